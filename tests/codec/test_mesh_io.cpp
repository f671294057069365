// OBJ and PLY reading and writing: exact round trips, the PLY encodings and layouts, polygon
// triangulation, cleaning counts, and a kBadInput naming the file and element for every
// malformed input the readers promise to catch.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

#include "codec/io/clean.h"
#include "codec/io/mesh_io.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

using test::MakeFigure;
using test::MakeIcosphere;

std::string WriteText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string WriteBytes(const std::string& dir, const std::string& name, const std::vector<uint8_t>& bytes) {
  return WriteText(dir, name, std::string(bytes.begin(), bytes.end()));
}

// Positions compared bit for bit (EXPECT_EQ on floats would also accept -0 == 0).
void ExpectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  EXPECT_EQ(0, std::memcmp(a.position_data(), b.position_data(), a.vertex_count() * sizeof(Vec3)));
  EXPECT_EQ(a.faces, b.faces);
}

// Asserts kBadInput and that the message holds every fragment.
void ExpectBadInput(const Status& status, std::initializer_list<std::string> fragments) {
  ASSERT_FALSE(status.ok()) << "expected an error containing " << *fragments.begin();
  EXPECT_EQ(status.code(), ErrorCode::kBadInput) << status.message();
  for (const std::string& f : fragments) EXPECT_NE(status.message().find(f), std::string::npos) << status.message();
}

Status ObjStatus(const std::string& text) { return DecodeObj(text, "t.obj").status(); }
Status PlyStatus(const std::string& text) {
  return DecodePly(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "t.ply").status();
}

// ---- round trips -------------------------------------------------------------------------

TEST(MeshIo, WriteThenReadGivesTheSameMeshBothFormats) {
  const std::string dir = test::TempDir("mesh_io_roundtrip");
  const Mesh figure = MakeFigure(0.37f, 2);
  for (const char* name : {"figure.obj", "figure.ply", "FIGURE.OBJ", "figure.Ply"}) {
    const std::string path = dir + "/" + name;
    ASSERT_TRUE(WriteMesh(path, figure, false).ok()) << name;
    MeshCleanReport report;
    auto back = ReadMesh(path, &report);
    ASSERT_TRUE(back.ok()) << back.status().message();
    ExpectSameMesh(figure, *back);
    EXPECT_EQ(report.dropped(), 0u);
  }
}

TEST(MeshIo, ObjTextRoundTripsEveryFloatExactly) {
  // Arbitrary bit patterns: subnormals, huge and tiny magnitudes, negative zero. Each random
  // vertex makes a face with two fixed ones, so no face is degenerate and cleaning keeps all.
  std::mt19937 rng(7);
  Mesh mesh;
  mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(-0.0f, 1e-45f, 3.4028235e38f)};
  for (uint32_t i = 0; i < 3000; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      float f;
      do {
        const uint32_t bits = rng();
        std::memcpy(&f, &bits, 4);
      } while (!std::isfinite(f));
      p[k] = f;
    }
    p.y() = p.y() == 0 ? 1.0f : p.y();  // off the line through the fixed vertices
    mesh.positions.push_back(p);
  }
  for (uint32_t i = 2; i < mesh.vertex_count(); ++i) mesh.faces.push_back({0, 1, i});
  auto back = DecodeObj(EncodeObj(mesh), "random.obj");
  ASSERT_TRUE(back.ok()) << back.status().message();
  ExpectSameMesh(mesh, *back);
  const std::vector<uint8_t> ply = EncodePly(mesh);
  auto back_ply = DecodePly(ply.data(), ply.size(), "random.ply");
  ASSERT_TRUE(back_ply.ok()) << back_ply.status().message();
  ExpectSameMesh(mesh, *back_ply);
}

TEST(MeshIo, WriteMeshRefusals) {
  const std::string dir = test::TempDir("mesh_io_write");
  const Mesh ico = MakeIcosphere(0, 1.0f);
  ASSERT_TRUE(WriteMesh(dir + "/a.obj", ico, false).ok());
  EXPECT_EQ(WriteMesh(dir + "/a.obj", ico, false).code(), ErrorCode::kIoError);
  EXPECT_TRUE(WriteMesh(dir + "/a.obj", ico, true).ok());
  EXPECT_EQ(WriteMesh(dir + "/a.stl", ico, true).code(), ErrorCode::kUsage);
  EXPECT_EQ(WriteMesh(dir + "/missing/a.obj", ico, true).code(), ErrorCode::kIoError);
  Mesh broken = ico;
  broken.faces[3][1] = 99;
  EXPECT_EQ(WriteMesh(dir + "/b.ply", broken, true).code(), ErrorCode::kInternal);
}

// ---- OBJ ---------------------------------------------------------------------------------

TEST(MeshIo, ObjIgnoresExtrasAndFanTriangulatesPolygons) {
  const std::string text =
      "# a quad, a pentagon and a triangle\r\n"
      "mtllib none.mtl\r\no thing\r\ng part\r\n"
      "v 0 0 0\r\nv 1 0 0\r\n  v\t1 1 0 1.0\r\nv 0 1 0 0.5 0.5 0.5\r\nv -1 0.5 0\r\n"
      "v +2 2e0 .5\nvn 0 0 1\nvt 0.5 0.5\nusemtl skin\ns 1\n"
      "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
      "f 1//1 4//1 5//1 6//1 2//1\n"
      "f 2 6 3\n"
      "l 1 2\n";
  MeshCleanReport report;
  auto mesh = DecodeObj(text, "poly.obj", &report);
  ASSERT_TRUE(mesh.ok()) << mesh.status().message();
  EXPECT_EQ(mesh->vertex_count(), 6u);
  EXPECT_EQ(mesh->positions[2], Vec3(1, 1, 0));
  EXPECT_EQ(mesh->positions[5], Vec3(2, 2, 0.5f));
  EXPECT_EQ(report.polygons_triangulated, 2u);
  EXPECT_EQ(report.dropped(), 0u);
  const std::vector<Face> expected = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1}, {1, 5, 2}};
  EXPECT_EQ(mesh->faces, expected);
  EXPECT_EQ(report.Summary(), "");
}

TEST(MeshIo, CleaningCountsAndCompaction) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 0 0 1\nv 5 5 5\n"
      "f 1 2 3\n"   // kept
      "f 1 1 2\n"   // repeated index
      "f 1 2 4\n"   // zero area: 4 lies on the line through 1 and 2
      "f 3 2 1\n"   // same vertex set as the first, reversed
      "f 2 3 1\n"   // same vertex set, rotated
      "f 1 3 5\n"   // kept
      "f 1 2\n";    // two corners
  MeshCleanReport report;
  auto mesh = DecodeObj(text, "dirty.obj", &report);
  ASSERT_TRUE(mesh.ok()) << mesh.status().message();
  EXPECT_EQ(report.degenerate_faces, 3u);
  EXPECT_EQ(report.duplicate_faces, 2u);
  EXPECT_EQ(report.unreferenced_vertices, 2u);  // vertex 4 (only in a degenerate face) and 6
  EXPECT_EQ(report.dropped(), 7u);
  EXPECT_EQ(report.Summary(), "dropped 3 degenerate faces, 2 duplicate faces, 2 unreferenced vertices");
  // Order kept, indices compacted: vertices 1, 2, 3, 5.
  ASSERT_EQ(mesh->vertex_count(), 4u);
  EXPECT_EQ(mesh->positions[3], Vec3(0, 0, 1));
  const std::vector<Face> expected = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(mesh->faces, expected);
  // The report passed to a reader accumulates.
  ASSERT_TRUE(DecodeObj(text, "dirty.obj", &report).ok());
  EXPECT_EQ(report.dropped(), 14u);
}

TEST(MeshIo, CleanMeshAndSummaryDirectly) {
  Mesh mesh = MakeIcosphere(1, 1.0f);
  const Mesh clean = mesh;
  mesh.faces.push_back(mesh.faces[5]);
  mesh.positions.push_back(Vec3(9, 9, 9));
  MeshCleanReport report;
  Mesh out = CleanMesh(mesh, &report);
  ExpectSameMesh(clean, out);
  EXPECT_EQ(report.Summary(), "dropped 1 duplicate face, 1 unreferenced vertex");
  MeshCleanReport sum;
  sum.Add(report);
  sum.Add(report);
  EXPECT_EQ(sum.duplicate_faces, 2u);
  EXPECT_EQ(sum.dropped(), 4u);
  EXPECT_EQ(MeshCleanReport{}.Summary(), "");
  // Out-of-range faces are dropped, never read.
  Mesh bad = clean;
  bad.faces[0][2] = 1000;
  MeshCleanReport bad_report;
  EXPECT_EQ(CleanMesh(bad, &bad_report).face_count(), clean.face_count() - 1);
  EXPECT_EQ(bad_report.degenerate_faces, 1u);
  EXPECT_EQ(CleanMesh(clean, nullptr).face_count(), clean.face_count());
}

TEST(MeshIo, ValidateMeshNamesTheElement) {
  Mesh mesh = MakeIcosphere(0, 1.0f);
  EXPECT_TRUE(ValidateMesh(mesh, "m").ok());
  Mesh bad_index = mesh;
  bad_index.faces[12][1] = 12;
  ExpectBadInput(ValidateMesh(bad_index, "m"), {"m: face 12", "index 12", "12 vertices"});
  Mesh bad_value = mesh;
  bad_value.positions[3].y() = std::numeric_limits<float>::quiet_NaN();
  ExpectBadInput(ValidateMesh(bad_value, "m"), {"vertex 3", "y is nan"});
  bad_value.positions[3].y() = -std::numeric_limits<float>::infinity();
  ExpectBadInput(ValidateMesh(bad_value, "m"), {"vertex 3", "y is infinite"});
}

TEST(MeshIo, MalformedObjIsBadInputNamingFileAndElement) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  ExpectBadInput(ObjStatus(""), {"t.obj", "no vertices"});
  ExpectBadInput(ObjStatus(tri), {"t.obj", "no faces"});
  ExpectBadInput(ObjStatus(tri + "f 1 2 3\nf 1 2 4\n"), {"t.obj", "face 1", "index 4 out of range", "3 vertices"});
  ExpectBadInput(ObjStatus(tri + "f -1 -2 -3\n"), {"t.obj", "face 0", "negative index -1"});
  ExpectBadInput(ObjStatus(tri + "f 0 1 2\n"), {"t.obj", "face 0", "index 0"});
  ExpectBadInput(ObjStatus(tri + "f 1 2 3\nf 1 a 3\n"), {"t.obj", "face 1", "index 'a' is not a number"});
  ExpectBadInput(ObjStatus("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), {"t.obj", "line 2", "vertex 1", "'nan'"});
  ExpectBadInput(ObjStatus("v 0 0 0\n\nv 0 -inf 0\nf 1 2 2\n"), {"line 3", "vertex 1", "not finite"});
  ExpectBadInput(ObjStatus("v 0 0 1e39\n"), {"line 1", "vertex 0", "overflows"});
  ExpectBadInput(ObjStatus("v 0 0\n"), {"line 1", "vertex 0", "fewer than 3"});
  ExpectBadInput(ObjStatus("v 0 x 1\n"), {"vertex 0", "'x' is not a number"});
  ExpectBadInput(ObjStatus("v 0 0 0\r\nv 1 1 1\r\nv 2 2 2\r\nf 1 2 3\r\n"), {"t.obj", "no faces left", "1 degenerate face"});
  // Underflow is a number (zero), not an error.
  EXPECT_TRUE(ObjStatus("v 1e-60 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").ok());
}

// The strict parser (issue 11): 64-bit indices, corner syntax, binary data and line length.
TEST(MeshIo, ObjParserRefusesWhatTinyobjloaderBent) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_TRUE(ObjStatus(tri + "f 1/1/1 2//3 +3/7\n").ok());
  ExpectBadInput(ObjStatus(tri + "f 1 2 4294967297\n"), {"face 0", "index 4294967297 out of range"});
  ExpectBadInput(ObjStatus(tri + "f 1 2 99999999999999999999\n"), {"face 0", "is out of range"});
  ExpectBadInput(ObjStatus(tri + "f 1 2 3a\n"), {"face 0", "index '3a' is not a number"});
  ExpectBadInput(ObjStatus(tri + "f 1/x 2 3\n"), {"face 0", "corner '1/x'"});
  ExpectBadInput(ObjStatus(tri + "f 1/2/3/4 2 3\n"), {"face 0", "corner '1/2/3/4'"});
  ExpectBadInput(ObjStatus(tri + std::string("# \0\nf 1 2 3\n", 12)), {"line 4", "NUL byte"});
  ExpectBadInput(ObjStatus(tri + "# " + std::string(70000, 'x') + "\nf 1 2 3\n"), {"line 4", "longer than 65536"});
  // A face may name a vertex defined after it; the first wrong face is reported, in face order.
  EXPECT_TRUE(ObjStatus("f 1 2 3\n" + tri).ok());
  ExpectBadInput(ObjStatus(tri + "f 1 2 9\nf 0 1 2\n"), {"face 0", "index 9 out of range"});
}

TEST(MeshIo, ReadMeshFileErrorsNameThePath) {
  const std::string dir = test::TempDir("mesh_io_files");
  ExpectBadInput(ReadMesh(dir + "/absent.obj").status(), {dir + "/absent.obj"});
  ExpectBadInput(ReadMesh(dir + "/absent.ply").status(), {dir + "/absent.ply"});
  const std::string stl = WriteText(dir, "mesh.stl", "solid\n");
  ExpectBadInput(ReadMesh(stl).status(), {stl, "unsupported mesh format '.stl'"});
  const std::string empty = WriteText(dir, "empty.ply", "");
  ExpectBadInput(ReadMesh(empty).status(), {empty, "not a PLY file"});
  const std::string bad = WriteText(dir, "bad.obj", "v 0 0 0\nf 1 2 3\n");
  ExpectBadInput(ReadMesh(bad).status(), {bad, "face 0", "out of range"});
}

// Truncating OBJ text anywhere may leave a valid smaller mesh, but never a crash or a
// different kind of error.
TEST(MeshIo, EveryObjPrefixIsAMeshOrBadInput) {
  const std::string text = EncodeObj(MakeIcosphere(0, 1.0f)) + "f 1 2 3 4 5\n";
  for (size_t n = 0; n <= text.size(); ++n) {
    auto mesh = DecodeObj(std::string_view(text.data(), n), "p.obj");
    if (!mesh.ok()) {
      EXPECT_EQ(mesh.status().code(), ErrorCode::kBadInput) << mesh.status().message();
    }
  }
}

// ---- PLY ---------------------------------------------------------------------------------

TEST(MeshIo, AsciiPlyWithExtraPropertiesAndElements) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment hand written\r\nobj_info test\r\n"
      "element vertex 5\r\n"
      "property float nx\r\nproperty double x\r\nproperty float64 y\r\nproperty float32 z\r\n"
      "property uchar red\r\nproperty list uchar int uv\r\n"
      "element face 2\r\n"
      "property uchar flags\r\nproperty list uchar int vertex_indices\r\n"
      "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
      "end_header\r\n"
      "0.5 0 0 0 255 2 7 8\r\n"
      "0.5 1 0 0 1 0\r\n"
      "0.5 1 1 0 1 1 9\r\n"
      "0.5 0 1 0 1 0\r\n"
      "0.5 +0.25 0.5 1e-1 0 0\r\n"
      "3 4 0 1 2 3\r\n"
      "0 3 3 2 4\r\n"
      "0 1\r\n";
  MeshCleanReport report;
  auto mesh = DecodePly(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "a.ply", &report);
  ASSERT_TRUE(mesh.ok()) << mesh.status().message();
  ASSERT_EQ(mesh->vertex_count(), 5u);
  EXPECT_EQ(mesh->positions[2], Vec3(1, 1, 0));
  EXPECT_EQ(mesh->positions[4], Vec3(0.25f, 0.5f, 0.1f));
  const std::vector<Face> expected = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}};
  EXPECT_EQ(mesh->faces, expected);
  EXPECT_EQ(report.polygons_triangulated, 1u);
}

// Builds binary PLY bodies in either byte order.
class BinaryBody {
 public:
  explicit BinaryBody(bool big_endian) : big_(big_endian) {}
  template <typename T>
  BinaryBody& Put(T value) {
    uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // the test machine is little endian
    for (size_t i = 0; i < sizeof(T); ++i) bytes_.push_back(raw[big_ ? sizeof(T) - 1 - i : i]);
    return *this;
  }
  std::vector<uint8_t> With(const std::string& header) const {
    std::vector<uint8_t> all(header.begin(), header.end());
    all.insert(all.end(), bytes_.begin(), bytes_.end());
    return all;
  }

 private:
  bool big_;
  std::vector<uint8_t> bytes_;
};

std::string MixedTypesHeader(const char* format) {
  return std::string("ply\nformat ") + format +
         " 1.0\n"
         "element vertex 4\nproperty uchar tag\nproperty float x\nproperty double y\nproperty int16 z\n"
         "property list uint8 float32 uv\n"
         "element face 2\nproperty list int uint vertex_index\n"
         "element extra 3\nproperty short a\n"
         "end_header\n";
}

std::vector<uint8_t> MixedTypesPly(bool big_endian) {
  BinaryBody b(big_endian);
  const float xs[4] = {0.0f, 1.5f, 1.5f, -0.25f};
  const double ys[4] = {0.0, 0.0, 2.0, 1e-3};
  const int16_t zs[4] = {0, -3, 7, 300};
  for (int i = 0; i < 4; ++i) {
    b.Put(uint8_t(i)).Put(xs[i]).Put(ys[i]).Put(zs[i]);
    b.Put(uint8_t(i % 2));
    if (i % 2) b.Put(0.5f);
  }
  b.Put(int32_t(3)).Put(uint32_t(0)).Put(uint32_t(1)).Put(uint32_t(2));
  b.Put(int32_t(4)).Put(uint32_t(0)).Put(uint32_t(2)).Put(uint32_t(3)).Put(uint32_t(1));
  for (int i = 0; i < 3; ++i) b.Put(int16_t(i));
  return b.With(MixedTypesHeader(big_endian ? "binary_big_endian" : "binary_little_endian"));
}

TEST(MeshIo, BinaryPlyBothEndiannessesAnyScalarTypes) {
  const std::string dir = test::TempDir("mesh_io_binary");
  for (bool big : {false, true}) {
    const std::string path = WriteBytes(dir, big ? "be.ply" : "le.PLY", MixedTypesPly(big));
    MeshCleanReport report;
    auto mesh = ReadMesh(path, &report);
    ASSERT_TRUE(mesh.ok()) << mesh.status().message();
    ASSERT_EQ(mesh->vertex_count(), 4u);
    EXPECT_EQ(mesh->positions[1], Vec3(1.5f, 0, -3));
    EXPECT_EQ(mesh->positions[3], Vec3(-0.25f, float(1e-3), 300));
    const std::vector<Face> expected = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}};
    EXPECT_EQ(mesh->faces, expected);
    EXPECT_EQ(report.polygons_triangulated, 1u);
  }
}

// Every strict prefix of a valid binary PLY lacks bytes the header promised: always kBadInput.
TEST(MeshIo, EveryTruncatedBinaryPlyIsBadInput) {
  const std::vector<uint8_t> bytes = EncodePly(MakeIcosphere(0, 1.0f));
  ASSERT_TRUE(DecodePly(bytes.data(), bytes.size(), "full.ply").ok());
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + long(n));  // own buffer: ASan sees overreads
    auto mesh = DecodePly(prefix.data(), prefix.size(), "cut.ply");
    ASSERT_FALSE(mesh.ok()) << n << " bytes decoded";
    EXPECT_EQ(mesh.status().code(), ErrorCode::kBadInput);
    EXPECT_NE(mesh.status().message().find("cut.ply"), std::string::npos);
  }
}

TEST(MeshIo, CorruptedPlyNeverCrashes) {
  const std::vector<uint8_t> clean = MixedTypesPly(false);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> bytes = clean;
    for (int flips = 0; flips < 3; ++flips) bytes[rng() % bytes.size()] ^= uint8_t(1u << (rng() % 8));
    auto mesh = DecodePly(bytes.data(), bytes.size(), "fuzz.ply");
    if (!mesh.ok()) {
      EXPECT_EQ(mesh.status().code(), ErrorCode::kBadInput) << mesh.status().message();
    } else {
      EXPECT_TRUE(ValidateMesh(*mesh, "").ok());
    }
  }
}

const char* const kTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(MeshIo, MalformedPlyIsBadInputNamingFileAndElement) {
  const std::string header = kTriangleHeader;
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
  ASSERT_TRUE(PlyStatus(header + verts + "3 0 1 2\n").ok());
  // Body shorter than the header promises.
  ExpectBadInput(PlyStatus(header + "0 0 0\n1 0 0\n"), {"t.ply", "element vertex"});
  ExpectBadInput(PlyStatus(header + verts + "3 0 1\n"), {"t.ply", "element face 0", "file ends early"});
  // Indices.
  ExpectBadInput(PlyStatus(header + verts + "3 0 1 3\n"), {"element face 0", "index 3 out of range"});
  ExpectBadInput(PlyStatus(header + verts + "3 0 -1 2\n"), {"element face 0", "negative index -1"});
  ExpectBadInput(PlyStatus(header + verts + "300 0 1 2\n"), {"element face 0", "out of range for its type"});
  ExpectBadInput(PlyStatus(header + verts + "3 0 1.5 2\n"), {"element face 0", "not a number"});
  // Values.
  ExpectBadInput(PlyStatus(header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), {"t.ply", "vertex 1", "y is nan"});
  ExpectBadInput(PlyStatus(header + "0 0 0\n1 0 zz\n0 1 0\n3 0 1 2\n"), {"element vertex 1", "property z", "not a number"});
  ExpectBadInput(PlyStatus(header + "0 0 0\n1 0 1e39\n0 1 0\n3 0 1 2\n"), {"element vertex 1", "overflows"});
  // Header.
  ExpectBadInput(PlyStatus("plx\n"), {"t.ply", "not a PLY file"});
  ExpectBadInput(PlyStatus("ply\nformat ascii 1.0\nelement vertex 3\n"), {"no end_header"});
  ExpectBadInput(PlyStatus("ply\nelement vertex 0\nend_header\n"), {"no format line"});
  ExpectBadInput(PlyStatus("ply\nformat binary_middle_endian 1.0\nend_header\n"), {"header line 2", "unsupported format"});
  ExpectBadInput(PlyStatus("ply\nformat ascii 1.0\nelement vertex -5\nend_header\n"), {"header line 3", "bad count '-5'"});
  ExpectBadInput(PlyStatus("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n"), {"unknown type 'float128'"});
  ExpectBadInput(PlyStatus("ply\nformat ascii 1.0\nproperty float x\nend_header\n"), {"property before any element"});
  ExpectBadInput(PlyStatus("ply\nformat ascii 1.0\nbanana\nend_header\n"), {"header line 3", "unsupported header keyword"});
}

TEST(MeshIo, AbsurdPlyCountsAreRefusedBeforeAllocating) {
  auto binary = [](const std::string& vertex_count, const std::string& face_count) {
    return "ply\nformat binary_little_endian 1.0\nelement vertex " + vertex_count +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " + face_count +
           "\nproperty list uchar int vertex_indices\nend_header\n" + std::string(36 + 13, '\0');
  };
  ExpectBadInput(PlyStatus(binary("18446744073709551615", "1")), {"t.ply", "element vertex", "absurd count"});
  ExpectBadInput(PlyStatus(binary("5000000000", "1")), {"element vertex", "absurd count"});
  ExpectBadInput(PlyStatus(binary("1000000", "1")), {"element vertex", "promises 1000000"});
  ExpectBadInput(PlyStatus(binary("3", "99999999999")), {"element face", "promises 99999999999"});
  ExpectBadInput(PlyStatus(std::string(kTriangleHeader).replace(std::string(kTriangleHeader).find("vertex 3"), 8, "vertex 123456789") + "0 0 0\n"),
                 {"element vertex", "promises 123456789"});
  // Skipped elements are bounded too, and an element without properties costs nothing.
  ExpectBadInput(PlyStatus("ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                           "property float z\nelement junk 99999999999\nproperty double a\nend_header\n"),
                 {"element junk", "promises"});
  ExpectBadInput(PlyStatus("ply\nformat ascii 1.0\nelement junk 18446744073709551615\nelement vertex 0\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n"),
                 {"no vertices"});
}

TEST(MeshIo, UnsupportedPlyLayouts) {
  const std::string tail = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  auto layout = [&](const std::string& properties) {
    return PlyStatus("ply\nformat ascii 1.0\n" + properties + tail);
  };
  const std::string xyz = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\n";
  ASSERT_TRUE(layout(xyz + face).ok());
  ExpectBadInput(layout(face), {"unsupported PLY layout", "no vertex element"});
  ExpectBadInput(layout("element vertex 3\nproperty float x\nproperty float y\nproperty float w\n" + face),
                 {"unsupported PLY layout", "no scalar property z"});
  ExpectBadInput(layout("element vertex 3\nproperty float x\nproperty list uchar float y\nproperty float z\n" + face),
                 {"unsupported PLY layout", "no scalar property y"});
  ExpectBadInput(layout(xyz + "element face 1\nproperty list uchar int corners\n"), {"unsupported PLY layout", "vertex_indices"});
  ExpectBadInput(layout(xyz + "element face 1\nproperty list uchar float vertex_indices\n"), {"unsupported PLY layout", "not integers"});
  ExpectBadInput(layout(xyz + "element face 1\nproperty list float int vertex_indices\n"), {"unsupported PLY layout", "non-integer count"});
  ExpectBadInput(layout(xyz + face + xyz), {"unsupported PLY layout", "two 'vertex' elements"});
  ExpectBadInput(PlyStatus("ply\nformat ascii 1.0\n" + xyz + "end_header\n0 0 0\n1 0 0\n0 1 0\n"), {"t.ply", "no faces"});
}

}  // namespace
}  // namespace edmc
