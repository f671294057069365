// Tangential residuals (issue 23, 3-D displacements): the local frame, the values, their
// coding, the RTAN chunk through the whole codec, and the stream's version stamp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/io/sequence.h"
#include "codec/residual/residual.h"
#include "codec/residual/tangential.h"
#include "codec/stream/stream.h"
#include "codec/geometry/surface_index.h"
#include "codec/geometry/bvh.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

TEST(Tangential, BasisIsOrthonormalAndRightHanded) {
  const Vec3 normals[] = {Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitZ(), Vec3(1, 2, 3).normalized(),
                          Vec3(-0.3f, 0.01f, 0.95f).normalized(), Vec3(0.577f, 0.577f, 0.577f).normalized()};
  for (const Vec3& n : normals) {
    Vec3 t1, t2;
    TangentBasis(n, &t1, &t2);
    EXPECT_NEAR(t1.norm(), 1, 1e-5f);
    EXPECT_NEAR(t2.norm(), 1, 1e-5f);
    EXPECT_NEAR(t1.dot(n), 0, 1e-5f);
    EXPECT_NEAR(t2.dot(n), 0, 1e-5f);
    EXPECT_NEAR(t1.dot(t2), 0, 1e-5f);
    EXPECT_GT(n.cross(t1).dot(t2), 0.99f);
  }
  Vec3 t1 = Vec3::Ones(), t2 = Vec3::Ones();
  TangentBasis(Vec3::Zero(), &t1, &t2);
  EXPECT_EQ(t1, Vec3::Zero());
  EXPECT_EQ(t2, Vec3::Zero());
}

TEST(Tangential, BringsOvershootingVerticesBackToTheSurface) {
  // An arm predicted too long: the prediction's capsule reaches 0.2 past the source's. Beside
  // the overshoot the normal line misses the source (it runs past the source's cap), so the
  // normal value cannot bring those vertices back; their closest source points lie below them,
  // in their tangent planes. After the normal residual, the tangential values move them there.
  const Mesh source = test::MakeCapsule(Vec3(0, 0, 0), Vec3(0, 1.0f, 0), 0.2f, 8, 24);
  const Mesh predicted = test::MakeCapsule(Vec3(0, 0, 0), Vec3(0, 1.2f, 0), 0.2f, 8, 24);
  const ResidualTopology topo = BuildResidualTopology(predicted);
  const std::vector<Vec3> normals = WeldedNormals(predicted, topo);
  const SurfaceIndex index(source);
  const TriangleBvh bvh(source);
  ResidualOptions o;
  o.step = 0.005f;
  o.rounding = 0.5f;
  Mesh corrected = predicted;
  ApplyResiduals(&corrected, normals, ComputeResiduals(predicted, normals, index, topo, o), o.step, topo);
  const TangentialFrame t = ComputeTangentialResiduals(corrected, normals, bvh, topo, o);
  ASSERT_EQ(t.t1.size(), topo.order.size());
  ASSERT_GT(t.nonzero(), 10u);
  Mesh moved = corrected;
  ApplyTangentialResiduals(&moved, normals, t, topo);
  double before = 0, after = 0;
  for (size_t i = 0; i < topo.order.size(); ++i) {
    if (t.t1[i] == 0 && t.t2[i] == 0) continue;
    const uint32_t v = topo.order[i];
    const Vec3 target = bvh.Closest(corrected.positions[v]).point;
    const double d0 = (corrected.positions[v] - target).norm(), d1 = (moved.positions[v] - target).norm();
    EXPECT_LE(d1, d0 + 1e-6) << v;  // never farther from the point it aims at
    before += d0 * d0, after += d1 * d1;
  }
  EXPECT_LT(after, 0.25 * before);  // the moved vertices land near their closest points
}

TEST(Tangential, PayloadRoundTripsAndRejectsGarbage) {
  const Mesh mesh = test::MakeFigure(0.2f, 2);
  const ResidualTopology topo = BuildResidualTopology(mesh);
  const size_t n = topo.order.size();
  TangentialFrame t{0.004f, std::vector<int32_t>(n, 0), std::vector<int32_t>(n, 0)};
  std::vector<int32_t> normal(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (i % 5 == 0) t.t1[i] = int32_t(i % 7) - 3;
    if (i % 3 == 0) t.t2[i] = int32_t(i % 4) - 2;
    if (i % 2 == 0) normal[i] = 1;
  }
  const std::vector<uint8_t> payload = EncodeTangentialPayload(t, normal, topo);
  Expected<TangentialFrame> back = DecodeTangentialPayload(payload, normal, topo);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->t1, t.t1);
  EXPECT_EQ(back->t2, t.t2);
  EXPECT_EQ(back->step, t.step);
  for (size_t cut = 0; cut < payload.size(); ++cut) {  // every truncation: an error, never a crash
    const std::vector<uint8_t> part(payload.begin(), payload.begin() + long(cut));
    EXPECT_FALSE(DecodeTangentialPayload(part, normal, topo).ok()) << cut;
  }
  std::vector<uint8_t> long_first = payload;
  long_first[0] = 0x7f;  // the t1 part claims more bytes than there are (or leaves t2 none)
  EXPECT_EQ(DecodeTangentialPayload(long_first, normal, topo).status().code(), ErrorCode::kCorruptStream);
  EXPECT_EQ(DecodeTangentialPayload(payload, std::vector<int32_t>(n + 1, 0), topo).status().code(),
            ErrorCode::kCorruptStream);
}

std::vector<Mesh> Cesium(int frames) {
  Expected<Sequence> s = LoadSequence(test::Asset("cesiumman"), FrameRange{0, frames, 1});
  EXPECT_TRUE(s.ok()) << s.status().message();
  return s.ok() ? s->frames : std::vector<Mesh>{};
}

EncoderSettings Small(bool tangential) {
  EncoderSettings s;
  s.gof_size = 5;
  s.nodes = 30;
  s.mode_decision = false;
  s.vertex_errors = false;
  s.tangential = tangential;
  s.tangential_step_factor = 1;
  return s;
}

TEST(TangentialCodec, ClosedLoopIsBitExactAndStampedVersion13) {
  const std::vector<Mesh> seq = Cesium(6);
  ASSERT_EQ(seq.size(), 6u);
  Expected<EncodeResult> on = EncodeSequence(seq, Small(true));
  ASSERT_TRUE(on.ok()) << on.status().message();
  Expected<ParsedStream> parsed = ParseStream(on->stream.data(), on->stream.size());
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  size_t with_rtan = 0;
  for (const FrameChunk& c : parsed->content.frames) with_rtan += !c.tangential.empty();
  ASSERT_GT(with_rtan, 0u);
  EXPECT_EQ(parsed->content.version_minor, 3);
  Expected<DecodeResult> dec = DecodeSequence(on->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ASSERT_EQ(dec->frames.size(), seq.size());
  for (size_t t = 0; t < seq.size(); ++t) {
    const Mesh& a = on->frames[t].mesh;
    const Mesh& b = dec->frames[t].mesh;
    ASSERT_EQ(a.positions.size(), b.positions.size()) << t;
    EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vec3)), 0) << t;
    EXPECT_EQ(on->frames[t].info.residual_bits, dec->frames[t].info.residual_bits) << t;
  }
  EXPECT_EQ(EncodeSequence(seq, Small(true))->stream, on->stream);  // deterministic
  // Without RTAN the writer stamps 1.2: such a stream is what a 1.2 decoder reads.
  Expected<EncodeResult> off = EncodeSequence(seq, Small(false));
  ASSERT_TRUE(off.ok());
  Expected<ParsedStream> parsed_off = ParseStream(off->stream.data(), off->stream.size());
  ASSERT_TRUE(parsed_off.ok());
  EXPECT_EQ(parsed_off->content.version_minor, 2);
}

TEST(TangentialStream, ChunkWithoutItsResidualIsCorrupt) {
  const std::vector<Mesh> seq = Cesium(3);
  Expected<EncodeResult> on = EncodeSequence(seq, Small(true));
  ASSERT_TRUE(on.ok());
  Expected<ParsedStream> parsed = ParseStream(on->stream.data(), on->stream.size());
  ASSERT_TRUE(parsed.ok());
  StreamContent content = parsed->content;
  bool moved = false;
  for (FrameChunk& c : content.frames)
    if (!c.tangential.empty() && !moved) c.residual.clear(), moved = true;  // RTAN with no RSDL
  ASSERT_TRUE(moved);
  const std::vector<uint8_t> bytes = WriteStream(content);
  EXPECT_EQ(ParseStream(bytes.data(), bytes.size()).status().code(), ErrorCode::kCorruptStream);
}

}  // namespace
}  // namespace edmc
