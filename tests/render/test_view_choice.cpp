// Frame-selected view choice: plain arrays, no GL.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/view_choice.h"

namespace edmc::render {
namespace {

// A grid of triangles in a plane: z = `z`, [x0, x1] x [y0, y1], facing +z.
void AddPlate(float z, float x0, float x1, float y0, float y1, int n, std::vector<float>* xyz, std::vector<uint32_t>* idx,
              std::vector<uint32_t>* part = nullptr) {
  const uint32_t base = uint32_t(xyz->size() / 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      xyz->insert(xyz->end(), {x0 + (x1 - x0) * float(i) / float(n), y0 + (y1 - y0) * float(j) / float(n), z});
      if (part) part->push_back(uint32_t(xyz->size() / 3 - 1));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = base + uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      idx->insert(idx->end(), {a, b, d, a, d, c});
    }
}

// A small patch (the region) facing +z, with a big plate 1 unit in front of it: from +z it is
// hidden, so the choice turns to a side where it shows (a plate has two faces: the region's
// normals face +z, so from behind it does not count either).
TEST(ViewChoice, TurnsAwayFromAnOccluder) {
  std::vector<float> xyz;
  std::vector<uint32_t> idx, part;
  AddPlate(0.0f, -0.2f, 0.2f, -0.2f, 0.2f, 8, &xyz, &idx, &part);
  AddPlate(1.0f, -0.6f, 0.6f, -0.6f, 0.6f, 12, &xyz, &idx);
  ViewChoiceInput in{xyz.data(), xyz.size() / 3, idx.data(), idx.size() / 3, part.data(), part.size()};
  in.preferred = {0, 0, 1};  // the current view: straight through the occluder
  EXPECT_LT(VisibleShare(in, {0, 0, 1}), 0.05f) << "hidden behind the plate from the front";
  const ViewChoice v = ChooseViewDirection(in);
  ASSERT_TRUE(v.valid);
  EXPECT_GT(v.visible, 0.9f);
  EXPECT_GT(v.direction.z, 0.1f) << "from the side the region faces";
  EXPECT_NEAR(glm::length(v.center), 0.0f, 1e-5f);
  EXPECT_NEAR(v.radius, std::sqrt(0.08f), 1e-4f);
  // The plate seen from where the choice looks: the region is not under it.
  EXPECT_GT(VisibleShare(in, v.direction), 0.9f);
}

// Nothing in the way: the current direction is kept (no jump).
TEST(ViewChoice, KeepsTheCurrentViewWhenNothingHides) {
  std::vector<float> xyz;
  std::vector<uint32_t> idx, part;
  AddPlate(0.0f, -0.2f, 0.2f, -0.2f, 0.2f, 8, &xyz, &idx, &part);
  ViewChoiceInput in{xyz.data(), xyz.size() / 3, idx.data(), idx.size() / 3, part.data(), part.size()};
  in.preferred = glm::normalize(glm::vec3(0.2f, 0.1f, 1.0f));
  const ViewChoice v = ChooseViewDirection(in);
  ASSERT_TRUE(v.valid);
  EXPECT_GT(glm::dot(v.direction, in.preferred), 0.99f);
  EXPECT_GT(v.visible, 0.95f);
}

TEST(ViewChoice, EmptyOrBadInputIsInvalid) {
  std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<uint32_t> idx = {0, 1, 2, 0, 1, 7};  // the second triangle points past the vertices
  std::vector<uint32_t> part = {9};
  ViewChoiceInput in{xyz.data(), 3, idx.data(), 2, part.data(), part.size()};
  EXPECT_FALSE(ChooseViewDirection(in).valid) << "no vertex of the part exists";
  part = {0, 1, 2};
  in.part = part.data();
  in.part_count = part.size();
  EXPECT_TRUE(ChooseViewDirection(in).valid) << "the bad triangle is skipped";
  in.part_count = 0;
  EXPECT_FALSE(ChooseViewDirection(in).valid);
}

}  // namespace
}  // namespace edmc::render
