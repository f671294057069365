// Canonical length-limited Huffman code; see huffman.h.
//
// Build: the two-queue construction (van Leeuwen 1976) on counts sorted once, then, only if a
// code is longer than kMaxLength, a deterministic Kraft-sum repair on the count of codes per
// length (clamp, lengthen the longest codes below the limit until the sum fits, then shorten
// the longest codes while room is left, so the code stays complete). Lengths are then handed
// out again in frequency order, shortest to the most frequent symbol.
#include "codec/entropy/huffman.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <limits>
#include <string>

namespace edmc {
namespace {

using SymbolCount = std::pair<uint32_t, uint64_t>;
using LengthCounts = std::array<uint64_t, HuffmanCode::kMaxLength + 1>;
constexpr int kTableBits = 10;  // 4 KiB lookup; byte alphabets rarely need the slow path

uint64_t SaturatingAdd(uint64_t a, uint64_t b) {
  return a > std::numeric_limits<uint64_t>::max() - b ? std::numeric_limits<uint64_t>::max()
                                                      : a + b;
}

// Sorted by symbol, repeated symbols merged, zero counts dropped.
std::vector<SymbolCount> MergeCounts(std::vector<SymbolCount> counts) {
  std::sort(counts.begin(), counts.end());
  std::vector<SymbolCount> merged;
  for (const auto& [symbol, count] : counts) {
    if (count == 0) continue;
    if (!merged.empty() && merged.back().first == symbol)
      merged.back().second = SaturatingAdd(merged.back().second, count);
    else
      merged.emplace_back(symbol, count);
  }
  return merged;
}

// Least frequent first; among equal counts the larger symbol first, so that reading the list
// backwards gives "most frequent, then smallest symbol" for handing out short codes.
void SortLeastFrequentFirst(std::vector<SymbolCount>& leaves) {
  std::sort(leaves.begin(), leaves.end(), [](const SymbolCount& a, const SymbolCount& b) {
    return a.second != b.second ? a.second < b.second : a.first > b.first;
  });
}

// Depth of each leaf in a Huffman tree; `leaves` sorted least frequent first, size >= 2.
// Internal nodes are created in non-decreasing weight order, so two queues replace a heap.
std::vector<uint32_t> HuffmanDepths(const std::vector<SymbolCount>& leaves) {
  const size_t n = leaves.size();
  std::vector<uint64_t> weight(2 * n - 1);
  std::vector<uint32_t> parent(2 * n - 1, 0);
  for (size_t i = 0; i < n; ++i) weight[i] = leaves[i].second;
  size_t next_leaf = 0, next_inner = n, created = n;
  auto take_smallest = [&]() {
    // On equal weights take the leaf: deterministic, and it keeps the tree shallower.
    if (next_leaf < n && (next_inner == created || weight[next_leaf] <= weight[next_inner]))
      return next_leaf++;
    return next_inner++;
  };
  while (created < 2 * n - 1) {
    const size_t a = take_smallest();
    const size_t b = take_smallest();
    weight[created] = SaturatingAdd(weight[a], weight[b]);
    parent[a] = parent[b] = uint32_t(created);
    ++created;
  }
  // Parents are created after their children, so one backwards pass sets every depth.
  std::vector<uint32_t> depth(2 * n - 1, 0);
  for (size_t i = 2 * n - 2; i-- > 0;) depth[i] = depth[parent[i]] + 1;
  depth.resize(n);
  return depth;
}

// Kraft sum in units of 2^-kMaxLength.
uint64_t KraftSum(const LengthCounts& counts) {
  uint64_t sum = 0;
  for (int l = 1; l <= HuffmanCode::kMaxLength; ++l)
    sum += counts[l] << (HuffmanCode::kMaxLength - l);
  return sum;
}

// Makes the per-length code counts a complete prefix code within kMaxLength bits.
// Precondition: at least 2 codes and at most 2^kMaxLength.
void RepairKraft(LengthCounts& counts) {
  constexpr int kL = HuffmanCode::kMaxLength;
  constexpr uint64_t kOne = uint64_t(1) << kL;
  uint64_t sum = KraftSum(counts);
  // Over-subscribed: lengthen the longest code below the limit, the cheapest step (it frees
  // 2^-(l+1)), until the sum fits. Some l < kL exists while sum > 1 since n <= 2^kL.
  while (sum > kOne) {
    int l = kL - 1;
    while (counts[l] == 0) --l;
    --counts[l];
    ++counts[l + 1];
    sum -= uint64_t(1) << (kL - l - 1);
  }
  // Room left: shorten a longest code. The slack is a multiple of 2^-lmax, so this always fits.
  while (sum < kOne) {
    int l = kL;
    while (counts[l] == 0) --l;
    --counts[l];
    ++counts[l - 1];
    sum += uint64_t(1) << (kL - l);
  }
}

// Code lengths for `leaves` (sorted least frequent first), in the same order.
std::vector<uint8_t> LimitedLengths(const std::vector<SymbolCount>& leaves) {
  if (leaves.size() == 1) return {1};
  const std::vector<uint32_t> depth = HuffmanDepths(leaves);
  LengthCounts counts{};
  bool too_long = false;
  for (uint32_t d : depth) {
    too_long |= d > uint32_t(HuffmanCode::kMaxLength);
    ++counts[std::min<uint32_t>(d, HuffmanCode::kMaxLength)];
  }
  if (too_long) RepairKraft(counts);
  // Shortest lengths to the most frequent symbols (the end of `leaves`).
  std::vector<uint8_t> lengths(leaves.size());
  int l = 1;
  for (size_t i = leaves.size(); i-- > 0;) {
    while (counts[l] == 0) ++l;
    --counts[l];
    lengths[i] = uint8_t(l);
  }
  return lengths;
}

}  // namespace

HuffmanCode HuffmanCode::Build(const std::vector<std::pair<uint32_t, uint64_t>>& symbol_counts) {
  std::vector<SymbolCount> leaves = MergeCounts(symbol_counts);
  SortLeastFrequentFirst(leaves);
  if (leaves.size() > kMaxSymbols) leaves.erase(leaves.begin(), leaves.end() - kMaxSymbols);
  std::vector<uint8_t> lengths =
      leaves.empty() ? std::vector<uint8_t>() : LimitedLengths(leaves);
  std::vector<std::pair<uint32_t, uint8_t>> by_symbol(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i) by_symbol[i] = {leaves[i].first, lengths[i]};
  std::sort(by_symbol.begin(), by_symbol.end());
  std::vector<uint32_t> symbols(by_symbol.size());
  for (size_t i = 0; i < by_symbol.size(); ++i) {
    symbols[i] = by_symbol[i].first;
    lengths[i] = by_symbol[i].second;
  }
  auto code = FromLengths(std::move(symbols), std::move(lengths));
  assert(code.ok());  // the repair above guarantees a valid length set
  return code.ok() ? std::move(code).value() : HuffmanCode();
}

Expected<HuffmanCode> HuffmanCode::FromLengths(std::vector<uint32_t> symbols,
                                               std::vector<uint8_t> lengths) {
  if (symbols.size() != lengths.size() || symbols.size() > kMaxSymbols)
    return CorruptStream("Huffman table has " + std::to_string(symbols.size()) + " symbols and " +
                         std::to_string(lengths.size()) + " lengths");
  HuffmanCode code;
  for (size_t i = 0; i < lengths.size(); ++i) {
    if (i > 0 && symbols[i] <= symbols[i - 1])
      return CorruptStream("Huffman symbols are not strictly ascending at " + std::to_string(i));
    if (lengths[i] < 1 || lengths[i] > kMaxLength)
      return CorruptStream("Huffman code length " + std::to_string(lengths[i]) + " of symbol " +
                           std::to_string(symbols[i]) + " is outside 1.." +
                           std::to_string(kMaxLength));
    ++code.count_[lengths[i]];
    code.max_length_ = std::max<int>(code.max_length_, lengths[i]);
  }
  // Canonical first codes; `next` counts codes in units of 2^-l, so passing 2^l means the
  // lengths are over-subscribed and cannot form a prefix code.
  uint64_t next = 0;
  uint32_t index = 0;
  for (int l = 1; l <= kMaxLength; ++l) {
    code.first_code_[l] = uint32_t(next);
    code.first_index_[l] = index;
    next += code.count_[l];
    index += code.count_[l];
    if (next > (uint64_t(1) << l))
      return CorruptStream("Huffman code lengths are over-subscribed at length " +
                           std::to_string(l) + " (not a prefix code)");
    next <<= 1;
  }
  if (symbols.size() >= 2 && next != (uint64_t(1) << (kMaxLength + 1)))
    return CorruptStream("Huffman code lengths are incomplete (" + std::to_string(symbols.size()) +
                         " symbols leave unused codes)");
  // Canonical order (length, then symbol): symbols ascend already, so a stable bucket by length.
  code.by_code_.resize(symbols.size());
  code.by_symbol_.resize(symbols.size());
  uint32_t fill[kMaxLength + 1];
  std::copy(std::begin(code.first_index_), std::end(code.first_index_), fill);
  for (size_t i = 0; i < symbols.size(); ++i) {
    const int l = lengths[i];
    const uint32_t rank = fill[l]++;
    code.by_code_[rank] = symbols[i];
    code.by_symbol_[i] = {symbols[i], code.first_code_[l] + (rank - code.first_index_[l]),
                          uint8_t(l)};
  }
  code.BuildLookupTable();
  return code;
}

// Every table index that starts with a short code maps to it; longer codes leave 0.
void HuffmanCode::BuildLookupTable() {
  table_bits_ = std::min(max_length_, kTableBits);
  table_.assign(size_t(1) << table_bits_, 0);
  for (const Entry& e : by_symbol_) {
    if (e.length > table_bits_) continue;
    const int spare = table_bits_ - e.length;
    const uint32_t rank = first_index_[e.length] + (e.code - first_code_[e.length]);
    std::fill_n(table_.begin() + (size_t(e.code) << spare), size_t(1) << spare,
                (rank << 5) | e.length);
  }
}

void HuffmanCode::Write(ByteWriter& out) const {
  out.VarU(by_symbol_.size());
  for (size_t i = 0; i < by_symbol_.size(); ++i)
    out.VarU(i == 0 ? by_symbol_[0].symbol : by_symbol_[i].symbol - by_symbol_[i - 1].symbol - 1);
  BitWriter lengths;
  for (const Entry& e : by_symbol_) lengths.Write(e.length, 5);
  const std::vector<uint8_t> bytes = lengths.Finish();
  out.Bytes(bytes.data(), bytes.size());
}

Expected<HuffmanCode> HuffmanCode::Read(ByteReader& in) {
  // Every symbol takes at least one varint byte, which bounds the allocation below.
  EDMC_ASSIGN_OR_RETURN(const uint64_t n, in.Count("Huffman symbol count", 1));
  if (n > kMaxSymbols)
    return CorruptStream("Huffman symbol count " + std::to_string(n) + " exceeds " +
                         std::to_string(kMaxSymbols));
  std::vector<uint32_t> symbols(n);
  uint64_t previous = 0;
  for (size_t i = 0; i < n; ++i) {
    EDMC_ASSIGN_OR_RETURN(const uint64_t gap, in.VarU("Huffman symbol"));
    const uint64_t symbol = i == 0 ? gap : previous + 1 + std::min<uint64_t>(gap, 1ull << 32);
    if (symbol > std::numeric_limits<uint32_t>::max())
      return CorruptStream("Huffman symbol " + std::to_string(i) + " is past 2^32-1");
    symbols[i] = uint32_t(symbol);
    previous = symbol;
  }
  EDMC_ASSIGN_OR_RETURN(const std::string_view packed, in.Bytes((5 * n + 7) / 8, "Huffman code lengths"));
  BitReader bits(reinterpret_cast<const uint8_t*>(packed.data()), packed.size());
  std::vector<uint8_t> lengths(n);
  for (size_t i = 0; i < n; ++i) {
    EDMC_ASSIGN_OR_RETURN(const uint32_t length, bits.Read(5));  // cannot fail: size checked
    lengths[i] = uint8_t(length);
  }
  if (bits.Peek(int(bits.bits_left())) != 0)
    return CorruptStream("Huffman code length padding bits are not zero");
  return FromLengths(std::move(symbols), std::move(lengths));
}

const HuffmanCode::Entry* HuffmanCode::Find(uint32_t symbol) const {
  auto it = std::lower_bound(by_symbol_.begin(), by_symbol_.end(), symbol,
                             [](const Entry& e, uint32_t s) { return e.symbol < s; });
  return it != by_symbol_.end() && it->symbol == symbol ? &*it : nullptr;
}

int HuffmanCode::CodeLength(uint32_t symbol) const {
  const Entry* e = Find(symbol);
  return e ? e->length : 0;
}

std::vector<uint32_t> HuffmanCode::Symbols() const {
  std::vector<uint32_t> out;
  out.reserve(by_symbol_.size());
  for (const Entry& e : by_symbol_) out.push_back(e.symbol);
  return out;
}

std::vector<uint8_t> HuffmanCode::Lengths() const {
  std::vector<uint8_t> out;
  out.reserve(by_symbol_.size());
  for (const Entry& e : by_symbol_) out.push_back(e.length);
  return out;
}

void HuffmanCode::Encode(uint32_t symbol, BitWriter& out) const {
  const Entry* e = Find(symbol);
  assert(e != nullptr && "HuffmanCode::Encode: symbol has no code");
  if (e) out.Write(e->code, e->length);
}

Expected<uint32_t> HuffmanCode::Decode(BitReader& in) const {
  if (by_symbol_.empty()) return CorruptStream("Huffman decode with an empty code table");
  const uint32_t entry = table_[in.Peek(table_bits_)];
  if (entry == 0) return DecodeLong(in);
  Status skipped = in.Skip(entry & 31);
  if (!skipped.ok()) return skipped.WithContext("Huffman symbol");
  return by_code_[entry >> 5];
}

// Codes longer than the lookup table (or an unused prefix): try each longer length in turn.
Expected<uint32_t> HuffmanCode::DecodeLong(BitReader& in) const {
  const uint32_t bits = in.Peek(max_length_);
  for (int l = table_bits_ + 1; l <= max_length_; ++l) {
    const uint32_t offset = (bits >> (max_length_ - l)) - first_code_[l];
    if (offset >= count_[l]) continue;
    Status skipped = in.Skip(size_t(l));
    if (!skipped.ok()) return skipped.WithContext("Huffman symbol");
    return by_code_[first_index_[l] + offset];
  }
  return CorruptStream("invalid Huffman code at bit " + std::to_string(in.bit_position()));
}

}  // namespace edmc
