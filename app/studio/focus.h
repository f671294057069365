// Going to the error (no GL): the camera turned and zoomed to an unoccluded view of a control
// region or of the frame's worst point (render/view_choice.h), like Blender's "frame selected".
#pragma once

#include "app/studio/model.h"

namespace edmc::studio {

// The worst point of the current frame for run `side` (either direction), null if none.
const WorstPoint* CurrentWorstPoint(const Model& m, int side = 0);

// Turns and zooms the camera onto run `side`'s control region `node` in the current frame, from
// the direction that hides least of it; false if there is no such region.
bool FrameRegion(Model& m, int side, int node);
// The same for the worst point of the current frame (its neighbourhood on its own surface),
// and selects the control region of the decoded vertex nearest to it; false if there is none.
bool FocusWorstPoint(Model& m, int side = 0);
// "." : the selected region, else the worst point.
bool FrameSelection(Model& m);

}  // namespace edmc::studio
