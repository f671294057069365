// Static Huffman coding of float32 values, two readings; see float_coding.h.
//
// kBytes uses one code per byte position rather than one code over all bytes: the top byte
// (sign and high exponent bits) of R/T values takes a handful of values while the low mantissa
// bytes are close to uniform, and a shared code spends ~8 bits on each. Measured on rotations
// ~N(0, 0.02) and translations ~N(0, 0.005), 150k values each (test_float_coding): 26.7 bits
// a value with a code per position, 29.6 with one shared code. kWholeValues costs 33.0 bits
// on such continuous values (nearly all are escaped); it wins only when values repeat (values
// on a 1e-3 grid: 6.5 bits against 15.4 for kBytes).
#include "codec/entropy/float_coding.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace edmc {
namespace {

constexpr int kBytesPerFloat = 4;

uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

float FromBits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// Distinct bit patterns with their counts, ascending by pattern.
std::vector<std::pair<uint32_t, uint64_t>> PatternCounts(const std::vector<float>& values) {
  std::vector<uint32_t> patterns(values.size());
  for (size_t i = 0; i < values.size(); ++i) patterns[i] = Bits(values[i]);
  std::sort(patterns.begin(), patterns.end());
  std::vector<std::pair<uint32_t, uint64_t>> counts;
  for (uint32_t p : patterns) {
    if (!counts.empty() && counts.back().first == p)
      ++counts.back().second;
    else
      counts.emplace_back(p, 1);
  }
  return counts;
}

// The smallest pattern not in `sorted` (ascending, distinct, fewer than 2^32 entries).
uint32_t SmallestAbsent(const std::vector<std::pair<uint32_t, uint64_t>>& sorted) {
  uint32_t candidate = 0;
  for (const auto& entry : sorted) {
    if (entry.first != candidate) break;
    ++candidate;
  }
  return candidate;
}

constexpr size_t kByteTableBytes = 256 * 5 / 8;

void WriteByteLengths(const HuffmanCode& code, ByteWriter& out) {
  BitWriter bits;
  for (uint8_t l : code.Lengths()) bits.Write(l, 5);  // symbols are exactly 0..255, ascending
  const std::vector<uint8_t> packed = bits.Finish();
  out.Bytes(packed.data(), packed.size());
}

Expected<HuffmanCode> ReadByteLengths(ByteReader& in, int position) {
  const std::string what = "float byte " + std::to_string(position) + " code lengths";
  EDMC_ASSIGN_OR_RETURN(const std::string_view packed, in.Bytes(kByteTableBytes, what.c_str()));
  BitReader bits(reinterpret_cast<const uint8_t*>(packed.data()), packed.size());
  std::vector<uint32_t> symbols(256);
  std::vector<uint8_t> lengths(256);
  for (uint32_t b = 0; b < 256; ++b) {
    EDMC_ASSIGN_OR_RETURN(const uint32_t length, bits.Read(5));  // cannot fail: size checked
    symbols[b] = b;
    lengths[b] = uint8_t(length);
  }
  auto code = HuffmanCode::FromLengths(std::move(symbols), std::move(lengths));
  if (!code.ok()) return code.status().WithContext(what);
  return code;
}

}  // namespace

FloatHuffman::FloatHuffman() : FloatHuffman(TrainBytes({})) {}

FloatHuffman FloatHuffman::Train(const std::vector<float>& all_values, FloatReading reading) {
  return reading == FloatReading::kWholeValues ? TrainWholeValues(all_values)
                                               : TrainBytes(all_values);
}

FloatHuffman FloatHuffman::TrainBytes(const std::vector<float>& all_values) {
  // Start every count at one so that any float can be coded later (a few bits of table cost).
  std::vector<std::pair<uint32_t, uint64_t>> counts[kBytesPerFloat];
  for (auto& c : counts) {
    c.resize(256);
    for (uint32_t b = 0; b < 256; ++b) c[b] = {b, 1};
  }
  for (float f : all_values) {
    const uint32_t u = Bits(f);
    for (int p = 0; p < kBytesPerFloat; ++p) ++counts[p][(u >> (8 * p)) & 0xFF].second;
  }
  FloatHuffman out(FloatReading::kBytes);
  for (const auto& c : counts) out.codes_.push_back(HuffmanCode::Build(c));
  return out;
}

FloatHuffman FloatHuffman::TrainWholeValues(const std::vector<float>& all_values) {
  std::vector<std::pair<uint32_t, uint64_t>> counts = PatternCounts(all_values);
  // Keep patterns seen twice or more, at most kMaxTableValues of them, the most frequent.
  uint64_t escaped = 0;
  std::vector<std::pair<uint32_t, uint64_t>> kept;
  for (const auto& entry : counts) {
    if (entry.second >= 2)
      kept.push_back(entry);
    else
      escaped += entry.second;
  }
  if (kept.size() > kMaxTableValues) {
    std::stable_sort(kept.begin(), kept.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    for (size_t i = kMaxTableValues; i < kept.size(); ++i) escaped += kept[i].second;
    kept.resize(kMaxTableValues);
    std::sort(kept.begin(), kept.end());
  }
  FloatHuffman out(FloatReading::kWholeValues);
  out.escape_ = SmallestAbsent(kept);
  kept.emplace_back(out.escape_, escaped + 1);  // + 1: the escape must always have a code
  out.codes_.assign(1, HuffmanCode::Build(kept));
  return out;
}

void FloatHuffman::WriteTable(ByteWriter& out) const {
  out.U8(uint8_t(reading_));
  if (reading_ == FloatReading::kBytes) {
    for (const HuffmanCode& code : codes_) WriteByteLengths(code, out);
    return;
  }
  out.VarU(escape_);
  codes_[0].Write(out);
}

Expected<FloatHuffman> FloatHuffman::ReadTable(ByteReader& in) {
  EDMC_ASSIGN_OR_RETURN(const uint8_t reading, in.U8("float table reading"));
  if (reading == uint8_t(FloatReading::kBytes)) {
    FloatHuffman out(FloatReading::kBytes);
    for (int p = 0; p < kBytesPerFloat; ++p) {
      EDMC_ASSIGN_OR_RETURN(HuffmanCode code, ReadByteLengths(in, p));
      out.codes_.push_back(std::move(code));
    }
    return out;
  }
  if (reading != uint8_t(FloatReading::kWholeValues))
    return CorruptStream("float table reading " + std::to_string(reading) + " is unknown");
  FloatHuffman out(FloatReading::kWholeValues);
  EDMC_ASSIGN_OR_RETURN(const uint64_t escape, in.VarU("float table escape pattern"));
  if (escape > 0xFFFFFFFFull)
    return CorruptStream("float table escape pattern " + std::to_string(escape) + " is past 2^32-1");
  out.escape_ = uint32_t(escape);
  auto code = HuffmanCode::Read(in);
  if (!code.ok()) return code.status().WithContext("float value table");
  if (!code->Contains(out.escape_))
    return CorruptStream("float value table has no code for its escape pattern");
  out.codes_.push_back(std::move(code).value());
  return out;
}

void FloatHuffman::Encode(const float* values, size_t n, BitWriter& out) const {
  for (size_t i = 0; i < n; ++i) {
    const uint32_t u = Bits(values[i]);
    if (reading_ == FloatReading::kBytes) {
      for (int p = kBytesPerFloat - 1; p >= 0; --p) codes_[p].Encode((u >> (8 * p)) & 0xFF, out);
    } else if (u != escape_ && codes_[0].Contains(u)) {
      codes_[0].Encode(u, out);
    } else {
      codes_[0].Encode(escape_, out);
      out.Write(u, 32);
    }
  }
}

Expected<uint32_t> FloatHuffman::DecodeOne(BitReader& in) const {
  if (reading_ == FloatReading::kBytes) {
    uint32_t u = 0;
    for (int p = kBytesPerFloat - 1; p >= 0; --p) {
      EDMC_ASSIGN_OR_RETURN(const uint32_t byte, codes_[p].Decode(in));
      u |= byte << (8 * p);  // < 256: byte codes have exactly the symbols 0..255
    }
    return u;
  }
  EDMC_ASSIGN_OR_RETURN(const uint32_t symbol, codes_[0].Decode(in));
  if (symbol != escape_) return symbol;
  return in.Read(32);
}

Status FloatHuffman::Decode(BitReader& in, size_t n, float* out) const {
  for (size_t i = 0; i < n; ++i) {
    auto u = DecodeOne(in);
    if (!u.ok()) return u.status().WithContext("float value " + std::to_string(i) + " of " +
                                               std::to_string(n));
    out[i] = FromBits(*u);
  }
  return Status::Ok();
}

}  // namespace edmc
