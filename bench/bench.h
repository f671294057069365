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
  std::string stream;                // decode: --stream FILE instead of encoding each sequence
  bool frames_set = false;  // --frames given (layouts: every frame otherwise)
  // layouts only:
  int seeds = 4;                     // --seeds: uniform's farthest-point seeds 0..N-1
  std::vector<int> node_counts;      // --nodes A,B: the counts of the protocol (default 100,150,200)
  std::string plots;                 // --plots DIR: Fig. 4/6 data files for scripts/plot_layouts.sh
  // --sections: side sections after the protocol: time (optimiser vs uniform encode), ablation
  // (the optimiser's choices one at a time), fig4 (node CSVs); "none" for the protocol alone.
  std::vector<std::string> sections = {"time", "ablation", "fig4"};
  std::vector<std::string> ablation = {"tvm/dancer", "tvm/basketball_player", "samba_tvm"};  // --ablation-seq
  bool slow = false;                 // --slow: also time the single-removal schedule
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
// `closest`: closest points, TriangleBvh against a plain Embree scene (build and query times).
std::string ClosestReport(const Options& o);
// `decode`: the decoder's time per frame on one core, in memory (I-frame, P-frames).
std::string DecodeReport(const Options& o);
// `edits`: reconstructions that follow the capture (refinement, patches, deleted faces) against
// Draco all-intra qp 8..12 and the codec without them; the open-loop oracles on dancer.
std::string EditsReport(const Options& o);

}  // namespace edmc::bench
