// The key-node graph that L_reg and the isometry term run over (method.md section 4; Sumner et
// al. 2007 connect nodes that are near each other on the surface).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

struct Binding;

// neighbours[j]: the nodes linked to node j, sorted ascending. Symmetric, no self edges.
struct NodeGraph {
  std::vector<std::vector<uint32_t>> neighbours;

  size_t node_count() const { return neighbours.size(); }
  size_t edge_count() const;  // undirected edges
};

// Links every node to its k nearest nodes (Euclidean; ties to the lower index), then symmetrises.
// Deterministic. k is clamped to [0, node count - 1].
NodeGraph BuildNodeGraph(const std::vector<Vec3>& node_positions, int k = 6);

// Links two nodes when they both move some vertex (shared influence in the binding; with the
// geodesic binding this follows the surface, where Euclidean k-NN would tie limbs that come
// close). A node left with fewer than `min_neighbours` links (alone on a small component) is
// then linked to its nearest nodes (Euclidean) up to that count, so that no node is free of the
// regulariser. Deterministic.
NodeGraph BuildNodeGraphFromBinding(const Binding& binding, const std::vector<Vec3>& node_positions,
                                    int min_neighbours = 3);

}  // namespace edmc
