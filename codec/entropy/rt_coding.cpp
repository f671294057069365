#include "codec/entropy/rt_coding.h"

#include <cmath>

#include "codec/core/bit_io.h"
#include "codec/core/byte_io.h"
#include "codec/entropy/float_coding.h"
#include "codec/entropy/range_coder.h"

namespace edmc {

using format::RtCoding;

class RtTables {
 public:
  FloatHuffman rotation, translation;  // paper mode: one code per kind (method.md 6)
};
void RtTablesDeleter::operator()(RtTables* t) const { delete t; }

namespace {

// Values in coding order: all rotations of the frame, then all translations.
void Split(const std::vector<NodeTransform>& t, std::vector<float>* rot, std::vector<float>* trans) {
  for (const NodeTransform& n : t)
    for (int k = 0; k < 3; ++k) {
      rot->push_back(n.rotation[k]);
      trans->push_back(n.translation[k]);
    }
}

// ---- paper mode: float32 + static Huffman ----------------------------------------------------

// Trains both readings of "Huffman over float32" and keeps the one that codes `values` (table
// included) in fewer bits; the table's first byte records the choice. See docs/format.md.
FloatHuffman TrainBest(const std::vector<float>& values) {
  FloatHuffman best;
  size_t best_bits = SIZE_MAX;
  for (FloatReading reading : {FloatReading::kBytes, FloatReading::kWholeValues}) {
    FloatHuffman code = FloatHuffman::Train(values, reading);
    ByteWriter table;
    code.WriteTable(table);
    BitWriter bits;
    code.Encode(values.data(), values.size(), bits);
    size_t total = table.size() * 8 + bits.bit_count();
    if (total < best_bits) best = code, best_bits = total;
  }
  return best;
}

std::vector<uint8_t> EncodeFloatPayload(const std::vector<NodeTransform>& t, const RtTables& tables) {
  std::vector<float> rot, trans;
  Split(t, &rot, &trans);
  BitWriter bits;
  tables.rotation.Encode(rot.data(), rot.size(), bits);
  tables.translation.Encode(trans.data(), trans.size(), bits);
  return bits.Finish();
}

Expected<std::vector<NodeTransform>> DecodeFloatPayload(const std::vector<uint8_t>& payload, size_t n,
                                                        const RtTables& tables) {
  std::vector<float> rot(3 * n), trans(3 * n);
  BitReader bits(payload);
  EDMC_RETURN_IF_ERROR(tables.rotation.Decode(bits, rot.size(), rot.data()).WithContext("rotations"));
  EDMC_RETURN_IF_ERROR(tables.translation.Decode(bits, trans.size(), trans.data()).WithContext("translations"));
  if (bits.bits_left() >= 8) return CorruptStream("P-frame has " + std::to_string(bits.bits_left()) + " unused bits");
  std::vector<NodeTransform> t(n);
  for (size_t j = 0; j < n; ++j)
    for (int k = 0; k < 3; ++k) {
      t[j].rotation[k] = rot[3 * j + k];
      t[j].translation[k] = trans[3 * j + k];
    }
  return t;
}

// ---- quantised mode: integer steps, temporal prediction, adaptive range coder (method.md 7) ----

constexpr int32_t kMaxSteps = 1 << 20;  // keeps k * step exact enough to recover k by rounding

int32_t ToSteps(float v, float step) {
  double k = std::nearbyint(double(v) / double(step));
  if (std::isnan(k)) return 0;  // the solver never emits NaN, but never let one reach a cast
  return int32_t(std::fmax(-kMaxSteps, std::fmin(kMaxSteps, k)));
}
float FromSteps(int32_t k, float step) { return float(k) * step; }

std::vector<uint8_t> EncodeQuantizedPayload(const std::vector<NodeTransform>& t, const std::vector<NodeTransform>* previous,
                                            const RtParams& h) {
  RangeEncoder enc;
  AdaptiveIntCoder rot, trans;  // one context per kind, fresh in every frame
  for (size_t j = 0; j < t.size(); ++j)
    for (int k = 0; k < 3; ++k) {
      int32_t pr = previous ? ToSteps((*previous)[j].rotation[k], h.rotation_step) : 0;
      int32_t pt = previous ? ToSteps((*previous)[j].translation[k], h.translation_step) : 0;
      rot.Encode(enc, ToSteps(t[j].rotation[k], h.rotation_step) - pr);
      trans.Encode(enc, ToSteps(t[j].translation[k], h.translation_step) - pt);
    }
  return enc.Finish();
}

Expected<std::vector<NodeTransform>> DecodeQuantizedPayload(const std::vector<uint8_t>& payload, size_t n,
                                                            const std::vector<NodeTransform>* previous,
                                                            const RtParams& h) {
  RangeDecoder dec(payload);
  AdaptiveIntCoder rot, trans;
  std::vector<NodeTransform> t(n);
  for (size_t j = 0; j < n; ++j)
    for (int k = 0; k < 3; ++k) {
      int32_t pr = previous ? ToSteps((*previous)[j].rotation[k], h.rotation_step) : 0;
      int32_t pt = previous ? ToSteps((*previous)[j].translation[k], h.translation_step) : 0;
      EDMC_ASSIGN_OR_RETURN(int32_t dr, rot.Decode(dec));
      EDMC_ASSIGN_OR_RETURN(int32_t dt, trans.Decode(dec));
      int64_t kr = int64_t(pr) + dr, kt = int64_t(pt) + dt;
      if (std::abs(kr) > kMaxSteps || std::abs(kt) > kMaxSteps)
        return CorruptStream("P-frame node " + std::to_string(j) + " value out of range");
      t[j].rotation[k] = FromSteps(int32_t(kr), h.rotation_step);
      t[j].translation[k] = FromSteps(int32_t(kt), h.translation_step);
    }
  return t;
}

}  // namespace

std::vector<NodeTransform> QuantizeTransforms(const std::vector<NodeTransform>& t, const RtParams& h) {
  if (h.rt_coding != RtCoding::kQuantizedAdaptive) return t;
  std::vector<NodeTransform> q = t;
  for (NodeTransform& n : q)
    for (int k = 0; k < 3; ++k) {
      n.rotation[k] = FromSteps(ToSteps(n.rotation[k], h.rotation_step), h.rotation_step);
      n.translation[k] = FromSteps(ToSteps(n.translation[k], h.translation_step), h.translation_step);
    }
  return q;
}

RtTablesPtr TrainRtTables(const std::vector<const std::vector<NodeTransform>*>& pframes, const RtParams& h,
                          std::vector<uint8_t>* payload) {
  payload->clear();
  RtTablesPtr tables(new RtTables);
  if (h.rt_coding != RtCoding::kHuffmanFloat || pframes.empty()) return tables;
  std::vector<float> rot, trans;
  for (const std::vector<NodeTransform>* t : pframes) Split(*t, &rot, &trans);
  tables->rotation = TrainBest(rot);
  tables->translation = TrainBest(trans);
  ByteWriter w;
  tables->rotation.WriteTable(w);
  tables->translation.WriteTable(w);
  *payload = w.take();
  return tables;
}

Expected<RtTablesPtr> ReadRtTables(const std::vector<uint8_t>& payload, const RtParams& h) {
  RtTablesPtr tables(new RtTables);
  if (h.rt_coding != RtCoding::kHuffmanFloat || payload.empty()) return tables;
  ByteReader r(payload);
  Expected<FloatHuffman> rot = FloatHuffman::ReadTable(r);
  if (!rot.ok()) return rot.status().WithContext("rotation table");
  Expected<FloatHuffman> trans = FloatHuffman::ReadTable(r);
  if (!trans.ok()) return trans.status().WithContext("translation table");
  if (!r.at_end()) return CorruptStream("entropy tables: unexpected trailing bytes");
  tables->rotation = std::move(rot).value();
  tables->translation = std::move(trans).value();
  return tables;
}

std::vector<uint8_t> EncodeRt(const std::vector<NodeTransform>& t, const std::vector<NodeTransform>* previous,
                              const RtTables* tables, const RtParams& h) {
  if (previous && previous->size() != t.size()) previous = nullptr;  // as DecodeRt does
  if (h.rt_coding == RtCoding::kQuantizedAdaptive) return EncodeQuantizedPayload(t, previous, h);
  return EncodeFloatPayload(t, *tables);
}

Expected<std::vector<NodeTransform>> DecodeRt(const std::vector<uint8_t>& payload, size_t node_count,
                                              const std::vector<NodeTransform>* previous, const RtTables* tables,
                                              const RtParams& h) {
  if (previous && previous->size() != node_count) previous = nullptr;  // node set changed: no prediction
  if (h.rt_coding != RtCoding::kQuantizedAdaptive && !tables)  // found by fuzz_stream (tests/fuzz)
    return CorruptStream("Huffman-coded P-frame without entropy tables");
  Expected<std::vector<NodeTransform>> t = h.rt_coding == RtCoding::kQuantizedAdaptive
                                               ? DecodeQuantizedPayload(payload, node_count, previous, h)
                                               : DecodeFloatPayload(payload, node_count, *tables);
  if (!t.ok()) return t.status();
  for (const NodeTransform& n : *t)
    if (!n.rotation.allFinite() || !n.translation.allFinite()) return CorruptStream("P-frame holds a non-finite R/T value");
  return t;
}

uint64_t RtPayloadBytes(const std::vector<NodeTransform>& t, const std::vector<NodeTransform>* previous,
                        const RtParams& rt) {
  if (rt.rt_coding == format::RtCoding::kQuantizedAdaptive) return EncodeRt(t, previous, nullptr, rt).size();
  return t.size() * 6 * 27 / 8;
}

}  // namespace edmc
