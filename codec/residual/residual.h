// Residuals of a predicted P-frame (method.md 7, beyond the paper): the error that prediction
// alone leaves, sent per vertex as one signed distance along the vertex normal. After
// M'_t = GT(M'_{t-1}), the encoder measures for every vertex of M'_t how far the source surface M_t
// lies along that vertex's normal, quantises it with a step and a dead zone (most values become
// 0), and both sides move each vertex by q * step along its normal, so the corrected frame, not
// the raw prediction, is what the next frame is predicted from (closed loop). Tangential error
// costs little surface distance, so the normal scalar carries most of the gain at a third of a
// vector's rate.
//
// Texture seams: captured meshes duplicate vertices along seams. Copies are welded: they share
// one normal and one value, so seams stay closed and are coded once.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "codec/geometry/mesh.h"
#include "codec/geometry/surface_index.h"

namespace edmc {

// What encoder and decoder derive once per GoF from the decoded I-frame's topology: the welded
// representative of every vertex, the representatives in coding order (ascending index: Draco's
// traversal of the connectivity), and for each of them the neighbours coded before it (the
// entropy coder's context).
struct ResidualTopology {
  std::vector<uint32_t> rep;    // per vertex: its representative (the lowest coincident index)
  std::vector<uint32_t> order;  // representatives in coding order
  std::vector<uint32_t> slot;   // per vertex: position of its representative in `order`
  std::vector<uint32_t> earlier_start, earlier;  // per position: earlier positions it shares an edge with
};
ResidualTopology BuildResidualTopology(const Mesh& reference);
// The topology of a reconstruction that changed inside a GoF (method.md 7: refined, patched or
// deleted faces): its first previous.rep.size() vertices are those `previous` was built for (the
// same welds: coincident vertices move alike), later vertices are new and their own
// representatives (coded after every earlier one); edges come from the faces as they are now.
ResidualTopology UpdateResidualTopology(const ResidualTopology& previous, const Mesh& reference);

// Unit vertex normals of `frame` (the GoF's topology), the same for every seam copy: area-weighted
// face normals accumulated on representatives in face order, then normalised. Deterministic; both
// sides compute it from the same floats. Zero where no face contributes.
std::vector<Vec3> WeldedNormals(const Mesh& frame, const ResidualTopology& topo);

// Largest |q| the coder takes; ComputeResiduals clamps to it.
inline constexpr int32_t kMaxResidualSteps = 1 << 20;

struct ResidualOptions {
  float step = 0;                // quantisation step, scene units (> 0)
  float rounding = 1.0f / 3;     // dead zone: |r| / step below 1 - rounding quantises to 0
  float max_distance = 0;        // a closest point farther than this is not trusted (0 = no bound)
  float min_normal_cos = 0.5f;   // nor one whose surface faces another way (60 degrees) ...
  bool oblique = true;           // ... unless this is set: then the closest point's offset along n
  int iterations = 3;            // refinements of the distance (each one closest-point query)
};

// How far along the unit normal n from x the source surface lies (signed, scene units): where
// the normal line meets the tangent plane at the closest point, refined from the point reached
// (options.iterations queries in all). Empty when the surface there is not the one x belongs to
// (farther than options.max_distance, or tilted by more than options.min_normal_cos, unless
// options.oblique, or facing away). Encoder only.
std::optional<double> DistanceAlongNormal(const Vec3& x, const Vec3& n, const SurfaceIndex& source,
                                          const ResidualOptions& options);

// Dead-zone quantiser of the residuals (and of refinement details): floor(|r| / step + rounding)
// with the sign of r (inv_step = 1 / step), so |r| below (1 - rounding) * step gives 0; at most
// kMaxResidualSteps in magnitude.
int32_t QuantiseResidual(double r, double inv_step, float rounding);

// Encoder: for every representative (in `order`), q = Quantise((c - x) . n / step), c the
// closest point of the source surface to vertex x. 0 where that point is not trusted (too far,
// surface facing away) or the normal is zero. Parallel over fixed chunks: deterministic.
std::vector<int32_t> ComputeResiduals(const Mesh& predicted, const std::vector<Vec3>& normals,
                                      const SurfaceIndex& source, const ResidualTopology& topo,
                                      const ResidualOptions& options);

// Both sides: every vertex moves by q[slot] * step along its normal. `q` has one value per
// representative in coding order.
void ApplyResiduals(Mesh* frame, const std::vector<Vec3>& normals, const std::vector<int32_t>& q, float step,
                    const ResidualTopology& topo);


}  // namespace edmc
