// Binary range coder and adaptive integer coder; see range_coder.h.
//
// Interval arithmetic: the coder keeps [low, low + range) with 2^24 <= range < 2^32 after every
// step. A bit with probability p0 splits the range at bound = (range >> 16) * p0; both parts are
// non-empty because p0 stays within [31, 65505]. When range drops below 2^24 its top byte is
// settled except for a possible carry, so the top byte of low moves out (ShiftLow) and range
// grows by 8 bits. The decoder mirrors every step with code = value - low.
#include "codec/entropy/range_coder.h"

#include <bit>
#include <string>

namespace edmc {
namespace {

constexpr uint32_t kTop = 1u << 24;
constexpr uint32_t kProbOne = 1u << AdaptiveBit::kBits;

void Adapt(AdaptiveBit& m, int bit) {
  if (bit)
    m.p0 = uint16_t(m.p0 - (m.p0 >> AdaptiveBit::kAdaptShift));
  else
    m.p0 = uint16_t(m.p0 + ((kProbOne - m.p0) >> AdaptiveBit::kAdaptShift));
}

}  // namespace

// ---- Encoder ----

void RangeEncoder::ShiftLow() {
  const uint32_t leaving = uint32_t(low_ >> 24);  // the top byte of low plus the carry bit
  if (leaving == 0xFF) {
    ++held_ff_;  // a later carry would turn it into 0x00 and bump the held byte
  } else {
    const uint8_t carry = uint8_t(leaving >> 8);
    // No held byte yet means the carry would reach the leading zero byte, which cannot happen:
    // the coded value stays below 1.0 (the initial range).
    if (has_held_) out_.push_back(uint8_t(held_ + carry));
    for (; held_ff_ > 0; --held_ff_) out_.push_back(uint8_t(0xFF + carry));
    held_ = uint8_t(leaving);
    has_held_ = true;
  }
  low_ = (low_ & 0x00FFFFFFu) << 8;
}

void RangeEncoder::Normalize() {
  while (range_ < kTop) {
    range_ <<= 8;
    ShiftLow();
  }
}

void RangeEncoder::EncodeBit(AdaptiveBit& model, int bit) {
  const uint32_t bound = (range_ >> AdaptiveBit::kBits) * model.p0;
  if (bit) {
    low_ += bound;
    range_ -= bound;
  } else {
    range_ = bound;
  }
  Adapt(model, bit != 0);
  Normalize();
}

void RangeEncoder::EncodeRaw(uint32_t value, int bits) {
  for (int i = bits - 1; i >= 0; --i) {
    range_ >>= 1;
    if ((value >> i) & 1) low_ += range_;
    Normalize();
  }
}

std::vector<uint8_t> RangeEncoder::Finish() {
  // Four shifts move all of low out; then the held bytes are final (low is 0: no carry left).
  for (int i = 0; i < 4; ++i) ShiftLow();
  if (has_held_) out_.push_back(held_);
  for (; held_ff_ > 0; --held_ff_) out_.push_back(0xFF);
  std::vector<uint8_t> out = std::move(out_);
  *this = RangeEncoder();
  return out;
}

// ---- Decoder ----

RangeDecoder::RangeDecoder(const uint8_t* data, size_t size) : data_(data), size_(size) {
  if (size_ < 4) {
    Fail(CorruptStream("range coder stream truncated: " + std::to_string(size_) +
                       " bytes, the first 4 are needed to start"));
    return;
  }
  for (; pos_ < 4; ++pos_) code_ = (code_ << 8) | data_[pos_];
  if (code_ >= range_) Fail(CorruptStream("range coder stream starts with an impossible value"));
}

void RangeDecoder::Fail(Status s) {
  if (status_.ok()) status_ = std::move(s);
}

Status RangeDecoder::Normalize() {
  while (range_ < kTop) {
    if (pos_ == size_) {
      Fail(CorruptStream("range coder stream truncated after " + std::to_string(size_) +
                         " bytes"));
      return status_;
    }
    code_ = (code_ << 8) | data_[pos_++];
    range_ <<= 8;
  }
  // A valid stream keeps code < range; garbage can break it, and would then never recover.
  if (code_ >= range_)
    Fail(CorruptStream("range coder state impossible at byte " + std::to_string(pos_)));
  return status_;
}

Expected<int> RangeDecoder::DecodeBit(AdaptiveBit& model) {
  if (!status_.ok()) return status_;
  const uint32_t bound = (range_ >> AdaptiveBit::kBits) * model.p0;
  int bit = 0;
  if (code_ >= bound) {
    code_ -= bound;
    range_ -= bound;
    bit = 1;
  } else {
    range_ = bound;
  }
  Adapt(model, bit);
  EDMC_RETURN_IF_ERROR(Normalize());
  return bit;
}

Expected<uint32_t> RangeDecoder::DecodeRaw(int bits) {
  if (!status_.ok()) return status_;
  if (bits < 0 || bits > 32) return InternalError("DecodeRaw: bit count " + std::to_string(bits));
  uint32_t value = 0;
  for (int i = 0; i < bits; ++i) {
    range_ >>= 1;
    const uint32_t bit = code_ >= range_ ? 1 : 0;
    if (bit) code_ -= range_;
    value = (value << 1) | bit;
    EDMC_RETURN_IF_ERROR(Normalize());
  }
  return value;
}

// ---- Adaptive integers ----

void AdaptiveIntCoder::Encode(RangeEncoder& enc, int32_t v) {
  const uint32_t magnitude = v < 0 ? uint32_t(-int64_t(v)) : uint32_t(v);
  const int cls = std::bit_width(magnitude);
  for (int k = 0; k < cls; ++k) enc.EncodeBit(more_[k], 1);
  if (cls < kMaxClass) enc.EncodeBit(more_[cls], 0);
  if (cls == 0) return;
  enc.EncodeBit(sign_, v < 0);
  const int below = cls - 1;  // bits under the leading one
  if (below == 0) return;
  const int first = (magnitude >> (below - 1)) & 1;
  enc.EncodeBit(high_[cls][0], first);
  if (below == 1) return;
  enc.EncodeBit(high_[cls][1 + first], (magnitude >> (below - 2)) & 1);
  enc.EncodeRaw(magnitude, below - 2);
}

Expected<int32_t> AdaptiveIntCoder::Decode(RangeDecoder& dec) {
  int cls = 0;
  while (cls < kMaxClass) {
    EDMC_ASSIGN_OR_RETURN(const int more, dec.DecodeBit(more_[cls]));
    if (!more) break;
    ++cls;
  }
  if (cls == 0) return 0;
  EDMC_ASSIGN_OR_RETURN(const int negative, dec.DecodeBit(sign_));
  uint64_t magnitude = 1;
  const int below = cls - 1;
  if (below >= 1) {
    EDMC_ASSIGN_OR_RETURN(const int first, dec.DecodeBit(high_[cls][0]));
    magnitude = (magnitude << 1) | uint64_t(first);
    if (below >= 2) {
      EDMC_ASSIGN_OR_RETURN(const int second, dec.DecodeBit(high_[cls][1 + first]));
      EDMC_ASSIGN_OR_RETURN(const uint32_t rest, dec.DecodeRaw(below - 2));
      magnitude = (((magnitude << 1) | uint64_t(second)) << (below - 2)) | rest;
    }
  }
  const uint64_t limit = negative ? (uint64_t(1) << 31) : (uint64_t(1) << 31) - 1;
  if (magnitude > limit)
    return CorruptStream("adaptive integer magnitude " + std::to_string(magnitude) +
                         " is outside int32");
  return int32_t(negative ? -int64_t(magnitude) : int64_t(magnitude));
}

}  // namespace edmc
