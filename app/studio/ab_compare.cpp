#include "app/studio/ab_compare.h"

#include <algorithm>
#include <cmath>

#include "app/studio/model.h"
#include "codec/core/parallel.h"
#include "codec/geometry/bvh.h"

namespace edmc::studio {

std::vector<float> ErrorAtClosestPoints(const Mesh& at, const Mesh& b_mesh, const std::vector<float>& b_error) {
  std::vector<float> out(at.vertex_count(), std::numeric_limits<float>::quiet_NaN());
  if (b_mesh.faces.empty() || b_error.size() != b_mesh.vertex_count()) return out;
  const TriangleBvh bvh(b_mesh);
  ForEachChunk(out.size(), 2048, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      const ClosestHit h = bvh.Closest(at.positions[v]);
      if (!h.found()) continue;
      const Face& f = b_mesh.faces[h.face];
      out[v] = h.barycentric.x() * b_error[f[0]] + h.barycentric.y() * b_error[f[1]] + h.barycentric.z() * b_error[f[2]];
    }
  });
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

void UpdateAbFrame(const CodingResult* a, const CodingResult* b, int t, uint64_t generation, const Mesh* source,
                   AbFrame* ab) {
  if (ab->generation == generation && ab->a == a && ab->b == b && (ab->frame == t || (ab->frame < 0 && ab->tried == t))) return;
  *ab = AbFrame{};
  ab->generation = generation, ab->a = a, ab->b = b, ab->tried = t;
  if (!a || !b || t < 0 || t >= a->frame_count() || t >= b->frame_count()) return;
  const EncodedFrame& fa = a->frames[size_t(t)];
  const EncodedFrame& fb = b->frames[size_t(t)];
  if (fa.vertex_error.size() != fa.mesh.vertex_count() || fb.vertex_error.size() != fb.mesh.vertex_count()) return;
  ab->frame = t;
  ab->b_on_a = ErrorAtClosestPoints(fa.mesh, fb.mesh, fb.vertex_error);
  std::vector<float> diff(ab->b_on_a.size());
  for (size_t v = 0; v < diff.size(); ++v) diff[v] = fa.vertex_error[v] - ab->b_on_a[v];
  ab->diff_decoded = SmoothOverRings(fa.mesh, std::move(diff), kDiffRings);
  ab->range_decoded = DiffRange(ab->diff_decoded);
  const size_t u = size_t(t);
  if (source && u < a->source_error.size() && u < b->source_error.size() &&
      a->source_error[u].size() == b->source_error[u].size() && a->source_error[u].size() == source->vertex_count()) {
    std::vector<float> d(a->source_error[u].size());
    for (size_t v = 0; v < d.size(); ++v) d[v] = a->source_error[u][v] - b->source_error[u][v];
    ab->diff_source = SmoothOverRings(*source, std::move(d), kDiffRings);
    ab->range_source = DiffRange(ab->diff_source);
  }
}

char Versus::winner() const {
  if (!(rms_a >= 0) || !(rms_b >= 0) || std::max(rms_a, rms_b) <= 0) return '=';
  if (rms_a < 0.95f * rms_b) return 'A';
  if (rms_b < 0.95f * rms_a) return 'B';
  return '=';
}

float Versus::margin() const {
  const float hi = std::max(rms_a, rms_b);
  return hi > 0 ? (hi - std::min(rms_a, rms_b)) / hi : 0;
}

namespace {

// RMS of A's and of B's error over a set of A's vertices (NaN values left out).
void AddRms(const std::vector<uint32_t>& vertices, const std::vector<float>& a, const std::vector<float>& b, Versus* out) {
  double sa = 0, sb = 0;
  size_t n = 0;
  for (uint32_t v : vertices)
    if (v < a.size() && v < b.size() && std::isfinite(a[v]) && std::isfinite(b[v])) sa += double(a[v]) * a[v], sb += double(b[v]) * b[v], ++n;
  out->vertices = n;
  out->rms_a = n ? float(std::sqrt(sa / double(n))) : 0;
  out->rms_b = n ? float(std::sqrt(sb / double(n))) : 0;
}

}  // namespace

std::vector<Versus> RegionsVersus(const std::vector<std::vector<uint32_t>>& regions, const std::vector<float>& a_error,
                                  const std::vector<float>& b_on_a) {
  std::vector<Versus> out;
  for (size_t j = 0; j < regions.size(); ++j) {
    Versus v;
    v.name = "node " + std::to_string(j);
    v.node = int(j);
    AddRms(regions[j], a_error, b_on_a, &v);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<uint8_t> BodyParts(const Mesh& mesh) {
  std::vector<uint8_t> part(mesh.vertex_count(), 0);
  if (mesh.empty()) return part;
  const Aabb box = BoundingBox(mesh);
  const float y0 = box.min.y(), h = box.max.y() - box.min.y();
  std::vector<float> xs, zs;
  for (const Vec3& p : mesh.positions)
    if (p.y() >= y0 + 0.55f * h && p.y() <= y0 + 0.75f * h) xs.push_back(p.x()), zs.push_back(p.z());
  auto median = [](std::vector<float>& v) {
    if (v.empty()) return 0.0f;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const float ax = xs.empty() ? box.center().x() : median(xs), az = zs.empty() ? box.center().z() : median(zs);
  for (size_t v = 0; v < part.size(); ++v) {
    const Vec3& p = mesh.positions[v];
    if (p.y() < y0 + 0.47f * h) part[v] = 2;
    else part[v] = std::hypot(p.x() - ax, p.z() - az) <= 0.11f * h ? 0 : 1;
  }
  return part;
}

std::vector<Versus> BodyPartsVersus(const Mesh& a_mesh, const std::vector<float>& a_error, const std::vector<float>& b_on_a) {
  const std::vector<uint8_t> part = BodyParts(a_mesh);
  std::vector<std::vector<uint32_t>> members(3);
  for (size_t v = 0; v < part.size(); ++v) members[part[v]].push_back(uint32_t(v));
  std::vector<Versus> out(3);
  for (int k = 0; k < 3; ++k) {
    out[size_t(k)].name = kBodyPartNames[k];
    AddRms(members[size_t(k)], a_error, b_on_a, &out[size_t(k)]);
  }
  return out;
}

}  // namespace edmc::studio
