// Entropy coding of P-frame rotations and translations (method.md 6 and 7).
//  kHuffmanFloat (paper mode): float32 values, no quantisation, two static Huffman codes (one for
//    rotations, one for translations) trained in a first pass over the whole sequence and sent
//    once in the TABL chunk.
//  kQuantizedAdaptive (beyond the paper): values quantised with the header's steps, predicted
//    from the same node's value in the previous P-frame of the GoF (node motion is smooth), the
//    residuals coded by an adaptive range coder that starts afresh in every frame.
// Encoder and decoder of each mode sit side by side in rt_coding.cpp.
#pragma once

#include <memory>
#include <vector>

#include "codec/core/format.h"
#include "codec/core/status.h"
#include "codec/geometry/node_transform.h"

namespace edmc {

// What the R/T coder needs from the sequence header (SequenceHeader::rt() in codec/stream).
struct RtParams {
  format::RtCoding rt_coding = format::RtCoding::kHuffmanFloat;
  float rotation_step = 0;     // kQuantizedAdaptive: radians
  float translation_step = 0;  // kQuantizedAdaptive: scene units
};

// The values the decoder will see. The encoder reconstructs with these (closed loop).
std::vector<NodeTransform> QuantizeTransforms(const std::vector<NodeTransform>& t, const RtParams& h);

class RtTables;  // trained codes (paper mode); opaque
struct RtTablesDeleter { void operator()(RtTables*) const; };
using RtTablesPtr = std::unique_ptr<RtTables, RtTablesDeleter>;

// First pass: trains the tables on every P-frame of the sequence; `payload` gets the TABL bytes
// (empty when the mode needs no tables).
RtTablesPtr TrainRtTables(const std::vector<const std::vector<NodeTransform>*>& pframes,
                          const RtParams& h, std::vector<uint8_t>* payload);
Expected<RtTablesPtr> ReadRtTables(const std::vector<uint8_t>& payload, const RtParams& h);

// `previous`: the same node set's transforms in the previous P-frame of the GoF, or null at the
// first P-frame (prediction then starts from zero motion).
std::vector<uint8_t> EncodeRt(const std::vector<NodeTransform>& t, const std::vector<NodeTransform>* previous,
                              const RtTables* tables, const RtParams& h);
// Bytes a P-frame's R/T payload will take: exact in the adaptive mode (coded now), estimated for
// the paper's Huffman mode (its tables come at the end of the segment; 27 bits a value measured).
uint64_t RtPayloadBytes(const std::vector<NodeTransform>& t, const std::vector<NodeTransform>* previous,
                        const RtParams& rt);
Expected<std::vector<NodeTransform>> DecodeRt(const std::vector<uint8_t>& payload, size_t node_count,
                                              const std::vector<NodeTransform>* previous,
                                              const RtTables* tables, const RtParams& h);

}  // namespace edmc
