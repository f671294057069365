// Small test scenes built in code: a bumpy icosphere ("blob"), its scalar field, and a camera.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "render/camera.h"
#include "render/icosphere.h"

namespace edmc::test {

// The bump that displaces the blob; also its colormapped scalar.
inline float BlobBump(float x, float y, float z) { return std::sin(3.0f * x) * std::sin(3.0f * y) * std::sin(3.0f * z); }

// An icosphere pushed in and out by BlobBump, so shading has something to show.
inline render::PlainMesh MakeBlob(int subdivisions) {
  render::PlainMesh m = render::MakeIcosphere(subdivisions);
  for (size_t i = 0; i < m.positions.size(); i += 3) {
    const float x = m.positions[i], y = m.positions[i + 1], z = m.positions[i + 2];
    const float r = 1.0f + 0.18f * BlobBump(x, y, z);
    m.positions[i] *= r, m.positions[i + 1] *= r, m.positions[i + 2] *= r;
  }
  return m;
}

inline std::vector<float> BlobScalars(const render::PlainMesh& m) {
  std::vector<float> s;
  for (size_t i = 0; i < m.positions.size(); i += 3) {
    const float len = std::sqrt(m.positions[i] * m.positions[i] + m.positions[i + 1] * m.positions[i + 1] +
                                m.positions[i + 2] * m.positions[i + 2]);
    s.push_back(len);  // radius: 0.82 .. 1.18
  }
  return s;
}

// Removes the triangles whose centroid has z > cut, opening a hole towards a camera on +z.
inline void CutHole(render::PlainMesh& m, float cut) {
  std::vector<uint32_t> kept;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    float z = 0;
    for (int k = 0; k < 3; ++k) z += m.positions[3 * m.indices[t + k] + 2] / 3.0f;
    if (z <= cut) kept.insert(kept.end(), {m.indices[t], m.indices[t + 1], m.indices[t + 2]});
  }
  m.indices = std::move(kept);
}

inline render::Camera FittedCamera() {
  render::Camera cam;
  cam.Fit({-1.2f, -1.2f, -1.2f}, {1.2f, 1.2f, 1.2f});
  cam.Zoom(1.45f);
  return cam;
}

}  // namespace edmc::test
