// What the views and plots show of one coded frame beyond its mesh (no GL, no ImGui): the
// prediction before its residuals, the key frames, the ADMM removal cost of each key node and
// its colour. (A frame's motion / residual bits: SplitBits, app/common/bits_split.h, as `edmc info`.)
// `side` 0 is run A.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/studio/model.h"
#include "codec/reconstruction.h"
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
// What a P-frame's own chunks changed in its reconstruction (method.md 7), read from its bits
// so a decoded stream tells the same as an encode: the timeline's edit ticks.
struct FrameEdits {
  bool refined = false, patched = false, deleted = false;
  bool any() const { return refined || patched || deleted; }
};
FrameEdits EditsOf(const FrameInfo& f);
// Some frame of the result has an edit (the timeline then keeps a lane for the ticks).
bool HasEdits(const CodingResult& r);

// The bits plot's stacked bar of one frame, in kbit from the axis up: motion, then displacement
// (residual and refinement), then patch (patch and deleted faces); patch_top is the frame's bits.
struct BitsBar {
  double motion_top = 0, displacement_top = 0, patch_top = 0;
};
BitsBar BitsBarOf(const FrameInfo& f);

// sRGB of a face origin in the decoded view (render/palette.h): clay, green, blue.
glm::vec3 FaceOriginColor(FaceOrigin origin);
// The faces of a frame by origin, and the faces its DELF removed.
struct FaceOriginCounts {
  size_t reference = 0, refined = 0, patch = 0, deleted = 0;
};
FaceOriginCounts CountFaceOrigins(const EncodedFrame& f);
// The decoded mesh with every face in its origin's colour: each face gets its own three
// corners (a vertex shared by a refined and a reference face would blend the two colours), with
// the normals of the whole mesh, so smooth shading shows no seams. `positions` are the shown
// ones (ShownPositions), one per vertex of f.mesh. Empty when f has no tagged face.
struct OriginMesh {
  std::vector<float> positions, normals, tints;  // 3 floats per corner
  std::vector<uint32_t> indices;                 // 0, 1, 2, ...
  size_t triangles() const { return indices.size() / 3; }
};
OriginMesh MakeOriginMesh(const EncodedFrame& f, const std::vector<Vec3>& positions);

// The colormap of node costs (Turbo: blue cheap, red dear; the decoded view has no heatmap).
inline constexpr render::Colormap kNodeCostColormap = render::Colormap::kTurbo;

}  // namespace edmc::studio
