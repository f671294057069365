// The pieces of a reconstruction that changes inside a GoF (method.md 7, issue 16): deleted-face
// masks, refinement (subdivision + displacements), patches on the sequence grid, the bindings of
// new vertices and the topology the next frame codes against.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "codec/deform/deformation.h"
#include "codec/frame_edits.h"
#include "codec/geometry/surface_index.h"
#include "codec/geometry/topology.h"
#include "codec/patch/face_mask.h"
#include "codec/patch/patch.h"
#include "codec/refine/refine.h"
#include "codec/residual/residual.h"
#include "tests/support/mesh_generators.h"

namespace edmc {
namespace {

// Two triangles sharing the edge (1, 2): a unit square in z = 0, faces pointing +z.
Mesh Square() {
  Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  m.faces = {{0, 1, 2}, {1, 3, 2}};
  return m;
}

// Every face keeps the orientation of a +z surface.
void ExpectFacingUp(const Mesh& m) {
  for (const Vec3& n : FaceNormals(m)) EXPECT_GT(n.z(), 0.99f);
}

// Each undirected edge is used by at most two faces and every inner edge by exactly two: no
// T-junction (a split edge whose neighbour is not split would leave an edge used once inside).
size_t BoundaryEdges(const Mesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const Face& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = f[size_t(k)], b = f[size_t((k + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  size_t once = 0;
  for (const auto& [edge, n] : uses) {
    EXPECT_LE(n, 2);
    once += n == 1;
  }
  return once;
}

Binding UniformBinding(size_t vertices) {
  Binding b;
  b.q = 2;
  for (size_t v = 0; v < vertices; ++v) {
    b.node.push_back(uint32_t(v % 3));
    b.node.push_back(uint32_t((v + 1) % 3));
    b.weight.push_back(0.75f);
    b.weight.push_back(0.25f);
  }
  return b;
}

TEST(FaceMask, RoundTripsAndChecksItsCounts) {
  std::vector<uint8_t> mask(500, 0);
  for (size_t i : {3u, 4u, 5u, 200u, 499u}) mask[i] = 1;
  const std::vector<uint8_t> payload = EncodeFaceMask(mask);
  Expected<std::vector<uint8_t>> back = DecodeFaceMask(payload, mask.size());
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(*back, mask);
  EXPECT_EQ(*DeletedFaceCount(payload), 5u);
  EXPECT_EQ(DecodeFaceMask(payload, 499).status().code(), ErrorCode::kCorruptStream);  // another face count
  std::vector<uint8_t> cut(payload.begin(), payload.end() - 2);
  EXPECT_FALSE(DecodeFaceMask(cut, mask.size()).ok());
  EXPECT_FALSE(DecodeFaceMask(EncodeFaceMask(std::vector<uint8_t>(10, 0)), 10).ok());  // deletes nothing
}

TEST(FaceMask, ExactDistancesKeepASurfaceTessellatedDifferently) {
  // The same sphere, the source tessellated finer (as a capture re-decimates every frame): every
  // face of the reconstruction lies within ~0.005 of it. With exact closest points none is off
  // at 0.01, whatever the tessellations; lifting one patch of faces by 0.1 makes exactly those off.
  const Mesh source = test::MakeIcosphere(4, 1.0f);
  Mesh recon = test::MakeIcosphere(3, 1.0f);
  const TriangleBvh exact(source);
  for (OffSurfaceRule rule : {OffSurfaceRule::kAnyVertex, OffSurfaceRule::kCentroid, OffSurfaceRule::kSamples}) {
    const std::vector<uint8_t> off = FindOffSurfaceFaces(recon, exact, 0.01f, rule);
    EXPECT_EQ(std::count(off.begin(), off.end(), uint8_t(1)), 0) << "rule " << int(rule);
  }
  const Face lifted = recon.faces[0];
  for (uint32_t v : lifted) recon.positions[v] *= 1.1f;
  const std::vector<uint8_t> off = FindOffSurfaceFaces(recon, exact, 0.01f, OffSurfaceRule::kCentroid);
  EXPECT_TRUE(off[0]);
  for (size_t f = 0; f < off.size(); ++f) {
    size_t moved = 0;
    for (uint32_t v : recon.faces[f]) moved += std::find(lifted.begin(), lifted.end(), v) != lifted.end();
    if (moved == 0) {
      EXPECT_FALSE(off[f]) << "face " << f << " touches no lifted vertex";
    }
  }
}

TEST(FaceMask, DeletesOnlyFacesOffTheSource) {
  // The reconstruction: a sphere and a second, far one the source does not have.
  const Mesh source = test::MakeIcosphere(3, 1.0f);
  const Mesh extra = test::MakeIcosphere(2, 0.3f, Vec3(3, 0, 0));
  Mesh recon = test::MergeMeshes({test::MakeIcosphere(3, 1.002f), extra});
  const TriangleBvh index(source);
  for (OffSurfaceRule rule : {OffSurfaceRule::kAnyVertex, OffSurfaceRule::kCentroid, OffSurfaceRule::kSamples}) {
    const std::vector<uint8_t> off = FindOffSurfaceFaces(recon, index, 0.05f, rule);
    size_t deleted = 0;
    for (size_t f = 0; f < off.size(); ++f) {
      deleted += off[f];
      EXPECT_EQ(off[f] != 0, f >= source.face_count()) << "face " << f;
    }
    EXPECT_EQ(deleted, extra.face_count());
  }
  std::vector<uint8_t> tags(recon.face_count(), 7);
  const size_t before = recon.vertex_count();
  DeleteFaces(&recon, FindOffSurfaceFaces(recon, index, 0.05f, OffSurfaceRule::kSamples), &tags);
  EXPECT_EQ(recon.face_count(), source.face_count());
  EXPECT_EQ(tags.size(), recon.face_count());
  EXPECT_EQ(recon.vertex_count(), before);  // the far sphere's vertices stay, as ghosts
  EXPECT_EQ(ReferencedVertexCount(recon), source.vertex_count());
  EXPECT_EQ(WithoutUnreferencedVertices(recon).vertex_count(), source.vertex_count());
}

TEST(Refinement, SplitsConformWithoutTJunctions) {
  for (int splits = 1; splits <= 5; ++splits) {  // edges of the square: (0,1) (1,2) (0,2) (1,3) (2,3)
    Mesh m = Square();
    const ResidualTopology topo = BuildResidualTopology(m);
    const EdgeCandidates e = ListEdgeCandidates(m, topo, 0);
    ASSERT_EQ(e.edge.size(), 5u);
    Refinement r;
    r.step = 0.01f;
    r.q.assign(5, 0);
    for (int k = 0; k < splits; ++k) r.q[size_t(k)] = 1;
    Binding b = UniformBinding(m.vertex_count());
    const std::vector<Vec3> normals(topo.order.size(), Vec3(0, 0, 1));
    std::vector<uint8_t> tags;
    ApplyRefinement(&m, &b, normals, topo, e, r, &tags, 1);
    EXPECT_EQ(m.vertex_count(), 4u + size_t(splits));
    EXPECT_EQ(b.vertex_count(), m.vertex_count());
    EXPECT_EQ(tags.size(), m.face_count());
    // Candidates in coding order: (0,1) (0,2) (1,2) (1,3) (2,3); all but (1,2) on the boundary,
    // and a split boundary edge becomes two.
    const size_t split_boundary[] = {1, 2, 2, 3, 4};
    EXPECT_EQ(BoundaryEdges(m), 4u + split_boundary[splits - 1]) << splits;
    ExpectFacingUp(m);
    for (size_t v = 4; v < m.vertex_count(); ++v) EXPECT_FLOAT_EQ(m.positions[v].z(), 0.01f);  // q * step along +z
    double area = 0;
    for (const Face& f : m.faces)
      area += 0.5 * double((m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]).norm());
    EXPECT_NEAR(area, 1.0, 0.01);
  }
}

TEST(Refinement, CodesItsDisplacementsAndChecksThem) {
  const Mesh m = test::MakeIcosphere(2, 1.0f);
  const ResidualTopology topo = BuildResidualTopology(m);
  const EdgeCandidates e = ListEdgeCandidates(m, topo, 0);
  Refinement r{0.002f, 0, std::vector<int32_t>(e.edge.size(), 0)};
  for (size_t c = 0; c < r.q.size(); c += 7) r.q[c] = int32_t(c % 5) - 2;
  r.q[1] = 3;
  std::vector<int32_t> residual(topo.order.size(), 0);
  residual[4] = 2;
  const std::vector<uint8_t> payload = EncodeRefinement(r, e, residual, topo.order.size());
  Expected<RefinementHeader> h = ReadRefinementHeader(payload);
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h->splits, r.splits());
  EXPECT_EQ(h->candidates, e.edge.size());
  Expected<Refinement> back = DecodeRefinement(payload, e, residual, topo.order.size());
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->q, r.q);
  EXPECT_FLOAT_EQ(back->step, r.step);
  // Decoded against other residuals the contexts differ: it must not decode to the same values
  // silently as if nothing mattered, and never crash.
  EdgeCandidates fewer = e;
  fewer.edge.pop_back(), fewer.earlier.pop_back(), fewer.later.pop_back();
  EXPECT_EQ(DecodeRefinement(payload, fewer, residual, topo.order.size()).status().code(), ErrorCode::kCorruptStream);
  for (size_t cut = 0; cut < payload.size(); ++cut) {
    std::vector<uint8_t> prefix(payload.begin(), payload.begin() + long(cut));
    EXPECT_FALSE(DecodeRefinement(prefix, e, residual, topo.order.size()).ok()) << cut;
  }
}

TEST(Refinement, FindsTheDetailTheCoarseMeshMisses) {
  // A coarse sphere against a fine one of the same radius: every edge midpoint lies inside the
  // fine sphere by about r (1 - cos(theta/2)); refined toward it, the coarse sphere gets closer.
  const Mesh coarse = test::MakeIcosphere(1, 1.0f);
  const Mesh fine = test::MakeIcosphere(4, 1.0f);
  const SurfaceIndex index(fine);
  const ResidualTopology topo = BuildResidualTopology(coarse);
  const EdgeCandidates e = ListEdgeCandidates(coarse, topo, 0);
  ResidualOptions o;
  o.step = 0.005f;
  const std::vector<Vec3> normals = WeldedNormals(coarse, topo);
  Refinement r{o.step, 0, ComputeRefinement(coarse, normals, topo, e, index, o, 1000)};
  EXPECT_EQ(r.splits(), e.edge.size());
  for (int32_t q : r.q) EXPECT_GT(q, 0);  // outward
  Mesh refined = coarse;
  Binding b = UniformBinding(coarse.vertex_count());
  ApplyRefinement(&refined, &b, normals, topo, e, r, nullptr, 1);
  const TriangleBvh target(fine);
  double before = 0, after = 0;
  for (size_t c = 0; c < e.edge.size(); ++c) {
    const Vec3 mid = 0.5f * (coarse.positions[topo.order[e.earlier[c]]] + coarse.positions[topo.order[e.later[c]]]);
    before = std::max(before, double(target.Closest(mid).distance));
  }
  for (size_t v = coarse.vertex_count(); v < refined.vertex_count(); ++v)
    after = std::max(after, double(target.Closest(refined.positions[v]).distance));
  EXPECT_GT(before, 0.04);
  EXPECT_LT(after, 0.5 * o.step + 2e-3);
  // A bound on the splits keeps the largest.
  const std::vector<int32_t> bounded = ComputeRefinement(coarse, normals, topo, e, index, o, 10);
  EXPECT_EQ(std::count_if(bounded.begin(), bounded.end(), [](int32_t q) { return q != 0; }), 10);
}

TEST(Binding, NewVerticesMoveLikeTheirSources) {
  Binding b;
  b.q = 2;
  b.node = {0, 1, 1, 2};
  b.weight = {0.6f, 0.4f, 0.9f, 0.1f};
  AppendMergedBinding(&b, 0, 1);  // (0: 0.3, 1: 0.2 + 0.45, 2: 0.05): keeps 1 and 0
  ASSERT_EQ(b.vertex_count(), 3u);
  EXPECT_EQ(b.node[4], 1u);
  EXPECT_EQ(b.node[5], 0u);
  EXPECT_NEAR(b.weight[4] + b.weight[5], 1.0f, 1e-6f);
  EXPECT_NEAR(b.weight[4], 0.65f / 0.95f, 1e-6f);
  AppendCopiedBinding(&b, 1);
  EXPECT_EQ(std::vector<uint32_t>(b.node.begin() + 6, b.node.end()), (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(std::vector<float>(b.weight.begin() + 6, b.weight.end()), (std::vector<float>{0.9f, 0.1f}));
}

TEST(ResidualTopology, UpdatedForAnUnchangedMeshIsTheBuiltOne) {
  const Mesh m = test::MakeFigure(0.3f, 2);
  const ResidualTopology a = BuildResidualTopology(m);
  const ResidualTopology b = UpdateResidualTopology(a, m);
  EXPECT_EQ(a.rep, b.rep);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.earlier_start, b.earlier_start);
  EXPECT_EQ(a.earlier, b.earlier);
  // New vertices come after every old one in the coding order.
  Mesh grown = m;
  grown.positions.push_back(Vec3(9, 9, 9));
  grown.positions.push_back(Vec3(9, 9, 9.1f));
  grown.positions.push_back(Vec3(9, 9.1f, 9));
  grown.faces.push_back({uint32_t(m.vertex_count()), uint32_t(m.vertex_count() + 1), uint32_t(m.vertex_count() + 2)});
  const ResidualTopology c = UpdateResidualTopology(a, grown);
  ASSERT_EQ(c.order.size(), a.order.size() + 3);
  EXPECT_TRUE(std::equal(a.order.begin(), a.order.end(), c.order.begin()));
  EXPECT_EQ(c.slot[m.vertex_count()], a.order.size());
}

TEST(Patch, FindsTheUncoveredRegionAndCodesItOnTheGrid) {
  // The source has a sphere the reconstruction lacks.
  const Mesh body = test::MakeIcosphere(3, 1.0f);
  const Mesh ball = test::MakeIcosphere(2, 0.25f, Vec3(2, 0, 0));
  const Mesh source = test::MergeMeshes({body, ball});
  Mesh recon = test::MakeIcosphere(3, 1.001f);
  const TriangleBvh index(recon);
  PatchOptions o;
  o.tau = 0.05f;
  PatchRegions r = FindUncoveredRegions(source, index, o);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.mesh.face_count(), ball.face_count());
  o.min_faces = ball.face_count() + 1;  // too small to send ...
  EXPECT_TRUE(FindUncoveredRegions(source, index, o).mesh.empty());
  o.keep_beyond = 0.5f;  // ... unless it is that far
  EXPECT_EQ(FindUncoveredRegions(source, index, o).mesh.face_count(), ball.face_count());

  GridSettings grid;
  grid.qp = 11;
  grid.origin = Vec3(-1.5f, -1.5f, -1.5f);
  grid.range = 4;
  Expected<std::vector<uint8_t>> payload = EncodePatch(r.mesh, grid);
  ASSERT_TRUE(payload.ok()) << payload.status().message();
  Expected<Mesh> patch = DecodePatch(*payload, 10000);
  ASSERT_TRUE(patch.ok()) << patch.status().message();
  EXPECT_EQ(patch->face_count(), ball.face_count());
  const float step = grid.range / float((1 << grid.qp) - 1);
  for (const Vec3& p : patch->positions)
    for (int k = 0; k < 3; ++k) {
      const float cells = (p[k] - grid.origin[k]) / step;
      EXPECT_NEAR(cells, std::round(cells), 2e-3f) << "on the sequence grid";
    }
  EXPECT_EQ(DecodePatch(*payload, 10).status().code(), ErrorCode::kCorruptStream);  // more than the frame allows

  // Appended with bindings from the nearest reference vertex that faces the same way.
  Binding b = UniformBinding(recon.vertex_count());
  std::vector<uint8_t> tags;
  const size_t before = recon.vertex_count();
  AppendPatch(&recon, &b, *patch, &tags, uint8_t(FaceOrigin::kPatch));
  EXPECT_EQ(recon.vertex_count(), before + patch->vertex_count());
  EXPECT_EQ(b.vertex_count(), recon.vertex_count());
  EXPECT_EQ(tags.size(), recon.face_count());
  EXPECT_EQ(tags.back(), uint8_t(FaceOrigin::kPatch));
  EXPECT_EQ(tags.front(), 0);
}

}  // namespace
}  // namespace edmc
