// The paper's R/T coding (method.md 6, paper mode): float32 values, no quantisation, Huffman
// coded with a static code trained in a first pass over the whole sequence, one code per kind
// (rotations, translations). Huffman over raw 32-bit values is close to useless, so there are
// two readings of "Huffman-code the floats" to measure and pick from:
//  - kBytes: each float as its 4 bytes, one Huffman code per byte position.
//  - kWholeValues: each float's 32-bit pattern is a symbol; patterns seen once in training are
//    sent as an escape symbol followed by the 32 raw bits (a table entry would cost as much).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/core/bit_io.h"
#include "codec/core/byte_io.h"
#include "codec/entropy/huffman.h"
#include "codec/core/status.h"

namespace edmc {

// Values reach the stream (the table's first byte): never renumber.
enum class FloatReading : uint8_t { kBytes = 0, kWholeValues = 1 };

// A static code trained on all values of one kind (first pass), then used per frame.
// Round trips are bit-exact for every float pattern (NaN payloads, -0, denormals included).
class FloatHuffman {
 public:
  // kWholeValues keeps at most this many distinct patterns in its table (the most frequent).
  static constexpr size_t kMaxTableValues = size_t(1) << 20;

  // Untrained: equivalent to Train({}, FloatReading::kBytes) (8 bits a byte).
  FloatHuffman();

  // Deterministic. The trained code can encode any float, also ones absent from `all_values`
  // (kBytes gives every byte value a count of at least one; kWholeValues escapes them), but
  // codes best the values it was trained on.
  static FloatHuffman Train(const std::vector<float>& all_values, FloatReading reading);

  // Table: U8 reading; kBytes: for byte 0 (least significant) to 3, the code lengths of the
  // byte values 0..255 in 5 bits each, MSB-first (160 bytes; every byte value has a code);
  // kWholeValues: VarU escape pattern, then one HuffmanCode::Write table that contains it.
  void WriteTable(ByteWriter& out) const;
  // Safe on untrusted input: kCorruptStream naming the field for a bad reading, a bad length set
  // or Huffman table, or a value table without its escape pattern.
  static Expected<FloatHuffman> ReadTable(ByteReader& in);

  // Appends the codes of values[0..n). kBytes: per value, byte 3 (sign, exponent) to byte 0.
  void Encode(const float* values, size_t n, BitWriter& out) const;
  // Decodes n values into out[0..n) (the caller owns and sizes `out`). kCorruptStream, naming
  // the value index, if the bits run out or are not codes of this table.
  Status Decode(BitReader& in, size_t n, float* out) const;

  FloatReading reading() const { return reading_; }

 private:
  explicit FloatHuffman(FloatReading reading) : reading_(reading) {}
  static FloatHuffman TrainBytes(const std::vector<float>& all_values);
  static FloatHuffman TrainWholeValues(const std::vector<float>& all_values);
  Expected<uint32_t> DecodeOne(BitReader& in) const;

  FloatReading reading_ = FloatReading::kBytes;
  std::vector<HuffmanCode> codes_;  // kBytes: one per byte position; kWholeValues: one
  uint32_t escape_ = 0;             // kWholeValues: the symbol that announces 32 raw bits
};

}  // namespace edmc
