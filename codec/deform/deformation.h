// The deformation operator GT (method.md section 3; Sumner, Schmid, Pauly, "Embedded Deformation
// for Shape Manipulation", SIGGRAPH 2007):
//   x'_i = sum_j w_ij (R_j (x_i - n_j) + n_j + t_j)
// over the q nearest key nodes of vertex i, with Sumner's weights. The binding (which nodes, which
// weights) is computed once per GoF on the decoded I-frame; the node positions n_j are read from
// the frame being deformed, so they follow the reconstruction frame to frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"
#include "codec/geometry/node_transform.h"
#include "codec/core/status.h"

namespace edmc {

struct Binding {
  int q = 4;                   // entries per vertex (min(requested q, node count))
  std::vector<uint32_t> node;  // vertex_count * q: index into the node list (not a vertex id)
  std::vector<float> weight;   // vertex_count * q Sumner weights, sum 1 per vertex, nearest first

  size_t vertex_count() const { return q > 0 ? node.size() / static_cast<size_t>(q) : 0; }
  // The node with the largest weight for `vertex` (the nearest one); 0 if q == 0.
  uint32_t DominantNode(size_t vertex) const;
};

// For every vertex of `reference`: its q nearest nodes and weights w_j = (1 - d_j / d_max)^2
// normalised to sum 1, d_max = distance to the (q+1)-th nearest node (Sumner et al. 2007).
// Distances are geodesic, along mesh edges (a decision beyond method.md 3, which does not say
// which distance): with Euclidean distances a hand close to the other hand, or an arm close to
// the torso, in the I-frame is bound to both and they cannot separate later (tvm/dancer, GoF 10,
// 150 nodes, same solver: worst P-frame error / repeat-previous error 0.99 Euclidean, the right
// forearm stuck to the left one; 0.53 geodesic). Paths cross texture seams: coincident vertices
// are welded, and get identical bindings, so seams stay closed. A vertex that
// reaches q or fewer nodes along the surface uses those (d_max = 1.5x the farthest); one that
// reaches none (isolated, or a component without a node) falls back to Euclidean distance.
// Weight entries beyond the reachable nodes are 0; a vertex whose weights all vanish is bound
// to its nearest node alone. Ties break by node index. Deterministic (sequential, fixed order):
// the decoder recomputes this from the same decoded mesh. Node vertex ids out of range are
// skipped; an empty node list gives q = 0 (GT is then the identity).
Binding ComputeBinding(const Mesh& reference, const std::vector<uint32_t>& node_vertices, int q = 4);

// Bindings of vertices a reconstruction gains inside a GoF (method.md 7: refined and patched
// vertices), appended after the existing ones so every earlier index keeps its meaning. Both
// sides run them on the same data, so they agree bit for bit.
// A vertex between vertices a and b (an edge's midpoint): the two vertices' (node, weight)
// entries pooled at half weight each (a node both use adds up), the q heaviest kept (ties to the
// lower node index), renormalised to sum 1.
void AppendMergedBinding(Binding* binding, uint32_t a, uint32_t b);
// A vertex that moves like vertex v (a patch vertex and its nearest reference vertex).
void AppendCopiedBinding(Binding* binding, uint32_t v);

// Checks that a binding, a node list and a transform list fit a mesh of `vertex_count` vertices;
// the message names the first inconsistent element. Use on anything decoded from a stream.
Status ValidateDeformationInputs(size_t vertex_count, const std::vector<uint32_t>& node_vertices,
                                 const Binding& binding, size_t transform_count);

// The node rotations as matrices, built once per frame through RotationFromVector.
std::vector<Eigen::Matrix3f> NodeRotations(const std::vector<NodeTransform>& transforms);

// GT for one vertex; `rotations` from NodeRotations(transforms). Entries whose node or node vertex
// is out of range contribute no motion, so bad input cannot read out of bounds.
Vec3 DeformVertex(size_t vertex, const std::vector<Vec3>& positions, const std::vector<uint32_t>& node_vertices,
                  const Binding& binding, const std::vector<Eigen::Matrix3f>& rotations,
                  const std::vector<NodeTransform>& transforms);

// GT on every vertex. Bit-reproducible: a fixed summation order per vertex and no reductions
// across vertices, so encoder and decoder get identical floats. Vertices beyond the binding are
// copied unchanged.
std::vector<Vec3> ApplyDeformation(const std::vector<Vec3>& positions, const std::vector<uint32_t>& node_vertices,
                                   const Binding& binding, const std::vector<NodeTransform>& transforms);

// Normals move by the blended rotations only: n'_i = normalise(sum_j w_ij R_j n_i) (R_j is a
// rotation, so its inverse transpose is itself). Zero normals stay zero.
std::vector<Vec3> DeformNormals(const std::vector<Vec3>& normals, const Binding& binding,
                                const std::vector<NodeTransform>& transforms);

// control_regions[j]: the vertices that node j moves with non-zero weight, ascending
// (method.md section 3; the ADMM removal step re-deforms only these).
std::vector<std::vector<uint32_t>> ControlRegions(const Binding& binding, size_t node_count);

}  // namespace edmc
