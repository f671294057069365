// What the views and plots show of one coded frame beyond its mesh (no GL, no ImGui): the
// prediction before its residuals, the key frames, the ADMM removal cost of each key node and
// its colour. (A frame's motion / residual bits: SplitBits, app/common/bits_split.h, as `edmc info`.)
// `side` 0 is run A.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/studio/model.h"
#include "render/colormap.h"

namespace edmc::studio {

// The frame has the prediction GT(M'_{t-1}) before residuals (a P-frame that sent residuals).
bool HasPrediction(const EncodedFrame& f);
// The positions the decoded view draws: the prediction before the residuals when that is asked
// for (ViewSettings::decoded_before_residual) and known, else M'_t. Null without a frame.
const std::vector<Vec3>* ShownPositions(const Model& model, int side = 0);
// The heatmap's unsigned values: the error before the residuals when asked for
// (error_before_residual), known and the heatmap is not signed, else the error of M'_t. Null
// when there is none.
const std::vector<float>* ShownErrors(const Model& model, int side = 0);
// X: both views to the prediction before the residuals, or (if either shows it) both back.
void ToggleBeforeResidual(ViewSettings& view);
// Whether a view shows the prediction before the residuals (asked for and known for this frame).
bool ShowsBeforeResidual(const Model& model, int side, bool error_view);

// The key frame of the GoF holding frame t (the frame its optimised nodes were fitted to), -1
// if it has none (uniform or simplify layouts, carried sets, all-intra).
int KeyFrameOfGof(const CodingResult& r, int t);
// Frame t is the key frame of its GoF.
bool IsKeyFrame(const CodingResult& r, int t);

// The removal cost of every key node of the current frame's GoF (EncodedFrame::node_cost of its
// I-frame, in node order), empty when not known or not matching the nodes.
std::vector<double> NodeCosts(const Model& model, int side = 0);
// The colour ends of the node-cost legend: the cheapest and the dearest positive cost.
struct CostScale {
  double lo = 0, hi = 0;
  bool valid() const { return hi > 0 && hi >= lo; }
};
CostScale CostScaleOf(const std::vector<double>& costs);
// Where a cost lies on the legend, 0 (cheapest) to 1 (dearest), on a log scale: costs span
// orders of magnitude between a flat back and a bending elbow.
float CostPosition(double cost, const CostScale& scale);
// sRGB per node (3 floats each) for the glyphs: the costs through `map`; empty without costs.
std::vector<float> NodeCostColors(const std::vector<double>& costs, render::Colormap map);
// The key nodes of the current frame as CSV (header first): node, vertex (in the decoded
// I-frame), x, y, z (in the frame as shown), region_vertices, cost (empty when not known). For
// counting where an optimised layout puts its nodes (scripts/node_split.py).
std::string NodesCsv(const Model& model, int side = 0);
// The colormap of node costs (Turbo: blue cheap, red dear; the decoded view has no heatmap).
inline constexpr render::Colormap kNodeCostColormap = render::Colormap::kTurbo;

}  // namespace edmc::studio
