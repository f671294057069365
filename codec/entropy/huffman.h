// Canonical, length-limited Huffman code over uint32 symbols (method.md 6, paper mode: the
// static two-pass tables for rotations and translations).
//
// Huffman, "A method for the construction of minimum-redundancy codes", 1952; canonical codes as
// in Schwartz & Kallick 1964 (codes of one length are consecutive, ordered by symbol), so a table
// needs only the symbols and their code lengths.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "codec/core/bit_io.h"
#include "codec/core/byte_io.h"
#include "codec/core/status.h"

namespace edmc {

class HuffmanCode {
 public:
  static constexpr int kMaxLength = 24;
  // Build() keeps at most this many symbols, the most frequent (2^kMaxLength codes exist).
  static constexpr size_t kMaxSymbols = size_t(1) << kMaxLength;

  HuffmanCode() = default;

  // A code for the symbols with a non-zero count (repeated symbols have their counts summed;
  // symbols with count 0 get no code). Deterministic: independent of the input order; equal
  // counts are broken by symbol value. Lengths are limited to kMaxLength bits. One symbol gets a
  // 1-bit code; no symbols give an empty code (Decode then always fails).
  static HuffmanCode Build(const std::vector<std::pair<uint32_t, uint64_t>>& symbol_counts);

  // Table: VarU(symbol count), the symbols in ascending order as varints (the first as is, then
  // each gap minus one), then each symbol's code length in 5 bits, MSB-first, zero-padded to a byte.
  void Write(ByteWriter& out) const;
  // Reads a Write() table. Safe on untrusted input: kCorruptStream (naming the field) on a
  // truncated table, a symbol past 2^32-1, a length outside 1..kMaxLength, or a length set that
  // is over-subscribed (not a prefix code) or, for two or more symbols, incomplete.
  static Expected<HuffmanCode> Read(ByteReader& in);

  // A code from explicit lengths (for callers with their own table layout): `symbols` strictly
  // ascending, `lengths` in the same order. kCorruptStream for the same length sets Read() rejects.
  static Expected<HuffmanCode> FromLengths(std::vector<uint32_t> symbols,
                                           std::vector<uint8_t> lengths);

  // Appends the code of `symbol`. Precondition: Contains(symbol) (asserted in debug builds;
  // in release an absent symbol writes nothing, which the decoder will not follow).
  void Encode(uint32_t symbol, BitWriter& out) const;
  // Decodes one symbol: a table lookup on the next few bits, a short search for long codes.
  // kCorruptStream if the bits run out or form no code of this table.
  Expected<uint32_t> Decode(BitReader& in) const;

  size_t size() const { return by_symbol_.size(); }
  bool empty() const { return by_symbol_.empty(); }
  bool Contains(uint32_t symbol) const { return Find(symbol) != nullptr; }
  // Code length of `symbol` in bits, 0 if it has no code.
  int CodeLength(uint32_t symbol) const;
  int max_length() const { return max_length_; }
  // Symbols in ascending order, and their code lengths in the same order.
  std::vector<uint32_t> Symbols() const;
  std::vector<uint8_t> Lengths() const;

 private:
  struct Entry {
    uint32_t symbol;
    uint32_t code;   // right-aligned, `length` bits
    uint8_t length;
  };
  void BuildLookupTable();
  const Entry* Find(uint32_t symbol) const;
  Expected<uint32_t> DecodeLong(BitReader& in) const;

  std::vector<Entry> by_symbol_;      // ascending symbol, for Encode
  std::vector<uint32_t> by_code_;     // symbols in canonical order (length, then symbol)
  // Canonical decode: codes of length l are first_code_[l] .. first_code_[l] + count_[l] - 1,
  // and map to by_code_[first_index_[l] + (code - first_code_[l])].
  uint32_t first_code_[kMaxLength + 1] = {};
  uint32_t count_[kMaxLength + 1] = {};
  uint32_t first_index_[kMaxLength + 1] = {};
  // Lookup on the next table_bits_ bits: (index into by_code_ << 5) | length, or 0 when the code
  // is longer than table_bits_ (or unused).
  std::vector<uint32_t> table_;
  int table_bits_ = 0;
  int max_length_ = 0;
};

}  // namespace edmc
