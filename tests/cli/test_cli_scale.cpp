// Runs the real `edmc` binary on what issue 10 added: decode --null and --frames, a decode that
// fails leaving nothing behind, shards encoded by GNU parallel and joined by `edmc concat`.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "codec/core/file_util.h"
#include "codec/io/mesh_io.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

namespace fs = std::filesystem;

struct ProcessRun {
  int code = -1;
  std::string output;
};

ProcessRun Shell(const std::string& cmd) {
  ProcessRun r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}
ProcessRun Edmc(const std::string& args) { return Shell(std::string(EDMC_CLI_PATH) + " " + args); }

std::string WriteSequence(const std::string& name, int frames) {
  const std::string dir = test::TempDir(name) + "/seq";
  fs::create_directories(dir);
  const std::vector<Mesh> seq = test::MakeFigureSequence(frames, true);
  for (int t = 0; t < frames; ++t) {
    char file[32];
    std::snprintf(file, sizeof file, "/f%02d.obj", t);
    EXPECT_TRUE(WriteMesh(dir + file, seq[size_t(t)], false).ok());
  }
  return dir;
}

size_t Entries(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) (void)e, ++n;
  return n;
}

TEST(CliScale, DecodeNullFramesAndSeek) {
  const std::string seq = WriteSequence("cli_decode", 8), root = fs::path(seq).parent_path().string();
  ASSERT_EQ(Edmc("encode " + seq + " -o " + root + "/s.edm --gof 3 --nodes 30 --quiet").code, 0);
  ProcessRun null_run = Edmc("decode " + root + "/s.edm --null");
  EXPECT_EQ(null_run.code, 0) << null_run.output;
  EXPECT_NE(null_run.output.find("8 frames decoded"), std::string::npos) << null_run.output;
  EXPECT_NE(null_run.output.find("frames/s"), std::string::npos);
  // Frames 4..5 live in the GoF [3, 6): only those two files are written.
  ASSERT_EQ(Edmc("decode " + root + "/s.edm -o " + root + "/part --frames 4:6 --quiet").code, 0);
  EXPECT_EQ(Entries(root + "/part"), 2u);
  EXPECT_TRUE(fs::exists(root + "/part/frame_0004.obj"));
  EXPECT_TRUE(fs::exists(root + "/part/frame_0005.obj"));
  EXPECT_EQ(Edmc("decode " + root + "/s.edm -o " + root + "/x --frames 9:12").code, 1);
  EXPECT_EQ(Edmc("decode " + root + "/s.edm").code, 1);  // neither -o nor --null
}

TEST(CliScale, FailedDecodeLeavesNothingBehind) {
  const std::string seq = WriteSequence("cli_decode_fail", 6), root = fs::path(seq).parent_path().string();
  ASSERT_EQ(Edmc("encode " + seq + " -o " + root + "/s.edm --gof 3 --nodes 30 --quiet").code, 0);
  Expected<std::vector<uint8_t>> bytes = ReadFileBytes(root + "/s.edm");
  ASSERT_TRUE(bytes.ok());
  // Corrupt the last P-frame's payload and reseal nothing: the CRC check fails late in the file,
  // after the first GoF could have been written.
  std::vector<uint8_t> bad = *bytes;
  bad[bad.size() - 20] ^= 0x40;
  ASSERT_TRUE(WriteFileAtomic(root + "/bad.edm", bad, true).ok());
  const size_t before = Entries(root);
  ProcessRun r = Edmc("decode " + root + "/bad.edm -o " + root + "/out");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_FALSE(fs::exists(root + "/out"));
  EXPECT_EQ(Entries(root), before);  // no temporary folder either
  EXPECT_EQ(Edmc("decode " + root + "/s.edm -o " + root + "/no/such/dir").code, 4);
  EXPECT_EQ(Edmc("decode " + root + "/missing.edm -o " + root + "/out").code, 2);
}

TEST(CliScale, ShardsFromGnuParallelJoinToOneEncode) {
  if (Shell("command -v parallel").code != 0) GTEST_SKIP() << "GNU parallel is not installed (Debian package 'parallel')";
  const std::string seq = WriteSequence("cli_shards", 10), root = fs::path(seq).parent_path().string();
  const std::string flags = " --gof 3 --segment 4 --nodes 30 --rt adaptive --quiet";
  ASSERT_EQ(Edmc("encode " + seq + " -o " + root + "/whole.edm" + flags).code, 0);
  ProcessRun sharded = Shell("parallel --halt now,fail=1 " + std::string(EDMC_CLI_PATH) + " encode " + seq +
                      " --frames {1}:{2} --bbox-from " + seq + " -o " + root + "/shard_{1}.edm" + flags +
                      " ::: 0 4 8 :::+ 4 8 12");
  ASSERT_EQ(sharded.code, 0) << sharded.output;
  ProcessRun joined = Edmc("concat " + root + "/shard_0.edm " + root + "/shard_4.edm " + root + "/shard_8.edm -o " + root +
                    "/joined.edm --quiet");
  ASSERT_EQ(joined.code, 0) << joined.output;
  EXPECT_EQ(*ReadFileBytes(root + "/joined.edm"), *ReadFileBytes(root + "/whole.edm"));
  ProcessRun wrong_order = Edmc("concat " + root + "/shard_4.edm " + root + "/shard_0.edm -o " + root + "/x.edm");
  EXPECT_EQ(wrong_order.code, 1);
  EXPECT_NE(wrong_order.output.find("consecutive"), std::string::npos) << wrong_order.output;
}

}  // namespace
}  // namespace edmc
