#include "codec/refine/refine.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/core/parallel.h"
#include "codec/entropy/range_coder.h"

namespace edmc {

namespace {

constexpr size_t kGrain = 2048;

Vec3 MidpointNormal(const std::vector<Vec3>& normals, uint32_t a, uint32_t b) {
  const Vec3 n = normals[a] + normals[b];
  const float len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

Vec3 Midpoint(const Mesh& frame, const ResidualTopology& topo, uint32_t a, uint32_t b) {
  return 0.5f * (frame.positions[topo.order[a]] + frame.positions[topo.order[b]]);
}

// The adaptive models of one frame's refinement (started afresh in every frame).
struct Models {
  AdaptiveBit significant[3][3];  // [|residual| at the ends: 0, 1, 2+][ends with a split edge: 0, 1, 2]
  AdaptiveBit negative[3];        // [ends with a split edge]
  AdaptiveIntCoder magnitude[2];  // |q| - 1, by whether the ends' residuals are zero
};

struct Context {
  int residual = 0, split = 0;
};

Context ContextOf(size_t c, const EdgeCandidates& e, const std::vector<int32_t>& residual,
                  const std::vector<uint8_t>& split_at) {
  Context x;
  if (!residual.empty()) {
    const int64_t s = std::llabs(int64_t(residual[e.earlier[c]])) + std::llabs(int64_t(residual[e.later[c]]));
    x.residual = int(std::min<int64_t>(s, 2));
  }
  x.split = split_at[e.earlier[c]] + split_at[e.later[c]];
  return x;
}

// The vertex that splits welded edge (slot a, slot b), or UINT32_MAX.
uint32_t SplitVertex(const ResidualTopology& topo, const std::vector<uint32_t>& edge_vertex, uint32_t a, uint32_t b) {
  if (a == b) return UINT32_MAX;
  const uint32_t later = std::max(a, b), earlier = std::min(a, b);
  const uint32_t* first = topo.earlier.data() + topo.earlier_start[later];
  const uint32_t* last = topo.earlier.data() + topo.earlier_start[later + 1];
  const uint32_t* it = std::lower_bound(first, last, earlier);
  return it != last && *it == earlier ? edge_vertex[size_t(it - topo.earlier.data())] : UINT32_MAX;
}

// Face (v0, v1, v2) with split vertices m[k] on edge (v_k, v_k+1) (UINT32_MAX = not split), as
// its children in a fixed order that keeps the orientation.
void SplitFace(const Face& f, const uint32_t m[3], std::vector<Face>& out) {
  const int split = (m[0] != UINT32_MAX) + (m[1] != UINT32_MAX) + (m[2] != UINT32_MAX);
  if (split == 0) {
    out.push_back(f);
    return;
  }
  if (split == 3) {
    out.push_back({f[0], m[0], m[2]});
    out.push_back({m[0], f[1], m[1]});
    out.push_back({m[2], m[1], f[2]});
    out.push_back({m[0], m[1], m[2]});
    return;
  }
  if (split == 1) {  // edge k = (a, b) split at s, c opposite
    const int k = m[0] != UINT32_MAX ? 0 : m[1] != UINT32_MAX ? 1 : 2;
    const uint32_t a = f[size_t(k)], b = f[size_t((k + 1) % 3)], c = f[size_t((k + 2) % 3)];
    out.push_back({a, m[k], c});
    out.push_back({m[k], b, c});
    return;
  }
  // Two: edges k = (a, b) and k+1 = (b, c) split, (c, a) not.
  const int k = m[2] == UINT32_MAX ? 0 : m[0] == UINT32_MAX ? 1 : 2;
  const uint32_t a = f[size_t(k)], b = f[size_t((k + 1) % 3)], c = f[size_t((k + 2) % 3)];
  const uint32_t ab = m[k], bc = m[(k + 1) % 3];
  out.push_back({ab, b, bc});
  out.push_back({a, ab, bc});
  out.push_back({a, bc, c});
}

}  // namespace

size_t Refinement::splits() const {
  return size_t(std::count_if(q.begin(), q.end(), [](int32_t v) { return v != 0; }));
}

EdgeCandidates ListEdgeCandidates(const Mesh& frame, const ResidualTopology& topo, float min_length) {
  EdgeCandidates e;
  const float min2 = min_length * min_length;
  for (uint32_t i = 0; i < topo.order.size(); ++i)
    for (uint32_t k = topo.earlier_start[i]; k < topo.earlier_start[i + 1]; ++k) {
      const uint32_t j = topo.earlier[k];
      if ((frame.positions[topo.order[i]] - frame.positions[topo.order[j]]).squaredNorm() < min2) continue;
      e.edge.push_back(k);
      e.earlier.push_back(j);
      e.later.push_back(i);
    }
  return e;
}

std::vector<int32_t> ComputeRefinement(const Mesh& frame, const std::vector<Vec3>& normals, const ResidualTopology& topo,
                                       const EdgeCandidates& e, const SurfaceIndex& source,
                                       const ResidualOptions& o, size_t max_splits, float min_split) {
  const size_t n = e.edge.size();
  std::vector<int32_t> q(n, 0);
  std::vector<double> magnitude(n, 0);
  const double inv_step = 1.0 / double(o.step);
  ForEachChunk(n, kGrain, [&](size_t, size_t begin, size_t end) {
    for (size_t c = begin; c < end; ++c) {
      const Vec3 normal = MidpointNormal(normals, e.earlier[c], e.later[c]);
      if (normal.squaredNorm() == 0) continue;
      const std::optional<double> r = DistanceAlongNormal(Midpoint(frame, topo, e.earlier[c], e.later[c]), normal, source, o);
      if (!r || std::fabs(*r) < double(min_split)) continue;
      q[c] = QuantiseResidual(*r, inv_step, o.rounding);
      if (q[c] == 0) q[c] = *r > 0 ? 1 : -1;  // past the split threshold: split, at one step at least
      magnitude[c] = std::fabs(*r);
    }
  });
  std::vector<uint32_t> split;
  for (uint32_t c = 0; c < n; ++c)
    if (q[c] != 0) split.push_back(c);
  if (split.size() > max_splits) {  // keep the largest displacements (stable: earlier wins ties)
    std::stable_sort(split.begin(), split.end(), [&](uint32_t a, uint32_t b) { return magnitude[a] > magnitude[b]; });
    for (size_t k = max_splits; k < split.size(); ++k) q[split[k]] = 0;
  }
  return q;
}

std::vector<uint8_t> EncodeRefinement(const Refinement& r, const EdgeCandidates& e, const std::vector<int32_t>& residual,
                                      size_t slots) {
  ByteWriter w;
  w.F32(r.step);
  w.F32(r.min_length);
  w.VarU(r.q.size());
  w.VarU(r.splits());
  RangeEncoder enc;
  Models m;
  std::vector<uint8_t> split_at(slots, 0);
  for (size_t c = 0; c < r.q.size(); ++c) {
    const Context x = ContextOf(c, e, residual, split_at);
    const int32_t v = r.q[c];
    enc.EncodeBit(m.significant[x.residual][x.split], v != 0);
    if (v == 0) continue;
    enc.EncodeBit(m.negative[x.split], v < 0);
    m.magnitude[x.residual > 0].Encode(enc, std::abs(v) - 1);
    split_at[e.earlier[c]] = split_at[e.later[c]] = 1;
  }
  const std::vector<uint8_t> coded = enc.Finish();
  w.Bytes(coded.data(), coded.size());
  return w.take();
}

namespace {

Expected<RefinementHeader> ReadHeader(ByteReader& r) {
  RefinementHeader h;
  EDMC_ASSIGN_OR_RETURN(h.step, r.F32("refinement step"));
  EDMC_ASSIGN_OR_RETURN(h.min_length, r.F32("refinement edge length"));
  EDMC_ASSIGN_OR_RETURN(h.candidates, r.VarU("refinement candidate count"));
  EDMC_ASSIGN_OR_RETURN(h.splits, r.VarU("refinement split count"));
  if (!(std::isfinite(h.step) && h.step > 0 && h.step < 1e30f))
    return CorruptStream("refinement: step " + std::to_string(h.step) + " is not a positive finite number");
  if (!(std::isfinite(h.min_length) && h.min_length >= 0 && h.min_length < 1e30f))
    return CorruptStream("refinement: edge length " + std::to_string(h.min_length) + " is not a finite number >= 0");
  if (h.splits == 0 || h.splits > h.candidates)
    return CorruptStream("refinement: " + std::to_string(h.splits) + " split edges of " + std::to_string(h.candidates));
  return h;
}

}  // namespace

Expected<RefinementHeader> ReadRefinementHeader(const std::vector<uint8_t>& payload) {
  ByteReader r(payload);
  return ReadHeader(r);
}

Expected<Refinement> DecodeRefinement(const std::vector<uint8_t>& payload, const EdgeCandidates& e,
                                      const std::vector<int32_t>& residual, size_t slots) {
  ByteReader r(payload);
  EDMC_ASSIGN_OR_RETURN(const RefinementHeader h, ReadHeader(r));
  if (h.candidates != e.edge.size())
    return CorruptStream("refinement: " + std::to_string(h.candidates) + " values for " + std::to_string(e.edge.size()) +
                         " candidate edges");
  if (!residual.empty() && residual.size() != slots) return InternalError("refinement: residuals of another size");
  Refinement out;
  out.step = h.step;
  out.min_length = h.min_length;
  RangeDecoder dec(r.cursor(), r.remaining());
  Models m;
  std::vector<uint8_t> split_at(slots, 0);
  out.q.assign(h.candidates, 0);
  uint64_t splits = 0;
  for (size_t c = 0; c < out.q.size(); ++c) {
    const Context x = ContextOf(c, e, residual, split_at);
    EDMC_ASSIGN_OR_RETURN(const int significant, dec.DecodeBit(m.significant[x.residual][x.split]));
    if (!significant) continue;
    EDMC_ASSIGN_OR_RETURN(const int negative, dec.DecodeBit(m.negative[x.split]));
    EDMC_ASSIGN_OR_RETURN(const int32_t magnitude, m.magnitude[x.residual > 0].Decode(dec));
    if (magnitude < 0 || magnitude >= kMaxResidualSteps)
      return CorruptStream("refinement: value " + std::to_string(c) + " is out of range");
    out.q[c] = negative ? -(magnitude + 1) : magnitude + 1;
    split_at[e.earlier[c]] = split_at[e.later[c]] = 1;
    ++splits;
  }
  if (!dec.at_end())
    return CorruptStream("refinement: " + std::to_string(r.remaining() - dec.bytes_consumed()) + " unused bytes");
  if (splits != h.splits)
    return CorruptStream("refinement: " + std::to_string(splits) + " split edges, the header says " + std::to_string(h.splits));
  return out;
}

void ApplyRefinement(Mesh* frame, Binding* binding, const std::vector<Vec3>& normals, const ResidualTopology& topo,
                     const EdgeCandidates& e, const Refinement& r, std::vector<uint8_t>* face_tags, uint8_t tag) {
  std::vector<uint32_t> edge_vertex(topo.earlier.size(), UINT32_MAX);
  const size_t base = frame->vertex_count();
  for (size_t c = 0; c < r.q.size(); ++c) {
    if (r.q[c] == 0) continue;
    const uint32_t a = e.earlier[c], b = e.later[c];
    const Vec3 p = Midpoint(*frame, topo, a, b) + (float(r.q[c]) * r.step) * MidpointNormal(normals, a, b);
    edge_vertex[e.edge[c]] = uint32_t(frame->positions.size());
    frame->positions.push_back(p);
    AppendMergedBinding(binding, topo.order[a], topo.order[b]);
  }
  if (frame->vertex_count() == base) return;
  std::vector<Face> faces;
  faces.reserve(frame->faces.size() + 3 * (frame->vertex_count() - base));
  std::vector<uint8_t> tags;
  const bool tagged = face_tags != nullptr;
  if (tagged) face_tags->resize(frame->faces.size(), 0);  // empty meant "all 0"
  for (size_t i = 0; i < frame->faces.size(); ++i) {
    const Face& f = frame->faces[i];
    uint32_t m[3];
    for (int k = 0; k < 3; ++k)
      m[k] = SplitVertex(topo, edge_vertex, topo.slot[f[size_t(k)]], topo.slot[f[size_t((k + 1) % 3)]]);
    const size_t before = faces.size();
    SplitFace(f, m, faces);
    if (tagged) tags.resize(faces.size(), faces.size() - before > 1 ? tag : (*face_tags)[i]);
  }
  frame->faces = std::move(faces);
  if (tagged) *face_tags = std::move(tags);
}

}  // namespace edmc
