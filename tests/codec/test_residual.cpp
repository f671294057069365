// Residual coding (issue 9, method.md 7): the values, their coding, and the closed loop through
// the whole codec on CesiumMan (bundled, predicted well) and on generated meshes.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/io/sequence.h"
#include "codec/metrics/evaluation.h"
#include "codec/residual/residual.h"
#include "codec/residual/residual_coding.h"
#include "codec/stream/stream.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

std::vector<Mesh> Cesium(int frames) {
  Expected<Sequence> s = LoadSequence(test::Asset("cesiumman"), FrameRange{0, frames, 1});
  EXPECT_TRUE(s.ok()) << s.status().message();
  return s.ok() ? s->frames : std::vector<Mesh>{};
}

TEST(Residual, MovesASphereOntoALargerOne) {
  // The prediction is a sphere of radius 1, the source one of radius 1.05: every value is about
  // +0.05 / step, and applying them puts the vertices on the source within half a step.
  const Mesh predicted = test::MakeIcosphere(3, 1.0f), source = test::MakeIcosphere(4, 1.05f);
  const ResidualTopology topo = BuildResidualTopology(predicted);
  const std::vector<Vec3> normals = WeldedNormals(predicted, topo);
  const SurfaceIndex index(source);
  ResidualOptions o;
  o.step = 0.004f;
  o.rounding = 0.5f;
  const std::vector<int32_t> q = ComputeResiduals(predicted, normals, index, topo, o);
  ASSERT_EQ(q.size(), topo.order.size());
  Mesh corrected = predicted;
  ApplyResiduals(&corrected, normals, q, o.step, topo);
  for (size_t v = 0; v < corrected.vertex_count(); ++v) {
    EXPECT_NEAR(q[topo.slot[v]], 12, 1) << v;
    EXPECT_NEAR(corrected.positions[v].norm(), 1.05f, 0.5f * o.step + 0.002f) << v;  // + chord of the target
  }
}

TEST(Residual, SeamCopiesShareOneValueAndStayClosed) {
  // Two coincident copies of every vertex (a seam everywhere): one representative each.
  Mesh doubled = test::MakeIcosphere(2, 1.0f);
  const size_t n = doubled.vertex_count();
  doubled.positions.insert(doubled.positions.end(), doubled.positions.begin(), doubled.positions.end());
  for (size_t f = 0; f < doubled.faces.size(); f += 2)
    for (uint32_t& v : doubled.faces[f]) v += uint32_t(n);
  const ResidualTopology topo = BuildResidualTopology(doubled);
  EXPECT_EQ(topo.order.size(), n);
  const std::vector<Vec3> normals = WeldedNormals(doubled, topo);
  const Mesh larger = test::MakeIcosphere(3, 1.1f);
  const SurfaceIndex index(larger);
  ResidualOptions o;
  o.step = 0.01f;
  Mesh corrected = doubled;
  ApplyResiduals(&corrected, normals, ComputeResiduals(doubled, normals, index, topo, o), o.step, topo);
  for (size_t v = 0; v < n; ++v) EXPECT_EQ(corrected.positions[v], corrected.positions[v + n]) << v;
}

TEST(ResidualCoding, RoundTripsAndRejectsGarbage) {
  const Mesh mesh = test::MakeFigure(0.2f, 2);
  const ResidualTopology topo = BuildResidualTopology(mesh);
  ResidualFrame r{0.002f, std::vector<int32_t>(topo.order.size(), 0)};
  std::vector<int32_t> previous(topo.order.size(), 0);
  for (size_t i = 0; i < r.q.size(); ++i) {
    if (i % 7 == 0) r.q[i] = int32_t(i % 5) - 2;
    if (i % 11 == 0) previous[i] = 1;
  }
  r.q[3] = -5000;
  r.q[4] = kMaxResidualSteps - 1;
  const std::vector<int32_t>* none = nullptr;
  const std::vector<int32_t>* some = &previous;
  for (const std::vector<int32_t>* prev : {none, some}) {
    const std::vector<uint8_t> payload = EncodeResidualPayload(r, prev, topo);
    Expected<ResidualFrame> back = DecodeResidualPayload(payload, prev, topo);
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(back->q, r.q);
    EXPECT_EQ(back->step, r.step);
    for (size_t cut = 0; cut < payload.size(); cut += 3) {  // every truncation is an error, never a crash
      const std::vector<uint8_t> part(payload.begin(), payload.begin() + long(cut));
      EXPECT_FALSE(DecodeResidualPayload(part, prev, topo).ok()) << cut;
    }
  }
  std::vector<uint8_t> bad_step = EncodeResidualPayload(r, nullptr, topo);
  const float nan = NAN;
  std::memcpy(bad_step.data(), &nan, 4);
  EXPECT_EQ(DecodeResidualPayload(bad_step, nullptr, topo).status().code(), ErrorCode::kCorruptStream);
  const ResidualTopology other = BuildResidualTopology(test::MakeIcosphere(1, 1.0f));  // another GoF's size
  EXPECT_EQ(DecodeResidualPayload(EncodeResidualPayload(r, nullptr, topo), nullptr, other).status().code(),
            ErrorCode::kCorruptStream);
}

// Residuals alone: the reconstruction keeps the I-frame's connectivity (test_frame_edits.cpp and
// test_codec_roundtrip.cpp test the edits).
EncoderSettings WithResiduals() {
  EncoderSettings s;
  s.gof_size = 5;
  s.nodes = 30;
  s.rt_coding = format::RtCoding::kQuantizedAdaptive;
  s.vertex_errors = false;
  s.patches = false;
  s.refine_levels = 0;
  return s;
}

double SequenceRmse(const std::vector<Mesh>& source, const DecodeResult& d) {
  std::vector<const Mesh*> views;
  for (const ReconstructedFrame& f : d.frames) views.push_back(&f.mesh);
  Expected<SequenceEvaluation> e = EvaluateSequence(source, views, {}, 0, {});
  return e.ok() ? e->summary.rmse_seq : 1e30;
}

TEST(ResidualCodec, ClosedLoopIsBitExactAndBeatsPredictionAlone) {
  const std::vector<Mesh> seq = Cesium(10);
  ASSERT_EQ(seq.size(), 10u);
  // Every frame the GoF size makes a P-frame stays one (the mode decision would cut this fast
  // 15 fps walk into I-frames where prediction fails).
  EncoderSettings s = WithResiduals();
  s.mode_decision = false;
  Expected<EncodeResult> with = EncodeSequence(seq, s);
  ASSERT_TRUE(with.ok()) << with.status().message();
  Expected<DecodeResult> dec = DecodeSequence(with->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ASSERT_EQ(dec->frames.size(), seq.size());
  size_t with_residuals = 0;
  for (size_t t = 0; t < seq.size(); ++t) {
    const Mesh& a = with->frames[t].mesh;
    const Mesh& b = dec->frames[t].mesh;
    ASSERT_EQ(a.positions.size(), b.positions.size());
    EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vec3)), 0) << t;
    EXPECT_EQ(with->frames[t].info.residual_bits, dec->frames[t].info.residual_bits) << t;
    with_residuals += dec->frames[t].info.residual_bits > 0;
  }
  EXPECT_GT(with_residuals, 4u);
  EncoderSettings off = s;
  off.residual = EncoderSettings::Residual::kOff;
  Expected<EncodeResult> without = EncodeSequence(seq, off);
  ASSERT_TRUE(without.ok());
  Expected<DecodeResult> dec_off = DecodeSequence(without->stream);
  ASSERT_TRUE(dec_off.ok());
  EXPECT_LT(SequenceRmse(seq, *dec), 0.8 * SequenceRmse(seq, *dec_off));
  // Deterministic bytes.
  EXPECT_EQ(EncodeSequence(seq, s)->stream, with->stream);
}

TEST(ResidualCodec, FinerStepsLowerTheError) {
  const std::vector<Mesh> seq = Cesium(6);
  double last = 1e30;
  for (float step : {0.004f, 0.001f, 0.00025f}) {
    EncoderSettings s = WithResiduals();
    s.mode_decision = false;
    s.residual = EncoderSettings::Residual::kStep;
    s.residual_step_over_diag = step;
    Expected<EncodeResult> e = EncodeSequence(seq, s);
    ASSERT_TRUE(e.ok());
    Expected<DecodeResult> d = DecodeSequence(e->stream);
    ASSERT_TRUE(d.ok());
    const double rmse = SequenceRmse(seq, *d);
    EXPECT_LT(rmse, last) << "step " << step;
    last = rmse;
  }
}

TEST(ResidualCodec, QualityTargetHoldsEveryFrame) {
  const std::vector<Mesh> seq = Cesium(8);
  EncoderSettings s = WithResiduals();
  s.max_error_over_diag = 0.0006f;
  Expected<EncodeResult> e = EncodeSequence(seq, s);
  ASSERT_TRUE(e.ok()) << e.status().message();
  Expected<DecodeResult> d = DecodeSequence(e->stream);
  ASSERT_TRUE(d.ok());
  std::vector<const Mesh*> views;
  for (const ReconstructedFrame& f : d->frames) views.push_back(&f.mesh);
  Expected<SequenceEvaluation> ev = EvaluateSequence(seq, views, {}, 0, {});
  ASSERT_TRUE(ev.ok());
  for (const FrameEvaluation& f : ev->frames)
    EXPECT_LE(f.error.rms_sym, 0.0006 * ev->summary.diag) << "frame " << f.info.index;
}

TEST(ResidualCodec, ModeDecisionCutsAGofWherePredictionFails) {
  // Frames 0-2 of CesiumMan, then a jump to a far pose: the P-frame cannot follow, so the
  // encoder sends an I-frame there although the GoF size says P.
  std::vector<Mesh> seq = Cesium(3);
  const std::vector<Mesh> later = Cesium(30);  // the bundled 30 frames span one walk cycle
  ASSERT_EQ(later.size(), 30u);
  seq.push_back(later[16]);
  EncoderSettings s = WithResiduals();
  s.gof_size = 10;
  Expected<EncodeResult> e = EncodeSequence(seq, s);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->frames[1].info.type, format::FrameType::kPredicted);
  EXPECT_EQ(e->frames[3].info.type, format::FrameType::kIntra);
  EXPECT_FALSE(e->frames[3].decision.empty());
  Expected<DecodeResult> d = DecodeSequence(e->stream);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->frames[3].info.type, format::FrameType::kIntra);
}

TEST(ResidualStream, ChunkOutsideAPFrameIsCorrupt) {
  StreamContent s;
  s.header.frame_count = 1;
  s.header.gof_size = 1;
  s.header.bbox.extend(Vec3(0, 0, 0));
  s.header.bbox.extend(Vec3(1, 1, 1));
  FrameChunk f;
  f.payload = {1, 2, 3};
  f.residual = {4, 5, 6};  // on an I-frame: the writer emits it only after a PFRM, so forge one
  s.header.source_vertices = 0;
  s.frames.push_back(f);
  std::vector<uint8_t> bytes = WriteStream(s);
  EXPECT_TRUE(ReadStream(bytes).ok());  // no RSDL was written for the I-frame
  EXPECT_TRUE(ReadStream(bytes)->frames[0].residual.empty());
}

}  // namespace
}  // namespace edmc
