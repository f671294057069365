// Entropy coding of one P-frame's residuals (the RSDL chunk, docs/format.md), encoder and decoder
// side by side. One adaptive binary range coder stream (codec/entropy/range_coder.h) over the
// representatives in coding order; each value is a significance flag (q != 0), then a sign and
// |q| - 1. Contexts: how many of the vertex's already-coded neighbours are non-zero and how large
// they are, and the same vertex's value in the previous P-frame of the GoF (residuals persist
// where the prediction keeps missing the same way).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/residual/residual.h"

namespace edmc {

struct ResidualFrame {
  float step = 0;             // scene units
  std::vector<int32_t> q;     // one per representative, in coding order
};

// `previous`: the previous P-frame's values in this GoF, or null (then all zero); when the
// reconstruction has gained vertices since, its missing last values count as zero.
std::vector<uint8_t> EncodeResidualPayload(const ResidualFrame& r, const std::vector<int32_t>* previous,
                                           const ResidualTopology& topo);
// kCorruptStream for a payload that does not fit this GoF (value count, step not finite and
// positive, values out of range, trailing or missing bytes). Safe on untrusted input.
Expected<ResidualFrame> DecodeResidualPayload(const std::vector<uint8_t>& payload, const std::vector<int32_t>* previous,
                                              const ResidualTopology& topo);

}  // namespace edmc
