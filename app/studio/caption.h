// What the presentation caption (and the video's, and the report's) says, without ImGui: for the
// shown run and B while comparing, its settings, rate and error relative to the bbox diagonal,
// and how it compares with Draco all-intra. Draco is compared fairly: paired by the Draco demo
// at equal quality, "Draco needs N x the bits for this quality"; paired at equal rate, how much
// more error for the bits, flagged when Draco's qp falls below kFairDracoQp; unpaired, Draco at
// the run's own qp with Draco's RMSE there beside its rate.
#pragma once

#include <string>
#include <vector>

#include "app/studio/model.h"

namespace edmc::studio {

// The Draco demo's pairing of the shown pair, when A and B are the runs it paired.
struct DracoPairFigures {
  bool shown = false;
  DracoMatch match = DracoMatch::kQuality;
  int qp = 0;
  double draco_bpvf = 0, draco_rmse = 0, draco_rmse_over_diag = 0;
  double edmc_bpvf = 0, edmc_rmse = 0, edmc_rmse_over_diag = 0;
  double bits_ratio = 0;   // Draco's bits over edmc's
  double rmse_ratio = 0;   // Draco's RMSE over edmc's
  bool below_fair = false; // Draco's qp below kFairDracoQp (a straw man)
};
DracoPairFigures ShownDracoPair(const Model& m);

// "Equal quality: Draco needs 2.9x the bits (qp 10: 25.1 vs 8.79 bpvf, RMSE 0.0180 % vs 0.0195 %
// of diag)", or the equal-rate wording; empty without a shown pairing.
std::string DracoPairText(const Model& m);

// One line per shown run (A, then B while comparing), each as wordings from the longest to the
// shortest: a line too long for the room drops words before figures.
std::vector<std::vector<std::string>> CaptionLines(const Model& m);

// "2.9x" (or "12x" from 10 on).
std::string RatioText(double x);

}  // namespace edmc::studio
