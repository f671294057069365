// MSB-first bit packing; see bit_io.h.
#include "codec/core/bit_io.h"

#include <string>

namespace edmc {

void BitWriter::Write(uint32_t value, int n) {
  if (n <= 0) return;
  const uint64_t mask = (uint64_t(1) << n) - 1;
  // pending_bits_ < 8 and n <= 32, so the accumulator never holds more than 39 bits.
  pending_ = (pending_ << n) | (uint64_t(value) & mask);
  pending_bits_ += n;
  while (pending_bits_ >= 8) {
    pending_bits_ -= 8;
    bytes_.push_back(uint8_t(pending_ >> pending_bits_));
  }
  pending_ &= (uint64_t(1) << pending_bits_) - 1;
}

std::vector<uint8_t> BitWriter::Finish() {
  if (pending_bits_ > 0) bytes_.push_back(uint8_t(pending_ << (8 - pending_bits_)));
  pending_ = 0;
  pending_bits_ = 0;
  return std::move(bytes_);
}

uint32_t BitReader::Peek(int n) const {
  if (n <= 0) return 0;
  // Load the 8 bytes starting at the current byte, big-endian, zeros past the end: the n <= 32
  // wanted bits start at most 7 bits into them.
  const size_t first = pos_ >> 3;
  uint64_t window = 0;
  for (size_t i = 0; i < 8; ++i) {
    const size_t at = first + i;
    window = (window << 8) | (at < size_ ? data_[at] : 0u);
  }
  return uint32_t((window << (pos_ & 7)) >> (64 - n));
}

Status BitReader::Skip(size_t n) {
  if (n > bits_left())
    return CorruptStream("bit stream truncated: need " + std::to_string(n) + " bits at bit " +
                         std::to_string(pos_) + ", " + std::to_string(bits_left()) + " left");
  pos_ += n;
  return Status::Ok();
}

Expected<uint32_t> BitReader::Read(int n) {
  if (n < 0 || n > 32) return InternalError("BitReader::Read: bit count " + std::to_string(n));
  const uint32_t v = Peek(n);
  EDMC_RETURN_IF_ERROR(Skip(size_t(n)));
  return v;
}

}  // namespace edmc
