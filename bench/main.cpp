// edmc-bench: the measurements of docs/results.md (see bench.h).
//
//   edmc-bench rd    [--data DIR] [--seq NAME[,NAME]] [--frames N] [--out FILE]
//   edmc-bench speed [--data DIR] [--repeats N] [--edmc PATH] [--out FILE]
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "bench/bench.h"
#include "codec/core/file_util.h"

namespace {

using namespace edmc;
using namespace edmc::bench;

const char kUsage[] =
    "usage: edmc-bench rd|speed|layouts|residuals [--data DIR] [--seq A,B] [--frames N] [--repeats N] [--edmc PATH] [--out FILE]\n";

bool ParseOptions(int argc, char** argv, Options* o) {
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&](std::string* v) { return i + 1 < argc ? (*v = argv[++i], true) : false; };
    std::string v;
    if (a == "--data" && next(&v)) o->data = v;
    else if (a == "--out" && next(&v)) o->out = v;
    else if (a == "--edmc" && next(&v)) o->edmc = v;
    else if (a == "--frames" && next(&v)) o->frames = std::atoi(v.c_str());
    else if (a == "--repeats" && next(&v)) o->repeats = std::atoi(v.c_str());
    else if (a == "--seq" && next(&v)) {
      o->sequences.clear();
      std::stringstream ss(v);
      for (std::string s; std::getline(ss, s, ',');) o->sequences.push_back(s);
    } else {
      return false;
    }
  }
  return o->frames > 1 && o->repeats >= 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const std::string mode = argc > 1 ? argv[1] : "";
  if ((mode != "rd" && mode != "speed" && mode != "layouts" && mode != "residuals") || !ParseOptions(argc, argv, &o))
    return std::fputs(kUsage, stderr), 1;
  std::string report = "Command: `edmc-bench";
  for (int i = 1; i < argc; ++i) report += std::string(" ") + argv[i];
  report += "`\n\n" + (mode == "rd" ? RdReport(o) : mode == "speed" ? SpeedReport(o) : mode == "layouts" ? LayoutsReport(o) : ResidualsReport(o));
  std::fputs(report.c_str(), stdout);
  if (!o.out.empty()) {
    Status s = WriteFileAtomic(o.out, report, true);
    if (!s.ok()) return std::fprintf(stderr, "edmc-bench: %s\n", s.message().c_str()), 4;
  }
  return 0;
}
