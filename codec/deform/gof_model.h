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

// Current positions of the key nodes in `frame`.
std::vector<Vec3> NodePositions(const Mesh& frame, const std::vector<uint32_t>& node_vertices);

}  // namespace edmc
