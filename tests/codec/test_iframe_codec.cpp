// Draco I-frames: the decoded mesh is the reconstruction, identical positions are welded, and
// crafted or damaged Draco bytes are refused before Draco can be driven to a huge allocation.
#include <gtest/gtest.h>

#include "codec/core/byte_io.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/metrics/metro.h"
#include "tests/support/mesh_generators.h"

namespace edmc {
namespace {

TEST(IFrame, RoundTripWithinQuantisation) {
  Mesh m = test::MakeIcosphere(3, 1.0f);
  for (int qp : {8, 11, 14}) {
    Expected<std::vector<uint8_t>> bytes = EncodeIFrame(m, {qp, 7});
    ASSERT_TRUE(bytes.ok()) << bytes.status().message();
    Expected<Mesh> d = DecodeIFrame(bytes->data(), bytes->size(), MaxIFrameVertices(m.vertex_count()));
    ASSERT_TRUE(d.ok()) << d.status().message();
    EXPECT_EQ(d->vertex_count(), m.vertex_count());
    EXPECT_EQ(d->face_count(), m.face_count());
    double step = 2.0 / ((1 << qp) - 1);  // largest bbox side / (2^qp - 1)
    EXPECT_LT(CompareFrames(m, *d).hausdorff, step) << "qp " << qp;
  }
}

TEST(IFrame, HigherQpCostsMoreBits) {
  Mesh m = test::MakeIcosphere(3, 1.0f);
  EXPECT_LT(EncodeIFrame(m, {8, 7})->size(), EncodeIFrame(m, {12, 7})->size());
}

TEST(IFrame, WeldsIdenticalPositions) {
  // Two triangles sharing an edge, the shared corners duplicated as a texture seam would.
  Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  m.faces = {{0, 1, 2}, {3, 5, 4}};
  Expected<std::vector<uint8_t>> bytes = EncodeIFrame(m, {11, 7});
  ASSERT_TRUE(bytes.ok());
  Expected<Mesh> d = DecodeIFrame(bytes->data(), bytes->size(), MaxIFrameVertices(6));
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_EQ(d->vertex_count(), 4u);
  EXPECT_EQ(d->face_count(), 2u);
}

TEST(IFrame, BadSettingsAndEmptyMesh) {
  Mesh m = test::MakeIcosphere(1, 1.0f);
  EXPECT_EQ(EncodeIFrame(m, {0, 7}).status().code(), ErrorCode::kUsage);
  EXPECT_EQ(EncodeIFrame(m, {11, 11}).status().code(), ErrorCode::kUsage);
  EXPECT_EQ(EncodeIFrame(Mesh{}, {11, 7}).status().code(), ErrorCode::kBadInput);
}

TEST(IFrame, CraftedCountsAreRefusedBeforeDraco) {
  // A Draco 2.2 Edgebreaker header that claims 2^31 vertices and faces.
  ByteWriter w;
  w.Bytes("DRACO");
  for (uint8_t b : {2, 2, 1, 1}) w.U8(b);
  w.U16(0);
  w.U8(0);
  w.VarU(1u << 31);
  w.VarU(1u << 31);
  w.Bytes(std::string(40, '\0'));
  Expected<Mesh> d = DecodeIFrame(w.bytes().data(), w.size(), MaxIFrameVertices(1000));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().code(), ErrorCode::kCorruptStream);
  EXPECT_NE(d.status().message().find("declares 2147483648 vertices"), std::string::npos) << d.status().message();
}

TEST(IFrame, DamagedBytesNeverCrash) {
  Mesh m = test::MakeIcosphere(2, 1.0f);
  std::vector<uint8_t> bytes = *EncodeIFrame(m, {11, 7});
  for (size_t n = 0; n < bytes.size(); n += 3) {  // prefixes
    Expected<Mesh> d = DecodeIFrame(bytes.data(), n, MaxIFrameVertices(m.vertex_count()));
    if (d.ok()) {
      EXPECT_LE(d->vertex_count(), MaxIFrameVertices(m.vertex_count()));
    }
  }
  for (size_t i = 0; i < bytes.size(); ++i) {  // Draco has no checksum: flips may "decode"
    std::vector<uint8_t> bad = bytes;
    bad[i] ^= 0x5a;
    Expected<Mesh> d = DecodeIFrame(bad.data(), bad.size(), MaxIFrameVertices(m.vertex_count()));
    if (!d.ok()) continue;
    for (const Face& f : d->faces)
      for (uint32_t v : f) ASSERT_LT(v, d->vertex_count());
  }
}

}  // namespace
}  // namespace edmc
