// The paper's static Huffman coding of float32 R/T values, both readings (codec/entropy/float_coding.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>

#include "codec/entropy/float_coding.h"

namespace edmc {
namespace {

constexpr size_t kNodes = 500, kFrames = 100, kPerFrame = kNodes * 3;

uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// kFrames frames of kNodes 3-vectors ~N(0, sigma), as float32.
std::vector<float> Gaussian(double sigma, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<float> values(kFrames * kPerFrame);
  for (auto& v : values) v = float(normal(rng));
  return values;
}

struct Measured {
  size_t table_bytes = 0;
  size_t payload_bytes = 0;
};

// Trains, sends the table through bytes, codes frame by frame (one bit stream each), and checks
// every decoded float is bit-identical.
Measured RoundTrip(const std::vector<float>& values, size_t per_frame, FloatReading reading) {
  Measured m;
  const FloatHuffman trained = FloatHuffman::Train(values, reading);
  ByteWriter table;
  trained.WriteTable(table);
  m.table_bytes = table.size();
  ByteReader table_in(table.bytes());
  auto code = FloatHuffman::ReadTable(table_in);
  EXPECT_TRUE(code.ok()) << code.status().message();
  if (!code.ok()) return m;
  EXPECT_TRUE(table_in.at_end());
  EXPECT_EQ(code->reading(), reading);
  std::vector<float> back(per_frame);
  for (size_t start = 0; start < values.size(); start += per_frame) {
    const size_t n = std::min(per_frame, values.size() - start);
    BitWriter w;
    trained.Encode(values.data() + start, n, w);
    const std::vector<uint8_t> bytes = w.Finish();
    m.payload_bytes += bytes.size();
    BitReader r(bytes);
    const Status s = code->Decode(r, n, back.data());
    EXPECT_TRUE(s.ok()) << s.message();
    for (size_t i = 0; i < n; ++i)
      if (Bits(back[i]) != Bits(values[start + i])) {
        ADD_FAILURE() << "value " << start + i << " differs";
        return m;
      }
  }
  return m;
}

double BitsPerValue(size_t bytes, size_t values) { return double(bytes) * 8 / double(values); }

TEST(FloatHuffman, RealisticRotationsAndTranslationsRoundTripExactly) {
  const std::vector<float> rotations = Gaussian(0.02, 1);
  const std::vector<float> translations = Gaussian(0.005, 2);
  double payload[2][2], total[2][2];
  for (int kind = 0; kind < 2; ++kind) {
    const std::vector<float>& values = kind == 0 ? rotations : translations;
    for (FloatReading reading : {FloatReading::kBytes, FloatReading::kWholeValues}) {
      const Measured m = RoundTrip(values, kPerFrame, reading);
      const int r = int(reading);
      payload[kind][r] = BitsPerValue(m.payload_bytes, values.size());
      total[kind][r] = BitsPerValue(m.payload_bytes + m.table_bytes, values.size());
      std::printf("%-12s %-12s %6.2f bits/value payload, %6.2f with the %zu-byte table\n",
                  kind == 0 ? "rotations" : "translations",
                  r == 0 ? "kBytes" : "kWholeValues", payload[kind][r], total[kind][r],
                  m.table_bytes);
    }
    // Distinct continuous values: whole-value codes escape nearly all of them, bytes compress
    // the sign/exponent byte.
    EXPECT_LT(total[kind][0], 29.0);
    EXPECT_GT(payload[kind][1], 32.0);
    EXPECT_LT(payload[kind][1], 34.0);
    EXPECT_LT(total[kind][0], total[kind][1]);
  }
}

TEST(FloatHuffman, PerBytePositionCodesBeatOneSharedByteCode) {
  // The choice documented in float_coding.cpp, measured.
  const std::vector<float> rotations = Gaussian(0.02, 3);
  const Measured per_position = RoundTrip(rotations, kPerFrame, FloatReading::kBytes);
  std::vector<std::pair<uint32_t, uint64_t>> counts(256);
  for (uint32_t b = 0; b < 256; ++b) counts[b] = {b, 1};
  for (float f : rotations)
    for (int p = 0; p < 4; ++p) ++counts[(Bits(f) >> (8 * p)) & 0xFF].second;
  const HuffmanCode shared = HuffmanCode::Build(counts);
  uint64_t shared_bits = 0;
  for (const auto& [b, c] : counts) shared_bits += (c - 1) * uint64_t(shared.CodeLength(b));
  const double shared_bpv = double(shared_bits) / double(rotations.size());
  const double per_position_bpv = BitsPerValue(per_position.payload_bytes, rotations.size());
  std::printf("rotations kBytes: per-position codes %.2f bits/value, one shared code %.2f\n",
              per_position_bpv, shared_bpv);
  EXPECT_LT(per_position_bpv + 2.0, shared_bpv);
}

TEST(FloatHuffman, WholeValuesWinWhenValuesRepeat) {
  // Values on a 1e-3 grid (as if quantised): a few hundred distinct patterns.
  std::vector<float> values = Gaussian(0.02, 4);
  for (auto& v : values) v = float(std::round(double(v) * 1000) / 1000);
  const Measured bytes = RoundTrip(values, kPerFrame, FloatReading::kBytes);
  const Measured whole = RoundTrip(values, kPerFrame, FloatReading::kWholeValues);
  const double bytes_bpv = BitsPerValue(bytes.payload_bytes + bytes.table_bytes, values.size());
  const double whole_bpv = BitsPerValue(whole.payload_bytes + whole.table_bytes, values.size());
  std::printf("1e-3 grid: kBytes %.2f bits/value, kWholeValues %.2f\n", bytes_bpv, whole_bpv);
  EXPECT_LT(whole_bpv, 8.0);
  EXPECT_LT(whole_bpv, bytes_bpv);
}

TEST(FloatHuffman, SpecialAndUntrainedFloatsRoundTrip) {
  std::vector<float> special = {0.0f, -0.0f, std::numeric_limits<float>::infinity(),
                                -std::numeric_limits<float>::infinity(),
                                std::numeric_limits<float>::denorm_min(),
                                std::numeric_limits<float>::max(), 1.0f, 1.0f};
  uint32_t nan_payload = 0x7FC01234u, zero_pattern = 0;
  float nan, escape_like;
  std::memcpy(&nan, &nan_payload, 4);
  std::memcpy(&escape_like, &zero_pattern, 4);  // the smallest pattern: a likely escape value
  special.insert(special.end(), {nan, escape_like});
  for (FloatReading reading : {FloatReading::kBytes, FloatReading::kWholeValues}) {
    RoundTrip(special, 3, reading);
    // Trained on other values, or on nothing: still exact.
    const FloatHuffman other = FloatHuffman::Train(Gaussian(0.01, 5), reading);
    const FloatHuffman none = FloatHuffman::Train({}, reading);
    for (const FloatHuffman* code : {&other, &none}) {
      BitWriter w;
      code->Encode(special.data(), special.size(), w);
      const std::vector<uint8_t> bytes = w.Finish();
      std::vector<float> back(special.size());
      BitReader r(bytes);
      ASSERT_TRUE(code->Decode(r, special.size(), back.data()).ok());
      for (size_t i = 0; i < special.size(); ++i) EXPECT_EQ(Bits(back[i]), Bits(special[i]));
    }
  }
  RoundTrip({}, 1, FloatReading::kBytes);
  RoundTrip({}, 1, FloatReading::kWholeValues);
}

TEST(FloatHuffman, UntrainedCodeIsEightBitsAByte) {
  const FloatHuffman code;
  EXPECT_EQ(code.reading(), FloatReading::kBytes);
  const std::vector<float> values = Gaussian(0.02, 6);
  BitWriter w;
  code.Encode(values.data(), 1000, w);
  EXPECT_EQ(w.bit_count(), 32000u);
}

// ---- untrusted input ----

std::vector<uint8_t> Table(const FloatHuffman& code) {
  ByteWriter w;
  code.WriteTable(w);
  return w.bytes();
}

void ExpectCorruptTable(const std::vector<uint8_t>& table, const char* why) {
  ByteReader r(table);
  auto code = FloatHuffman::ReadTable(r);
  ASSERT_FALSE(code.ok()) << why;
  EXPECT_EQ(code.status().code(), ErrorCode::kCorruptStream) << why;
}

TEST(FloatHuffman, EveryTruncatedTableIsRejected) {
  std::vector<float> values = Gaussian(0.02, 7);
  values.resize(3000);
  for (size_t i = 0; i < 1000; ++i) values[i] = values[i % 50];  // some repeats for kWholeValues
  for (FloatReading reading : {FloatReading::kBytes, FloatReading::kWholeValues}) {
    const std::vector<uint8_t> full = Table(FloatHuffman::Train(values, reading));
    for (size_t size = 0; size < full.size(); ++size) {
      std::unique_ptr<uint8_t[]> copy(new uint8_t[size]);
      std::copy(full.begin(), full.begin() + size, copy.get());
      ByteReader r(copy.get(), size);
      auto code = FloatHuffman::ReadTable(r);
      ASSERT_FALSE(code.ok()) << "prefix of " << size << " bytes";
      EXPECT_EQ(code.status().code(), ErrorCode::kCorruptStream);
    }
  }
}

TEST(FloatHuffman, RejectsInconsistentTables) {
  ExpectCorruptTable({2}, "unknown reading");
  // Byte tables of 4 x 256 lengths in 5 bits: all 8 is valid; all 7 or a 0 is not.
  auto byte_table = [](uint32_t length, int zero_at) {
    ByteWriter w;
    w.U8(uint8_t(FloatReading::kBytes));
    BitWriter bits;
    for (int i = 0; i < 4 * 256; ++i) bits.Write(i == zero_at ? 0 : length, 5);
    const std::vector<uint8_t> packed = bits.Finish();
    w.Bytes(packed.data(), packed.size());
    return w.bytes();
  };
  const std::vector<uint8_t> all_eight = byte_table(8, -1);
  ByteReader valid(all_eight);
  ASSERT_TRUE(FloatHuffman::ReadTable(valid).ok());
  ExpectCorruptTable(byte_table(7, -1), "over-subscribed byte lengths");
  ExpectCorruptTable(byte_table(8, 700), "a byte value without a code");
  // A value table without its escape.
  ByteWriter no_escape;
  no_escape.U8(uint8_t(FloatReading::kWholeValues));
  no_escape.VarU(7);
  HuffmanCode::Build({{3, 5}, {9, 2}}).Write(no_escape);
  ExpectCorruptTable(no_escape.bytes(), "missing escape");
  ByteWriter big_escape;
  big_escape.U8(uint8_t(FloatReading::kWholeValues));
  big_escape.VarU(uint64_t(1) << 32);
  HuffmanCode::Build({{3, 5}}).Write(big_escape);
  ExpectCorruptTable(big_escape.bytes(), "escape past 2^32-1");
}

TEST(FloatHuffman, EveryTruncatedFrameFailsToDecode) {
  std::vector<float> values = Gaussian(0.005, 8);
  values.resize(2000);
  for (size_t i = 0; i < 500; ++i) values[i] = values[i % 20];
  for (FloatReading reading : {FloatReading::kBytes, FloatReading::kWholeValues}) {
    const FloatHuffman code = FloatHuffman::Train(values, reading);
    BitWriter w;
    code.Encode(values.data(), values.size(), w);
    const std::vector<uint8_t> bytes = w.Finish();
    std::vector<float> back(values.size());
    for (size_t size = 0; size < bytes.size(); size += 1 + size / 64) {
      std::unique_ptr<uint8_t[]> copy(new uint8_t[size]);
      std::copy(bytes.begin(), bytes.begin() + size, copy.get());
      BitReader r(copy.get(), size);
      const Status s = code.Decode(r, values.size(), back.data());
      ASSERT_FALSE(s.ok()) << "prefix of " << size << " bytes";
      EXPECT_EQ(s.code(), ErrorCode::kCorruptStream);
      EXPECT_NE(s.message().find("float value"), std::string::npos) << s.message();
    }
  }
}

}  // namespace
}  // namespace edmc
