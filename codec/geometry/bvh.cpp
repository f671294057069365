// AABB tree and exact point-triangle distance (see bvh.h for the references).
#include "codec/geometry/bvh.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include <memory>

#include <embree3/rtcore.h>


namespace edmc {
namespace {

using bvh_internal::PackedTriangle;

// ---------------------------------------------------------------------------------------------
// Point-triangle, in the frame of corner a: the barycentric weights (v, w) of b and c of the
// closest point to p. Templated so the tree's inner loop runs in float and the final answer can
// be recomputed in double.

template <typename S>
using V3 = Eigen::Matrix<S, 3, 1>;

template <typename S>
struct EdgeWeights {
  S v, w;  // point = a + v * ab + w * ac
};

template <typename S>
S SegmentParameter(const V3<S>& from_start, const V3<S>& dir) {
  S len2 = dir.dot(dir);
  if (!(len2 > 0)) return 0;  // zero-length edge: its start is the whole edge
  return std::clamp(from_start.dot(dir) / len2, S(0), S(1));
}

// Used for degenerate triangles and when rounding lets a point slip between Ericson's region
// tests: the closest point then lies on one of the three edges.
template <typename S>
EdgeWeights<S> ClosestOnEdges(const V3<S>& ap, const V3<S>& ab, const V3<S>& ac) {
  S t_ab = SegmentParameter<S>(ap, ab);
  S t_ac = SegmentParameter<S>(ap, ac);
  V3<S> bc = ac - ab;
  S t_bc = SegmentParameter<S>(ap - ab, bc);
  std::array<EdgeWeights<S>, 3> cand = {{{t_ab, 0}, {0, t_ac}, {1 - t_bc, t_bc}}};
  EdgeWeights<S> best = cand[0];
  S best_d2 = std::numeric_limits<S>::infinity();
  for (const auto& c : cand) {
    S d2 = (ap - c.v * ab - c.w * ac).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = c;
  }
  return best;
}

template <typename S>
EdgeWeights<S> ClosestWeights(const V3<S>& ap, const V3<S>& ab, const V3<S>& ac) {
  S d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {0, 0};  // vertex a
  V3<S> bp = ap - ab;
  S d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {1, 0};  // vertex b
  S vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {d1 / (d1 - d3), 0};  // edge ab
  V3<S> cp = ap - ac;
  S d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 1};  // vertex c
  S vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {0, d2 / (d2 - d6)};  // edge ac
  S va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {  // edge bc
    S w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {1 - w, w};
  }
  // Face interior. In exact arithmetic va, vb, vc > 0 here; otherwise the triangle is
  // degenerate or p sits on a region boundary, and the edges give the right answer.
  S sum = va + vb + vc;
  if (!(va >= 0 && vb >= 0 && vc >= 0 && sum > 0)) return ClosestOnEdges<S>(ap, ab, ac);
  return {vb / sum, vc / sum};
}

V3<double> ToDouble(const Vec3& v) { return v.cast<double>(); }

// The closest point evaluated in double, with its distance taken from the residual in a's frame
// (not from the rounded point, which would lose the digits of a small distance).
struct ExactResult {
  Vec3 point, barycentric;
  float distance;
};

ExactResult ExactClosest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  V3<double> da = ToDouble(a), ab = ToDouble(b) - da, ac = ToDouble(c) - da;
  V3<double> ap = ToDouble(p) - da;
  EdgeWeights<double> e = ClosestWeights<double>(ap, ab, ac);
  ExactResult r;
  r.point = (da + e.v * ab + e.w * ac).cast<float>();
  // 1 - v - w can round to -1e-17 on edge bc; weights are promised non-negative.
  r.barycentric = Vec3(float(std::max(0.0, 1 - e.v - e.w)), float(e.v), float(e.w));
  r.distance = static_cast<float>((ap - e.v * ab - e.w * ac).norm());
  return r;
}

bool UsableFace(const Mesh& mesh, const Face& f) {
  for (uint32_t v : f) {
    if (v >= mesh.positions.size() || !mesh.positions[v].allFinite()) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Query helpers.

inline float TriangleDistance2(const PackedTriangle& t, const Vec3& q) {
  Vec3 ap = q - t.a;
  EdgeWeights<float> e = ClosestWeights<float>(ap, t.ab, t.ac);
  return (ap - e.v * t.ab - e.w * t.ac).squaredNorm();
}

// ---------------------------------------------------------------------------------------------
// The tree is Embree's (issue 24: on dancer its build took half the time of the binned-SAH tree
// this file used to build, at the same query speed; docs/results.md), searched with
// rtcPointQuery and this file's point-triangle routine.

// Under ThreadSanitizer the codec runs plain threads (core/parallel.cpp) and Embree builds on the
// calling thread only: its TBB workers would be invisible to the sanitizer.
#if defined(__SANITIZE_THREAD__)
#define EDMC_EMBREE_CONFIG "threads=1"
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define EDMC_EMBREE_CONFIG "threads=1"
#endif
#endif
#ifndef EDMC_EMBREE_CONFIG
#define EDMC_EMBREE_CONFIG nullptr
#endif

RTCDevice Device() {
  static RTCDevice device = rtcNewDevice(EDMC_EMBREE_CONFIG);  // process-wide; released at exit by the OS
  return device;
}

// One query: the nearest triangle by the float distance of the tree's own routine, ties to the
// lower index, so the answer does not depend on the tree's shape (Embree's builder may change).
struct PointQuery {
  const PackedTriangle* tris;
  Vec3 q;
  float best;  // squared, inclusive bound
  uint32_t best_index = UINT32_MAX;
};

bool VisitTriangle(RTCPointQueryFunctionArguments* args) {
  PointQuery& p = *static_cast<PointQuery*>(args->userPtr);
  const float d2 = TriangleDistance2(p.tris[args->primID], p.q);
  const bool better = p.best_index == UINT32_MAX ? d2 <= p.best : d2 < p.best || (d2 == p.best && args->primID < p.best_index);
  if (!better) return false;
  p.best = d2, p.best_index = args->primID;
  // Shrunk with a margin: a triangle at the same distance (a tie) must still be visited.
  args->query->radius = std::sqrt(d2) * 1.0001f + 1e-30f;
  return true;
}

}  // namespace

Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            Vec3* barycentric) {
  ExactResult r = ExactClosest(p, a, b, c);
  if (barycentric) *barycentric = r.barycentric;
  return r.point;
}

struct TriangleBvh::Scene {
  RTCScene scene = nullptr;
  ~Scene() {
    if (scene) rtcReleaseScene(scene);
  }
};

TriangleBvh::TriangleBvh(const Mesh& mesh) : mesh_(mesh) {
  std::vector<uint32_t> corners;
  for (uint32_t i = 0; i < mesh_.faces.size(); ++i) {
    const Face& f = mesh_.faces[i];
    if (!UsableFace(mesh_, f)) continue;
    const Vec3& a = mesh_.positions[f[0]];
    packed_.push_back({a, mesh_.positions[f[1]] - a, mesh_.positions[f[2]] - a});
    packed_face_.push_back(i);
    corners.insert(corners.end(), f.begin(), f.end());
  }
  if (packed_.empty() || !Device()) return;  // no device (Embree could not start): an empty tree
  auto scene = std::make_shared<Scene>();
  scene->scene = rtcNewScene(Device());
  rtcSetSceneBuildQuality(scene->scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry g = rtcNewGeometry(Device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), mesh_.vertex_count()));
  for (size_t i = 0; i < mesh_.vertex_count(); ++i) std::copy_n(mesh_.positions[i].data(), 3, v + 3 * i);
  auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(uint32_t), packed_.size()));
  std::copy(corners.begin(), corners.end(), idx);
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene->scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene->scene);
  scene_ = std::move(scene);
}

ClosestHit TriangleBvh::Closest(const Vec3& query, float max_distance) const {
  if (!scene_ || !query.allFinite() || !(max_distance >= 0)) return {};
  PointQuery p{packed_.data(), query, max_distance * max_distance};
  RTCPointQuery q;
  q.x = query.x(), q.y = query.y(), q.z = query.z();
  q.time = 0;
  q.radius = std::isfinite(max_distance) ? max_distance * 1.0001f + 1e-30f : max_distance;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene_->scene, &q, &context, &VisitTriangle, &p);
  const uint32_t best_index = p.best_index;
  if (best_index == UINT32_MAX) return {};
  // Recompute the winner in double from the original corners: the float residual loses
  // relative precision when the distance is far below the size of the coordinates.
  ClosestHit hit;
  hit.face = packed_face_[best_index];
  const Face& f = mesh_.faces[hit.face];
  ExactResult r = ExactClosest(query, mesh_.positions[f[0]], mesh_.positions[f[1]],
                               mesh_.positions[f[2]]);
  hit.point = r.point;
  hit.barycentric = r.barycentric;
  hit.distance = r.distance;
  return hit;
}

}  // namespace edmc
