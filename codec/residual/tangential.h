// Tangential residuals (issue 23, 3-D displacements; method.md 7): the part of a vertex's error
// that lies in its tangent plane, sent after the normal residual (residual.h) in an RTAN chunk.
//
// The normal residual brings a vertex onto the source surface along its normal; it cannot move
// it along the surface. Where the prediction slid (an arm turning, a shoulder rolling), the
// vertices stay bunched or stretched and the faces between them chord across the source: the
// error each later frame inherits grows, and where the normal line misses the surface (oblique
// parts) the normal value alone cannot reach it. A tangential residual moves the vertex to the
// closest point of the source in its local frame (normal n, tangents t1, t2), at its own step
// (coarser than the normal one: tangential error costs little surface distance now, it matters
// for the frames after), with a dead zone, so most vertices send two zeros.
//
// The local frame is a function of the welded normal alone (TangentBasis), so both sides derive
// it from the same floats. Coding reuses the residual coder (residual_coding.h): the t1 values with
// this frame's normal values as their context, the t2 values with the t1 values as theirs.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/bvh.h"
#include "codec/residual/residual.h"

namespace edmc {

// Two unit tangents (t1, t2) completing unit n to a right-handed frame: t1 is perpendicular to n
// and to the coordinate axis along which n is smallest (ties: x before y before z). Zero vectors
// for a zero n. Deterministic, the same on both sides.
void TangentBasis(const Vec3& n, Vec3* t1, Vec3* t2);

struct TangentialFrame {
  float step = 0;              // scene units (> 0)
  std::vector<int32_t> t1, t2; // one per representative, in coding order
  size_t nonzero() const;
};

// Encoder: for every representative of `corrected` (the frame after its normal residual, the
// `normals` those used), the exact closest point c of the source; (c - x) . t1 and (c - x) . t2,
// dead-zone quantised at `options.step` (its rounding, its max_distance: a farther point is not
// trusted and gives 0, as does a zero normal). Parallel over fixed chunks: deterministic.
TangentialFrame ComputeTangentialResiduals(const Mesh& corrected, const std::vector<Vec3>& normals,
                                           const TriangleBvh& source, const ResidualTopology& topo,
                                           const ResidualOptions& options);

// Both sides: every vertex moves by (t1 q1 + t2 q2) * step of its representative.
void ApplyTangentialResiduals(Mesh* frame, const std::vector<Vec3>& normals, const TangentialFrame& t,
                              const ResidualTopology& topo);

// The RTAN payload: varint length of the t1 part, the t1 part, the t2 part; each part is a
// residual payload (residual_coding.h) of one component. `normal_q`: this frame's RSDL values
// (the t1 part's context).
std::vector<uint8_t> EncodeTangentialPayload(const TangentialFrame& t, const std::vector<int32_t>& normal_q,
                                             const ResidualTopology& topo);
// kCorruptStream for a payload that does not fit (lengths, counts, steps that differ, values).
// Safe on untrusted input.
Expected<TangentialFrame> DecodeTangentialPayload(const std::vector<uint8_t>& payload,
                                                  const std::vector<int32_t>& normal_q, const ResidualTopology& topo);

}  // namespace edmc
