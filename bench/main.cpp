// edmc-bench: the measurements of docs/results.md (see bench.h).
//
//   edmc-bench rd    [--data DIR] [--seq NAME[,NAME]] [--frames N] [--out FILE]
//   edmc-bench speed [--data DIR] [--repeats N] [--edmc PATH] [--out FILE]
//   edmc-bench decode [--seq ...] [--frames N (default 10)] [--repeats N] [--stream FILE]
//   edmc-bench closest [--seq NAME] [--repeats N]
//   edmc-bench edits [--seq ...] [--frames N (default 10)] [--out FILE]
//   edmc-bench layouts [--data DIR] [--seq ...] [--frames N] [--seeds N] [--nodes A,B] [--plots DIR]
//                      [--sections time,ablation,fig4|none] [--ablation-seq A,B] [--slow] [--out FILE]
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "codec/core/file_util.h"

namespace {

using namespace edmc;
using namespace edmc::bench;

const char kUsage[] =
    "usage: edmc-bench rd|speed|layouts|residuals|edits|decode|closest [--data DIR] [--seq A,B] [--frames N] [--repeats N] [--edmc PATH] [--out FILE]\n"
    "       layouts also: [--seeds N] [--nodes A,B] [--plots DIR] [--sections time,ablation,fig4|none] [--ablation-seq A,B] [--slow]\n";

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string s; std::getline(ss, s, ',');) out.push_back(s);
  return out;
}

bool ParseOptions(int argc, char** argv, Options* o) {
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&](std::string* v) { return i + 1 < argc ? (*v = argv[++i], true) : false; };
    std::string v;
    if (a == "--data" && next(&v)) o->data = v;
    else if (a == "--out" && next(&v)) o->out = v;
    else if (a == "--edmc" && next(&v)) o->edmc = v;
    else if (a == "--stream" && next(&v)) o->stream = v;
    else if (a == "--frames" && next(&v)) o->frames = std::atoi(v.c_str()), o->frames_set = true;
    else if (a == "--seeds" && next(&v)) o->seeds = std::atoi(v.c_str());
    else if (a == "--plots" && next(&v)) o->plots = v;
    else if (a == "--slow") o->slow = true;
    else if (a == "--nodes" && next(&v)) {
      o->node_counts.clear();
      for (const std::string& n : Split(v)) o->node_counts.push_back(std::atoi(n.c_str()));
    } else if (a == "--sections" && next(&v)) o->sections = Split(v);
    else if (a == "--ablation-seq" && next(&v)) o->ablation = Split(v);
    else if (a == "--repeats" && next(&v)) o->repeats = std::atoi(v.c_str());
    else if (a == "--seq" && next(&v)) o->sequences = Split(v);
    else {
      return false;
    }
  }
  for (int n : o->node_counts)
    if (n < 4) return false;
  return o->frames > 1 && o->repeats >= 1 && o->seeds >= 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "layouts") o.sequences = {"samba", "samba_tvm", "cesiumman", "tvm/dancer", "tvm/basketball_player"};
  if (mode == "edits") o.sequences = {"tvm/dancer", "tvm/basketball_player", "samba", "samba_tvm", "cesiumman"}, o.frames = 10;
  if (mode == "decode") o.sequences = {"tvm/dancer"}, o.frames = 10, o.repeats = 9;
  if (mode == "closest") o.sequences = {"tvm/dancer"}, o.repeats = 5;
  if ((mode != "rd" && mode != "speed" && mode != "layouts" && mode != "residuals" && mode != "edits" && mode != "decode" &&
       mode != "closest") ||
      !ParseOptions(argc, argv, &o))
    return std::fputs(kUsage, stderr), 1;
  std::string report = "Command: `edmc-bench";
  for (int i = 1; i < argc; ++i) report += std::string(" ") + argv[i];
  report += "`\n\n" + (mode == "rd" ? RdReport(o) : mode == "speed" ? SpeedReport(o) : mode == "layouts" ? LayoutsReport(o)
                                            : mode == "edits" ? EditsReport(o) : mode == "decode" ? DecodeReport(o)
                                            : mode == "closest" ? ClosestReport(o)
                                            : ResidualsReport(o));
  std::fputs(report.c_str(), stdout);
  if (!o.out.empty()) {
    Status s = WriteFileAtomic(o.out, report, true);
    if (!s.ok()) return std::fprintf(stderr, "edmc-bench: %s\n", s.message().c_str()), 4;
  }
  return 0;
}
