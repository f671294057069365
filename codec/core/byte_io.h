// Little-endian byte writer and a bounds-checked reader for untrusted input.
// Every read checks the bytes left first; counts are checked before anything is allocated.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "codec/core/status.h"

namespace edmc {

class ByteWriter {
 public:
  void U8(uint8_t v) { bytes_.push_back(v); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void F32(float v) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    U32(u);
  }
  // LEB128: 7 bits a byte, high bit = more.
  void VarU(uint64_t v) {
    while (v >= 0x80) {
      U8(uint8_t(v) | 0x80);
      v >>= 7;
    }
    U8(uint8_t(v));
  }
  void VarS(int64_t v) { VarU((uint64_t(v) << 1) ^ uint64_t(v >> 63)); }  // zig-zag
  void Bytes(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
  }
  void Bytes(std::string_view s) { Bytes(s.data(), s.size()); }
  // Overwrites 4 bytes at `offset` (for lengths known only after the payload).
  void PatchU32(size_t offset, uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_[offset + i] = uint8_t(v >> (8 * i));
  }

  size_t size() const { return bytes_.size(); }
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t>&& take() { return std::move(bytes_); }

 private:
  void Le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes_.push_back(uint8_t(v >> (8 * i)));
  }
  std::vector<uint8_t> bytes_;
};

// Reads from a span it does not own. On any failure it returns kCorruptStream naming `what`.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : p_(data), end_(data + size) {}
  explicit ByteReader(const std::vector<uint8_t>& v) : ByteReader(v.data(), v.size()) {}

  size_t remaining() const { return size_t(end_ - p_); }
  size_t position(const uint8_t* base) const { return size_t(p_ - base); }
  const uint8_t* cursor() const { return p_; }
  bool at_end() const { return p_ == end_; }

  Status Need(size_t n, const char* what) const {
    if (n > remaining())
      return CorruptStream(std::string("truncated ") + what + ": need " + std::to_string(n) +
                           " bytes, " + std::to_string(remaining()) + " left");
    return Status::Ok();
  }
  Expected<uint8_t> U8(const char* what) { return Le<uint8_t>(1, what); }
  Expected<uint16_t> U16(const char* what) { return Le<uint16_t>(2, what); }
  Expected<uint32_t> U32(const char* what) { return Le<uint32_t>(4, what); }
  Expected<uint64_t> U64(const char* what) { return Le<uint64_t>(8, what); }
  Expected<float> F32(const char* what) {
    auto u = U32(what);
    if (!u.ok()) return u.status();
    float f;
    uint32_t bits = *u;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  Expected<uint64_t> VarU(const char* what) {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (p_ == end_) return CorruptStream(std::string("truncated varint in ") + what);
      uint8_t b = *p_++;
      v |= uint64_t(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
    return CorruptStream(std::string("overlong varint in ") + what);
  }
  Expected<int64_t> VarS(const char* what) {
    auto u = VarU(what);
    if (!u.ok()) return u.status();
    return int64_t(*u >> 1) ^ -int64_t(*u & 1);
  }
  // A view of the next n bytes (valid while the underlying buffer lives).
  Expected<std::string_view> Bytes(size_t n, const char* what) {
    EDMC_RETURN_IF_ERROR(Need(n, what));
    std::string_view s(reinterpret_cast<const char*>(p_), n);
    p_ += n;
    return s;
  }
  // A count of items of `item_bytes` each that must fit in what is left (checked before allocating).
  Expected<uint64_t> Count(const char* what, size_t item_bytes) {
    auto n = VarU(what);
    if (!n.ok()) return n.status();
    if (item_bytes && *n > remaining() / item_bytes)
      return CorruptStream(std::string(what) + " count " + std::to_string(*n) +
                           " cannot fit in the " + std::to_string(remaining()) + " bytes left");
    return *n;
  }

 private:
  template <typename T>
  Expected<T> Le(int n, const char* what) {
    EDMC_RETURN_IF_ERROR(Need(size_t(n), what));
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t(p_[i]) << (8 * i);
    p_ += n;
    return T(v);
  }
  const uint8_t* p_;
  const uint8_t* end_;
};

}  // namespace edmc
