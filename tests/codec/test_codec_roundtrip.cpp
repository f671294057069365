// The whole codec: encode a sequence, decode the stream, and check that the decoder rebuilds the
// encoder's closed-loop reconstruction bit for bit, that output is deterministic, and that real
// streams are rejected when truncated or bit-flipped.
#include <gtest/gtest.h>

#include <memory>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/geometry/topology.h"
#include "codec/metrics/metro.h"
#include "codec/io/sequence.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

EncoderSettings Fast(int gof, int nodes, format::RtCoding coding) {
  EncoderSettings s = PaperSettings();
  s.gof_size = gof;
  s.nodes = nodes;
  s.rt_coding = coding;
  s.vertex_errors = false;
  return s;
}

void ExpectBitIdentical(const EncodeResult& enc, const DecodeResult& dec) {
  ASSERT_EQ(enc.frames.size(), dec.frames.size());
  for (size_t t = 0; t < enc.frames.size(); ++t) {
    const Mesh& a = enc.frames[t].mesh;
    const Mesh& b = dec.frames[t].mesh;
    ASSERT_EQ(a.faces, b.faces) << "frame " << t;
    ASSERT_EQ(a.positions.size(), b.positions.size()) << "frame " << t;
    for (size_t v = 0; v < a.positions.size(); ++v)
      ASSERT_EQ(std::memcmp(a.positions[v].data(), b.positions[v].data(), 12), 0) << "frame " << t << " vertex " << v;
    EXPECT_EQ(enc.frames[t].info.type, dec.frames[t].info.type);
    EXPECT_EQ(enc.frames[t].info.bits, dec.frames[t].info.bits);
  }
}

TEST(CodecRoundTrip, AllIntraOnChangingTopology) {
  std::vector<Mesh> seq = test::MakeFigureSequence(4, /*changing_topology=*/true);
  ASSERT_NE(seq[0].vertex_count(), seq[1].vertex_count());
  EncoderSettings s = Fast(10, 50, format::RtCoding::kHuffmanFloat);
  s.intra_only = true;
  Expected<EncodeResult> enc = EncodeSequence(seq, s);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  Expected<DecodeResult> dec = DecodeSequence(enc->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ExpectBitIdentical(*enc, *dec);
  float diag = BoundingBox(seq[0]).diagonal();
  for (size_t t = 0; t < seq.size(); ++t) {
    EXPECT_EQ(dec->frames[t].info.type, format::FrameType::kIntra);
    EXPECT_LT(CompareFrames(seq[t], dec->frames[t].mesh).rms_sym, 1e-3 * diag);  // qp 11
  }
}

class PFrameRoundTrip : public ::testing::TestWithParam<format::RtCoding> {};

TEST_P(PFrameRoundTrip, DecoderMatchesEncoderBitForBit) {
  std::vector<Mesh> seq = test::MakeFigureSequence(6, /*changing_topology=*/true);
  Expected<EncodeResult> enc = EncodeSequence(seq, Fast(3, 40, GetParam()));
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  Expected<DecodeResult> dec = DecodeSequence(enc->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ExpectBitIdentical(*enc, *dec);
  EXPECT_EQ(dec->frames[1].info.type, format::FrameType::kPredicted);
  EXPECT_EQ(dec->frames[3].info.type, format::FrameType::kIntra);
  // Inside a GoF the reconstruction keeps the I-frame's topology.
  EXPECT_EQ(dec->frames[2].mesh.faces, dec->frames[0].mesh.faces);
}

TEST_P(PFrameRoundTrip, SameInputSameBytes) {
  std::vector<Mesh> seq = test::MakeFigureSequence(4, true);
  Expected<EncodeResult> a = EncodeSequence(seq, Fast(4, 30, GetParam()));
  Expected<EncodeResult> b = EncodeSequence(seq, Fast(4, 30, GetParam()));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->stream, b->stream);
}

TEST_P(PFrameRoundTrip, PredictionBeatsRepeatingThePreviousFrame) {
  // 4 consecutive frames of a 24-frame walk cycle: the motion of a capture at ~30 fps.
  std::vector<Mesh> seq = test::MakeFigureSequence(24, true);
  seq.resize(4);
  Expected<EncodeResult> enc = EncodeSequence(seq, Fast(4, 60, GetParam()));
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  for (size_t t = 1; t < seq.size(); ++t) {
    double predicted = CompareFrames(seq[t], enc->frames[t].mesh).rms_sym;
    double repeated = CompareFrames(seq[t], enc->frames[t - 1].mesh).rms_sym;
    EXPECT_LT(predicted, 0.5 * repeated) << "frame " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, PFrameRoundTrip,
                         ::testing::Values(format::RtCoding::kHuffmanFloat, format::RtCoding::kQuantizedAdaptive),
                         [](const auto& info) { return info.param == format::RtCoding::kHuffmanFloat ? "Huffman" : "Adaptive"; });

TEST(CodecRoundTrip, RealStreamPrefixesAndBitFlipsAreRejected) {
  std::vector<Mesh> seq = test::MakeFigureSequence(3, true);
  Expected<EncodeResult> enc = EncodeSequence(seq, Fast(3, 20, format::RtCoding::kHuffmanFloat));
  ASSERT_TRUE(enc.ok());
  const std::vector<uint8_t>& bytes = enc->stream;
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::unique_ptr<uint8_t[]> copy(new uint8_t[n ? n : 1]);  // fresh allocation: ASan sees overruns
    std::copy(bytes.begin(), bytes.begin() + n, copy.get());
    Expected<DecodeResult> out = DecodeSequence(copy.get(), n);
    ASSERT_FALSE(out.ok()) << n;
    ASSERT_EQ(out.status().code(), ErrorCode::kCorruptStream) << n;
  }
  for (size_t i = 0; i < bytes.size(); i += 7) {  // a flip in every 7th byte, rotating the bit
    std::vector<uint8_t> bad = bytes;
    bad[i] ^= uint8_t(1 << (i % 8));
    Expected<DecodeResult> out = DecodeSequence(bad);
    ASSERT_FALSE(out.ok()) << "flip in byte " << i;
    ASSERT_EQ(out.status().code(), ErrorCode::kCorruptStream);
  }
}

TEST(CodecRoundTrip, BundledAssetAllIntra) {
  Expected<Sequence> seq = LoadSequence(test::Asset("cesiumman"), FrameRange{0, 4, 1});
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  EncoderSettings s = Fast(10, 50, format::RtCoding::kHuffmanFloat);
  s.intra_only = true;
  Expected<EncodeResult> enc = EncodeSequence(seq->frames, s);
  ASSERT_TRUE(enc.ok());
  Expected<DecodeResult> dec = DecodeSequence(enc->stream);
  ASSERT_TRUE(dec.ok());
  ExpectBitIdentical(*enc, *dec);
  EXPECT_GT(enc->bpvf(), 5);   // Draco at qp 11 on a 2.3k-vertex mesh: about 15-20 bpvf
  EXPECT_LT(enc->bpvf(), 40);
}

TEST(CodecRoundTrip, DriftControlStartsNewGofsAndStillDecodesBitForBit) {
  std::vector<Mesh> seq = test::MakeFigureSequence(24, true);
  seq.resize(6);
  EncoderSettings fixed = Fast(6, 30, format::RtCoding::kHuffmanFloat);
  Expected<EncodeResult> a = EncodeSequence(seq, fixed);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EncoderSettings bounded = fixed;
  bounded.max_drift_over_diag = 1e-6f;  // tighter than any P-frame can be: every frame an I-frame
  Expected<EncodeResult> b = EncodeSequence(seq, bounded);
  ASSERT_TRUE(b.ok()) << b.status().message();
  for (size_t t = 0; t < seq.size(); ++t) {
    EXPECT_EQ(b->frames[t].info.type, format::FrameType::kIntra) << t;
    EXPECT_TRUE(b->frames[t].vertex_error.empty());  // not asked for: not returned
  }
  EXPECT_EQ(a->frames[1].info.type, format::FrameType::kPredicted);
  Expected<DecodeResult> dec = DecodeSequence(b->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ExpectBitIdentical(*b, *dec);
  bounded.max_drift_over_diag = 0.5f;  // looser than any frame: the fixed GoF is kept
  Expected<EncodeResult> c = EncodeSequence(seq, bounded);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->stream, a->stream);
}

TEST(CodecRoundTrip, CancelStopsTheEncoder) {
  std::vector<Mesh> seq = test::MakeFigureSequence(3, true);
  Progress progress;
  progress.cancel = true;
  Expected<EncodeResult> enc = EncodeSequence(seq, Fast(3, 20, format::RtCoding::kHuffmanFloat), &progress);
  ASSERT_FALSE(enc.ok());
  EXPECT_EQ(enc.status().code(), ErrorCode::kCancelled);
}

TEST(CodecRoundTrip, BadSettingsAndInputAreErrors) {
  std::vector<Mesh> seq = test::MakeFigureSequence(2, true);
  EncoderSettings s;
  s.iframe.qp = 0;
  EXPECT_EQ(EncodeSequence(seq, s).status().code(), ErrorCode::kUsage);
  EXPECT_EQ(EncodeSequence({}, EncoderSettings{}).status().code(), ErrorCode::kBadInput);
  seq[1] = Mesh{};
  EXPECT_EQ(EncodeSequence(seq, EncoderSettings{}).status().code(), ErrorCode::kBadInput);
}

// A capture whose topology changes inside one GoF (method.md 7, issue 16): a torso with a head,
// and a small ball that appears beside it in frame 1 (a patch in the GoF's first P-frame) and
// moves a little in frame 2 (the prediction follows it); in frame 3 (the last P-frame) head and
// ball are gone (their faces deleted; a key node on the head stays as a ghost) and another ball
// has appeared on the other side (a patch in the same frame).
std::vector<Mesh> TopologyEvents() {
  std::vector<Mesh> seq;
  for (int t = 0; t < 4; ++t) {
    std::vector<Mesh> parts{test::MakeCapsule(Vec3(0, 0.2f, 0), Vec3(0, 1.2f, 0), 0.3f, 4, 16)};
    if (t < 3) parts.push_back(test::MakeIcosphere(2, 0.18f, Vec3(0, 1.75f, 0)));
    if (t == 1) parts.push_back(test::MakeIcosphere(2, 0.12f, Vec3(0.7f, 0.9f, 0)));
    if (t == 2) parts.push_back(test::MakeIcosphere(2, 0.12f, Vec3(0.76f, 0.9f, 0)));
    if (t == 3) parts.push_back(test::MakeIcosphere(2, 0.12f, Vec3(-0.7f, 0.5f, 0)));
    seq.push_back(test::MergeMeshes(parts));
  }
  return seq;
}

EncoderSettings EditSettings() {
  EncoderSettings s;
  s.gof_size = 4;
  s.nodes = 16;
  s.vertex_errors = false;
  s.mode_decision = false;  // one GoF, whatever it costs
  s.max_drift_over_diag = 0;
  s.patches_always = s.refine_always = true;
  s.patch_threshold_over_diag = 0.01f;
  return s;
}

TEST(CodecRoundTrip, PatchesDeletedFacesAndGhostsDecodeBitForBit) {
  const std::vector<Mesh> seq = TopologyEvents();
  Expected<EncodeResult> enc = EncodeSequence(seq, EditSettings());
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  Expected<DecodeResult> dec = DecodeSequence(enc->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ExpectBitIdentical(*enc, *dec);
  Expected<StreamContent> content = ReadStream(enc->stream);
  ASSERT_TRUE(content.ok());
  ASSERT_EQ(content->gofs.size(), 1u);
  const std::vector<FrameChunk>& f = content->frames;
  EXPECT_FALSE(f[1].patch.empty()) << "a patch in the first P-frame";
  EXPECT_FALSE(f[3].patch.empty()) << "and in the last";
  EXPECT_FALSE(f[3].deletion.empty()) << "deleted faces in the frame of a new patch";
  // The head's faces are gone by the last frame, and a key node on it stays as a ghost.
  const ReconstructedFrame& last = dec->frames[3];
  const std::vector<bool> used = ReferencedVertices(last.mesh);
  size_t ghost_nodes = 0;
  for (uint32_t v : last.model->node_vertices) ghost_nodes += !used[v];
  EXPECT_GT(ghost_nodes, 0u);
  EXPECT_EQ(last.model->binding.vertex_count(), last.mesh.vertex_count());
  // The edits follow the capture: each frame ends much nearer its source than without them.
  EncoderSettings plain = EditSettings();
  plain.patches = false;
  plain.refine_levels = 0;
  Expected<EncodeResult> without = EncodeSequence(seq, plain);
  ASSERT_TRUE(without.ok());
  for (size_t t = 1; t < seq.size(); ++t) {
    const double e = CompareFrames(seq[t], dec->frames[t].mesh).hausdorff;
    const double w = CompareFrames(seq[t], without->frames[t].mesh).hausdorff;
    EXPECT_LT(e, 0.5 * w) << "frame " << t;
  }
}

// Memory O(GoF) (issue 24): without keep_frames an edited frame keeps nothing per vertex or per
// face in the result (its welds, face tags, deleted faces), and the stream is the same bytes.
TEST(CodecRoundTrip, FramesNotKeptHoldNothingPerVertex) {
  const std::vector<Mesh> seq = TopologyEvents();
  Expected<EncodeResult> kept = EncodeSequence(seq, EditSettings());
  EncoderSettings s = EditSettings();
  s.keep_frames = false;
  Expected<EncodeResult> dropped = EncodeSequence(seq, s);
  ASSERT_TRUE(kept.ok() && dropped.ok());
  EXPECT_EQ(kept->stream, dropped->stream);
  ASSERT_EQ(dropped->frames.size(), seq.size());
  size_t edited = 0;
  for (size_t t = 0; t < seq.size(); ++t) {
    edited += !kept->frames[t].deleted_faces.empty() || !kept->frames[t].face_origin.empty();
    const EncodedFrame& f = dropped->frames[t];
    EXPECT_TRUE(f.mesh.empty() && !f.model && !f.topology) << "frame " << t;
    EXPECT_TRUE(f.face_origin.empty() && f.deleted_faces.empty() && f.predicted.empty()) << "frame " << t;
    EXPECT_EQ(f.info.bits, kept->frames[t].info.bits) << "frame " << t;
  }
  EXPECT_GT(edited, 0u) << "the sequence must exercise the edits";
}

TEST(CodecRoundTrip, EditedStreamsAreTheSameForAnyThreadCount) {
  const std::vector<Mesh> seq = TopologyEvents();
  EncoderSettings one = EditSettings(), two = EditSettings();
  one.threads = 1;
  two.threads = 2;
  Expected<EncodeResult> a = EncodeSequence(seq, one), b = EncodeSequence(seq, two);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->stream, b->stream);
  // And the decoder refuses them cut anywhere inside an edit chunk.
  Expected<StreamContent> c = ReadStream(a->stream);
  ASSERT_TRUE(c.ok());
  for (size_t t = 1; t < c->frames.size(); ++t)
    for (std::vector<uint8_t>* edit : {&c->frames[t].refinement, &c->frames[t].deletion, &c->frames[t].patch}) {
      if (edit->size() < 2) continue;
      StreamContent broken = *c;
      std::vector<uint8_t>& payload = edit == &c->frames[t].refinement ? broken.frames[t].refinement
                                      : edit == &c->frames[t].deletion ? broken.frames[t].deletion
                                                                       : broken.frames[t].patch;
      payload.resize(payload.size() / 2);
      const Expected<DecodeResult> d = DecodeSequence(WriteStream(broken));
      EXPECT_EQ(d.status().code(), ErrorCode::kCorruptStream) << "frame " << t;
    }
}

}  // namespace
}  // namespace edmc

namespace edmc {
namespace {

// On real captures (when ../shared/data is present): closed-loop P-frames decode bit for bit,
// and prediction beats repeating the previous reconstruction by the margin issue 3 asks for.
TEST(CodecRoundTripSharedData, DancerPFramesBitIdenticalAndPredictive) {
  EDMC_REQUIRE_SHARED_DATA("tvm/dancer");
  Expected<Sequence> seq = LoadSequence(test::SharedData("tvm/dancer"), FrameRange{0, 3, 1});
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  EncoderSettings s = Fast(3, 150, format::RtCoding::kHuffmanFloat);
  s.iframe.qp = 10;
  Expected<EncodeResult> enc = EncodeSequence(seq->frames, s);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  Expected<DecodeResult> dec = DecodeSequence(enc->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ExpectBitIdentical(*enc, *dec);
  for (size_t t = 1; t < 3; ++t) {
    double predicted = CompareFrames(seq->frames[t], dec->frames[t].mesh).rms_sym;
    double repeated = CompareFrames(seq->frames[t], dec->frames[t - 1].mesh).rms_sym;
    EXPECT_LE(predicted, repeated / 3) << "frame " << t;
  }
}

TEST(CodecRoundTripSharedData, SambaTvmSwingingVertexCountsStayFinite) {
  EDMC_REQUIRE_SHARED_DATA("samba_tvm");
  Expected<Sequence> seq = LoadSequence(test::SharedData("samba_tvm"), FrameRange{0, 4, 1});
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  Expected<EncodeResult> enc = EncodeSequence(seq->frames, Fast(4, 100, format::RtCoding::kQuantizedAdaptive));
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  for (const EncodedFrame& f : enc->frames)
    for (const Vec3& p : f.mesh.positions) ASSERT_TRUE(p.allFinite()) << "frame " << f.info.index;
  Expected<DecodeResult> dec = DecodeSequence(enc->stream);
  ASSERT_TRUE(dec.ok()) << dec.status().message();
  ExpectBitIdentical(*enc, *dec);
}

}  // namespace
}  // namespace edmc
