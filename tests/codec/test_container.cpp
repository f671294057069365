// The chunk layer and the stream layer of .edm: round trips, and rejection of every truncation,
// bit flip, unknown version and inconsistent field (docs/format.md).
#include <gtest/gtest.h>

#include <memory>

#include "codec/stream/container.h"
#include "codec/core/crc32.h"
#include "codec/core/format.h"
#include "codec/stream/stream.h"

namespace edmc {
namespace {

TEST(Crc32, KnownVector) {
  const char* s = "123456789";  // the standard check value of CRC-32/IEEE
  EXPECT_EQ(Crc32(s, 9), 0xCBF43926u);
  EXPECT_EQ(Crc32(s + 4, 5, Crc32(s, 4)), 0xCBF43926u);
}

StreamContent SmallStream() {
  StreamContent s;
  s.header.frame_count = 4;
  s.header.gof_size = 2;
  s.header.qp = 11;
  s.header.level = 7;
  s.header.bbox.extend(Vec3(-1, 0, -1));
  s.header.bbox.extend(Vec3(1, 2, 1));
  s.tables = {{1, 2, 3}};
  s.node_sets = {{1, {3, 7, 20}}, {2, {0, 5}}};
  for (uint32_t t = 0; t < 4; ++t) {
    FrameChunk f;
    f.type = t % 2 ? format::FrameType::kPredicted : format::FrameType::kIntra;
    f.index = t;
    f.source_vertices = 100 + t;
    f.node_set = t % 2 ? (t < 2 ? 1 : 2) : 0;
    f.tables = t % 2 ? 1 : 0;
    f.payload.assign(10 + t, uint8_t(t * 17));
    s.header.source_vertices += f.source_vertices;
    s.frames.push_back(f);
  }
  return s;
}

TEST(Stream, RoundTrip) {
  StreamContent in = SmallStream();
  std::vector<uint8_t> bytes = WriteStream(in);
  Expected<StreamContent> out = ReadStream(bytes);
  ASSERT_TRUE(out.ok()) << out.status().message();
  EXPECT_EQ(out->header.frame_count, 4u);
  EXPECT_EQ(out->header.source_vertices, in.header.source_vertices);
  EXPECT_EQ(out->header.bbox.max, Vec3(1, 2, 1));
  ASSERT_EQ(out->gofs.size(), 2u);
  EXPECT_EQ(out->gofs[1].first_frame, 2u);
  EXPECT_EQ(out->gofs[1].offset, in.gofs[1].offset);
  EXPECT_EQ(bytes[out->gofs[1].offset], 'I');  // the index points at the I-frame chunk
  EXPECT_EQ(out->tables, in.tables);
  ASSERT_EQ(out->node_sets.size(), 2u);
  EXPECT_EQ(out->node_sets[0].vertices, (std::vector<uint32_t>{3, 7, 20}));
  uint64_t total = 0;
  for (size_t t = 0; t < 4; ++t) {
    EXPECT_EQ(out->frames[t].payload, in.frames[t].payload);
    EXPECT_EQ(out->frames[t].chunk_bytes, in.frames[t].chunk_bytes);
    EXPECT_EQ(out->frames[t].node_set, in.frames[t].node_set);
    total += out->frames[t].chunk_bytes;
  }
  EXPECT_LT(total, bytes.size());  // the rest is header, index, tables and END
}

TEST(Stream, SameInputSameBytes) {
  StreamContent a = SmallStream(), b = SmallStream();
  EXPECT_EQ(WriteStream(a), WriteStream(b));
}

TEST(Stream, EveryPrefixIsRejected) {
  StreamContent in = SmallStream();
  std::vector<uint8_t> bytes = WriteStream(in);
  for (size_t n = 0; n < bytes.size(); ++n) {
    // A fresh allocation of exactly n bytes, so ASan sees any read past the end.
    std::unique_ptr<uint8_t[]> copy(new uint8_t[n ? n : 1]);
    std::copy(bytes.begin(), bytes.begin() + n, copy.get());
    Expected<StreamContent> out = ReadStream(copy.get(), n);
    ASSERT_FALSE(out.ok()) << "prefix of " << n << " bytes accepted";
    EXPECT_EQ(out.status().code(), ErrorCode::kCorruptStream);
    EXPECT_FALSE(out.status().message().empty());
  }
}

TEST(Stream, EveryBitFlipIsCaught) {
  StreamContent in = SmallStream();
  const std::vector<uint8_t> bytes = WriteStream(in);
  for (size_t i = 0; i < bytes.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> bad = bytes;
      bad[i] ^= uint8_t(1 << bit);
      Expected<StreamContent> out = ReadStream(bad);
      ASSERT_FALSE(out.ok()) << "flip of bit " << bit << " of byte " << i << " accepted";
      EXPECT_EQ(out.status().code(), ErrorCode::kCorruptStream);
    }
}

TEST(Stream, MessagesNameTheProblem) {
  StreamContent in = SmallStream();
  std::vector<uint8_t> bytes = WriteStream(in);
  std::vector<uint8_t> flipped = bytes;
  flipped[in.gofs[1].offset + 9] ^= 1;  // inside the second I-frame's payload
  EXPECT_NE(ReadStream(flipped).status().message().find("checksum mismatch in IFRM chunk"), std::string::npos);
  std::vector<uint8_t> cut(bytes.begin(), bytes.end() - 20);
  EXPECT_NE(ReadStream(cut).status().message().find("truncated"), std::string::npos);
  std::vector<uint8_t> magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(ReadStream(magic).status().message().find("magic"), std::string::npos);
}

// Re-seals the file header so only the version differs.
std::vector<uint8_t> WithVersion(std::vector<uint8_t> bytes, uint16_t major) {
  bytes[8] = uint8_t(major);
  bytes[9] = uint8_t(major >> 8);
  uint32_t crc = Crc32(bytes.data(), 12);
  for (int i = 0; i < 4; ++i) bytes[12 + i] = uint8_t(crc >> (8 * i));
  return bytes;
}

TEST(Stream, UnknownMajorVersionIsUnsupported) {
  StreamContent in = SmallStream();
  Expected<StreamContent> out = ReadStream(WithVersion(WriteStream(in), 2));
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.status().message().find("unsupported stream version 2."), std::string::npos);
}

// Inserts a chunk just before END.
std::vector<uint8_t> WithExtraChunk(const std::vector<uint8_t>& bytes, uint32_t type) {
  ContainerWriter w;
  auto chunks = ParseContainer(bytes.data(), bytes.size());
  for (const ChunkView& c : *chunks) w.AddChunk(c.type, std::vector<uint8_t>(c.data, c.data + c.size));
  w.AddChunk(type, {9, 9, 9});
  return w.Finish();
}

TEST(Stream, OptionalChunksAreSkippedCriticalOnesRejected) {
  StreamContent in = SmallStream();
  std::vector<uint8_t> bytes = WriteStream(in);
  std::vector<uint8_t> optional = WithExtraChunk(bytes, format::FourCC('r', 'E', 'S', 'D'));
  EXPECT_TRUE(ReadStream(optional).ok());  // GoF offsets are unchanged: the chunk comes last
  Expected<StreamContent> critical = ReadStream(WithExtraChunk(bytes, format::FourCC('R', 'E', 'S', 'D')));
  ASSERT_FALSE(critical.ok());
  EXPECT_NE(critical.status().message().find("unsupported critical chunk RESD"), std::string::npos);
}

TEST(Stream, InconsistentContentIsRejected) {
  StreamContent missing_set = SmallStream();
  missing_set.frames[1].node_set = 9;
  EXPECT_NE(ReadStream(WriteStream(missing_set)).status().message().find("node set 9"), std::string::npos);
  StreamContent wrong_count = SmallStream();
  wrong_count.header.frame_count = 5;
  EXPECT_FALSE(ReadStream(WriteStream(wrong_count)).ok());
  StreamContent wrong_total = SmallStream();
  wrong_total.header.source_vertices += 1;
  EXPECT_FALSE(ReadStream(WriteStream(wrong_total)).ok());
  StreamContent p_first = SmallStream();
  p_first.frames[0].type = format::FrameType::kPredicted;
  p_first.frames[0].node_set = 1;
  EXPECT_FALSE(ReadStream(WriteStream(p_first)).ok());
}

}  // namespace
}  // namespace edmc
