#include "app/studio/ab_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/studio/model.h"
#include "app/studio/model_queries.h"
#include "codec/core/parallel.h"
#include "codec/geometry/point_index.h"

namespace edmc::studio {

std::vector<uint32_t> NearestVertices(const Mesh& from, const Mesh& to) {
  std::vector<uint32_t> out(from.vertex_count(), UINT32_MAX);
  if (to.empty()) return out;
  const PointIndex index(to.positions);
  ForEachChunk(out.size(), 2048, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) out[v] = index.Nearest(from.positions[v]);
  });
  return out;
}

std::vector<float> CarryOnto(const Mesh& a, const Mesh& b, const std::vector<uint32_t>& b_to_a, const std::vector<float>& b_values) {
  std::vector<double> sum(a.vertex_count(), 0);
  std::vector<int> count(a.vertex_count(), 0);
  for (size_t u = 0; u < b_to_a.size() && u < b_values.size(); ++u)
    if (b_to_a[u] < sum.size() && std::isfinite(b_values[u])) sum[b_to_a[u]] += double(b_values[u]) * b_values[u], ++count[b_to_a[u]];
  std::vector<float> out(a.vertex_count(), std::numeric_limits<float>::quiet_NaN());
  std::vector<uint32_t> none;  // A vertices no B vertex chose
  for (size_t v = 0; v < out.size(); ++v) {
    if (count[v]) out[v] = float(std::sqrt(sum[v] / count[v]));
    else none.push_back(uint32_t(v));
  }
  if (!none.empty() && !b.empty() && b_values.size() == b.vertex_count()) {
    const PointIndex index(b.positions);
    for (uint32_t v : none)
      if (const uint32_t n = index.Nearest(a.positions[v]); n < b_values.size()) out[v] = b_values[n];
  }
  return out;
}

std::vector<float> SmoothOverRings(const Mesh& mesh, std::vector<float> values, int rings) {
  if (values.size() != mesh.vertex_count() || rings <= 0) return values;
  // Each vertex's one-ring, once: the edges of the faces (a vertex counts each neighbour once
  // per face it shares, which weighs the neighbours along more faces a little more).
  std::vector<std::vector<uint32_t>> ring(values.size());
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < ring.size() && f[(k + 1) % 3] < ring.size()) ring[f[k]].push_back(f[(k + 1) % 3]), ring[f[(k + 1) % 3]].push_back(f[k]);
  std::vector<float> next(values.size());
  for (int it = 0; it < rings; ++it) {
    for (size_t v = 0; v < values.size(); ++v) {
      double sum = std::isfinite(values[v]) ? values[v] : 0;
      int n = std::isfinite(values[v]) ? 1 : 0;
      for (uint32_t u : ring[v])
        if (std::isfinite(values[u])) sum += values[u], ++n;
      next[v] = n ? float(sum / n) : values[v];
    }
    values.swap(next);
  }
  return values;
}

float DiffRange(const std::vector<float>& diff) {
  std::vector<float> mag;
  mag.reserve(diff.size());
  for (float d : diff)
    if (std::isfinite(d)) mag.push_back(std::abs(d));
  return float(NiceNearest(RobustMax(mag)));
}

namespace {

// A's error minus B's in frame t, smoothed, on A's M'_t and (with the source) on the source;
// false when either frame has no errors.
bool FrameDiff(const CodingResult& a, const CodingResult& b, int t, const Mesh* source, AbFrame* ab) {
  if (t < 0 || t >= a.frame_count() || t >= b.frame_count()) return false;
  const EncodedFrame& fa = a.frames[size_t(t)];
  const EncodedFrame& fb = b.frames[size_t(t)];
  if (fa.vertex_error.size() != fa.mesh.vertex_count() || fb.vertex_error.size() != fb.mesh.vertex_count()) return false;
  ab->b_to_a = NearestVertices(fb.mesh, fa.mesh);
  ab->b_on_a = CarryOnto(fa.mesh, fb.mesh, ab->b_to_a, fb.vertex_error);
  std::vector<float> diff(ab->b_on_a.size());
  for (size_t v = 0; v < diff.size(); ++v) diff[v] = fa.vertex_error[v] - ab->b_on_a[v];
  ab->diff_decoded = SmoothOverRings(fa.mesh, std::move(diff), kDiffRings);
  ab->diff_source.clear();
  const size_t u = size_t(t);
  // On the source both runs are measured at the same vertices: source_to_decoded, exact.
  if (source && u < a.source_error.size() && u < b.source_error.size() &&
      a.source_error[u].size() == b.source_error[u].size() && a.source_error[u].size() == source->vertex_count()) {
    std::vector<float> d(a.source_error[u].size());
    for (size_t v = 0; v < d.size(); ++v) d[v] = a.source_error[u][v] - b.source_error[u][v];
    ab->diff_source = SmoothOverRings(*source, std::move(d), kDiffRings);
  }
  return true;
}

bool IsP(const CodingResult& r, int t) {
  return t >= 0 && t < r.frame_count() && r.frames[size_t(t)].info.type != format::FrameType::kIntra;
}

}  // namespace

int PairWorstPFrame(const CodingResult& a, const CodingResult& b) {
  const int n = std::min(a.frame_count(), b.frame_count());
  int best = -1, best_rank = -1;
  double top = -1;
  for (int t = 0; t < n; ++t) {
    const int rank = int(IsP(a, t)) + int(IsP(b, t));  // P in both first, then P in either
    if (rank == 0) continue;
    const double e = std::max(FrameErrorOf(a, t), FrameErrorOf(b, t));
    if (rank > best_rank || (rank == best_rank && e > top)) best = t, best_rank = rank, top = e;
  }
  return best;
}

void UpdateAbFrame(const CodingResult* a, const CodingResult* b, int t, uint64_t generation,
                   const std::vector<Mesh>* sources, AbFrame* ab) {
  if (ab->generation == generation && ab->a == a && ab->b == b && (ab->frame == t || (ab->frame < 0 && ab->tried == t))) return;
  const bool same_pair = ab->generation == generation && ab->a == a && ab->b == b;
  float pair_decoded = same_pair ? ab->pair_range_decoded : 0, pair_source = same_pair ? ab->pair_range_source : 0;
  *ab = AbFrame{};
  ab->generation = generation, ab->a = a, ab->b = b, ab->tried = t;
  if (!a || !b) return;
  auto source_of = [sources](int f) {
    return sources && f >= 0 && size_t(f) < sources->size() ? &(*sources)[size_t(f)] : nullptr;
  };
  if (!same_pair) {
    // The pair's range, once: the largest of the per-frame ranges over the pair's worst frames
    // (its worst P-frame and each run's own worst P-frame), so the colours do not fade while
    // the drift grows, and the same colour means the same difference in every frame.
    std::vector<int> worst = {PairWorstPFrame(*a, *b), PairWorstPFrame(*a, *a), PairWorstPFrame(*b, *b)};
    std::sort(worst.begin(), worst.end());
    worst.erase(std::unique(worst.begin(), worst.end()), worst.end());
    for (int w : worst)
      if (FrameDiff(*a, *b, w, source_of(w), ab)) {
        pair_decoded = std::max(pair_decoded, DiffRange(ab->diff_decoded));
        pair_source = std::max(pair_source, DiffRange(ab->diff_source));
      }
  }
  ab->pair_range_decoded = pair_decoded, ab->pair_range_source = pair_source;
  if (!FrameDiff(*a, *b, t, source_of(t), ab)) {
    ab->b_to_a.clear(), ab->b_on_a.clear(), ab->diff_decoded.clear(), ab->diff_source.clear();
    return;
  }
  ab->frame = t;
  ab->range_fixed = pair_decoded > 0;
  ab->range_decoded = pair_decoded > 0 ? pair_decoded : DiffRange(ab->diff_decoded);
  if (!ab->diff_source.empty()) ab->range_source = pair_source > 0 ? pair_source : DiffRange(ab->diff_source);
}

char Versus::winner() const {
  if (!(rms_a >= 0) || !(rms_b >= 0) || std::max(rms_a, rms_b) <= 0 || !vertices_a || !vertices_b) return '=';
  if (rms_a < 0.95f * rms_b) return 'A';
  if (rms_b < 0.95f * rms_a) return 'B';
  return '=';
}

float Versus::margin() const {
  const float hi = std::max(rms_a, rms_b);
  return hi > 0 ? (hi - std::min(rms_a, rms_b)) / hi : 0;
}

namespace {

// RMS of the finite values of each group.
void GroupRms(const std::vector<int>& group, const std::vector<float>& error, int count, std::vector<float>* rms,
              std::vector<size_t>* n) {
  std::vector<double> sq(size_t(count), 0);
  n->assign(size_t(count), 0);
  for (size_t v = 0; v < group.size() && v < error.size(); ++v)
    if (group[v] >= 0 && group[v] < count && std::isfinite(error[v])) sq[size_t(group[v])] += double(error[v]) * error[v], ++(*n)[size_t(group[v])];
  rms->assign(size_t(count), 0);
  for (size_t g = 0; g < sq.size(); ++g) (*rms)[g] = (*n)[g] ? float(std::sqrt(sq[g] / double((*n)[g]))) : 0;
}

}  // namespace

std::vector<Versus> GroupsVersus(const std::vector<int>& a_group, const std::vector<float>& a_error,
                                 const std::vector<int>& b_group, const std::vector<float>& b_error, int count) {
  std::vector<float> ra, rb;
  std::vector<size_t> na, nb;
  GroupRms(a_group, a_error, count, &ra, &na);
  GroupRms(b_group, b_error, count, &rb, &nb);
  std::vector<Versus> out(size_t(std::max(0, count)));
  for (size_t g = 0; g < out.size(); ++g) out[g].vertices_a = na[g], out[g].vertices_b = nb[g], out[g].rms_a = ra[g], out[g].rms_b = rb[g];
  return out;
}

std::vector<Versus> RegionsVersus(const std::vector<int32_t>& a_dominant, int nodes, const std::vector<float>& a_error,
                                  const std::vector<uint32_t>& b_to_a, const std::vector<float>& b_error) {
  const std::vector<int> a_group(a_dominant.begin(), a_dominant.end());
  std::vector<int> b_group(b_to_a.size(), -1);
  for (size_t u = 0; u < b_to_a.size(); ++u)
    if (b_to_a[u] < a_dominant.size()) b_group[u] = a_dominant[b_to_a[u]];
  std::vector<Versus> out = GroupsVersus(a_group, a_error, b_group, b_error, nodes);
  for (size_t j = 0; j < out.size(); ++j) out[j].name = "node " + std::to_string(j), out[j].node = int(j);
  return out;
}

BodyPartRule BodyPartRule::Of(const Mesh& m) {
  BodyPartRule r;
  if (m.empty()) return r;
  const Aabb box = BoundingBox(m);
  r.y0 = box.min.y();
  r.height = box.max.y() - box.min.y();
  std::vector<float> xs, zs;
  for (const Vec3& p : m.positions)
    if (p.y() >= r.y0 + 0.55f * r.height && p.y() <= r.y0 + 0.75f * r.height) xs.push_back(p.x()), zs.push_back(p.z());
  auto median = [](std::vector<float>& v, float fallback) {
    if (v.empty()) return fallback;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  r.axis_x = median(xs, box.center().x());
  r.axis_z = median(zs, box.center().z());
  return r;
}

int BodyPartRule::PartOf(const Vec3& p) const {
  if (p.y() < y0 + 0.47f * height) return 2;
  return std::hypot(p.x() - axis_x, p.z() - axis_z) <= 0.11f * height ? 0 : 1;
}

std::vector<int> BodyParts(const BodyPartRule& rule, const Mesh& mesh) {
  std::vector<int> part(mesh.vertex_count());
  for (size_t v = 0; v < part.size(); ++v) part[v] = rule.PartOf(mesh.positions[v]);
  return part;
}

std::vector<Versus> BodyPartsVersus(const BodyPartRule& rule, const Mesh& a_mesh, const std::vector<float>& a_error,
                                    const Mesh& b_mesh, const std::vector<float>& b_error) {
  std::vector<Versus> out = GroupsVersus(BodyParts(rule, a_mesh), a_error, BodyParts(rule, b_mesh), b_error, 3);
  for (int k = 0; k < 3; ++k) out[size_t(k)].name = kBodyPartNames[k];
  return out;
}

}  // namespace edmc::studio
