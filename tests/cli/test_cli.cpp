// Runs the real `edmc` binary: exit codes, messages, atomic outputs, -y, --help.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "codec/core/file_util.h"
#include "codec/io/mesh_io.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string output;  // stdout and stderr together
};

CliRun Edmc(const std::string& args) {
  std::string cmd = std::string(EDMC_CLI_PATH) + " " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

// A small generated sequence with changing topology, written as OBJ frames.
std::string WriteSequence(const std::string& name, int frames) {
  std::string dir = test::TempDir(name);
  std::vector<Mesh> seq = test::MakeFigureSequence(frames, true);
  for (int t = 0; t < frames; ++t)
    EXPECT_TRUE(WriteMesh(dir + "/f" + std::to_string(t) + ".obj", seq[t], false).ok());
  return dir;
}

TEST(Cli, HelpAndUsage) {
  EXPECT_EQ(Edmc("").code, 1);
  EXPECT_EQ(Edmc("--help").code, 0);
  for (const char* cmd : {"encode", "decode", "eval", "info"}) {
    CliRun r = Edmc(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.output.find("usage: edmc " + std::string(cmd)), std::string::npos) << r.output;
  }
  EXPECT_EQ(Edmc("frobnicate").code, 1);
  CliRun bad_flag = Edmc("encode x -o y.edm --bogus");
  EXPECT_EQ(bad_flag.code, 1);
  EXPECT_NE(bad_flag.output.find("unknown option '--bogus'"), std::string::npos);
  EXPECT_EQ(Edmc("encode x -o y.edm --gof").code, 1);
  EXPECT_EQ(Edmc("encode x -o y.edm --gof abc").code, 1);
  EXPECT_EQ(Edmc("encode x -o y.edm --qp 99").code, 1);
  // The edit flags (issue 16): words, levels and thresholds out of range are usage errors, named.
  for (const char* bad : {"--patches sometimes", "--refine 9", "--patch-threshold 0", "--delete-threshold abc",
                          "--delete-threshold 0.5"}) {
    CliRun r = Edmc(std::string("encode x -o y.edm ") + bad);
    EXPECT_EQ(r.code, 1) << bad;
    const std::string flag = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(r.output.find(flag), std::string::npos) << bad << ": " << r.output;
  }
  EXPECT_EQ(Edmc("encode x").code, 1);  // no -o
}

TEST(Cli, EncodeDecodeEvalInfo) {
  std::string dir = WriteSequence("cli_seq", 4);
  std::string out = test::TempDir("cli_out");
  std::string edm = out + "/s.edm";
  CliRun enc = Edmc("encode " + dir + " -o " + edm + " --gof 2 --nodes 30 --residual off --max-drift 0 -q");
  ASSERT_EQ(enc.code, 0) << enc.output;
  EXPECT_TRUE(enc.output.empty()) << "--quiet printed: " << enc.output;
  CliRun info = Edmc("info " + edm);
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("frames      4 in 2 GoFs"), std::string::npos) << info.output;
  CliRun dec = Edmc("decode " + edm + " -o " + out + "/dec -q");
  ASSERT_EQ(dec.code, 0) << dec.output;
  for (int t = 0; t < 4; ++t) EXPECT_TRUE(fs::exists(out + "/dec/frame_000" + std::to_string(t) + ".obj"));
  CliRun eval = Edmc("eval " + dir + " " + edm + " --json " + out + "/e.json --csv " + out + "/e.csv -q");
  ASSERT_EQ(eval.code, 0) << eval.output;
  std::ifstream json(out + "/e.json");
  std::string text((std::istreambuf_iterator<char>(json)), {});
  for (const char* key : {"\"frames\": 4", "\"bpvf\"", "\"rmse_seq\"", "\"rmse_seq_over_diag\"", "\"hausdorff\"",
                          "\"per_frame\"", "\"type\": \"P\"", "\"rms_sym\""})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  CliRun eval_dir = Edmc("eval " + dir + " " + out + "/dec --json - -q");  // decoded frames from files
  EXPECT_EQ(eval_dir.code, 0) << eval_dir.output;
  EXPECT_NE(eval_dir.output.find("\"rmse_seq\""), std::string::npos);
}

TEST(Cli, NeverOverwritesWithoutYes) {
  std::string dir = WriteSequence("cli_seq_y", 2);
  std::string out = test::TempDir("cli_out_y");
  std::string edm = out + "/s.edm";
  ASSERT_EQ(Edmc("encode " + dir + " -o " + edm + " --intra -q").code, 0);
  auto before = ReadFileBytes(edm);
  CliRun again = Edmc("encode " + dir + " -o " + edm + " --intra --qp 8 -q");
  EXPECT_EQ(again.code, 4);
  EXPECT_NE(again.output.find("exists"), std::string::npos);
  EXPECT_EQ(*ReadFileBytes(edm), *before);  // untouched
  EXPECT_EQ(Edmc("encode " + dir + " -o " + edm + " --intra --qp 8 -y -q").code, 0);
  EXPECT_NE(*ReadFileBytes(edm), *before);
  EXPECT_EQ(Edmc("encode " + dir + " -o " + out + "/no/such/dir/s.edm -q").code, 4);
  for (const auto& e : fs::directory_iterator(out))  // no temporary file left behind
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos);
}

TEST(Cli, BadInputIsExitTwo) {
  std::string dir = test::TempDir("cli_bad");
  std::ofstream(dir + "/a.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n";
  CliRun r = Edmc("encode " + dir + " -o " + dir + "/x.edm -q");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("a.obj"), std::string::npos) << r.output;
  EXPECT_EQ(Edmc("encode " + dir + "/missing -o " + dir + "/x.edm -q").code, 2);
  EXPECT_FALSE(fs::exists(dir + "/x.edm"));
}

TEST(Cli, CorruptStreamIsExitThree) {
  std::string dir = WriteSequence("cli_seq_c", 2);
  std::string out = test::TempDir("cli_out_c");
  ASSERT_EQ(Edmc("encode " + dir + " -o " + out + "/s.edm --gof 2 --nodes 20 --residual off --max-drift 0 -q").code, 0);
  std::vector<uint8_t> bytes = *ReadFileBytes(out + "/s.edm");
  std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + bytes.size() / 2);
  ASSERT_TRUE(WriteFileAtomic(out + "/cut.edm", cut, true).ok());
  std::vector<uint8_t> flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x10;
  ASSERT_TRUE(WriteFileAtomic(out + "/flip.edm", flipped, true).ok());
  for (const char* cmd : {"info", "decode", "eval"}) {
    std::string extra = std::string(cmd) == "decode" ? " -o " + out + "/d" : "";
    std::string src = std::string(cmd) == "eval" ? dir + " " : "";
    CliRun cut_run = Edmc(std::string(cmd) + " " + src + out + "/cut.edm" + extra + " -q");
    EXPECT_EQ(cut_run.code, 3) << cmd << ": " << cut_run.output;
    EXPECT_NE(cut_run.output.find("truncated"), std::string::npos) << cut_run.output;
    CliRun flip_run = Edmc(std::string(cmd) + " " + src + out + "/flip.edm" + extra + " -q");
    EXPECT_EQ(flip_run.code, 3) << cmd << ": " << flip_run.output;
    EXPECT_NE(flip_run.output.find("checksum mismatch"), std::string::npos) << flip_run.output;
  }
}

}  // namespace
}  // namespace edmc
