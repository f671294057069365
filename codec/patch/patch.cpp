#include "codec/patch/patch.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/core/parallel.h"
#include "codec/geometry/point_index.h"
#include "codec/geometry/topology.h"

namespace edmc {

namespace {

constexpr size_t kGrain = 4096;

// Union-find over welded source vertices, by index (smaller root wins: deterministic).
struct Components {
  std::vector<uint32_t> parent;
  explicit Components(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t Find(uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void Join(uint32_t a, uint32_t b) {
    a = Find(a), b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

std::vector<float> DistancesTo(const Mesh& source, const TriangleBvh& reconstruction) {
  std::vector<float> d(source.vertex_count());
  ForEachChunk(d.size(), kGrain, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      const ClosestHit hit = reconstruction.Closest(source.positions[v]);
      d[v] = hit.found() ? hit.distance : std::numeric_limits<float>::infinity();
    }
  });
  return d;
}

// Adds to `keep` every face sharing a (welded) vertex with a kept face, `rings` times.
void Grow(const Mesh& source, const std::vector<uint32_t>& rep, int rings, std::vector<uint8_t>& keep) {
  for (int r = 0; r < rings; ++r) {
    std::vector<uint8_t> touched(source.vertex_count(), 0);
    for (size_t f = 0; f < keep.size(); ++f)
      if (keep[f])
        for (uint32_t v : source.faces[f]) touched[rep[v]] = 1;
    for (size_t f = 0; f < keep.size(); ++f)
      for (uint32_t v : source.faces[f])
        if (touched[rep[v]]) keep[f] = 1;
  }
}

Mesh Extract(const Mesh& source, const std::vector<uint8_t>& keep) {
  Mesh out;
  std::vector<uint32_t> remap(source.vertex_count(), UINT32_MAX);
  for (size_t f = 0; f < keep.size(); ++f) {
    if (!keep[f]) continue;
    Face g;
    for (int k = 0; k < 3; ++k) {
      uint32_t& r = remap[source.faces[f][size_t(k)]];
      if (r == UINT32_MAX) r = uint32_t(out.positions.size()), out.positions.push_back(source.positions[source.faces[f][size_t(k)]]);
      g[size_t(k)] = r;
    }
    out.faces.push_back(g);
  }
  return out;
}

}  // namespace

PatchRegions FindUncoveredRegions(const Mesh& source, const TriangleBvh& reconstruction, const PatchOptions& o) {
  PatchRegions out;
  const std::vector<float> d = DistancesTo(source, reconstruction);
  const std::vector<uint32_t> rep = WeldCoincidentVertices(source);
  std::vector<uint8_t> far(source.face_count(), 0);
  Components parts(source.vertex_count());
  for (size_t f = 0; f < source.face_count(); ++f) {
    const Face& t = source.faces[f];
    if (!(d[t[0]] > o.tau && d[t[1]] > o.tau && d[t[2]] > o.tau)) continue;
    far[f] = 1;
    parts.Join(rep[t[0]], rep[t[1]]);
    parts.Join(rep[t[0]], rep[t[2]]);
  }
  // Per component (by its root): faces, largest distance, vertices.
  struct Part {
    size_t faces = 0;
    float max = 0;
  };
  std::vector<Part> part(source.vertex_count());
  for (size_t f = 0; f < far.size(); ++f)
    if (far[f]) {
      Part& p = part[parts.Find(rep[source.faces[f][0]])];
      ++p.faces;
      for (uint32_t v : source.faces[f]) p.max = std::max(p.max, d[v]);
    }
  std::vector<uint32_t> roots;
  for (uint32_t v = 0; v < part.size(); ++v)
    if (part[v].faces) roots.push_back(v);
  // Largest first (ties by root), so a vertex bound keeps the regions that matter most.
  std::sort(roots.begin(), roots.end(), [&](uint32_t a, uint32_t b) {
    return part[a].faces > part[b].faces || (part[a].faces == part[b].faces && a < b);
  });
  std::vector<uint8_t> kept_root(source.vertex_count(), 0);
  size_t vertices = 0;
  for (uint32_t r : roots) {
    const bool big = part[r].faces >= o.min_faces || (o.keep_beyond > 0 && part[r].max > o.keep_beyond);
    const size_t estimate = part[r].faces / 2 + 2;  // a triangulated region has about half as many vertices as faces
    if (!big || (o.max_vertices && vertices + estimate > o.max_vertices)) {
      ++out.dropped;
      continue;
    }
    kept_root[r] = 1;
    vertices += estimate;
    ++out.components;
    out.max_distance = std::max(out.max_distance, part[r].max);
  }
  std::vector<uint8_t> keep(source.face_count(), 0);
  for (size_t f = 0; f < far.size(); ++f) keep[f] = far[f] && kept_root[parts.Find(rep[source.faces[f][0]])];
  Grow(source, rep, o.grow_rings, keep);
  out.mesh = Extract(source, keep);
  return out;
}

namespace {

Expected<PatchHeader> ReadHeader(ByteReader& r) {
  PatchHeader h;
  EDMC_ASSIGN_OR_RETURN(h.vertices, r.VarU("patch vertex count"));
  EDMC_ASSIGN_OR_RETURN(h.faces, r.VarU("patch face count"));
  if (h.vertices < 3 || h.faces == 0)
    return CorruptStream("patch: " + std::to_string(h.vertices) + " vertices, " + std::to_string(h.faces) + " faces");
  return h;
}

}  // namespace

Expected<std::vector<uint8_t>> EncodePatch(const Mesh& regions, const GridSettings& grid) {
  EDMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> draco, EncodeMeshOnGrid(regions, grid));
  EDMC_ASSIGN_OR_RETURN(const Mesh decoded, DecodeIFrame(draco.data(), draco.size(), MaxIFrameVertices(regions.vertex_count())));
  ByteWriter w;
  w.VarU(decoded.vertex_count());
  w.VarU(decoded.face_count());
  w.Bytes(draco.data(), draco.size());
  return w.take();
}

Expected<PatchHeader> ReadPatchHeader(const std::vector<uint8_t>& payload) {
  ByteReader r(payload);
  return ReadHeader(r);
}

Expected<Mesh> DecodePatch(const std::vector<uint8_t>& payload, size_t max_vertices) {
  ByteReader r(payload);
  EDMC_ASSIGN_OR_RETURN(const PatchHeader h, ReadHeader(r));
  if (h.vertices > max_vertices || h.faces > 8 * uint64_t(max_vertices))
    return CorruptStream("patch: " + std::to_string(h.vertices) + " vertices and " + std::to_string(h.faces) +
                         " faces, more than this frame allows (" + std::to_string(max_vertices) + " vertices)");
  Expected<Mesh> decoded = DecodeIFrame(r.cursor(), r.remaining(), size_t(h.vertices));
  if (!decoded.ok()) return decoded.status().WithContext("patch");
  Mesh patch = std::move(decoded).value();
  if (patch.vertex_count() != h.vertices || patch.face_count() != h.faces)
    return CorruptStream("patch: decodes to " + std::to_string(patch.vertex_count()) + " vertices and " +
                         std::to_string(patch.face_count()) + " faces, the header says " + std::to_string(h.vertices) +
                         " and " + std::to_string(h.faces));
  return patch;
}

void AppendPatch(Mesh* reference, Binding* binding, const Mesh& patch, std::vector<uint8_t>* face_tags, uint8_t tag) {
  const uint32_t base = uint32_t(reference->vertex_count());
  const std::vector<Vec3> ref_normals = VertexNormals(*reference);
  const std::vector<Vec3> patch_normals = VertexNormals(patch);
  const std::vector<bool> used = ReferencedVertices(*reference);
  std::vector<uint32_t> ids;
  std::vector<Vec3> points;
  for (uint32_t v = 0; v < base; ++v)
    if (used[v]) ids.push_back(v), points.push_back(reference->positions[v]);
  const PointIndex index(std::move(points));
  for (size_t i = 0; i < patch.vertex_count(); ++i) {
    const std::vector<PointIndex::Neighbour> near = index.Nearest(patch.positions[i], 8);
    uint32_t pick = near.empty() ? 0 : ids[near[0].index];
    for (const PointIndex::Neighbour& n : near)
      if (ref_normals[ids[n.index]].dot(patch_normals[i]) > 0) {
        pick = ids[n.index];
        break;
      }
    AppendCopiedBinding(binding, pick);
  }
  reference->positions.insert(reference->positions.end(), patch.positions.begin(), patch.positions.end());
  if (face_tags) face_tags->resize(reference->faces.size(), 0);  // empty meant "all untagged"
  for (const Face& f : patch.faces) reference->faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  if (face_tags) face_tags->resize(reference->faces.size(), tag);
}

}  // namespace edmc
