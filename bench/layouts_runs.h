// The pieces of edmc-bench layouts (bench/layouts.cpp): one encode + decode + METRO per layout
// and its figures per GoF, statistics over seeds, and the report's side sections (the
// optimiser's time, the ablation of its choices, the paper's Fig. 4).
#pragma once

#include <string>
#include <vector>

#include "bench/bench.h"
#include "codec/core/status.h"
#include "codec/geometry/mesh.h"
#include "codec/settings.h"

namespace edmc::bench {

struct GofFigures {
  size_t first = 0;            // the GoF's I-frame
  double key_error = 0;        // symmetric RMS / diag of the GoF's middle frame
  double rmse = 0;             // the GoF's sequence RMSE / diag (method.md 8 over its frames)
  size_t fitted_frame = 0;     // admm: the frame the nodes were fitted to (the key, or the guard's fallback)
};

struct LayoutRun {
  double rmse = 0, mean_p = 0, mean_key = 0, bpvf = 0;
  double encode_seconds = 0, admm_seconds = 0;
  std::vector<GofFigures> gofs;
  std::vector<Vec3> first_nodes;  // the first GoF's key nodes, on its decoded I-frame
};

struct Stats {
  double mean = 0, min = 0, max = 0;
};
Stats Over(const std::vector<double>& values);
Stats Over(const std::vector<LayoutRun>& runs, double (*figure)(const LayoutRun&));

// The paper's codec at GoF 10, qp 10 with `nodes` key nodes laid by `layout` from `seed`.
EncoderSettings Paper(int nodes, EncoderSettings::NodeLayout layout, int seed);

// Encodes, decodes and evaluates `frames` (progress on stderr, prefixed with `name`).
Expected<LayoutRun> RunLayout(const std::string& name, const std::vector<Mesh>& frames, const EncoderSettings& s);

// Optimiser time on dancer's first GoF (600 -> 150), --threads 1, against the uniform encode of
// the same GoF timed back to back, for each schedule.
std::string OptimiserTime(const Options& o);
// Each choice of the optimiser (schedule, dual, area weighting, target-to-source)
// switched on or off alone, sequence RMSE on the ablation sequences at 150 nodes.
std::string Ablation(const Options& o);
// The paper's Fig. 4: the share of nodes on head/torso against limbs for admm and uniform on
// dancer's first GoF, as CSVs for scripts/node_split.py and scripts/plot_layouts.sh.
std::string Fig4(const Options& o);

}  // namespace edmc::bench
