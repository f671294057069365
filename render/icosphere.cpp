// Icosphere: the 12-vertex icosahedron (vertices on three golden rectangles), each triangle split
// into four through its edge midpoints, midpoints shared between neighbours via an edge map.
#include "render/icosphere.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace edmc::render {
namespace {

uint32_t Midpoint(PlainMesh& m, std::map<std::pair<uint32_t, uint32_t>, uint32_t>& cache, uint32_t a, uint32_t b) {
  const auto key = std::minmax(a, b);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  float p[3];
  for (int k = 0; k < 3; ++k) p[k] = 0.5f * (m.positions[3 * a + k] + m.positions[3 * b + k]);
  const float len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const auto id = static_cast<uint32_t>(m.positions.size() / 3);
  for (float v : p) m.positions.push_back(v / len);
  cache.emplace(key, id);
  return id;
}

}  // namespace

PlainMesh MakeIcosphere(int subdivisions) {
  subdivisions = std::clamp(subdivisions, 0, 7);
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  const float s = 1.0f / std::sqrt(1.0f + t * t);
  PlainMesh m;
  const float base[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& v : base)
    for (float c : v) m.positions.push_back(c * s);
  m.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
               3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> cache;
    std::vector<uint32_t> next;
    next.reserve(m.indices.size() * 4);
    for (size_t f = 0; f < m.indices.size(); f += 3) {
      const uint32_t a = m.indices[f], b = m.indices[f + 1], c = m.indices[f + 2];
      const uint32_t ab = Midpoint(m, cache, a, b), bc = Midpoint(m, cache, b, c), ca = Midpoint(m, cache, c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    m.indices = std::move(next);
  }
  return m;
}

}  // namespace edmc::render
