#include "app/studio/caption.h"

#include <cstdio>

#include "app/studio/controller.h"
#include "app/studio/jobs.h"
#include "app/studio/ui/format.h"

namespace edmc::studio {

std::string RatioText(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x >= 10 ? "%.0fx" : "%.1fx", x);
  return buf;
}

DracoPairFigures ShownDracoPair(const Model& m) {
  DracoPairFigures f;
  const DracoPairing& p = m.draco_pair;
  if (!m.comparing() || p.edmc < 0 || p.draco < 0) return f;
  const bool straight = m.runs.a == p.edmc && m.runs.b == p.draco, swapped = m.runs.a == p.draco && m.runs.b == p.edmc;
  const Run* e = m.runs.Find(p.edmc);
  const Run* d = m.runs.Find(p.draco);
  if (!(straight || swapped) || !e || !d || !(e->bpvf > 0)) return f;
  f.shown = true;
  f.match = p.match;
  f.qp = d->settings.iframe.qp;
  f.draco_bpvf = d->bpvf, f.draco_rmse = d->rmse, f.draco_rmse_over_diag = d->rmse_over_diag;
  f.edmc_bpvf = e->bpvf, f.edmc_rmse = e->rmse, f.edmc_rmse_over_diag = e->rmse_over_diag;
  f.bits_ratio = d->bpvf / e->bpvf;
  f.rmse_ratio = e->rmse > 0 ? d->rmse / e->rmse : 0;
  f.below_fair = f.qp < kFairDracoQp;
  return f;
}

std::string DracoPairText(const Model& m) {
  const DracoPairFigures f = ShownDracoPair(m);
  if (!f.shown) return "";
  const std::string qp = "qp " + std::to_string(f.qp);
  const std::string figures = FormatValue(f.draco_bpvf) + " vs " + FormatValue(f.edmc_bpvf) + " bpvf, RMSE " +
                              FormatPercent(f.draco_rmse_over_diag) + " vs " + FormatPercent(f.edmc_rmse_over_diag) +
                              " of diag";
  if (f.match == DracoMatch::kQuality)
    return "Equal quality: Draco needs " + RatioText(f.bits_ratio) + " the bits (" + qp + ": " + figures + ")";
  std::string text = "Equal rate: Draco has " + RatioText(f.rmse_ratio) + " the error (" + qp + ": " + figures + ")";
  if (f.below_fair) text += "; Draco below qp " + std::to_string(kFairDracoQp) + " is a straw man";
  return text;
}

namespace {

// The line of run `r` (`other`: the other run of a comparison, or null), longest wording first.
std::vector<std::string> CaptionOf(const Model& m, const Run& r, const Run* other, const std::string& tag,
                                   const DracoPairFigures& pair) {
  const std::string name = DescribeSettings(r.settings);
  const std::string short_name = r.intra() ? name : name.substr(0, name.find(", qp"));
  const std::string bpvf = FormatValue(r.bpvf) + " bpvf";
  const std::string rmse = r.evaluated ? "RMSE " + FormatPercent(r.rmse_over_diag) + " of diag" : "";
  const std::string rmse_short = r.evaluated ? "RMSE " + FormatPercent(r.rmse_over_diag) : "";
  std::string ratio_long, ratio_short;
  if (pair.shown && r.intra()) {
    // The demo's Draco run: what it costs for edmc's quality, or its error at edmc's rate.
    if (pair.match == DracoMatch::kQuality) {
      ratio_short = "needs " + RatioText(pair.bits_ratio) + " the bits for this quality";
    } else {
      char rate[32];
      std::snprintf(rate, sizeof rate, "%.0f %%", 100 * pair.bits_ratio);
      ratio_short = RatioText(pair.rmse_ratio) + " the error at " + rate + " of the rate";
      if (pair.below_fair) ratio_short += " (qp < " + std::to_string(kFairDracoQp) + ": coarse)";
    }
    ratio_long = ratio_short;
  } else if (const Run* draco = m.runs.Find(DracoRunAt(m, r.settings.iframe.qp));
             draco && !pair.shown && !r.intra() && r.bpvf > 0) {
    // Draco at the same qp: smaller, but say that Draco's error is lower there.
    ratio_short = RatioText(draco->bpvf / r.bpvf) + " smaller than Draco qp " + std::to_string(r.settings.iframe.qp);
    ratio_long = ratio_short + " (" + FormatValue(draco->bpvf) + " bpvf";
    if (draco->evaluated) ratio_long += ", RMSE " + FormatPercent(draco->rmse_over_diag);
    ratio_long += ")";
    if (draco->evaluated) ratio_short += " (RMSE " + FormatPercent(draco->rmse_over_diag) + ")";
  } else if (r.intra() && other && !other->intra() && other->evaluated && r.evaluated && other->rmse > 0) {
    ratio_short = RatioText(r.rmse / other->rmse) + " the error, " + RatioText(r.bpvf / other->bpvf) + " the bits";
    ratio_long = ratio_short;
  }
  auto line = [&](const std::string& who, const std::string& ratio, const std::string& error) {
    std::string out = tag + who + ":   " + bpvf;
    if (!error.empty()) out += ",   " + error;
    if (!ratio.empty()) out += ",   " + ratio;
    return out;
  };
  return {line(name, ratio_long, rmse), line(name, ratio_short, rmse), line(short_name, ratio_short, rmse),
          line(short_name, ratio_short, rmse_short), line(r.intra() ? "Draco" : "edmc", ratio_short, rmse_short)};
}

}  // namespace

std::vector<std::vector<std::string>> CaptionLines(const Model& m) {
  std::vector<std::vector<std::string>> lines;
  const Run* a = m.runs.Find(m.runs.a);
  const Run* b = m.comparing() ? m.runs.Find(m.runs.b) : nullptr;
  const DracoPairFigures pair = ShownDracoPair(m);
  if (a) lines.push_back(CaptionOf(m, *a, b, b ? "A  " : "", pair));
  if (b) lines.push_back(CaptionOf(m, *b, a, "B  ", pair));
  return lines;
}

}  // namespace edmc::studio
