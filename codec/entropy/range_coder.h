// Adaptive binary range coder and an adaptive integer coder on top of it (method.md 7: quantised,
// temporally predicted R/T residuals with an adaptive coder instead of static Huffman tables;
// one pass, so it also allows streaming).
//
// The coder is a 32-bit binary range coder with carry propagation, in the style of Subbotin's
// and of LZMA's: probabilities are 16-bit integers updated by a shift, so encoder and decoder
// stay bit-identical on every platform (integer arithmetic only).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/core/status.h"

namespace edmc {

// An adaptive model of one binary decision: the probability that the bit is 0, in 1/65536.
// Each coded bit moves it 1/32 of the way towards what was seen.
struct AdaptiveBit {
  static constexpr int kBits = 16;
  static constexpr int kAdaptShift = 5;
  uint16_t p0 = 1u << (kBits - 1);
};

class RangeEncoder {
 public:
  // Codes `bit` (0 or nonzero) with `model`'s probability, then adapts `model`.
  void EncodeBit(AdaptiveBit& model, int bit);
  // Codes the low `bits` bits (0..32) of `value` as equiprobable bits, most significant first.
  void EncodeRaw(uint32_t value, int bits);
  // Flushes and returns the stream: (number of renormalisations) + 4 bytes; 4 bytes for no
  // input. The encoder starts over afterwards.
  std::vector<uint8_t> Finish();

 private:
  void ShiftLow();
  void Normalize();

  uint64_t low_ = 0;           // bit 32 is a carry into the bytes not yet written
  uint32_t range_ = 0xFFFFFFFFu;
  // The last byte out and the 0xFF bytes after it are held back: a carry may still change them.
  uint8_t held_ = 0;
  bool has_held_ = false;      // false only before the first byte (which is always 0: dropped)
  uint64_t held_ff_ = 0;
  std::vector<uint8_t> out_;
};

// Decodes a RangeEncoder stream from a span it does not own. Safe on untrusted input: it never
// reads past the span, every call does bounded work, and once it detects a problem (the stream
// ends before the symbols do, or an impossible coder state) every later call returns the same
// kCorruptStream error. Garbage input may also decode "successfully" into garbage values.
class RangeDecoder {
 public:
  RangeDecoder(const uint8_t* data, size_t size);
  explicit RangeDecoder(const std::vector<uint8_t>& v) : RangeDecoder(v.data(), v.size()) {}

  Expected<int> DecodeBit(AdaptiveBit& model);
  Expected<uint32_t> DecodeRaw(int bits);

  const Status& status() const { return status_; }
  // A whole valid stream is consumed exactly when its last symbol has been decoded.
  size_t bytes_consumed() const { return pos_; }
  bool at_end() const { return pos_ == size_; }

 private:
  Status Normalize();
  void Fail(Status s);

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  uint32_t code_ = 0;  // offset of the coded value in the current range; < range_ when valid
  uint32_t range_ = 0xFFFFFFFFu;
  Status status_;
};

// Signed 32-bit integers with adaptive models: the magnitude class (0, 1, 2-3, 4-7, ..., that is
// the bit width of |v|) in a unary code whose every step has its own adaptive bit, a sign bit,
// the two bits below the leading one adaptive per class, the rest raw. Small, skewed values
// (prediction residuals) cost close to their entropy. The models adapt as values are coded:
// use one instance per kind of value (context) and the same sequence of instances on both sides.
class AdaptiveIntCoder {
 public:
  void Encode(RangeEncoder& enc, int32_t v);
  // kCorruptStream if the decoder fails or the bits decode to a magnitude outside int32.
  Expected<int32_t> Decode(RangeDecoder& dec);

 private:
  static constexpr int kMaxClass = 32;          // |INT32_MIN| = 2^31 has bit width 32
  AdaptiveBit more_[kMaxClass];                 // more_[k]: "class > k", coded once class >= k
  AdaptiveBit sign_;
  AdaptiveBit high_[kMaxClass + 1][3];          // [class][0]: first bit; [class][1 + it]: second
};

}  // namespace edmc
