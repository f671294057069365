// Going to the error (no GL): the worst point of a frame over both directions, the heatmaps of
// both directions (the source side shows missing surface), and the camera framed on the worst
// point and on a control region from a direction that shows them.
#include <gtest/gtest.h>

#include "app/studio/focus.h"
#include "app/studio/frame_queries.h"
#include "app/studio/model_queries.h"
#include "codec/geometry/bvh.h"
#include "render/mesh_renderer.h"
#include "render/view_choice.h"
#include "tests/studio/studio_env.h"

namespace edmc::studio {
namespace {

// SyntheticResult doubles the source-side error on the figure's left: the worst point is there,
// on the source.
TEST(WorstPoint, LargestVertexDistanceInEitherDirection) {
  auto seq = StillFigure(8);
  auto r = SyntheticResult(*seq, 4);
  const WorstPoint& w = r->worst[3];
  ASSERT_TRUE(w.valid);
  EXPECT_TRUE(w.on_source);
  const std::vector<float>& s = r->source_error[3];
  const size_t top = size_t(std::max_element(s.begin(), s.end()) - s.begin());
  EXPECT_EQ(w.vertex, top);
  EXPECT_FLOAT_EQ(w.distance, s[top]);
  EXPECT_EQ(w.position, seq->frames[3].positions[top]);
  EXPECT_FALSE(r->worst[0].valid) << "an exact I-frame has no worst point";
  // Without the source side, the decoded side's own worst.
  auto decoded_only = std::make_shared<CodingResult>(*r);
  decoded_only->source_error.clear();
  PrepareDerivedData(decoded_only.get(), &seq->frames);
  EXPECT_FALSE(decoded_only->worst[3].on_source);
  const std::vector<float>& e = decoded_only->frames[3].vertex_error;
  EXPECT_FLOAT_EQ(decoded_only->worst[3].distance, *std::max_element(e.begin(), e.end()));
}

// The heatmaps against a source: the source side is each source vertex's distance to the
// decoded surface, the decoded side each decoded vertex's to the source, signed by the side.
TEST(Heatmaps, BothDirectionsAndTheSign) {
  const std::vector<Mesh> source = test::MakeFigureSequence(2, /*changing_topology=*/true);
  CodingResult r;
  for (const Mesh& m : source) {
    EncodedFrame f;
    f.mesh = m;
    // Inflated along the normals: outside the source everywhere.
    const std::vector<float> n = render::ComputeVertexNormals(m.position_data(), m.vertex_count(), m.faces[0].data(), m.face_count());
    for (size_t v = 0; v < m.vertex_count(); ++v) f.mesh.positions[v] += 0.004f * Vec3(n[3 * v], n[3 * v + 1], n[3 * v + 2]);
    r.frames.push_back(std::move(f));
  }
  Progress progress;
  ASSERT_TRUE(ComputeHeatmaps(source, &r, &progress));
  EXPECT_EQ(progress.iteration.load(), 0) << "the pass marker is reset";
  for (size_t t = 0; t < source.size(); ++t) {
    const std::vector<float> expected = VertexDistances(source[t], TriangleBvh(r.frames[t].mesh), 1);
    ASSERT_EQ(r.source_error[t].size(), source[t].vertex_count());
    for (size_t v = 0; v < expected.size(); ++v) EXPECT_FLOAT_EQ(r.source_error[t][v], expected[v]);
    ASSERT_EQ(r.frames[t].vertex_error.size(), r.frames[t].mesh.vertex_count());
    size_t outside = 0;
    for (size_t v = 0; v < r.signed_error[t].size(); ++v) outside += r.signed_error[t][v] > 0;
    EXPECT_GT(outside, 9 * r.signed_error[t].size() / 10) << "inflated: outside the source";
  }
  // Cancelled: it says so.
  progress.cancel.store(true);
  EXPECT_FALSE(ComputeHeatmaps(source, &r, &progress));
}

Model ModelAt(int frame) {
  auto seq = StillFigure(8);
  Model m;
  m.SetSequence(seq);
  m.SetResult(SyntheticResult(*seq, 4));
  SeekFrame(m.playback, frame, m.frame_count());
  return m;
}

TEST(Focus, WorstPointInViewCloseUpAndItsRegionSelected) {
  Model m = ModelAt(3);
  const float home = m.camera.distance();
  const WorstPoint* w = CurrentWorstPoint(m);
  ASSERT_NE(w, nullptr);
  ASSERT_TRUE(FocusWorstPoint(m));
  EXPECT_LT(m.camera.distance(), 0.6f * home);
  const glm::vec3 p = m.camera.WorldToPixel({w->position.x(), w->position.y(), w->position.z()}, 400, 400);
  EXPECT_GT(p.x, 100);
  EXPECT_LT(p.x, 300);
  EXPECT_GT(p.y, 100);
  EXPECT_LT(p.y, 300);
  EXPECT_GT(p.z, -1);
  EXPECT_LT(p.z, 1);
  ASSERT_GE(m.selected_node, 0);
  const GofOverlay* o = m.overlay();
  const auto& region = o->regions[size_t(m.selected_node)];
  float nearest = 1e9f;
  for (uint32_t v : region) nearest = std::min(nearest, (m.coded_frame()->mesh.positions[v] - w->position).norm());
  EXPECT_LT(nearest, 0.05f * float(m.diag())) << "the selected region holds the worst point";
  // An I-frame of the synthetic run is exact: nothing to go to.
  Model exact = ModelAt(0);
  EXPECT_FALSE(FocusWorstPoint(exact));
}

// Framing a region: the camera looks at it from the side where most of it shows (a region
// wraps around a limb: no side shows all of it), at least as much as from any axis.
TEST(Focus, FrameRegionShowsTheRegion) {
  Model m = ModelAt(3);
  const int node = NextWorseRegion(m, -1);
  ASSERT_GE(node, 0);
  ASSERT_TRUE(FrameRegion(m, 0, node));
  const Mesh& mesh = m.coded_frame()->mesh;
  const std::vector<uint32_t>& part = m.overlay()->regions[size_t(node)];
  render::ViewChoiceInput in{mesh.position_data(), mesh.vertex_count(), mesh.faces[0].data(), mesh.face_count(),
                             part.data(), part.size()};
  const float shown = render::VisibleShare(in, m.camera.EyeDirection());
  EXPECT_GT(shown, 0.25f);
  for (const glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0)})
    EXPECT_GE(shown, render::VisibleShare(in, d) - 0.04f) << d.x << " " << d.y << " " << d.z;
  Vec3 c = Vec3::Zero();
  for (uint32_t v : part) c += mesh.positions[v];
  c /= float(part.size());
  EXPECT_LT((Vec3(m.camera.target().x, m.camera.target().y, m.camera.target().z) - c).norm(), 1e-4f);
  EXPECT_FALSE(FrameRegion(m, 0, 999));
  EXPECT_FALSE(FrameRegion(m, 1, node)) << "no run B";
}

}  // namespace
}  // namespace edmc::studio
