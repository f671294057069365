#include "codec/residual/tangential.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/core/parallel.h"
#include "codec/residual/residual_coding.h"

namespace edmc {

void TangentBasis(const Vec3& n, Vec3* t1, Vec3* t2) {
  if (n.squaredNorm() == 0) {
    *t1 = *t2 = Vec3::Zero();
    return;
  }
  const float ax = std::fabs(n.x()), ay = std::fabs(n.y()), az = std::fabs(n.z());
  const Vec3 axis = ax <= ay && ax <= az ? Vec3::UnitX() : ay <= az ? Vec3::UnitY() : Vec3::UnitZ();
  *t1 = n.cross(axis).normalized();
  *t2 = n.cross(*t1);
}

size_t TangentialFrame::nonzero() const {
  auto count = [](const std::vector<int32_t>& v) { return size_t(std::count_if(v.begin(), v.end(), [](int32_t q) { return q != 0; })); };
  return count(t1) + count(t2);
}

TangentialFrame ComputeTangentialResiduals(const Mesh& corrected, const std::vector<Vec3>& normals,
                                           const TriangleBvh& source, const ResidualTopology& topo,
                                           const ResidualOptions& o) {
  TangentialFrame t{o.step, std::vector<int32_t>(topo.order.size(), 0), std::vector<int32_t>(topo.order.size(), 0)};
  const double inv_step = 1.0 / double(o.step);
  const float bound = o.max_distance > 0 ? o.max_distance : std::numeric_limits<float>::infinity();
  ForEachChunk(topo.order.size(), 2048, [&](size_t, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      Vec3 t1, t2;
      TangentBasis(normals[i], &t1, &t2);
      if (t1.squaredNorm() == 0) continue;
      const Vec3& x = corrected.positions[topo.order[i]];
      const ClosestHit hit = source.Closest(x, bound);
      if (!hit.found()) continue;
      const Vec3 d = hit.point - x;
      t.t1[i] = QuantiseResidual(double(d.dot(t1)), inv_step, o.rounding);
      t.t2[i] = QuantiseResidual(double(d.dot(t2)), inv_step, o.rounding);
    }
  });
  return t;
}

void ApplyTangentialResiduals(Mesh* frame, const std::vector<Vec3>& normals, const TangentialFrame& t,
                              const ResidualTopology& topo) {
  // The offset per representative first, so seam copies move by the very same floats.
  std::vector<Vec3> offset(topo.order.size(), Vec3::Zero());
  for (size_t i = 0; i < offset.size(); ++i) {
    if (t.t1[i] == 0 && t.t2[i] == 0) continue;
    Vec3 t1, t2;
    TangentBasis(normals[i], &t1, &t2);
    offset[i] = (float(t.t1[i]) * t.step) * t1 + (float(t.t2[i]) * t.step) * t2;
  }
  for (size_t v = 0; v < frame->positions.size(); ++v) {
    const uint32_t s = topo.slot[v];
    if (s < offset.size()) frame->positions[v] += offset[s];
  }
}

std::vector<uint8_t> EncodeTangentialPayload(const TangentialFrame& t, const std::vector<int32_t>& normal_q,
                                             const ResidualTopology& topo) {
  const std::vector<uint8_t> first = EncodeResidualPayload({t.step, t.t1}, &normal_q, topo);
  const std::vector<uint8_t> second = EncodeResidualPayload({t.step, t.t2}, &t.t1, topo);
  ByteWriter w;
  w.VarU(first.size());
  w.Bytes(first.data(), first.size());
  w.Bytes(second.data(), second.size());
  return w.take();
}

Expected<TangentialFrame> DecodeTangentialPayload(const std::vector<uint8_t>& payload,
                                                  const std::vector<int32_t>& normal_q, const ResidualTopology& topo) {
  if (normal_q.size() != topo.order.size())
    return CorruptStream("tangential residuals without the frame's normal residuals");
  ByteReader r(payload);
  EDMC_ASSIGN_OR_RETURN(const uint64_t first_size, r.VarU("tangential t1 length"));
  if (first_size > r.remaining())
    return CorruptStream("tangential residuals: t1 part of " + std::to_string(first_size) + " bytes, " +
                         std::to_string(r.remaining()) + " left");
  const std::vector<uint8_t> first(r.cursor(), r.cursor() + first_size);
  const std::vector<uint8_t> second(r.cursor() + first_size, r.cursor() + r.remaining());
  Expected<ResidualFrame> a = DecodeResidualPayload(first, &normal_q, topo);
  if (!a.ok()) return a.status().WithContext("tangential t1");
  Expected<ResidualFrame> b = DecodeResidualPayload(second, &a->q, topo);
  if (!b.ok()) return b.status().WithContext("tangential t2");
  if (a->step != b->step) return CorruptStream("tangential residuals: the two parts have different steps");
  return TangentialFrame{a->step, std::move(a->q), std::move(b->q)};
}

}  // namespace edmc
