#include "codec/geometry/topology.h"

#include <algorithm>

namespace edmc {

std::vector<bool> ReferencedVertices(const Mesh& mesh) {
  std::vector<bool> used(mesh.vertex_count(), false);
  const size_t n = mesh.vertex_count();
  for (const Face& f : mesh.faces) {
    if (f[0] >= n || f[1] >= n || f[2] >= n) continue;
    for (uint32_t v : f) used[v] = true;
  }
  return used;
}

size_t ReferencedVertexCount(const Mesh& m) {
  const std::vector<bool> used = ReferencedVertices(m);
  return size_t(std::count(used.begin(), used.end(), true));
}

Mesh WithoutUnreferencedVertices(const Mesh& m) {
  const std::vector<bool> used = ReferencedVertices(m);
  if (std::find(used.begin(), used.end(), false) == used.end()) return m;
  Mesh out;
  std::vector<uint32_t> remap(m.vertex_count(), UINT32_MAX);
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    if (used[v]) remap[v] = uint32_t(out.positions.size()), out.positions.push_back(m.positions[v]);
  out.faces.reserve(m.faces.size());
  for (const Face& f : m.faces) out.faces.push_back({remap[f[0]], remap[f[1]], remap[f[2]]});
  return out;
}

std::vector<uint32_t> WeldCoincidentVertices(const Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  std::vector<uint32_t> order(n);
  for (uint32_t v = 0; v < n; ++v) order[v] = v;
  auto less = [&](uint32_t a, uint32_t b) {
    const Vec3 &p = mesh.positions[a], &q = mesh.positions[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<uint32_t> rep(n);
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    while (j < n && mesh.positions[order[j]] == mesh.positions[order[i]]) ++j;
    for (size_t k = i; k < j; ++k) rep[order[k]] = order[i];  // order[i] is the lowest index of the run
    i = j;
  }
  return rep;
}

VertexFaces BuildVertexFaces(const Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  VertexFaces out;
  out.start.assign(n + 1, 0);
  auto valid = [&](const Face& f) { return f[0] < n && f[1] < n && f[2] < n; };
  for (const Face& f : mesh.faces)
    if (valid(f))
      for (uint32_t v : f) ++out.start[v + 1];
  for (size_t v = 0; v < n; ++v) out.start[v + 1] += out.start[v];
  out.faces.resize(out.start[n]);
  std::vector<uint32_t> at(out.start.begin(), out.start.end() - 1);
  for (uint32_t i = 0; i < mesh.faces.size(); ++i)
    if (valid(mesh.faces[i]))
      for (uint32_t v : mesh.faces[i]) out.faces[at[v]++] = i;
  return out;
}

OpenBoundary FindOpenBoundary(const Mesh& mesh, const std::vector<uint32_t>& rep) {
  const size_t n = mesh.vertex_count();
  // Every face edge {lo, hi} (welded, lo < hi) in the bucket of lo.
  std::vector<uint32_t> bucket(n + 1, 0);
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = rep[f[size_t(k)]], b = rep[f[size_t((k + 1) % 3)]];
      if (a != b) ++bucket[std::min(a, b) + 1];
    }
  for (size_t v = 0; v < n; ++v) bucket[v + 1] += bucket[v];
  std::vector<uint32_t> fill(bucket.begin(), bucket.end() - 1), hi(bucket[n]);
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = rep[f[size_t(k)]], b = rep[f[size_t((k + 1) % 3)]];
      if (a != b) hi[fill[std::min(a, b)]++] = std::max(a, b);
    }
  // An edge seen once in its (short) bucket is a boundary edge.
  OpenBoundary out;
  out.on_boundary.assign(n, 0);
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (uint32_t lo = 0; lo < n; ++lo) {
    uint32_t* first = hi.data() + bucket[lo];
    uint32_t* last = hi.data() + bucket[lo + 1];
    std::sort(first, last);
    for (uint32_t* it = first; it != last;) {
      uint32_t* end = it;
      while (end != last && *end == *it) ++end;
      if (end - it == 1) edges.emplace_back(lo, *it), out.on_boundary[lo] = out.on_boundary[*it] = 1;
      it = end;
    }
  }
  out.start.assign(n + 1, 0);
  for (const auto& [a, b] : edges) ++out.start[a + 1], ++out.start[b + 1];
  for (size_t v = 0; v < n; ++v) out.start[v + 1] += out.start[v];
  out.next.resize(out.start[n]);
  std::vector<uint32_t> at(out.start.begin(), out.start.end() - 1);
  for (const auto& [a, b] : edges) out.next[at[a]++] = b, out.next[at[b]++] = a;
  for (size_t v = 0; v < n; ++v) out.on_boundary[v] = out.on_boundary[rep[v]];
  return out;
}

bool OpenBoundary::IsEdge(uint32_t a, uint32_t b) const {
  for (uint32_t k = start[a]; k < start[a + 1]; ++k)
    if (next[k] == b) return true;
  return false;
}

}  // namespace edmc
