// Bit-level writer and bounds-checked reader, MSB-first (method.md 6: the Huffman-coded R/T
// payload). The first bit written is the most significant bit of the first byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/core/status.h"

namespace edmc {

class BitWriter {
 public:
  // Appends the low `n` bits of `value` (0 <= n <= 32), most significant first; higher bits of
  // `value` are ignored.
  void Write(uint32_t value, int n);
  // Bits written so far (before padding).
  size_t bit_count() const { return bytes_.size() * 8 + size_t(pending_bits_); }
  // Pads the last byte with zero bits and returns all bytes. The writer is empty afterwards.
  std::vector<uint8_t> Finish();

 private:
  std::vector<uint8_t> bytes_;
  uint64_t pending_ = 0;  // the low `pending_bits_` bits are not yet in bytes_
  int pending_bits_ = 0;  // always < 8 between calls
};

// Reads bits from a span it does not own. Safe on untrusted input: reading past the end is a
// kCorruptStream error, never garbage; Peek() pads with zeros but Skip() refuses to pass the end.
class BitReader {
 public:
  BitReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  explicit BitReader(const std::vector<uint8_t>& v) : BitReader(v.data(), v.size()) {}

  // The next `n` bits (0 <= n <= 32) as an unsigned value; advances by n.
  Expected<uint32_t> Read(int n);
  // The next `n` bits (0 <= n <= 32) without advancing; bits past the end read as 0.
  uint32_t Peek(int n) const;
  // Advances by `n` bits; an error (and no move) if fewer than n are left.
  Status Skip(size_t n);

  size_t bits_left() const { return size_ * 8 - pos_; }
  size_t bit_position() const { return pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;  // in bits
};

}  // namespace edmc
