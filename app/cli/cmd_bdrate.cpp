// edmc bdrate ANCHOR.csv TEST.csv: Bjontegaard delta rate and delta PSNR (codec/metrics/bd_rate.h).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/report_file.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/core/file_util.h"
#include "codec/metrics/bd_rate.h"

namespace edmc::cli {

namespace {

CommandSpec BdrateSpec() {
  return {"bdrate", "ANCHOR.csv TEST.csv [options]",
          "Bjontegaard delta rate (the test's rate change at equal quality, %) and delta PSNR (its quality\n"
          "change at equal rate, dB) between two rate-distortion curves of 4 or more points each. Each\n"
          "needs the curves to share its interval (quality for BD-rate, rate for BD-PSNR); n/a otherwise.\n"
          "Each CSV has a header row naming its columns, then one row per RD point ('#' lines are\n"
          "skipped); `edmc eval --mpeg --json` gives every figure a row needs (scripts/bdrate_table.sh\n"
          "builds such files). The rate column is bpvf by default; --fps F reads bits and frames\n"
          "columns as Mbps at F frames per second instead (a constant factor: the BD-rate is the same).\n"
          "The quality column (dB, higher is better) is d1_psnr by default; --distortion COL takes an\n"
          "RMS error instead (e.g. rmse_seq_over_diag) as -20 log10(COL) dB. Interpolation: pchip, the\n"
          "piecewise cubic of the JCT-VC/JVET common test conditions' sheets (default), cubic,\n"
          "VCEG-M33's single cubic, or akima (Akima's spline, as scipy and the bjontegaard package).\n"
          "When the curves share less than 75 % of their quality (or log-rate) interval, a warning goes\n"
          "to stderr and into the JSON's \"warning\": the delta then rests on extrapolated shape.",
          2,
          {{"--rate", "", "COL", "rate column (default bpvf)"},
           {"--fps", "", "F", "rate in Mbps from the bits and frames columns at F frames per second"},
           {"--quality", "", "COL", "quality column in dB (default d1_psnr)"},
           {"--distortion", "", "COL", "an RMS error column, used as -20 log10(COL) dB"},
           {"--method", "", "pchip|cubic|akima", "interpolation (default pchip)"},
           {"--json", "", "FILE|-", "also write the result as JSON (- for stdout)"},
           {"--yes", "-y", "", "overwrite an existing JSON file"}}};
}

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) {
    const size_t b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// Rows of numbers under a header; a cell that is not a number (a label) reads as NaN and only
// fails if its column is used.
Expected<Table> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return BadInput(path + ": cannot open");
  Table t;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::vector<std::string> cells = SplitCsv(line);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      return BadInput(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) + " cells, the header has " +
                      std::to_string(t.columns.size()));
    std::vector<double> row;
    for (const std::string& c : cells) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      row.push_back(!c.empty() && !*end ? v : NAN);
    }
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) return BadInput(path + ": no header row");
  return t;
}

Expected<size_t> Column(const Table& t, const std::string& name, const std::string& path) {
  for (size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return i;
  return BadInput(path + ": no column '" + name + "'");
}

struct Axes {
  std::string rate = "bpvf", quality = "d1_psnr";
  bool distortion = false;  // quality is an RMS error
  double fps = 0;           // > 0: Mbps from bits and frames
};

Expected<std::vector<RdPoint>> ReadCurve(const std::string& path, const Axes& axes) {
  EDMC_ASSIGN_OR_RETURN(const Table t, ReadCsv(path));
  EDMC_ASSIGN_OR_RETURN(const size_t q, Column(t, axes.quality, path));
  std::vector<RdPoint> points;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    RdPoint p;
    if (axes.fps > 0) {
      EDMC_ASSIGN_OR_RETURN(const size_t bits, Column(t, "bits", path));
      EDMC_ASSIGN_OR_RETURN(const size_t frames, Column(t, "frames", path));
      p.rate = t.rows[r][bits] / t.rows[r][frames] * axes.fps / 1e6;
    } else {
      EDMC_ASSIGN_OR_RETURN(const size_t rate, Column(t, axes.rate, path));
      p.rate = t.rows[r][rate];
    }
    const double v = t.rows[r][q];
    p.quality = axes.distortion ? (v > 0 ? -20 * std::log10(v) : NAN) : v;
    if (!std::isfinite(p.rate) || !std::isfinite(p.quality))
      return BadInput(path + ": row " + std::to_string(r + 1) + " has no usable rate or quality");
    points.push_back(p);
  }
  return points;
}

std::string Summary(const BdResult& r, const Axes& axes, const std::string& method, size_t na, size_t nt) {
  const std::string unit = axes.fps > 0 ? "Mbps" : axes.rate;
  const std::string quality = axes.distortion ? "-20 log10(" + axes.quality + ")" : axes.quality;
  char buf[1024];
  std::snprintf(buf, sizeof buf, "anchor %zu points, test %zu points; rate %s, quality %s dB, %s interpolation\n", na, nt,
                unit.c_str(), quality.c_str(), method.c_str());
  std::string out = buf;
  if (r.rate_percent)
    std::snprintf(buf, sizeof buf,
                  "BD-rate %+.4f %%  (test against anchor at equal quality, over %.4f .. %.4f dB; negative = fewer bits)\n",
                  *r.rate_percent, r.quality_lo, r.quality_hi);
  else
    std::snprintf(buf, sizeof buf, "BD-rate n/a: %s\n", r.rate_missing.c_str());
  out += buf;
  if (r.quality_delta)
    std::snprintf(buf, sizeof buf,
                  "BD-PSNR %+.4f dB (test against anchor at equal rate, over %.6g .. %.6g %s; positive = better)\n",
                  *r.quality_delta, r.rate_lo, r.rate_hi, unit.c_str());
  else
    std::snprintf(buf, sizeof buf, "BD-PSNR n/a: %s\n", r.quality_missing.c_str());
  return out + buf;
}

std::string Json(const BdResult& r, const Axes& axes, const std::string& method) {
  using Json = nlohmann::ordered_json;
  auto number = [](const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); };
  const Json j{{"bd_rate_percent", number(r.rate_percent)},
               {"bd_psnr_db", number(r.quality_delta)},
               {"method", method},
               {"rate", axes.fps > 0 ? "mbps" : axes.rate},
               {"quality", axes.quality},
               {"distortion", axes.distortion},
               {"quality_lo", r.quality_lo},
               {"quality_hi", r.quality_hi},
               {"rate_lo", r.rate_lo},
               {"rate_hi", r.rate_hi},
               {"quality_overlap", r.quality_overlap},
               {"rate_overlap", r.rate_overlap},
               {"warning", r.warning.empty() ? Json(nullptr) : Json(r.warning)}};
  return j.dump(2) + "\n";
}

Expected<BdMethod> Method(const std::string& name) {
  if (name == "pchip") return BdMethod::kPchip;
  if (name == "cubic") return BdMethod::kCubic;
  if (name == "akima") return BdMethod::kAkima;
  return UsageError("--method expects pchip, cubic or akima (got '" + name + "')");
}

}  // namespace

int RunBdrate(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(BdrateSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  Axes axes;
  axes.rate = args->get("--rate", axes.rate);
  if (args->has("--quality") && args->has("--distortion")) return Fail(UsageError("give --quality or --distortion, not both"));
  axes.distortion = args->has("--distortion");
  axes.quality = args->get(axes.distortion ? "--distortion" : "--quality", axes.quality);
  Expected<double> fps = args->GetNumber("--fps", 0);
  if (!fps.ok()) return Fail(fps.status());
  if (args->has("--fps") && !(*fps > 0)) return Fail(UsageError("--fps expects a positive number"));
  if (args->has("--fps") && args->has("--rate")) return Fail(UsageError("give --rate or --fps, not both"));
  axes.fps = *fps;
  const std::string method = args->get("--method", "pchip");
  Expected<BdMethod> bd_method = Method(method);
  if (!bd_method.ok()) return Fail(bd_method.status());
  const std::string json = args->get("--json");
  if (Status s = CheckReportTarget(json, args->has("--yes")); !s.ok()) return Fail(s);

  Expected<std::vector<RdPoint>> anchor = ReadCurve(args->positionals()[0], axes);
  if (!anchor.ok()) return Fail(anchor.status());
  Expected<std::vector<RdPoint>> test = ReadCurve(args->positionals()[1], axes);
  if (!test.ok()) return Fail(test.status());
  Expected<BdResult> r = Bjontegaard(*anchor, *test, *bd_method);
  if (!r.ok()) return Fail(r.status());
  if (!r->warning.empty()) std::fprintf(stderr, "edmc: warning: %s\n", r->warning.c_str());
  if (json != "-") std::fputs(Summary(*r, axes, method, anchor->size(), test->size()).c_str(), stdout);
  if (Status s = WriteReport(json, Json(*r, axes, method), args->has("--yes")); !s.ok()) return Fail(s);
  return kExitOk;
}

}  // namespace edmc::cli
