// `edmc decode --format drc|glb` through the real binary: Draco files that Debian's own
// draco_decoder reads back to the decoded frames, glTF binaries that hold them (plain and under
// KHR_draco_mesh_compression), the manifest, and the refusals. (The Khronos validator runs in
// tests/export/gltf_validator.sh.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "codec/core/file_util.h"
#include "codec/export/draco_export.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/io/mesh_io.h"
#include "edmc/decode.h"
#include "edmc/export_frames.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 6;

test::CommandRun Edmc(const std::string& args) { return test::RunCommand(std::string(EDMC_CLI_PATH) + " " + args); }

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// A generated sequence with changing topology, encoded in GoFs of 3 (I- and P-frames both).
struct Encoded {
  std::string dir, edm;
};
Encoded EncodeFigure(const std::string& name) {
  Encoded e{test::TempDir(name), ""};
  const std::vector<Mesh> seq = test::MakeFigureSequence(kFrames, true);
  fs::create_directories(e.dir + "/src");
  for (int t = 0; t < kFrames; ++t) EXPECT_TRUE(WriteMesh(e.dir + "/src/f" + std::to_string(t) + ".obj", seq[t], false).ok());
  e.edm = e.dir + "/s.edm";
  const test::CommandRun r = Edmc("encode " + e.dir + "/src -o " + e.edm + " --gof 3 --nodes 30 --residual off --max-drift 0 -q");
  EXPECT_EQ(r.code, 0) << r.output;
  return e;
}

std::string Frame(const std::string& dir, int t, const char* ext) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%04d.%s", t, ext);
  return dir + name;
}

// Vertex and face lines of an OBJ as written (no cleaning).
std::pair<size_t, size_t> ObjCounts(const std::string& path) {
  std::istringstream in(ReadText(path));
  size_t v = 0, f = 0;
  for (std::string line; std::getline(in, line);) v += line.rfind("v ", 0) == 0, f += line.rfind("f ", 0) == 0;
  return {v, f};
}

Aabb ObjBox(const std::string& path) {
  std::istringstream in(ReadText(path));
  Aabb box;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("v ", 0) == 0) {
      std::istringstream xyz(line.substr(2));
      Vec3 p;
      xyz >> p.x() >> p.y() >> p.z();
      box.extend(p);
    }
  return box;
}

TEST(CliExport, DrcFramesAreWhatDracosOwnDecoderReads) {
  const Encoded e = EncodeFigure("cli_export_drc");
  ASSERT_EQ(Edmc("decode " + e.edm + " -o " + e.dir + "/obj -q").code, 0);
  const test::CommandRun r = Edmc("decode " + e.edm + " -o " + e.dir + "/drc --format drc -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const bool have_draco = test::RunCommand("command -v draco_decoder").code == 0;
  for (int t = 0; t < kFrames; ++t) {
    const std::string drc = Frame(e.dir + "/drc", t, "drc"), obj = Frame(e.dir + "/obj", t, "obj");
    Expected<std::vector<uint8_t>> bytes = ReadFileBytes(drc);
    ASSERT_TRUE(bytes.ok()) << bytes.status().message();
    const auto [obj_vertices, obj_faces] = ObjCounts(obj);
    Expected<DracoMeshFacts> facts = ReadDracoFacts(*bytes);
    ASSERT_TRUE(facts.ok()) << drc << ": " << facts.status().message();
    EXPECT_EQ(facts->faces, obj_faces) << drc;  // every face survives (a figure has no degenerate one)
    EXPECT_GE(facts->vertices, obj_vertices) << drc;  // Draco may split a non-manifold vertex, never merge
    if (!have_draco) continue;
    const std::string back = e.dir + "/back_" + std::to_string(t) + ".obj";
    const test::CommandRun d = test::RunCommand("draco_decoder -i " + drc + " -o " + back);
    ASSERT_EQ(d.code, 0) << d.output;
    const auto [vertices, faces] = ObjCounts(back);
    EXPECT_EQ(vertices, facts->vertices) << drc;
    EXPECT_EQ(faces, obj_faces) << drc;
    // The stream's qp (11): positions within one quantisation step of the decoded frame's.
    const Aabb a = ObjBox(back), b = ObjBox(obj);
    const float step = b.extent().maxCoeff() / float((1 << 11) - 1);
    EXPECT_LT((a.min - b.min).cwiseAbs().maxCoeff(), step) << drc;
    EXPECT_LT((a.max - b.max).cwiseAbs().maxCoeff(), step) << drc;
  }
  if (!have_draco) GTEST_SKIP() << "draco_decoder (Debian package draco) not found: checked with libdraco only";
}

TEST(CliExport, DracoQuantisationFollowsTheFlags) {
  const Encoded e = EncodeFigure("cli_export_qp");
  auto total = [&](const std::string& flags, const std::string& name) {
    const test::CommandRun r = Edmc("decode " + e.edm + " -o " + e.dir + "/" + name + " --format drc -q " + flags);
    EXPECT_EQ(r.code, 0) << r.output;
    uintmax_t bytes = 0;
    for (int t = 0; t < kFrames; ++t) bytes += fs::file_size(Frame(e.dir + "/" + name, t, "drc"));
    return bytes;
  };
  const uintmax_t coarse = total("--draco-qp 7", "q7"), stream = total("", "q11"), fine = total("--draco-qp 16", "q16");
  EXPECT_LT(coarse, stream);
  EXPECT_LT(stream, fine);
  EXPECT_EQ(stream, total("--draco-qp 11 --draco-level 7", "explicit"));  // the stream's qp 11, level 7
}

// A .glb read by hand (glTF 2.0, "GLB File Format Specification"): its JSON chunk and BIN chunk.
// (tinygltf 2.7's loader refuses the accessors without a bufferView that Draco primitives have.)
struct Glb {
  nlohmann::json json;
  std::string bin;
  const char* View(int view) const { return bin.data() + json["bufferViews"][view].value("byteOffset", 0); }
  size_t ViewLength(int view) const { return json["bufferViews"][view]["byteLength"].get<size_t>(); }
};

Glb LoadGlb(const std::string& path) {
  const std::string bytes = ReadText(path);
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  Glb g;
  EXPECT_GE(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32(4), 2u);            // version
  EXPECT_EQ(u32(8), bytes.size());  // total length
  const uint32_t json_length = u32(12);
  EXPECT_EQ(u32(16), 0x4E4F534Au);  // "JSON"
  g.json = nlohmann::json::parse(bytes.substr(20, json_length));
  const size_t bin_at = 20 + json_length;
  if (bin_at + 8 <= bytes.size()) {
    EXPECT_EQ(u32(bin_at + 4), 0x004E4942u);  // "BIN"
    g.bin = bytes.substr(bin_at + 8, u32(bin_at));
  }
  return g;
}

TEST(CliExport, GlbFramesHoldTheDecodedMeshes) {
  const Encoded e = EncodeFigure("cli_export_glb");
  ASSERT_EQ(Edmc("decode " + e.edm + " -o " + e.dir + "/obj -q").code, 0);
  ASSERT_EQ(Edmc("decode " + e.edm + " -o " + e.dir + "/glb --format glb -q").code, 0);
  const test::CommandRun r = Edmc("decode " + e.edm + " -o " + e.dir + "/glbd --format glb --glb-draco -q");
  ASSERT_EQ(r.code, 0) << r.output;
  for (int t = 0; t < kFrames; ++t) {
    const Mesh decoded = test::ReadMeshOrEmpty(Frame(e.dir + "/obj", t, "obj"));
    const Glb plain = LoadGlb(Frame(e.dir + "/glb", t, "glb"));
    ASSERT_EQ(plain.json["meshes"].size(), 1u);
    const nlohmann::json& p = plain.json["meshes"][0]["primitives"][0];
    const nlohmann::json& pos = plain.json["accessors"][p["attributes"]["POSITION"].get<int>()];
    ASSERT_EQ(pos["count"], decoded.vertex_count());
    EXPECT_EQ(plain.json["accessors"][p["indices"].get<int>()]["count"], 3 * decoded.face_count());
    ASSERT_EQ(plain.ViewLength(pos["bufferView"]), decoded.vertex_count() * sizeof(Vec3));
    const float* xyz = reinterpret_cast<const float*>(plain.View(pos["bufferView"]));
    for (size_t v = 0; v < decoded.vertex_count(); v += 97)  // the OBJ's 9 digits round-trip a float
      EXPECT_EQ(Vec3(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]), decoded.positions[v]) << "frame " << t << " vertex " << v;

    const Glb draco = LoadGlb(Frame(e.dir + "/glbd", t, "glb"));
    ASSERT_EQ(draco.json["extensionsRequired"], nlohmann::json::array({"KHR_draco_mesh_compression"}));
    const nlohmann::json& q = draco.json["meshes"][0]["primitives"][0];
    const nlohmann::json& ext = q["extensions"]["KHR_draco_mesh_compression"];
    const int view = ext["bufferView"];
    const std::vector<uint8_t> bitstream(draco.View(view), draco.View(view) + draco.ViewLength(view));
    Expected<DracoMeshFacts> facts = ReadDracoFacts(bitstream);
    ASSERT_TRUE(facts.ok()) << facts.status().message();
    EXPECT_EQ(facts->position_id, ext["attributes"]["POSITION"]);
    EXPECT_EQ(draco.json["accessors"][q["attributes"]["POSITION"].get<int>()]["count"], facts->vertices);
    EXPECT_EQ(draco.json["accessors"][q["indices"].get<int>()]["count"], 3 * size_t(facts->faces));
    EXPECT_EQ(facts->faces, decoded.face_count());
  }
}

TEST(CliExport, ManifestListsTheFramesInOrder) {
  const Encoded e = EncodeFigure("cli_export_manifest");
  const test::CommandRun r =
      Edmc("decode " + e.edm + " -o " + e.dir + "/m --format drc --manifest --fps 25 --frames 1:5 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = nlohmann::json::parse(ReadText(e.dir + "/m/manifest.json"));
  EXPECT_EQ(m["format"], "drc");
  EXPECT_EQ(m["fps"], 25.0);
  EXPECT_EQ(m["draco"]["quantization_bits"], 11);
  ASSERT_EQ(m["frame_count"], 4);
  for (int i = 0; i < 4; ++i) {
    const nlohmann::json& f = m["frames"][i];
    EXPECT_EQ(f["index"], i + 1);
    EXPECT_EQ(f["type"].get<std::string>(), i + 1 == 3 ? "I" : "P");  // GoFs of 3: frame 3 starts the second
    EXPECT_DOUBLE_EQ(f["time"].get<double>(), i / 25.0);
    EXPECT_TRUE(fs::exists(e.dir + "/m/" + f["file"].get<std::string>())) << f["file"];
  }
}

TEST(CliExport, RefusesBadFlagsAndOutputs) {
  const Encoded e = EncodeFigure("cli_export_bad");
  const std::string d = "decode " + e.edm + " -o " + e.dir;
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const Case cases[] = {
      {d + "/a --format gltf", 1, "--format must be obj, ply, drc or glb (got 'gltf')"},
      {d + "/a --format drc --glb-draco", 1, "--glb-draco (Draco-compressed glTF) needs --format glb"},
      {d + "/a --format glb --draco-qp 12", 1, "--draco-qp needs --format drc or --glb-draco"},
      {d + "/a --format drc --draco-qp 0", 1, "quantisation bits must be in 1..20"},
      {d + "/a --format drc --draco-level 11", 1, "the level in 0..10"},
      {d + "/a --format drc --draco-qp x", 1, "--draco-qp expects an integer"},
      {d + "/a --format drc --fps 30", 1, "--fps needs --manifest"},
      {d + "/a --format drc --manifest --fps 0", 1, "--fps expects a positive number"},
      {d + "/no/such/a --format glb", 4, "does not exist"},
  };
  for (const Case& c : cases) {
    const test::CommandRun r = Edmc(c.args + " -q");
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(e.dir + "/a"));  // nothing written by a refused run
  ASSERT_EQ(Edmc(d + "/a --format glb --manifest -q").code, 0);
  const test::CommandRun again = Edmc(d + "/a --format glb --manifest -q");
  EXPECT_EQ(again.code, 4);
  EXPECT_NE(again.output.find("exists (use -y to overwrite)"), std::string::npos) << again.output;
  EXPECT_EQ(Edmc(d + "/a --format glb --manifest -q -y").code, 0);
}

// edmc::api::ExportFrames on the API's decoded frames writes the CLI's bytes, file for file.
TEST(ApiExport, WritesWhatTheCliWrites) {
  const Encoded e = EncodeFigure("api_export");
  api::Result<api::Decoder> decoder = api::Decoder::OpenFile(e.edm);
  ASSERT_TRUE(decoder.ok()) << decoder.status().message();
  std::vector<api::Frame> frames;
  ASSERT_TRUE(decoder->DecodeAll([&](api::DecodedFrame&& f) { return frames.push_back(f.mesh), api::Status(); }).ok());
  for (const char* flags : {"--format glb --glb-draco", "--format drc", "--format ply"}) {
    const std::string format = std::string(flags).substr(9, 3);
    ASSERT_EQ(Edmc("decode " + e.edm + " -o " + e.dir + "/cli_" + format + " -q --manifest " + flags).code, 0);
    api::ExportOptions o;
    o.glb_draco = format == "glb";
    o.manifest = true;
    const api::Status s = api::ExportFrames(frames, e.dir + "/api_" + format, format, o);
    ASSERT_TRUE(s.ok()) << s.message();
    for (int t = 0; t < kFrames; ++t)
      EXPECT_EQ(ReadText(Frame(e.dir + "/api_" + format, t, format.c_str())),
                ReadText(Frame(e.dir + "/cli_" + format, t, format.c_str())))
          << format << " frame " << t;
    // The API knows no frame types: the manifests differ in those only.
    nlohmann::json a = nlohmann::json::parse(ReadText(e.dir + "/api_" + format + "/manifest.json"));
    nlohmann::json c = nlohmann::json::parse(ReadText(e.dir + "/cli_" + format + "/manifest.json"));
    for (nlohmann::json* m : {&a, &c})
      for (nlohmann::json& f : (*m)["frames"]) f.erase("type");
    EXPECT_EQ(a, c) << format;
  }
}

TEST(ApiExport, RefusesWithTheCodesOfTheCli) {
  const std::string dir = test::TempDir("api_export_bad");
  api::Frame triangle{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}};
  auto code = [&](const std::vector<api::Frame>& frames, const std::string& folder, const std::string& format,
                  api::ExportOptions o = {}) { return api::ExportFrames(frames, folder, format, o).code(); };
  EXPECT_EQ(code({triangle}, dir + "/a", "gltf"), api::ErrorCode::kUsage);
  api::ExportOptions draco_on_drc;
  draco_on_drc.glb_draco = true;
  EXPECT_EQ(code({triangle}, dir + "/a", "drc", draco_on_drc), api::ErrorCode::kUsage);
  api::ExportOptions bad_qp;
  bad_qp.draco_qp = 31;
  EXPECT_EQ(code({triangle}, dir + "/a", "drc", bad_qp), api::ErrorCode::kUsage);
  EXPECT_EQ(code({}, dir + "/a", "glb"), api::ErrorCode::kBadInput);
  EXPECT_EQ(code({api::Frame{{0, 0, 0}, {0, 1, 2}}}, dir + "/a", "glb"), api::ErrorCode::kBadInput);  // index 1 of 1 vertex
  EXPECT_EQ(code({api::Frame{{NAN, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}}}, dir + "/a", "drc"), api::ErrorCode::kBadInput);
  EXPECT_EQ(code({api::Frame{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {}}}, dir + "/a", "glb"), api::ErrorCode::kBadInput);  // no face
  EXPECT_EQ(code({triangle}, dir + "/no/a", "glb"), api::ErrorCode::kIoError);
  EXPECT_FALSE(fs::exists(dir + "/a"));
  ASSERT_EQ(code({triangle, triangle}, dir + "/a", "glb"), api::ErrorCode::kOk);
  EXPECT_TRUE(fs::exists(dir + "/a/frame_0001.glb"));
  EXPECT_EQ(code({triangle}, dir + "/a", "glb"), api::ErrorCode::kIoError);  // exists, no overwrite
}

}  // namespace
}  // namespace edmc
