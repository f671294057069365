// Segments and shards (issue 10 item 5): a long capture encoded as shards cut at segment
// boundaries, each with the whole sequence's bounding box, joins into the bytes of one encode.
// Also the streaming writer (memory or temporary file: the same bytes) and the frame source.
#include <gtest/gtest.h>

#include <filesystem>

#include "codec/core/file_util.h"
#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/io/frame_source.h"
#include "codec/io/mesh_io.h"
#include "codec/io/sequence.h"
#include "codec/stream/concat.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

EncoderSettings Settings(format::RtCoding coding) {
  EncoderSettings s = PaperSettings();
  s.gof_size = 3;
  s.segment_frames = 4;
  s.nodes = 40;
  s.rt_coding = coding;
  s.vertex_errors = false;
  return s;
}

Aabb BoxOf(const std::vector<Mesh>& frames) {
  Aabb box;
  for (const Mesh& m : frames) box.extend(BoundingBox(m));
  return box;
}

std::vector<uint8_t> Encode(const std::vector<Mesh>& frames, EncoderSettings s) {
  Expected<EncodeResult> r = EncodeSequence(frames, s);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? r->stream : std::vector<uint8_t>{};
}

class Shards : public ::testing::TestWithParam<format::RtCoding> {};

TEST_P(Shards, JoinToTheBytesOfOneEncode) {
  const std::vector<Mesh> seq = test::MakeFigureSequence(10, /*changing_topology=*/true);
  EncoderSettings s = Settings(GetParam());
  const std::vector<uint8_t> whole = Encode(seq, s);
  // Shards [0, 4), [4, 8), [8, 10): each knows where it starts and takes the whole box.
  s.bbox = BoxOf(seq);
  std::vector<StreamContent> shards;
  for (size_t first : {0u, 4u, 8u}) {
    const std::vector<Mesh> part(seq.begin() + long(first), seq.begin() + long(std::min<size_t>(first + 4, seq.size())));
    s.first_frame = uint32_t(first);
    Expected<StreamContent> content = ReadStream(Encode(part, s));
    ASSERT_TRUE(content.ok()) << content.status().message();
    shards.push_back(std::move(content).value());
  }
  Expected<StreamContent> joined = ConcatStreams(shards);
  ASSERT_TRUE(joined.ok()) << joined.status().message();
  EXPECT_EQ(WriteStream(*joined), whole);
  // Shards that do not fit are refused, naming the shard.
  std::vector<StreamContent> swapped = {shards[1], shards[0]};
  EXPECT_NE(ConcatStreams(swapped).status().message().find("shard 2"), std::string::npos);
  std::vector<StreamContent> gap = {shards[0], shards[2]};
  EXPECT_EQ(ConcatStreams(gap).status().code(), ErrorCode::kUsage);
  std::vector<StreamContent> other_box = shards;
  other_box[1].header.bbox.max.x() += 1;
  EXPECT_NE(ConcatStreams(other_box).status().message().find("bounding box"), std::string::npos);
  std::vector<StreamContent> short_first = {shards[2], shards[2]};
  short_first[1].header.first_frame = 10;
  EXPECT_NE(ConcatStreams(short_first).status().message().find("multiple of the segment"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(RtCodings, Shards,
                         ::testing::Values(format::RtCoding::kHuffmanFloat, format::RtCoding::kQuantizedAdaptive),
                         [](const auto& info) {
                           return info.param == format::RtCoding::kHuffmanFloat ? "Huffman" : "Adaptive";
                         });

TEST(Shards, WithResidualsAndModeDecisionsToo) {
  // The default codec (residuals, rate-distortion I/P decisions, safety net) on CesiumMan: every
  // decision is local to its frame, so shards still join to one encode's bytes.
  Expected<Sequence> cesium = LoadSequence(test::Asset("cesiumman"), FrameRange{0, 10, 1});
  ASSERT_TRUE(cesium.ok());
  const std::vector<Mesh>& seq = cesium->frames;
  EncoderSettings s;
  s.gof_size = 3;
  s.segment_frames = 5;
  s.nodes = 30;
  s.rt_coding = format::RtCoding::kQuantizedAdaptive;
  s.vertex_errors = false;
  const std::vector<uint8_t> whole = Encode(seq, s);
  s.bbox = BoxOf(seq);
  std::vector<StreamContent> shards;
  for (size_t first : {0u, 5u}) {
    s.first_frame = uint32_t(first);
    Expected<StreamContent> c = ReadStream(Encode({seq.begin() + long(first), seq.begin() + long(first + 5)}, s));
    ASSERT_TRUE(c.ok());
    shards.push_back(std::move(c).value());
  }
  size_t residual_chunks = 0;
  for (const StreamContent& c : shards)
    for (const FrameChunk& f : c.frames) residual_chunks += !f.residual.empty();
  EXPECT_GT(residual_chunks, 2u);
  Expected<StreamContent> joined = ConcatStreams(shards);
  ASSERT_TRUE(joined.ok()) << joined.status().message();
  EXPECT_EQ(WriteStream(*joined), whole);
}

TEST(Segments, StartAGofAndCarryNothing) {
  const std::vector<Mesh> seq = test::MakeFigureSequence(9, false);
  EncoderSettings s = Settings(format::RtCoding::kHuffmanFloat);
  s.gof_size = 10;
  Expected<EncodeResult> r = EncodeSequence(seq, s);
  ASSERT_TRUE(r.ok());
  for (size_t t = 0; t < seq.size(); ++t)
    EXPECT_EQ(r->frames[t].info.type == format::FrameType::kIntra, t % 4 == 0) << "frame " << t;
  Expected<StreamContent> c = ReadStream(r->stream);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->tables.size(), 2u);  // one set of Huffman tables per segment with P-frames (not frame 8's)
  EXPECT_EQ(c->header.segment_frames, 4u);
}

TEST(StreamWriter, FileAndMemoryGiveTheSameBytes) {
  const std::vector<Mesh> seq = test::MakeFigureSequence(5, true);
  EncoderSettings s = Settings(format::RtCoding::kQuantizedAdaptive);
  const std::vector<uint8_t> in_memory = Encode(seq, s);
  const std::string path = test::TempDir("stream_writer") + "/out.edm";
  MemoryFrames frames(seq);
  Expected<EncodeResult> r = EncodeSequence(frames, s, EncodeTarget{path, false});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->stream.empty());
  Expected<std::vector<uint8_t>> on_disk = ReadFileBytes(path);
  ASSERT_TRUE(on_disk.ok());
  EXPECT_EQ(*on_disk, in_memory);
  EXPECT_EQ(r->stream_bytes, in_memory.size());
  // No temporary file is left beside it, and an existing file is not replaced without overwrite.
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) (void)e, ++files;
  EXPECT_EQ(files, 1u);
  EXPECT_EQ(EncodeSequence(frames, s, EncodeTarget{path, false}).status().code(), ErrorCode::kIoError);
}

TEST(FileFrames, HoldsAWindowAndReadsEachFrameOnce) {
  const std::vector<Mesh> seq = test::MakeFigureSequence(7, true);
  const std::string dir = test::TempDir("file_frames");
  std::vector<std::string> paths;
  for (size_t t = 0; t < seq.size(); ++t) {
    paths.push_back(dir + "/f" + std::to_string(t) + ".obj");
    ASSERT_TRUE(WriteMesh(paths.back(), seq[t], true).ok());
  }
  FileFrames frames(paths, 3);
  Expected<SequenceExtent> extent = MeasureExtent(frames);
  ASSERT_TRUE(extent.ok());
  uint64_t vertices = 0;
  for (const Mesh& m : seq) vertices += m.vertex_count();
  EXPECT_EQ(extent->vertices, vertices);
  EXPECT_EQ(extent->bbox.max, BoxOf(seq).max);
  for (size_t t = 0; t < seq.size(); ++t) {
    Expected<const Mesh*> m = frames.Get(t);
    ASSERT_TRUE(m.ok());
    EXPECT_EQ((*m)->positions, seq[t].positions);
    frames.Release(t + 1);
  }
  std::filesystem::remove(paths[2]);  // a frame that vanished is an error naming its file
  FileFrames again(paths, 3);
  Expected<const Mesh*> missing = again.Get(1);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("f2.obj"), std::string::npos);
}

}  // namespace
}  // namespace edmc
