// The whole codec: encode a sequence, decode the stream, and check that the decoder rebuilds the
// encoder's closed-loop reconstruction bit for bit, that output is deterministic, and that real
// streams are rejected when truncated or bit-flipped.
#include <gtest/gtest.h>

#include <memory>

#include "codec/decoder.h"
#include "codec/encoder.h"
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
