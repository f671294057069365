// Questions the panels and the scene ask of the Model (no GL, no ImGui): heatmap range, key-node
// positions of the current frame, picking, the selected node's motion, and the drift questions
// (which region of which frame is worst). `side` 0 is run A (the shown result), 1 is run B.
#pragma once

#include <cstdint>
#include <vector>

#include "app/studio/model.h"
#include "codec/deform/deformation.h"

namespace edmc::studio {

struct HeatRange {
  float min = 0, max = 1;  // scene units
};
// Whether the heatmap top is the locked fraction of the diagonal (HeatLock, auto: comparing, or
// two measured runs in the list).
bool HeatLocked(const Model& model);
// The locked top in scene units (lock_fraction x diagonal; 0 before any run chose it).
double LockedTop(const Model& model);
// Locked; else fixed over the sequence (default: drift shows as a colour change along the GoF),
// the current frame's own robust maximum, or the typed-in range. While comparing, one range
// for both runs (the larger of theirs). The signed heatmap is symmetric: [-max, max]. Always
// max > min.
HeatRange CurrentHeatRange(const Model& model);

// Key nodes of the current frame as x, y, z floats (their vertices in M'_t); empty without nodes.
std::vector<float> NodeCentres(const Model& model, int side = 0);
// Drawn radius of a key node: a fraction of the scene diagonal, times the view's node scale.
float NodeRadius(const Model& model);

// The key node under pixel (x, y) of a width x height view (origin top-left), or -1.
int PickNode(const Model& model, float x, float y, int width, int height, int side = 0);

struct NodeInfo {
  int index = -1;
  uint32_t vertex = 0;        // vertex id in the decoded I-frame
  size_t region_vertices = 0; // vertices it moves
  bool has_motion = false;    // P-frames only
  float angle_degrees = 0;    // |R| as axis-angle
  Vec3 axis = Vec3::UnitY();
  Vec3 translation = Vec3::Zero();
  // ADMM layouts: what removing it cost in the optimiser's last iteration (squared scene units
  // over its region), and its rank among the GoF's nodes (1 = cheapest); -1 / 0 when not known.
  double cost = -1;
  int cost_rank = 0;
};
// Facts about node `index` in the current frame; index -1 if there is no such node.
NodeInfo DescribeNode(const Model& model, int index, int side = 0);

// 0/1 per vertex of the current reconstruction: the control region of `node` (empty if none).
std::vector<uint8_t> RegionMask(const Model& model, int node, int side = 0);

// The drift of one control region: the RMS of the vertex errors over the vertices the node
// moves, in the current frame and in the worst frame of its GoF (nodes are per GoF).
struct RegionError {
  int node = -1;
  size_t vertices = 0;
  float rms = 0;           // current frame
  int worst_frame = -1;    // in this GoF
  float worst_rms = 0;
};
// Every region of the current frame's GoF, by node index; empty without key nodes or errors.
std::vector<RegionError> RegionErrors(const Model& model, int side = 0);
// The region after `node` in order of decreasing error in this frame (the worst when node < 0;
// after the last, the worst again); -1 without regions.
int NextWorseRegion(const Model& model, int node, int side = 0);

// Comparing: which run wins where in the current frame (B's errors at the same places): the
// body parts of a standing person, then A's control regions, those where the runs differ most
// first, and how many regions each run wins. Not valid while the frame has no A/B errors.
struct WinnerTable {
  bool valid = false;
  std::vector<Versus> parts, regions;
  int a_wins = 0, b_wins = 0;
  float largest = 0;  // the largest RMS in the table (its unit)
};
WinnerTable ComputeWinnerTable(const Model& model);

// The frame with the largest error (symmetric METRO RMS; the mean vertex distance when there is
// no METRO) in [first, end) of a result; -1 if none.
int WorstFrame(const CodingResult& result, int first, int end);
// [first, end) of the GoF holding frame t.
void GofRange(const CodingResult& result, int t, int* first, int* end);
// The error of one frame as WorstFrame ranks it.
double FrameErrorOf(const CodingResult& result, int t);

}  // namespace edmc::studio
