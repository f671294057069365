// A unit icosphere as plain arrays: the node glyph mesh, and a handy test subject.
#pragma once

#include <cstdint>
#include <vector>

namespace edmc::render {

struct PlainMesh {
  std::vector<float> positions;   // 3 per vertex
  std::vector<uint32_t> indices;  // 3 per triangle, counter-clockwise seen from outside
};

// Subdivides an icosahedron `subdivisions` times (clamped to 0..7), projecting new vertices to
// the unit sphere: 10 * 4^s + 2 vertices, 20 * 4^s triangles. Deterministic.
PlainMesh MakeIcosphere(int subdivisions);

}  // namespace edmc::render
