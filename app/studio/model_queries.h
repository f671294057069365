// Questions the panels and the scene ask of the Model (no GL, no ImGui): heatmap range, key-node
// positions of the current frame, picking, the selected node's motion.
#pragma once

#include <cstdint>
#include <vector>

#include "app/studio/model.h"
#include "codec/deform/deformation.h"

namespace edmc::studio {

struct HeatRange {
  float min = 0, max = 1;  // scene units
};
// Fixed over the sequence (default: drift shows as a colour change along the GoF), the current
// frame's own robust maximum, or the typed-in range. Always max > min.
HeatRange CurrentHeatRange(const Model& model);

// Key nodes of the current frame as x, y, z floats (their vertices in M'_t); empty without nodes.
std::vector<float> NodeCentres(const Model& model);
// Drawn radius of a key node: a fraction of the scene diagonal, times the view's node scale.
float NodeRadius(const Model& model);

// The key node under pixel (x, y) of a width x height view (origin top-left), or -1.
int PickNode(const Model& model, float x, float y, int width, int height);

struct NodeInfo {
  int index = -1;
  uint32_t vertex = 0;        // vertex id in the decoded I-frame
  size_t region_vertices = 0; // vertices it moves
  bool has_motion = false;    // P-frames only
  float angle_degrees = 0;    // |R| as axis-angle
  Vec3 axis = Vec3::UnitY();
  Vec3 translation = Vec3::Zero();
};
// Facts about node `index` in the current frame; index -1 if there is no such node.
NodeInfo DescribeNode(const Model& model, int index);

// 0/1 per vertex of the current reconstruction: the control region of `node` (empty if none).
std::vector<uint8_t> RegionMask(const Model& model, int node);

}  // namespace edmc::studio
