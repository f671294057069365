// Where to look at a part of a mesh from so that it is seen whole: Blender's "frame selected",
// plus a visibility test, because a region under a forearm is a few outlined pixels from the
// front. Plain arrays, no GL: candidate directions on a sphere are scored by the share of the
// part's sample vertices that face them and are not behind other surface when seen along them
// (the mesh's triangles rasterised into a small depth grid around the part, per direction).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace edmc::render {

struct ViewChoice {
  glm::vec3 center{0.0f};                // the part's centroid
  float radius = 0;                      // of the part around it (its bounding sphere)
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  // from the centre toward the eye (unit)
  float visible = 0;                     // share of the part's samples seen from there, 0..1
  bool valid = false;                    // false for an empty part or bad input
};

struct ViewChoiceInput {
  const float* positions = nullptr;  // vertex_count x 3
  std::size_t vertex_count = 0;
  const uint32_t* indices = nullptr;  // triangle_count x 3
  std::size_t triangle_count = 0;
  const uint32_t* part = nullptr;  // the vertices to show (indices into positions)
  std::size_t part_count = 0;
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  glm::vec3 preferred{0.0f, 0.0f, 1.0f};  // ties go toward it (the current view): less of a jump
};

// The best direction among ~100 candidates (a Fibonacci sphere, the part's mean normal and the
// preferred direction). Out-of-range indices are skipped.
ViewChoice ChooseViewDirection(const ViewChoiceInput& in);

// The share of the part's samples visible along `direction` (toward the eye), 0..1, by the same
// test ChooseViewDirection scores with.
float VisibleShare(const ViewChoiceInput& in, const glm::vec3& direction);

}  // namespace edmc::render
