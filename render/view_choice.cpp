// Frame-selected view choice (see view_choice.h).
#include "render/view_choice.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/mesh_renderer.h"

namespace edmc::render {
namespace {

constexpr int kGrid = 48;          // depth cells across the part's neighbourhood
constexpr int kMaxSamples = 96;    // part vertices tested per direction
constexpr int kSphereDirections = 96;

struct Part {
  glm::vec3 center{0.0f}, normal{0.0f};
  float radius = 0;
  std::vector<uint32_t> samples;
  std::vector<float> normals;  // of every vertex (area-weighted)
};

glm::vec3 At(const float* xyz, std::size_t i) { return {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}; }

bool Finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool MakePart(const ViewChoiceInput& in, Part* p) {
  if (!in.positions || !in.part || in.part_count == 0 || (in.triangle_count && !in.indices)) return false;
  std::vector<uint32_t> valid;
  for (std::size_t k = 0; k < in.part_count; ++k)
    if (in.part[k] < in.vertex_count && Finite(At(in.positions, in.part[k]))) valid.push_back(in.part[k]);
  if (valid.empty()) return false;
  for (uint32_t v : valid) p->center += At(in.positions, v);
  p->center /= float(valid.size());
  for (uint32_t v : valid) p->radius = std::max(p->radius, glm::length(At(in.positions, v) - p->center));
  // Indices past the vertices would make ComputeVertexNormals read out of bounds: drop them.
  std::vector<uint32_t> tris;
  for (std::size_t t = 0; t < in.triangle_count; ++t) {
    const uint32_t* f = in.indices + 3 * t;
    if (f[0] < in.vertex_count && f[1] < in.vertex_count && f[2] < in.vertex_count) tris.insert(tris.end(), f, f + 3);
  }
  p->normals = ComputeVertexNormals(in.positions, in.vertex_count, tris.data(), tris.size() / 3);
  const std::size_t stride = std::max<std::size_t>(1, valid.size() / kMaxSamples);
  for (std::size_t k = 0; k < valid.size(); k += stride) p->samples.push_back(valid[k]);
  for (uint32_t v : valid) p->normal += At(p->normals.data(), v);
  return true;
}

// The share of samples that face `d` and have no surface in front of them, looking along -d.
float Score(const ViewChoiceInput& in, const Part& p, const glm::vec3& d) {
  const glm::vec3 helper = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(helper, d)), w = glm::cross(d, u);
  const float half = std::max(1.2f * p.radius, 1e-6f), cell = 2 * half / kGrid;
  std::vector<float> nearest(kGrid * kGrid, -1e30f);  // largest depth toward the eye per cell
  auto to_cell = [&](const glm::vec3& q, float* x, float* y) {
    *x = (glm::dot(q, u) + half) / cell, *y = (glm::dot(q, w) + half) / cell;
  };
  for (std::size_t t = 0; t < in.triangle_count; ++t) {
    const uint32_t* f = in.indices + 3 * t;
    if (f[0] >= in.vertex_count || f[1] >= in.vertex_count || f[2] >= in.vertex_count) continue;
    glm::vec2 c[3];
    float z[3];
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 q = At(in.positions, f[k]) - p.center;
      to_cell(q, &c[k].x, &c[k].y);
      z[k] = glm::dot(q, d);
    }
    const float x0 = std::floor(std::min({c[0].x, c[1].x, c[2].x})), x1 = std::ceil(std::max({c[0].x, c[1].x, c[2].x}));
    const float y0 = std::floor(std::min({c[0].y, c[1].y, c[2].y})), y1 = std::ceil(std::max({c[0].y, c[1].y, c[2].y}));
    if (x1 < 0 || y1 < 0 || x0 >= kGrid || y0 >= kGrid || !(x1 - x0 < 4 * kGrid)) continue;
    const float area = (c[1].x - c[0].x) * (c[2].y - c[0].y) - (c[2].x - c[0].x) * (c[1].y - c[0].y);
    const float zmax = std::max({z[0], z[1], z[2]});
    for (int y = std::max(0, int(y0)); y < std::min(kGrid, int(y1) + 1); ++y)
      for (int x = std::max(0, int(x0)); x < std::min(kGrid, int(x1) + 1); ++x) {
        float& cellz = nearest[size_t(y) * kGrid + size_t(x)];
        if (zmax <= cellz) continue;
        // The cell centre inside the triangle, or a triangle smaller than a cell touching it.
        const glm::vec2 q{float(x) + 0.5f, float(y) + 0.5f};
        const float b1 = ((c[2].x - c[1].x) * (q.y - c[1].y) - (c[2].y - c[1].y) * (q.x - c[1].x));
        const float b2 = ((c[0].x - c[2].x) * (q.y - c[2].y) - (c[0].y - c[2].y) * (q.x - c[2].x));
        const float b3 = ((c[1].x - c[0].x) * (q.y - c[0].y) - (c[1].y - c[0].y) * (q.x - c[0].x));
        const bool inside = area > 0 ? (b1 >= 0 && b2 >= 0 && b3 >= 0) : (b1 <= 0 && b2 <= 0 && b3 <= 0);
        const bool tiny = std::abs(area) < 1.0f && x1 - x0 <= 2 && y1 - y0 <= 2;
        if (inside || tiny) cellz = zmax;
      }
  }
  int seen = 0;
  for (uint32_t v : p.samples) {
    const glm::vec3 n = At(p.normals.data(), v);
    if (glm::dot(n, d) < 0.1f * glm::length(n)) continue;  // faces away (or edge-on)
    float x = 0, y = 0;
    const glm::vec3 q = At(in.positions, v) - p.center;
    to_cell(q, &x, &y);
    const int cx = std::clamp(int(x), 0, kGrid - 1), cy = std::clamp(int(y), 0, kGrid - 1);
    // Surface of its own neighbourhood lies within a couple of cells in depth.
    if (nearest[size_t(cy) * kGrid + size_t(cx)] <= glm::dot(q, d) + 2.5f * cell) ++seen;
  }
  return p.samples.empty() ? 0.0f : float(seen) / float(p.samples.size());
}

}  // namespace

float VisibleShare(const ViewChoiceInput& in, const glm::vec3& direction) {
  Part p;
  if (!MakePart(in, &p) || !Finite(direction) || glm::length(direction) < 1e-6f) return 0;
  return Score(in, p, glm::normalize(direction));
}

ViewChoice ChooseViewDirection(const ViewChoiceInput& in) {
  ViewChoice best;
  Part p;
  if (!MakePart(in, &p)) return best;
  const glm::vec3 up = glm::length(in.up) > 1e-6f ? glm::normalize(in.up) : glm::vec3(0, 1, 0);
  const glm::vec3 preferred = glm::length(in.preferred) > 1e-6f ? glm::normalize(in.preferred) : up;
  std::vector<glm::vec3> dirs = {preferred};
  if (glm::length(p.normal) > 1e-9f) dirs.push_back(glm::normalize(p.normal));
  const float golden = 2.39996323f;  // the golden angle: evenly spread points on the sphere
  for (int i = 0; i < kSphereDirections; ++i) {
    const float y = 1 - 2 * (float(i) + 0.5f) / kSphereDirections, r = std::sqrt(1 - y * y);
    dirs.push_back({r * std::cos(golden * float(i)), y, r * std::sin(golden * float(i))});
  }
  float best_score = -1e9f, kept = 0;
  for (const glm::vec3& d : dirs) {
    const float visible = Score(in, p, d);
    if (&d == &dirs.front()) kept = visible;
    // Near the current view and not from straight above or below, when the parts are equal.
    const float score = visible + 0.08f * glm::dot(d, preferred) - 0.08f * std::abs(glm::dot(d, up));
    if (score > best_score) best_score = score, best = {p.center, p.radius, d, visible, true};
  }
  // The current direction shows the part about as well: no turn, only the zoom.
  if (kept >= best.visible - 0.03f) best.direction = preferred, best.visible = kept;
  return best;
}

}  // namespace edmc::render
