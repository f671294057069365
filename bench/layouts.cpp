// edmc-bench layouts: the key-node layouts (issues 8 and 17; the paper's Fig. 4 and Fig. 6) on
// prediction alone (the paper's codec: no residuals, fixed GoFs), GoF 10, qp 10, every GoF of
// every sequence. Uniform is measured over several farthest-point seeds (its noise: mean and
// min-max), simplify and admm once each; errors are METRO's symmetric RMS (method.md 8) on the
// sequence, on each GoF and on each GoF's key frame; the optimiser's time per GoF beside the
// uniform encode of the same GoFs, in the same run.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bench/bench.h"
#include "bench/layouts_runs.h"
#include "codec/io/sequence.h"

namespace edmc::bench {

namespace {

std::string Num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4e", x);
  return b;
}

std::string Pct(double ratio) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f%%", 100 * (ratio - 1));
  return b;
}

// "mean [min-max]" of one figure over the seeds.
std::string Spread(const std::vector<LayoutRun>& seeds, double (*figure)(const LayoutRun&)) {
  const Stats s = Over(seeds, figure);
  return Num(s.mean) + " [" + Num(s.min) + "-" + Num(s.max) + "]";
}

double Rmse(const LayoutRun& r) { return r.rmse; }
double MeanP(const LayoutRun& r) { return r.mean_p; }
double MeanKey(const LayoutRun& r) { return r.mean_key; }

struct Row {
  int nodes = 0;
  std::vector<LayoutRun> uniform;  // one per seed
  LayoutRun simplify, admm;
};

std::string SequenceTable(const std::string& name, const std::vector<Row>& rows, size_t frames, size_t gofs) {
  std::ostringstream out;
  out << "\n#### " << name << " (" << frames << " frames, " << gofs << " GoFs)\n\n"
      << "| nodes | uniform RMSE/diag, mean [min-max] over seeds | simplify | admm | admm vs uniform mean "
         "| uniform key frame | admm key frame | uniform mean P | admm mean P | admm optimiser s/GoF | uniform encode s/GoF |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const double mean = Over(r.uniform, Rmse).mean;
    out << "| " << r.nodes << " | " << Spread(r.uniform, Rmse) << " | " << Num(r.simplify.rmse) << " | **"
        << Num(r.admm.rmse) << "** | " << Pct(r.admm.rmse / mean) << " | " << Spread(r.uniform, MeanKey) << " | "
        << Num(r.admm.mean_key) << " | " << Spread(r.uniform, MeanP) << " | " << Num(r.admm.mean_p) << " | ";
    char t[64];
    std::snprintf(t, sizeof t, "%.2f | %.2f |\n", r.admm.admm_seconds / double(gofs),
                  r.uniform.front().encode_seconds / double(gofs));
    out << t;
  }
  return out.str();
}

// Per GoF at one node count: the key frame and the whole GoF, uniform's spread against admm.
std::string GofTable(const std::string& name, const Row& r) {
  std::ostringstream out;
  out << "\n" << name << ", " << r.nodes << " nodes, per GoF (symmetric RMS / diag; key = the GoF's middle frame):\n\n"
      << "| GoF | uniform key, mean [min-max] | admm key | uniform GoF RMSE | admm GoF RMSE | admm fitted to |\n"
         "|---|---|---|---|---|---|\n";
  for (size_t g = 0; g < r.admm.gofs.size(); ++g) {
    std::vector<double> key, gof;
    for (const LayoutRun& u : r.uniform) key.push_back(u.gofs[g].key_error), gof.push_back(u.gofs[g].rmse);
    const Stats k = Over(key), e = Over(gof);
    const GofFigures& a = r.admm.gofs[g];
    out << "| " << a.first << " | " << Num(k.mean) << " [" << Num(k.min) << "-" << Num(k.max) << "] | "
        << Num(a.key_error) << " | " << Num(e.mean) << " [" << Num(e.min) << "-" << Num(e.max) << "] | " << Num(a.rmse)
        << " | frame " << a.fitted_frame << " |\n";
  }
  return out.str();
}

// The paper's Fig. 6 as data for scripts/plot_layouts.sh: nodes, uniform mean, min, max, simplify, admm.
void WriteFig6(const std::string& dir, const std::string& name, const std::vector<Row>& rows) {
  if (dir.empty()) return;
  std::string file = name;
  std::replace(file.begin(), file.end(), '/', '_');
  std::ofstream out(dir + "/fig6_" + file + ".dat");
  out << "# nodes uniform_mean uniform_min uniform_max simplify admm (sequence RMSE / diag)\n";
  for (const Row& r : rows) {
    const Stats u = Over(r.uniform, Rmse);
    out << r.nodes << " " << u.mean << " " << u.min << " " << u.max << " " << r.simplify.rmse << " " << r.admm.rmse << "\n";
  }
}

struct SequenceResult {
  std::string table;
  bool admm_wins = true;  // below uniform's seed mean and below simplify at every count
  std::vector<Row> rows;
};

Expected<SequenceResult> MeasureSequence(const std::string& name, const std::vector<Mesh>& frames,
                                         const std::vector<int>& counts, int seeds, const std::string& plots) {
  SequenceResult res;
  std::string gof_tables;
  for (int n : counts) {
    Row r;
    r.nodes = n;
    for (int seed = 0; seed < seeds; ++seed) {
      EDMC_ASSIGN_OR_RETURN(LayoutRun u, RunLayout(name, frames, Paper(n, EncoderSettings::NodeLayout::kUniform, seed)));
      r.uniform.push_back(std::move(u));
    }
    EDMC_ASSIGN_OR_RETURN(r.simplify, RunLayout(name, frames, Paper(n, EncoderSettings::NodeLayout::kSimplify, 0)));
    EDMC_ASSIGN_OR_RETURN(r.admm, RunLayout(name, frames, Paper(n, EncoderSettings::NodeLayout::kAdmm, 0)));
    const bool wins = r.admm.rmse < Over(r.uniform, Rmse).mean && r.admm.rmse < r.simplify.rmse;
    if (n >= 100 && n <= 200) res.admm_wins = res.admm_wins && wins;
    if (n == 150) gof_tables += GofTable(name, r);
    res.rows.push_back(std::move(r));
  }
  res.table = SequenceTable(name, res.rows, frames.size(), res.rows.front().admm.gofs.size()) + gof_tables;
  WriteFig6(plots, name, res.rows);
  return res;
}

// Done-when: admm with at most 85% of the nodes reaches uniform's seed-mean error at `base`.
std::string FewerNodes(const std::string& name, const std::vector<Mesh>& frames, const Row& base) {
  const int fewer = base.nodes * 85 / 100;
  Expected<LayoutRun> a = RunLayout(name, frames, Paper(fewer, EncoderSettings::NodeLayout::kAdmm, 0));
  if (!a.ok()) return "| " + name + " | failed: " + a.status().message() + " |\n";
  const double mean = Over(base.uniform, Rmse).mean;
  return "| " + name + " | " + Num(mean) + " | " + std::to_string(fewer) + " | " + Num(a->rmse) + " | " +
         Pct(a->rmse / mean) + " |\n";
}

bool Has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

std::string LayoutsReport(const Options& o) {
  std::ostringstream out;
  out << "Prediction alone (the paper's codec: `--residual off --max-drift 0 --no-mode-decision`), GoF 10, qp 10,\n"
         "R/T Huffman float32. RMSE is the sequence RMSE (method.md 8) over the bbox diagonal; key frame is the mean\n"
         "over GoFs of the symmetric RMS of each GoF's middle frame; mean P the mean over P-frames. Uniform over "
      << o.seeds << " farthest-point seeds (0.." << o.seeds - 1 << "), simplify and admm (default settings) once.\n";
  bool all_win = true;
  std::string fewer = "\n### admm with 85% of the nodes against uniform's seed mean (sequence RMSE / diag)\n\n"
                      "| sequence | uniform 150, seed mean | admm nodes | admm | admm vs uniform |\n|---|---|---|---|---|\n";
  const std::vector<int> counts = o.node_counts.empty() ? std::vector<int>{100, 150, 200} : o.node_counts;
  for (const std::string& name : o.sequences) {
    Expected<Sequence> seq = LoadSequence(o.data + "/" + name, FrameRange{0, o.frames_set ? o.frames : -1, 1});
    if (!seq.ok()) return out.str() + "layouts: " + seq.status().message() + "\n";
    Expected<SequenceResult> r = MeasureSequence(name, seq->frames, counts, o.seeds, o.plots);
    if (!r.ok()) return out.str() + "layouts: " + name + ": " + r.status().message() + "\n";
    out << r->table;
    all_win = all_win && r->admm_wins;
    for (const Row& row : r->rows)
      if (row.nodes == 150 && (name == "tvm/dancer" || name == "samba")) fewer += FewerNodes(name, seq->frames, row);
  }
  out << fewer;
  out << "\nadmm below uniform's seed mean and below simplify at every count in 100..200 on every sequence: "
      << (all_win ? "yes" : "no") << "\n";
  if (Has(o.sections, "time")) out << OptimiserTime(o);
  if (Has(o.sections, "ablation")) out << Ablation(o);
  if (Has(o.sections, "fig4")) out << Fig4(o);
  return out.str();
}

}  // namespace edmc::bench
