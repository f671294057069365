// The key-node optimiser's choices (method.md 5; issue 17), kept apart from admm_nodes.h so that
// the encoder's settings can hold them without the optimiser's dependencies.
#pragma once

#include <cstdint>

namespace edmc {

struct AdmmSettings {
  // How many nodes go (one at a time, each priced on the current cached fit) before the next
  // P-step re-fits R, T (method.md 5: large batches priced on one fit measured 8-23% worse):
  //   balanced: 25% of the nodes while more than twice the target are left, then 10% (default:
  //             9 P-steps for 600 -> 150; as good as fine or better on the shared sequences at
  //             an eighth of the time, docs/results_issue17.md);
  //   fine:     2% throughout;
  //   single:   a P-step after every node (the paper's literal loop; slowest).
  enum class Schedule : uint8_t { kBalanced, kFine, kSingle };
  Schedule schedule = Schedule::kBalanced;
  // The scaled dual u of the augmented Lagrangian shifts the P-step's source-to-target points.
  // Off by default: measured worse on most shared sequences (docs/results_issue17.md). Removal
  // costs are priced against the undisplaced correspondences either way.
  bool dual = false;
  // Removal costs and the distortion weigh each vertex by its share of the surface area (METRO
  // integrates over area, and captures are denser where the detail is).
  bool area_weighted = true;
  // Add the target-to-source term (key-frame vertices to their nearest deformed reference
  // vertex, pairs held fixed) to the removal cost, at the solver's relative weight.
  bool target_to_source = false;
};

// "balanced", "fine", "single"; nullptr for an unknown value.
inline const char* AdmmScheduleName(AdmmSettings::Schedule s) {
  switch (s) {
    case AdmmSettings::Schedule::kBalanced: return "balanced";
    case AdmmSettings::Schedule::kFine: return "fine";
    case AdmmSettings::Schedule::kSingle: return "single";
  }
  return nullptr;
}

}  // namespace edmc
