#include "codec/geometry/surface_index.h"

namespace edmc {

namespace {

// Faces around each welded vertex: the faces of all its copies, listed under the representative.
VertexFaces WeldedRings(const Mesh& m, const std::vector<uint32_t>& rep) {
  const VertexFaces plain = BuildVertexFaces(m);
  VertexFaces out;
  out.start.assign(m.vertex_count() + 1, 0);
  for (size_t v = 0; v < m.vertex_count(); ++v) out.start[rep[v] + 1] += plain.start[v + 1] - plain.start[v];
  for (size_t v = 0; v < m.vertex_count(); ++v) out.start[v + 1] += out.start[v];
  out.faces.resize(out.start.back());
  std::vector<uint32_t> at(out.start.begin(), out.start.end() - 1);
  for (size_t v = 0; v < m.vertex_count(); ++v)
    for (uint32_t k = plain.start[v]; k < plain.start[v + 1]; ++k) out.faces[at[rep[v]]++] = plain.faces[k];
  return out;
}

std::vector<uint32_t> UsedVertexIds(const Mesh& m) {
  const std::vector<bool> used = ReferencedVertices(m);
  std::vector<uint32_t> ids;
  ids.reserve(m.vertex_count());
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    if (used[v]) ids.push_back(v);
  return ids;
}

std::vector<Vec3> PointsOf(const Mesh& m, const std::vector<uint32_t>& ids) {
  std::vector<Vec3> points;
  points.reserve(ids.size());
  for (uint32_t v : ids) points.push_back(m.positions[v]);
  return points;
}

}  // namespace

SurfaceIndex::SurfaceIndex(const Mesh& m)
    : mesh(&m), normals(VertexNormals(m)), rep(WeldCoincidentVertices(m)), boundary(FindOpenBoundary(m, rep)),
      vertex_ids(UsedVertexIds(m)), vertices(PointsOf(m, vertex_ids)), rings(WeldedRings(m, rep)) {}

uint32_t SurfaceIndex::NearestVertex(const Vec3& query, float* distance2) const {
  const uint32_t k = vertices.Nearest(query, distance2);
  return k == UINT32_MAX ? k : vertex_ids[k];
}

ClosestHit SurfaceIndex::ClosestAround(uint32_t vertex, const Vec3& query) const {
  ClosestHit best;
  const uint32_t r = rep[vertex];
  for (uint32_t k = rings.start[r]; k < rings.start[r + 1]; ++k) {
    const Face& f = mesh->faces[rings.faces[k]];
    Vec3 bary;
    const Vec3 point = ClosestPointOnTriangle(query, mesh->positions[f[0]], mesh->positions[f[1]], mesh->positions[f[2]], &bary);
    const float d = (point - query).norm();
    if (d < best.distance) best = {point, d, rings.faces[k], bary};
  }
  return best;
}

ClosestHit SurfaceIndex::Closest(const Vec3& query) const {
  const uint32_t near = NearestVertex(query);
  return near == UINT32_MAX ? ClosestHit{} : ClosestAround(near, query);
}

}  // namespace edmc
