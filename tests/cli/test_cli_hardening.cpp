// The eleven cases of issue 11 (docs/hardening.md), each through the real `edmc` binary: the
// exit code, the message, bounded time and memory, and no partial output. The crafted inputs
// are built here: streams are written by the codec, then a field is patched and the chunk CRC
// resealed (or the chunks rewritten by WriteStream), so only the plausibility checks stand
// between them and the decoder.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "codec/core/crc32.h"
#include "codec/core/file_util.h"
#include "codec/io/mesh_io.h"
#include "codec/stream/container.h"
#include "codec/stream/stream.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

namespace fs = std::filesystem;

// Under AddressSanitizer (scripts/test.sh, build-asan) freed memory sits in ASan's quarantine
// and every access is checked: the memory and time bounds hold for the Release build only.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

struct CliRun {
  int code = -1;
  std::string output;  // stdout and stderr together
  double seconds = 0;
};

CliRun Edmc(const std::string& args) {
  const std::string cmd = std::string(EDMC_CLI_PATH) + " " + args + " 2>&1";
  CliRun r;
  const auto t0 = std::chrono::steady_clock::now();
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

// Peak RSS in MB of the largest child this test process has waited for (each ctest test is its
// own process, so this is the largest edmc run of the test).
double PeakChildMegabytes() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_maxrss) / 1024.0;
}

bool Has(const CliRun& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

// The exit code, a message, and the time bound of the issue (10 s).
void ExpectFails(const CliRun& r, int code, const std::string& message) {
  EXPECT_EQ(r.code, code) << r.output;
  EXPECT_TRUE(Has(r, message)) << "expected '" << message << "' in: " << r.output;
  if (!kSanitized) {
    EXPECT_LT(r.seconds, 10.0) << r.output;
  }
}

std::string WriteFrames(const std::string& dir, const std::vector<Mesh>& frames) {
  for (size_t t = 0; t < frames.size(); ++t)
    EXPECT_TRUE(WriteMesh(dir + "/f" + std::to_string(t) + ".obj", frames[t], false).ok());
  return dir;
}

std::string WriteSequence(const std::string& name, int frames) {
  return WriteFrames(test::TempDir(name), test::MakeFigureSequence(frames, true));
}

bool NothingBesides(const std::string& dir, const std::vector<std::string>& expected) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) return false;
  }
  return true;
}

// Re-seals the CRC of the chunk whose type field is at `offset`.
void ResealChunk(std::vector<uint8_t>* bytes, size_t offset) {
  uint8_t* chunk = bytes->data() + offset;
  uint32_t length = 0;
  std::memcpy(&length, chunk + 4, 4);
  const uint32_t crc = Crc32(chunk + 8, length, Crc32(chunk, 8));
  std::memcpy(chunk + 8 + length, &crc, 4);
}

// A stream of the generated figure, encoded by the binary; `flags` are encoder flags.
std::vector<uint8_t> EncodeFigure(const std::string& name, int frames, const std::string& flags,
                                  std::string* source = nullptr) {
  const std::string dir = WriteSequence(name, frames);
  if (source) *source = dir;
  const std::string edm = test::TempDir(name + "_edm") + "/s.edm";
  const CliRun enc = Edmc("encode " + dir + " -o " + edm + " " + flags + " -q");
  EXPECT_EQ(enc.code, 0) << enc.output;
  return *ReadFileBytes(edm);
}

// Case 1: a 2 GB file of zero bytes named frame.obj (sparse: costs no disk), and binary garbage
// below the size guard.
TEST(CliHardening, Case01HugeAndBinaryMeshFilesFailFast) {
  const std::string dir = test::TempDir("hard_zero");
  fs::create_directory(dir + "/big");
  std::ofstream(dir + "/big/frame.obj").close();
  fs::resize_file(dir + "/big/frame.obj", 2ull << 30);
  ExpectFails(Edmc("encode " + dir + "/big -o " + dir + "/x.edm -q"), 2, "more than the 1073741824");
  fs::create_directory(dir + "/zeros");
  std::ofstream(dir + "/zeros/frame.obj").close();
  fs::resize_file(dir + "/zeros/frame.obj", 512ull << 20);  // under the guard: the first NUL stops it
  ExpectFails(Edmc("encode " + dir + "/zeros -o " + dir + "/x.edm -q"), 2, "line 1: NUL byte");
  fs::create_directory(dir + "/line");
  std::ofstream(dir + "/line/frame.obj") << "v 0 0 0\n# " << std::string(1 << 20, 'x');
  ExpectFails(Edmc("encode " + dir + "/line -o " + dir + "/x.edm -q"), 2, "line 2: longer than 65536 bytes");
  fs::create_directory(dir + "/ply");
  std::ofstream(dir + "/ply/frame.ply").close();
  fs::resize_file(dir + "/ply/frame.ply", 512ull << 20);
  ExpectFails(Edmc("encode " + dir + "/ply -o " + dir + "/x.edm -q"), 2, "not a PLY file");
  if (!kSanitized) {
    EXPECT_LT(PeakChildMegabytes(), 500);
  }
  EXPECT_FALSE(fs::exists(dir + "/x.edm"));
}

// Case 2: --qp past the cap where Draco stays fast is a usage error, and --help says why.
TEST(CliHardening, Case02QpIsCapped) {
  const std::string dir = WriteSequence("hard_qp", 2);
  ExpectFails(Edmc("encode " + dir + " -o " + dir + "/x.edm --qp 30 -q"), 1, "--qp must be in 1..20");
  EXPECT_TRUE(Has(Edmc("encode --help"), "capped at 20"));
  const CliRun ok = Edmc("encode " + dir + " -o " + dir + "/x.edm --qp 20 --intra -q");
  EXPECT_EQ(ok.code, 0) << ok.output;
  if (!kSanitized) {
    EXPECT_LT(ok.seconds, 10.0);
  }
}

// Case 3: header steps no encoder writes, with valid checksums: refused before any frame, by
// every command, and decode leaves no folder.
TEST(CliHardening, Case03ImplausibleHeaderStepsAreCorrupt) {
  std::string src;
  const std::vector<uint8_t> good = EncodeFigure("hard_steps", 4, "--gof 4 --nodes 20 --rt adaptive --residual off", &src);
  const std::string out = test::TempDir("hard_steps_out");
  const size_t seqh = kFileHeaderBytes, payload = seqh + 8;
  for (auto [field, value, name] : {std::tuple{12, 1e30f, "rotation step"}, std::tuple{16, 1e35f, "translation step"}}) {
    std::vector<uint8_t> bad = good;
    std::memcpy(bad.data() + payload + field, &value, 4);
    ResealChunk(&bad, seqh);
    ASSERT_TRUE(WriteFileAtomic(out + "/bad.edm", bad, true).ok());
    ExpectFails(Edmc("decode " + out + "/bad.edm -o " + out + "/dec -q"), 3, name);
    EXPECT_FALSE(fs::exists(out + "/dec"));
    ExpectFails(Edmc("eval " + src + " " + out + "/bad.edm -q"), 3, name);
    ExpectFails(Edmc("info " + out + "/bad.edm"), 3, name);
  }
  EXPECT_TRUE(NothingBesides(out, {"bad.edm"}));
}

// Case 3, the payload side: a P-frame whose R/T (valid, resealed) throws the mesh a million
// diagonals away is refused naming the frame and the vertex, and no frame is written.
TEST(CliHardening, Case03FarAwayDecodedVertexIsCorrupt) {
  const std::vector<uint8_t> good = EncodeFigure("hard_far", 3, "--gof 3 --nodes 20 --rt adaptive --residual off");
  Expected<StreamContent> s = ReadStream(good);
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->frames[1].type, format::FrameType::kPredicted);
  const NodeSet& set = s->node_sets.front();
  std::vector<NodeTransform> far(set.vertices.size());
  for (NodeTransform& t : far) t.translation = Vec3(1e6f * s->header.bbox.diagonal(), 0, 0);
  s->frames[1].payload = EncodeRt(far, nullptr, nullptr, s->header.rt());
  const std::string out = test::TempDir("hard_far_out");
  ASSERT_TRUE(WriteFileAtomic(out + "/far.edm", WriteStream(*s), true).ok());
  ExpectFails(Edmc("decode " + out + "/far.edm -o " + out + "/dec -q"), 3, "frame 1: vertex 0: decoded position");
  EXPECT_FALSE(fs::exists(out + "/dec"));
  EXPECT_TRUE(NothingBesides(out, {"far.edm"}));
}

// Case 4: a valid stream of 4000 tiny P-frames in one GoF decodes in the memory of a few frames.
TEST(CliHardening, Case04LongGofDecodesInBoundedMemory) {
  const std::vector<uint8_t> good =
      EncodeFigure("hard_long", 3, "--gof 3 --nodes 8 --rt adaptive --residual off --max-drift 0 --no-mode-decision "
                                       "--patches off --refine off");
  Expected<StreamContent> s = ReadStream(good);
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->frames[2].type, format::FrameType::kPredicted);
  // Zero motion (identity R, T): a valid P-frame that leaves the mesh where it is, repeated.
  const std::vector<NodeTransform> still(s->node_sets.front().vertices.size());
  s->frames[1].payload = EncodeRt(still, nullptr, nullptr, s->header.rt());
  FrameChunk p = s->frames[2];
  p.payload = EncodeRt(still, &still, nullptr, s->header.rt());
  s->frames.resize(2);
  while (s->frames.size() < 4000) {
    s->frames.push_back(p);
    s->frames.back().index = uint32_t(s->frames.size() - 1);
  }
  s->header.frame_count = 4000;
  s->header.source_vertices = 0;
  for (const FrameChunk& f : s->frames) s->header.source_vertices += f.source_vertices;
  const std::string out = test::TempDir("hard_long_out");
  ASSERT_TRUE(WriteFileAtomic(out + "/long.edm", WriteStream(*s), true).ok());
  const CliRun dec = Edmc("decode " + out + "/long.edm --null --threads 1");
  EXPECT_EQ(dec.code, 0) << dec.output;
  EXPECT_TRUE(Has(dec, "4000 frames decoded")) << dec.output;
  if (kSanitized) return;
  EXPECT_LT(dec.seconds, 10.0);
  // The frames of one GoF were all held before: 144 MB for these 4000 frames of ~1k vertices.
  EXPECT_LT(PeakChildMegabytes(), 100) << "decode holds the frames of the GoF";
}

// Case 5: one vertex at 1e30 is bad input in both R/T modes, before any coding.
TEST(CliHardening, Case05CoordinateOutsideTheRangeIsBadInput) {
  std::vector<Mesh> frames = test::MakeFigureSequence(3, true);
  frames[1].positions[7].x() = 1e30f;
  const std::string dir = WriteFrames(test::TempDir("hard_far_vertex"), frames);
  for (const char* rt : {"huffman", "adaptive"})
    ExpectFails(Edmc("encode " + dir + " -o " + dir + "/x.edm --rt " + rt + " -q"), 2,
                "f1.obj: vertex 7: x = 1e+30 is outside the input range");
  EXPECT_FALSE(fs::exists(dir + "/x.edm"));
}

// Case 6: a scale jump of 100x between two frames is refused, naming both frames.
TEST(CliHardening, Case06ScaleJumpIsBadInput) {
  std::vector<Mesh> frames = test::MakeFigureSequence(4, true);
  for (Vec3& p : frames[2].positions) p *= 100.0f;
  const std::string dir = WriteFrames(test::TempDir("hard_scale"), frames);
  ExpectFails(Edmc("encode " + dir + " -o " + dir + "/x.edm -q"), 2, "frame 2: bounding-box diagonal");
  EXPECT_TRUE(Has(Edmc("encode " + dir + " -o " + dir + "/x.edm -q"), "scale jump"));
  EXPECT_FALSE(fs::exists(dir + "/x.edm"));
}

// Case 7, the output rule: the folder that holds an output must exist (exit 4); decode's OUTDIR
// is itself the output, created when its parent exists.
TEST(CliHardening, Case07MissingOutputFolderIsExitFour) {
  const std::string dir = WriteSequence("hard_outdir", 2);
  const std::string out = test::TempDir("hard_outdir_out");
  ASSERT_EQ(Edmc("encode " + dir + " -o " + out + "/s.edm --intra -q").code, 0);
  ExpectFails(Edmc("decode " + out + "/s.edm -o " + out + "/no/such/dir -q"), 4, "does not exist");
  EXPECT_FALSE(fs::exists(out + "/no"));
  ExpectFails(Edmc("encode " + dir + " -o " + out + "/no/s.edm -q"), 4, "does not exist");
  ExpectFails(Edmc("eval " + dir + " " + out + "/s.edm --json " + out + "/no/e.json -q"), 4, "does not exist");
  ExpectFails(Edmc("concat " + out + "/s.edm -o " + out + "/no/c.edm -q"), 4, "does not exist");
  EXPECT_FALSE(fs::exists(out + "/no"));
  EXPECT_EQ(Edmc("decode " + out + "/s.edm -o " + out + "/new -q").code, 0);  // one level is created
  EXPECT_TRUE(fs::exists(out + "/new/frame_0001.obj"));
}

// Case 8, the input rule: a missing input file or folder is exit 2 in every command.
TEST(CliHardening, Case08MissingInputIsExitTwo) {
  const std::string dir = WriteSequence("hard_missing", 2);
  const std::string none = dir + "/none.edm";
  ExpectFails(Edmc("decode " + none + " -o " + dir + "/dec -q"), 2, "none.edm: no such file");
  ExpectFails(Edmc("eval " + dir + " " + none + " -q"), 2, "none.edm");
  ExpectFails(Edmc("info " + none), 2, "none.edm: no such file");
  ExpectFails(Edmc("concat " + none + " -o " + dir + "/c.edm -q"), 2, "none.edm: no such file");
  ExpectFails(Edmc("encode " + dir + "/nothing -o " + dir + "/x.edm -q"), 2, "nothing");
  ExpectFails(Edmc("eval " + dir + "/nothing " + dir + " -q"), 2, "nothing");
  EXPECT_FALSE(fs::exists(dir + "/dec"));
}

// Case 9: more key nodes than a sensible share of the smallest frame's vertices is refused fast.
TEST(CliHardening, Case09TooManyNodesIsRefused) {
  const std::string dir = WriteSequence("hard_nodes", 3);
  ExpectFails(Edmc("encode " + dir + " -o " + dir + "/x.edm --nodes 65536 -q"), 1, "--nodes 65536");
  EXPECT_FALSE(fs::exists(dir + "/x.edm"));
}

// Case 10: OBJ face indices of 2^32 and more no longer wrap into range.
TEST(CliHardening, Case10HugeObjIndicesAreBadInput) {
  const std::string dir = test::TempDir("hard_index");
  for (const char* index : {"4294967297", "4294967296", "18446744073709551617"}) {
    std::ofstream(dir + "/a.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 " << index << "\n";
    const CliRun r = Edmc("encode " + dir + " -o " + dir + "/x.edm -q");
    ExpectFails(r, 2, "a.obj: face 0: index");
    EXPECT_TRUE(Has(r, "out of range")) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir + "/x.edm"));
}

}  // namespace
}  // namespace edmc
