// --report FILE.json: what the picture shows, in figures a test or a script can read instead of
// looking at pixels: the frame and its type per run, the heatmap's scale (lock, range, unit) and
// the A - B range, the caption's text and figures, the Draco pairing (qp, bits, RMSE), the
// per-region winner table and the worst point. Written next to the screenshot, from the same
// Model the frame was drawn from.
#pragma once

#include <string>

#include "app/studio/model.h"

namespace edmc::studio {

// The report of the frame last drawn, as JSON text (a trailing newline).
std::string StudioReportJson(const Model& model);

}  // namespace edmc::studio
