// Adaptive binary range coder and AdaptiveIntCoder (codec/entropy/range_coder.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>

#include "codec/entropy/range_coder.h"

namespace edmc {
namespace {

std::vector<uint8_t> EncodeInts(const std::vector<int32_t>& values) {
  RangeEncoder enc;
  AdaptiveIntCoder coder;
  for (int32_t v : values) coder.Encode(enc, v);
  return enc.Finish();
}

// Decodes up to n ints from a fresh copy of bytes[0..size), so ASan sees any overrun.
Expected<std::vector<int32_t>> DecodeInts(const uint8_t* bytes, size_t size, size_t n) {
  std::unique_ptr<uint8_t[]> copy(new uint8_t[size]);
  std::copy(bytes, bytes + size, copy.get());
  RangeDecoder dec(copy.get(), size);
  AdaptiveIntCoder coder;
  std::vector<int32_t> out;
  for (size_t i = 0; i < n; ++i) {
    EDMC_ASSIGN_OR_RETURN(int32_t v, coder.Decode(dec));
    out.push_back(v);
  }
  if (!dec.at_end()) return InternalError("stream not fully consumed");
  return out;
}

void ExpectIntRoundTrip(const std::vector<int32_t>& values) {
  const std::vector<uint8_t> bytes = EncodeInts(values);
  auto decoded = DecodeInts(bytes.data(), bytes.size(), values.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  EXPECT_EQ(*decoded, values);
}

double EntropyBits(const std::vector<int32_t>& values) {
  std::map<int32_t, double> counts;
  for (int32_t v : values) counts[v] += 1;
  double bits = 0;
  for (const auto& [v, c] : counts) bits -= c * std::log2(c / double(values.size()));
  return bits;
}

std::vector<int32_t> Laplacian(size_t n, double scale, uint32_t seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<double> magnitude(1.0 / scale);
  std::vector<int32_t> values(n);
  for (auto& v : values) v = int32_t(std::lround((rng() & 1 ? 1 : -1) * magnitude(rng)));
  return values;
}

// ---- the binary coder ----

TEST(RangeCoder, SkewedBitsRoundTripNearTheirEntropy) {
  std::mt19937 rng(1);
  std::bernoulli_distribution one(0.1);
  std::vector<int> bits(200000);
  for (auto& b : bits) b = one(rng);
  RangeEncoder enc;
  AdaptiveBit model;
  for (int b : bits) enc.EncodeBit(model, b);
  const std::vector<uint8_t> bytes = enc.Finish();
  const double entropy = -(0.1 * std::log2(0.1) + 0.9 * std::log2(0.9)) * double(bits.size());
  EXPECT_LT(double(bytes.size()) * 8, 1.03 * entropy);
  RangeDecoder dec(bytes);
  AdaptiveBit back;
  for (size_t i = 0; i < bits.size(); ++i) {
    auto b = dec.DecodeBit(back);
    ASSERT_TRUE(b.ok()) << b.status().message();
    ASSERT_EQ(*b, bits[i]) << "bit " << i;
  }
  EXPECT_TRUE(dec.at_end());
}

TEST(RangeCoder, RawAndAdaptiveBitsInterleave) {
  std::mt19937 rng(2);
  std::vector<std::pair<uint32_t, int>> raw;
  std::vector<int> flags;
  RangeEncoder enc;
  AdaptiveBit model;
  for (int i = 0; i < 5000; ++i) {
    const int n = int(rng() % 33);
    const uint32_t v = n == 32 ? rng() : rng() & ((1u << n) - 1);
    raw.emplace_back(v, n);
    flags.push_back(rng() % 4 == 0);
    enc.EncodeRaw(v, n);
    enc.EncodeBit(model, flags.back());
  }
  const std::vector<uint8_t> bytes = enc.Finish();
  RangeDecoder dec(bytes);
  AdaptiveBit back;
  for (size_t i = 0; i < raw.size(); ++i) {
    auto v = dec.DecodeRaw(raw[i].second);
    ASSERT_TRUE(v.ok()) << v.status().message();
    ASSERT_EQ(*v, raw[i].first);
    auto f = dec.DecodeBit(back);
    ASSERT_TRUE(f.ok());
    ASSERT_EQ(*f, flags[i]);
  }
  EXPECT_TRUE(dec.at_end());
}

TEST(RangeCoder, EmptyStreamIsFourBytes) {
  RangeEncoder enc;
  const std::vector<uint8_t> bytes = enc.Finish();
  EXPECT_EQ(bytes.size(), 4u);
  RangeDecoder dec(bytes);
  EXPECT_TRUE(dec.status().ok());
  EXPECT_TRUE(dec.at_end());
  ExpectIntRoundTrip({});
}

TEST(RangeCoder, ShortOrImpossibleStartsAreErrors) {
  for (size_t size = 0; size < 4; ++size) {
    const std::vector<uint8_t> bytes(size, 0);
    RangeDecoder dec(bytes.data(), bytes.size());
    AdaptiveBit m;
    auto b = dec.DecodeBit(m);
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.status().code(), ErrorCode::kCorruptStream);
  }
  const std::vector<uint8_t> top = {0xFF, 0xFF, 0xFF, 0xFF, 0x00};
  RangeDecoder dec(top);
  EXPECT_EQ(dec.status().code(), ErrorCode::kCorruptStream);
}

TEST(RangeCoder, GoldenStream) {
  // Guards the bitstream: these bytes must not change without a format version bump.
  const std::vector<uint8_t> bytes = EncodeInts({0, 1, -1, 5, -100, 12345, 0, 0, -2147483647 - 1});
  std::string hex;
  for (uint8_t b : bytes) {
    char s[3];
    std::snprintf(s, sizeof s, "%02x", b);
    hex += s;
  }
  EXPECT_EQ(hex, "4d887943cb7f313e845d0cf361ce0000000000");
}

// ---- adaptive integers ----

TEST(AdaptiveIntCoder, RoundTripsTheWholeInt32Range) {
  std::mt19937 rng(3);
  std::vector<int32_t> values = {0, 1, -1, 2147483647, -2147483647 - 1, -2147483647, 1 << 30};
  for (int i = 0; i < 20000; ++i) values.push_back(int32_t(rng()));
  for (int i = 0; i < 20000; ++i) values.push_back(int32_t(rng()) >> (rng() % 32));
  ExpectIntRoundTrip(values);
}

TEST(AdaptiveIntCoder, OneRepeatedValueCostsAlmostNothing) {
  const std::vector<int32_t> values(100000, 0);
  const std::vector<uint8_t> bytes = EncodeInts(values);
  EXPECT_LT(bytes.size(), 100u);  // < 0.01 bit a value
  ExpectIntRoundTrip(values);
  ExpectIntRoundTrip(std::vector<int32_t>(1000, -77));
}

TEST(AdaptiveIntCoder, LaplacianSmallIntsApproachTheirEntropy) {
  // 2^20 values per scale; the residuals of smooth node motion look like this.
  for (double scale : {0.7, 3.0, 12.0, 30.0}) {
    const std::vector<int32_t> values = Laplacian(size_t(1) << 20, scale, 4);
    const std::vector<uint8_t> bytes = EncodeInts(values);
    const double bits_per_value = double(bytes.size()) * 8 / double(values.size());
    const double entropy = EntropyBits(values) / double(values.size());
    std::printf("Laplacian scale %5.1f: %.3f bits/value, empirical entropy %.3f (+%.1f%%)\n", scale,
                bits_per_value, entropy, 100 * (bits_per_value / entropy - 1));
    EXPECT_LT(bits_per_value, 8.0) << "scale " << scale;
    EXPECT_LT(bits_per_value, 1.10 * entropy) << "scale " << scale;
    auto decoded = DecodeInts(bytes.data(), bytes.size(), values.size());
    ASSERT_TRUE(decoded.ok()) << decoded.status().message();
    EXPECT_EQ(*decoded, values);
  }
}

TEST(AdaptiveIntCoder, SeparateContextsShareOneStream) {
  const std::vector<int32_t> small = Laplacian(30000, 1.0, 5);
  const std::vector<int32_t> large = Laplacian(30000, 5000.0, 6);
  RangeEncoder enc;
  AdaptiveIntCoder a, b;
  for (size_t i = 0; i < small.size(); ++i) {
    a.Encode(enc, small[i]);
    b.Encode(enc, large[i]);
  }
  const std::vector<uint8_t> both = enc.Finish();
  RangeDecoder dec(both);
  AdaptiveIntCoder da, db;
  for (size_t i = 0; i < small.size(); ++i) {
    auto x = da.Decode(dec);
    auto y = db.Decode(dec);
    ASSERT_TRUE(x.ok() && y.ok());
    ASSERT_EQ(*x, small[i]);
    ASSERT_EQ(*y, large[i]);
  }
  EXPECT_TRUE(dec.at_end());
  // One shared model for both kinds costs more than two separate ones.
  std::vector<int32_t> mixed;
  for (size_t i = 0; i < small.size(); ++i) mixed.insert(mixed.end(), {small[i], large[i]});
  EXPECT_GT(EncodeInts(mixed).size(), both.size());
}

// ---- untrusted input ----

TEST(AdaptiveIntCoder, EveryTruncatedStreamFailsCleanly) {
  const std::vector<int32_t> values = Laplacian(2000, 20.0, 7);
  const std::vector<uint8_t> bytes = EncodeInts(values);
  // A valid stream is consumed exactly by its last value, so every shorter prefix runs out.
  for (size_t size = 0; size < bytes.size(); ++size) {
    auto decoded = DecodeInts(bytes.data(), size, values.size());
    ASSERT_FALSE(decoded.ok()) << "prefix of " << size << " bytes";
    EXPECT_EQ(decoded.status().code(), ErrorCode::kCorruptStream) << decoded.status().message();
  }
}

TEST(AdaptiveIntCoder, GarbageTerminatesWithValuesOrAnError) {
  std::mt19937 rng(8);
  int errors = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> garbage(size_t(rng() % 300));
    for (auto& b : garbage) b = uint8_t(rng());
    if (trial % 2) std::fill(garbage.begin(), garbage.end(), 0xFF);
    std::unique_ptr<uint8_t[]> copy(new uint8_t[garbage.size()]);
    std::copy(garbage.begin(), garbage.end(), copy.get());
    RangeDecoder dec(copy.get(), garbage.size());
    AdaptiveIntCoder coder;
    Status status;
    for (int i = 0; i < 100000 && status.ok(); ++i) status = coder.Decode(dec).status();
    if (!status.ok()) {
      EXPECT_EQ(status.code(), ErrorCode::kCorruptStream);
      ++errors;
    }
    EXPECT_LE(dec.bytes_consumed(), garbage.size());
  }
  EXPECT_GT(errors, 0);
}

}  // namespace
}  // namespace edmc
