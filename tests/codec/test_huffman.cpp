// BitWriter/BitReader and the canonical length-limited Huffman code (codec/entropy/huffman.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "codec/core/bit_io.h"
#include "codec/entropy/huffman.h"

namespace edmc {
namespace {

using Counts = std::vector<std::pair<uint32_t, uint64_t>>;

Counts CountSymbols(const std::vector<uint32_t>& symbols) {
  std::map<uint32_t, uint64_t> m;
  for (uint32_t s : symbols) ++m[s];
  return Counts(m.begin(), m.end());
}

std::vector<uint8_t> EncodeAll(const HuffmanCode& code, const std::vector<uint32_t>& symbols) {
  BitWriter w;
  for (uint32_t s : symbols) code.Encode(s, w);
  return w.Finish();
}

// Decodes `n` symbols from a fresh copy of bytes[0..size) so ASan sees any overrun.
Expected<std::vector<uint32_t>> DecodeAll(const HuffmanCode& code, const uint8_t* bytes,
                                          size_t size, size_t n) {
  std::unique_ptr<uint8_t[]> copy(new uint8_t[size]);
  std::copy(bytes, bytes + size, copy.get());
  BitReader r(copy.get(), size);
  std::vector<uint32_t> out;
  for (size_t i = 0; i < n; ++i) {
    EDMC_ASSIGN_OR_RETURN(uint32_t s, code.Decode(r));
    out.push_back(s);
  }
  return out;
}

HuffmanCode WriteRead(const HuffmanCode& code) {
  ByteWriter w;
  code.Write(w);
  ByteReader r(w.bytes());
  auto read = HuffmanCode::Read(r);
  EXPECT_TRUE(read.ok()) << read.status().message();
  EXPECT_TRUE(r.at_end());
  return read.ok() ? *read : HuffmanCode();
}

void ExpectRoundTrip(const std::vector<uint32_t>& symbols) {
  const HuffmanCode code = HuffmanCode::Build(CountSymbols(symbols));
  const HuffmanCode read = WriteRead(code);
  EXPECT_EQ(read.Symbols(), code.Symbols());
  EXPECT_EQ(read.Lengths(), code.Lengths());
  const std::vector<uint8_t> bytes = EncodeAll(code, symbols);
  auto decoded = DecodeAll(read, bytes.data(), bytes.size(), symbols.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  EXPECT_EQ(*decoded, symbols);
}

double KraftSum(const HuffmanCode& code) {
  double sum = 0;
  for (uint8_t l : code.Lengths()) sum += std::ldexp(1.0, -l);
  return sum;
}

// ---- bits ----

TEST(BitIo, RoundTripsMixedWidthsMsbFirst) {
  std::mt19937 rng(1);
  std::vector<std::pair<uint32_t, int>> items;
  BitWriter w;
  for (int i = 0; i < 5000; ++i) {
    const int n = int(rng() % 33);
    const uint32_t v = n == 32 ? rng() : rng() & ((1u << n) - 1);
    items.emplace_back(v, n);
    w.Write(v | (n < 32 ? 0xFFFFFFFFu << n : 0), n);  // high garbage must be ignored
  }
  const size_t bits = w.bit_count();
  const std::vector<uint8_t> bytes = w.Finish();
  EXPECT_EQ(bytes.size(), (bits + 7) / 8);
  BitReader r(bytes);
  for (const auto& [v, n] : items) {
    auto got = r.Read(n);
    ASSERT_TRUE(got.ok());
    ASSERT_EQ(*got, v);
  }
  EXPECT_LT(r.bits_left(), 8u);
}

TEST(BitIo, FirstBitIsTheMostSignificantAndPaddingIsZero) {
  BitWriter w;
  w.Write(1, 1);
  w.Write(0, 2);
  w.Write(0x3, 2);
  EXPECT_EQ(w.Finish(), std::vector<uint8_t>{0x98});  // 1 00 11 000
}

TEST(BitIo, ReadingPastTheEndIsAnError) {
  const std::vector<uint8_t> bytes = {0xAB, 0xCD};
  BitReader r(bytes);
  EXPECT_EQ(r.Peek(32), 0xABCD0000u);  // zero padded, no move
  ASSERT_EQ(*r.Read(12), 0xABCu);
  auto past = r.Read(5);
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.status().code(), ErrorCode::kCorruptStream);
  EXPECT_EQ(r.bits_left(), 4u);  // the failed read did not move
  EXPECT_EQ(*r.Read(4), 0xDu);
  EXPECT_FALSE(r.Read(1).ok());
  BitReader empty(nullptr, 0);
  EXPECT_EQ(*empty.Read(0), 0u);
  EXPECT_FALSE(empty.Read(1).ok());
}

// ---- building ----

TEST(Huffman, LengthsAreOptimalForKnownDistribution) {
  // Dyadic probabilities: the Huffman lengths are exactly -log2 p.
  const HuffmanCode code = HuffmanCode::Build({{7, 8}, {3, 4}, {9, 2}, {1, 1}, {4, 1}});
  EXPECT_EQ(code.CodeLength(7), 1);
  EXPECT_EQ(code.CodeLength(3), 2);
  EXPECT_EQ(code.CodeLength(9), 3);
  EXPECT_EQ(code.CodeLength(1), 4);
  EXPECT_EQ(code.CodeLength(4), 4);
  EXPECT_EQ(code.CodeLength(5), 0);
  EXPECT_FALSE(code.Contains(5));
}

TEST(Huffman, AverageLengthIsWithinOneBitOfEntropy) {
  std::mt19937 rng(7);
  Counts counts;
  for (uint32_t s = 0; s < 300; ++s) counts.emplace_back(s * 17, 1 + rng() % 100000);
  const HuffmanCode code = HuffmanCode::Build(counts);
  double total = 0, entropy = 0, bits = 0;
  for (const auto& c : counts) total += double(c.second);
  for (const auto& [s, c] : counts) {
    entropy -= double(c) * std::log2(double(c) / total);
    bits += double(c) * code.CodeLength(s);
  }
  EXPECT_GE(bits, entropy);
  EXPECT_LT(bits, entropy + total);
  EXPECT_DOUBLE_EQ(KraftSum(code), 1.0);
}

TEST(Huffman, DeterministicRegardlessOfInputOrderAndDuplicates) {
  Counts counts;
  for (uint32_t s = 0; s < 64; ++s) counts.emplace_back(s, 1 + s % 3);  // many ties
  Counts shuffled = counts;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(3));
  // Split one count in two entries and add a zero-count symbol: same code.
  shuffled.emplace_back(5, 0);
  for (auto& c : shuffled)
    if (c.first == 10) c.second -= 1;
  shuffled.emplace_back(10, 1);
  shuffled.emplace_back(1000, 0);
  ByteWriter a, b;
  HuffmanCode::Build(counts).Write(a);
  HuffmanCode::Build(shuffled).Write(b);
  EXPECT_EQ(a.bytes(), b.bytes());
  EXPECT_FALSE(HuffmanCode::Build(shuffled).Contains(1000));
}

TEST(Huffman, LongCodesAreLimitedTo24BitsAndStayComplete) {
  // Fibonacci counts give a maximally skewed tree of depth 59 without limiting.
  Counts counts;
  uint64_t a = 1, b = 1;
  for (uint32_t s = 0; s < 60; ++s) {
    counts.emplace_back(s, a);
    const uint64_t next = a + b;
    a = b;
    b = next;
  }
  const HuffmanCode code = HuffmanCode::Build(counts);
  EXPECT_EQ(code.max_length(), HuffmanCode::kMaxLength);
  EXPECT_DOUBLE_EQ(KraftSum(code), 1.0);
  // Lengths never grow with frequency.
  for (uint32_t s = 1; s < 60; ++s) EXPECT_LE(code.CodeLength(s), code.CodeLength(s - 1));
  // Round trip through the table-lookup and the long-code paths.
  std::vector<uint32_t> symbols;
  for (uint32_t s = 0; s < 60; ++s)
    for (int k = 0; k < 3; ++k) symbols.push_back(s);
  std::shuffle(symbols.begin(), symbols.end(), std::mt19937(5));
  const std::vector<uint8_t> bytes = EncodeAll(code, symbols);
  auto decoded = DecodeAll(WriteRead(code), bytes.data(), bytes.size(), symbols.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  EXPECT_EQ(*decoded, symbols);
}

TEST(Huffman, LengthLimitingWithManySymbolsRoundTrips) {
  // 90 Fibonacci counts on top of 2000 rare symbols: hundreds of codes would pass 24 bits.
  Counts counts;
  uint64_t a = 1, b = 2;
  for (uint32_t s = 0; s < 90; ++s) {
    counts.emplace_back(s, a);
    const uint64_t next = a + b;
    a = b;
    b = next;
  }
  for (uint32_t s = 100; s < 2100; ++s) counts.emplace_back(s, 1);
  const HuffmanCode code = HuffmanCode::Build(counts);
  EXPECT_EQ(code.size(), counts.size());
  EXPECT_EQ(code.max_length(), HuffmanCode::kMaxLength);
  EXPECT_DOUBLE_EQ(KraftSum(code), 1.0);
  std::vector<uint32_t> symbols;
  for (const auto& c : counts) symbols.push_back(c.first);
  std::shuffle(symbols.begin(), symbols.end(), std::mt19937(6));
  const std::vector<uint8_t> bytes = EncodeAll(code, symbols);
  auto decoded = DecodeAll(WriteRead(code), bytes.data(), bytes.size(), symbols.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  EXPECT_EQ(*decoded, symbols);
}

// ---- round trips ----

TEST(Huffman, RoundTripsUniformRandomSymbols) {
  std::mt19937 rng(11);
  std::vector<uint32_t> symbols(20000);
  for (auto& s : symbols) s = rng();  // sparse, huge symbol values
  for (size_t i = 0; i < 10000; ++i) symbols[i] = symbols[i % 100];
  ExpectRoundTrip(symbols);
}

TEST(Huffman, RoundTripsSkewedSymbols) {
  std::mt19937 rng(12);
  std::geometric_distribution<uint32_t> geo(0.05);
  std::vector<uint32_t> symbols(50000);
  for (auto& s : symbols) s = geo(rng);
  symbols.push_back(0xFFFFFFFFu);  // the largest symbol
  ExpectRoundTrip(symbols);
}

TEST(Huffman, RoundTrips2To20Values) {
  std::mt19937 rng(13);
  std::geometric_distribution<uint32_t> geo(0.01);
  std::vector<uint32_t> symbols(1u << 20);
  for (auto& s : symbols) s = geo(rng) * 3;
  ExpectRoundTrip(symbols);
}

TEST(Huffman, OneSymbolAlphabetUsesOneBit) {
  const std::vector<uint32_t> symbols(100, 42);
  const HuffmanCode code = HuffmanCode::Build(CountSymbols(symbols));
  EXPECT_EQ(code.CodeLength(42), 1);
  EXPECT_EQ(EncodeAll(code, symbols).size(), 13u);
  ExpectRoundTrip(symbols);
  // The unused code '1' is not a symbol.
  const std::vector<uint8_t> ones = {0xFF};
  auto bad = DecodeAll(code, ones.data(), ones.size(), 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), ErrorCode::kCorruptStream);
}

TEST(Huffman, EmptyCodeRoundTripsAndRefusesToDecode) {
  const HuffmanCode code = HuffmanCode::Build({});
  EXPECT_TRUE(code.empty());
  const HuffmanCode read = WriteRead(code);
  EXPECT_TRUE(read.empty());
  const std::vector<uint8_t> bytes = {0x00};
  EXPECT_FALSE(DecodeAll(read, bytes.data(), bytes.size(), 1).ok());
  ExpectRoundTrip({});
}

// ---- untrusted input ----

Expected<HuffmanCode> ReadBytes(const std::vector<uint8_t>& bytes) {
  ByteReader r(bytes);
  return HuffmanCode::Read(r);
}

// A table of `symbols` 0..n-1 with the given lengths, written by hand.
std::vector<uint8_t> HandTable(const std::vector<uint32_t>& lengths) {
  ByteWriter w;
  w.VarU(lengths.size());
  for (size_t i = 0; i < lengths.size(); ++i) w.VarU(0);
  BitWriter bits;
  for (uint32_t l : lengths) bits.Write(l, 5);
  const std::vector<uint8_t> packed = bits.Finish();
  w.Bytes(packed.data(), packed.size());
  return w.bytes();
}

void ExpectCorrupt(const std::vector<uint8_t>& table, const char* why) {
  auto code = ReadBytes(table);
  ASSERT_FALSE(code.ok()) << why;
  EXPECT_EQ(code.status().code(), ErrorCode::kCorruptStream) << why;
  EXPECT_FALSE(code.status().message().empty());
}

TEST(Huffman, RejectsBadLengthSets) {
  ASSERT_TRUE(ReadBytes(HandTable({1, 2, 2})).ok());
  ASSERT_TRUE(ReadBytes(HandTable({3})).ok());  // one symbol: any single length is a prefix code
  ExpectCorrupt(HandTable({1, 1, 1}), "over-subscribed");
  ExpectCorrupt(HandTable({1, 2, 2, 3}), "over-subscribed at a longer length");
  ExpectCorrupt(HandTable({2, 2, 2}), "incomplete");
  ExpectCorrupt(HandTable({0, 1}), "length 0");
  ExpectCorrupt(HandTable({1, 25}), "length 25");
  std::vector<uint8_t> padded = HandTable({1, 2, 2});
  padded.back() |= 1;
  ExpectCorrupt(padded, "nonzero padding");
}

TEST(Huffman, RejectsSymbolOverflowAndHugeCounts) {
  ByteWriter w;
  w.VarU(2);
  w.VarU(0xFFFFFFFFu);
  w.VarU(0);  // 0xFFFFFFFF + 1
  w.U8(0x08);
  w.U8(0x40);
  ExpectCorrupt(w.bytes(), "symbol past 2^32-1");
  ByteWriter huge;
  huge.VarU(uint64_t(1) << 40);
  huge.U8(0);
  ExpectCorrupt(huge.bytes(), "count larger than the bytes left");
}

TEST(Huffman, EveryTruncatedTableIsRejected) {
  std::vector<uint32_t> symbols;
  for (uint32_t s = 0; s < 200; ++s) symbols.insert(symbols.end(), 1 + s % 7, s * 1000);
  ByteWriter w;
  HuffmanCode::Build(CountSymbols(symbols)).Write(w);
  const std::vector<uint8_t>& full = w.bytes();
  for (size_t size = 0; size < full.size(); ++size) {
    std::unique_ptr<uint8_t[]> copy(new uint8_t[size]);
    std::copy(full.begin(), full.begin() + size, copy.get());
    ByteReader r(copy.get(), size);
    auto code = HuffmanCode::Read(r);
    ASSERT_FALSE(code.ok()) << "prefix of " << size << " bytes";
    EXPECT_EQ(code.status().code(), ErrorCode::kCorruptStream);
  }
}

TEST(Huffman, EveryTruncatedStreamFailsToDecode) {
  std::mt19937 rng(21);
  std::geometric_distribution<uint32_t> geo(0.02);
  std::vector<uint32_t> symbols(3000);
  for (auto& s : symbols) s = geo(rng);
  const HuffmanCode code = HuffmanCode::Build(CountSymbols(symbols));
  const std::vector<uint8_t> bytes = EncodeAll(code, symbols);
  // The last byte holds at least one real bit, so every shorter prefix must run out.
  for (size_t size = 0; size < bytes.size(); ++size) {
    auto decoded = DecodeAll(code, bytes.data(), size, symbols.size());
    ASSERT_FALSE(decoded.ok()) << "prefix of " << size << " bytes";
    EXPECT_EQ(decoded.status().code(), ErrorCode::kCorruptStream);
  }
}

TEST(Huffman, GarbageDecodesToSymbolsOrErrors) {
  std::mt19937 rng(22);
  std::vector<uint32_t> symbols;
  for (uint32_t s = 0; s < 50; ++s) symbols.insert(symbols.end(), 1 + s, s);
  const HuffmanCode code = HuffmanCode::Build(CountSymbols(symbols));
  std::vector<uint8_t> garbage(1000);
  for (auto& b : garbage) b = uint8_t(rng());
  BitReader r(garbage);
  size_t decoded = 0;
  while (true) {
    auto s = code.Decode(r);
    if (!s.ok()) break;
    ASSERT_TRUE(code.Contains(*s));
    ++decoded;
  }
  EXPECT_GT(decoded, 0u);
  EXPECT_LT(r.bits_left(), size_t(code.max_length()));
}

}  // namespace
}  // namespace edmc
