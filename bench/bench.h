// edmc-bench: the measurements of docs/results.md, one report per subcommand, each in one run so
// that its figures are comparable (and Draco is measured beside edmc).
#pragma once

#include <string>
#include <vector>

namespace edmc::bench {

struct Options {
  std::string data = EDMC_SHARED_DATA_DIR;
  std::vector<std::string> sequences = {"tvm/dancer", "samba"};
  int frames = 20;
  int repeats = 3;
  std::string edmc = EDMC_CLI_PATH;  // the CLI, for the subprocess measurements
  std::string out;
};

// `rd`: rate-distortion and per-frame speed of the ED codec against Draco all-intra.
std::string RdReport(const Options& o);
// `speed`: encode and decode speed, peak memory and shard throughput against Draco's tools.
std::string SpeedReport(const Options& o);
// `layouts`: key-node layouts against node count (the paper's Fig. 6), key-frame rules,
// the optimiser's time and the solver's convergence.
std::string LayoutsReport(const Options& o);
// `residuals`: residual steps, node counts, mode decision and the quality target against Draco
// all-intra qp 8..12: the bit split, drift, Hausdorff, time per frame.
std::string ResidualsReport(const Options& o);

}  // namespace edmc::bench
