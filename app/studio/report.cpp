#include "app/studio/report.h"

#include <nlohmann/json.hpp>

#include "app/studio/caption.h"
#include "app/studio/focus.h"
#include "app/studio/model_queries.h"

namespace edmc::studio {

namespace {

using nlohmann::json;

json RunJson(const Run& r) {
  return {{"id", r.id},
          {"name", r.name},
          {"codec", r.intra() ? "draco" : "edmc"},
          {"qp", r.settings.iframe.qp},
          {"bpvf", r.bpvf},
          {"evaluated", r.evaluated},
          {"rmse", r.rmse},
          {"rmse_percent_diag", 100 * r.rmse_over_diag},
          {"iframes", r.iframes()},
          {"pframes", r.pframes()},
          {"fixed_gofs", !r.intra() && !r.settings.mode_decision}};
}

json FrameJson(const Model& m, int side) {
  const EncodedFrame* f = m.coded_frame(side);
  if (!f) return nullptr;
  json j = {{"type", std::string(1, FrameTypeLetter(f->info.type))}, {"gof", f->info.gof}, {"bits", f->info.bits}};
  if (const WorstPoint* w = CurrentWorstPoint(m, side); w && w->valid)
    j["worst_point"] = {{"distance", w->distance},
                        {"percent_diag", m.diag() > 0 ? 100 * w->distance / m.diag() : 0},
                        {"direction", w->on_source ? "source -> decoded (missing surface)"
                                                   : "decoded -> source (surface off the source)"}};
  return j;
}

json ScaleJson(const Model& m) {
  const HeatRange range = CurrentHeatRange(m);
  const double diag = m.diag();
  json j = {{"locked", HeatLocked(m)},
            {"lock_percent_diag", 100 * m.view.lock_fraction},
            {"min", range.min},
            {"max", range.max},
            {"max_percent_diag", diag > 0 ? 100 * range.max / diag : 0},
            {"unit", "% of the bbox diagonal"}};
  if (m.comparing()) {
    j["diff_shown"] = m.view.ab_diff;
    j["diff_range"] = m.ab.range_decoded;
    j["diff_range_source"] = m.ab.range_source;
    j["diff_range_percent_diag"] = diag > 0 ? 100 * m.ab.range_decoded / diag : 0;
    j["diff_range_fixed_for_pair"] = m.ab.range_fixed;
  }
  return j;
}

json WinnersJson(const Model& m) {
  const WinnerTable t = ComputeWinnerTable(m);
  if (!t.valid) return nullptr;
  const double diag = m.diag() > 0 ? m.diag() : 1;
  auto rows = [&](const std::vector<Versus>& list) {
    json out = json::array();
    for (const Versus& v : list)
      out.push_back({{"name", v.name},
                     {"node", v.node},
                     {"rms_a_percent_diag", 100 * v.rms_a / diag},
                     {"rms_b_percent_diag", 100 * v.rms_b / diag},
                     {"winner", std::string(1, v.winner())},
                     {"margin", v.margin()}});
    return out;
  };
  return {{"frame", m.frame()}, {"parts", rows(t.parts)}, {"regions", rows(t.regions)},
          {"a_wins", t.a_wins}, {"b_wins", t.b_wins}};
}

json PairingJson(const Model& m) {
  const DracoPairFigures f = ShownDracoPair(m);
  if (!f.shown) return nullptr;
  json probes = json::array();
  for (const auto& [qp, v] : m.draco_pair.probes) probes.push_back({qp, v});
  return {{"match", f.match == DracoMatch::kQuality ? "quality" : "rate"},
          {"qp", f.qp},
          {"draco_bpvf", f.draco_bpvf},
          {"draco_rmse", f.draco_rmse},
          {"draco_rmse_percent_diag", 100 * f.draco_rmse_over_diag},
          {"edmc_bpvf", f.edmc_bpvf},
          {"edmc_rmse", f.edmc_rmse},
          {"edmc_rmse_percent_diag", 100 * f.edmc_rmse_over_diag},
          {"bits_ratio", f.bits_ratio},
          {"rmse_ratio", f.rmse_ratio},
          {"below_fair_qp", f.below_fair},
          {"probes", probes},
          {"text", DracoPairText(m)}};
}

}  // namespace

std::string StudioReportJson(const Model& m) {
  json j;
  j["sequence"] = m.sequence ? m.sequence->name : "";
  j["frame"] = m.frame();
  j["frame_count"] = m.frame_count();
  j["comparing"] = m.comparing();
  j["present"] = m.present;
  j["frames"] = {{"a", FrameJson(m, 0)}, {"b", m.comparing() ? FrameJson(m, 1) : json(nullptr)}};
  json runs;
  for (int side = 0; side < 2; ++side)
    if (const Run* r = m.runs.Find(side ? m.runs.b : m.runs.a); r && (side == 0 || m.comparing())) {
      runs[side ? "b" : "a"] = RunJson(*r);
      if (const CodingResult* res = m.result_of(side)) runs[side ? "b" : "a"]["bits"] = 8 * res->stream_bytes;
    }
  j["runs"] = runs;
  j["scale"] = ScaleJson(m);
  j["caption"] = {{"lines", m.caption_shown}, {"drawn", m.present && !m.caption_shown.empty()}};
  j["draco_pairing"] = PairingJson(m);
  j["winner_table"] = WinnersJson(m);
  return j.dump(2) + "\n";
}

}  // namespace edmc::studio
