// What the P-frames of one GoF are predicted with (method.md 2-3): key nodes on the decoded
// I-frame, their binding, and (encoder only) the node graph. Encoder and decoder build it with
// this same code from the same decoded mesh, so their reconstructions agree bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/deform/deformation.h"
#include "codec/deform/node_graph.h"

namespace edmc {

struct GofModel {
  std::vector<uint32_t> node_vertices;  // sorted vertex ids into the decoded I-frame
  Binding binding;
  NodeGraph graph;                      // empty on the decoder side
};

// `with_graph`: the encoder's solver needs the graph; the decoder does not.
GofModel BuildGofModel(const Mesh& iframe, std::vector<uint32_t> node_vertices, int q, bool with_graph);

// GT applied to the previous reconstruction: the P-frame both sides reconstruct.
Mesh PredictFrame(const Mesh& previous, const GofModel& model, const std::vector<NodeTransform>& transforms);

// Node-set reuse (method.md 2: "not every GoF requires a key frame"): the previous GoF's nodes,
// at their positions in its last reconstructed frame, each moved to the nearest vertex (in a
// face) of the new decoded I-frame; a vertex two nodes land on is kept once. Sorted. Encoder and
// decoder run it on the same floats, so no indices are sent.
std::vector<uint32_t> CarryNodes(const Mesh& last_frame, const std::vector<uint32_t>& nodes, const Mesh& iframe);

// Current positions of the key nodes in `frame`.
std::vector<Vec3> NodePositions(const Mesh& frame, const std::vector<uint32_t>& node_vertices);

}  // namespace edmc
