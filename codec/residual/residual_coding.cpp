#include "codec/residual/residual_coding.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/entropy/range_coder.h"

namespace edmc {

namespace {

// The adaptive models of one frame, started afresh in every frame (frames decode independently
// of each other's models; only the previous frame's values are context).
struct Models {
  AdaptiveBit significant[3][3];  // [non-zero coded neighbours: 0, 1, 2+][previous |q|: 0, 1, 2+]
  AdaptiveBit negative[3][3];     // [previous sign: none, +, -][neighbour sign sum: <0, 0, >0]
  AdaptiveIntCoder magnitude[3];  // |q| - 1, by the largest neighbour |q|: <= 1, 2, 3+
};

struct Context {
  int nonzero = 0, previous = 0, previous_sign = 0, neighbour_sign = 1, largest = 0;
};

Context ContextOf(size_t i, const std::vector<int32_t>& q, const std::vector<int32_t>* previous,
                  const ResidualTopology& topo) {
  Context c;
  int nonzero = 0, sign_sum = 0;
  int32_t largest = 0;
  for (uint32_t k = topo.earlier_start[i]; k < topo.earlier_start[i + 1]; ++k) {
    const int32_t v = q[topo.earlier[k]];
    nonzero += v != 0;
    sign_sum += (v > 0) - (v < 0);
    largest = std::max(largest, int32_t(std::min<int64_t>(std::llabs(int64_t(v)), kMaxResidualSteps)));
  }
  c.nonzero = std::min(nonzero, 2);
  c.neighbour_sign = sign_sum < 0 ? 0 : sign_sum == 0 ? 1 : 2;
  c.largest = largest <= 1 ? 0 : largest == 2 ? 1 : 2;
  // A reconstruction that gained vertices since (method.md 7) has new slots after the old ones.
  const int32_t p = previous && i < previous->size() ? (*previous)[i] : 0;
  c.previous = std::min<int32_t>(std::abs(p), 2);
  c.previous_sign = p == 0 ? 0 : p > 0 ? 1 : 2;
  return c;
}

}  // namespace

std::vector<uint8_t> EncodeResidualPayload(const ResidualFrame& r, const std::vector<int32_t>* previous,
                                           const ResidualTopology& topo) {
  ByteWriter w;
  w.F32(r.step);
  w.VarU(r.q.size());
  RangeEncoder enc;
  Models m;
  for (size_t i = 0; i < r.q.size(); ++i) {
    const Context c = ContextOf(i, r.q, previous, topo);
    const int32_t v = r.q[i];
    enc.EncodeBit(m.significant[c.nonzero][c.previous], v != 0);
    if (v == 0) continue;
    enc.EncodeBit(m.negative[c.previous_sign][c.neighbour_sign], v < 0);
    m.magnitude[c.largest].Encode(enc, std::abs(v) - 1);
  }
  const std::vector<uint8_t> coded = enc.Finish();
  w.Bytes(coded.data(), coded.size());
  return w.take();
}

Expected<ResidualFrame> DecodeResidualPayload(const std::vector<uint8_t>& payload, const std::vector<int32_t>* previous,
                                              const ResidualTopology& topo) {
  ByteReader r(payload);
  ResidualFrame out;
  EDMC_ASSIGN_OR_RETURN(out.step, r.F32("residual step"));
  EDMC_ASSIGN_OR_RETURN(const uint64_t count, r.VarU("residual count"));
  if (!(std::isfinite(out.step) && out.step > 0 && out.step < 1e30f))
    return CorruptStream("residuals: step " + std::to_string(out.step) + " is not a positive finite number");
  if (count != topo.order.size())
    return CorruptStream("residuals: " + std::to_string(count) + " values for a GoF of " +
                         std::to_string(topo.order.size()) + " vertices");
  if (previous && previous->size() > count) return InternalError("residuals: previous frame has more values");
  RangeDecoder dec(r.cursor(), r.remaining());
  Models m;
  out.q.assign(count, 0);
  for (size_t i = 0; i < count; ++i) {
    const Context c = ContextOf(i, out.q, previous, topo);
    EDMC_ASSIGN_OR_RETURN(const int significant, dec.DecodeBit(m.significant[c.nonzero][c.previous]));
    if (!significant) continue;
    EDMC_ASSIGN_OR_RETURN(const int negative, dec.DecodeBit(m.negative[c.previous_sign][c.neighbour_sign]));
    EDMC_ASSIGN_OR_RETURN(const int32_t magnitude, m.magnitude[c.largest].Decode(dec));
    if (magnitude < 0 || magnitude >= kMaxResidualSteps)
      return CorruptStream("residuals: value " + std::to_string(i) + " is out of range");
    out.q[i] = negative ? -(magnitude + 1) : magnitude + 1;
  }
  if (!dec.at_end())
    return CorruptStream("residuals: " + std::to_string(r.remaining() - dec.bytes_consumed()) + " unused bytes");
  return out;
}

}  // namespace edmc
