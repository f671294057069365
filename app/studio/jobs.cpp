#include "app/studio/jobs.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "codec/geometry/bvh.h"
#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/metrics/evaluation.h"
#include "codec/core/file_util.h"

namespace edmc::studio {

namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string ShortName(const std::string& input) {
  std::filesystem::path p(input);
  while (!p.empty() && p.filename().empty()) p = p.parent_path();  // "dir/" -> "dir"
  const std::string name = p.filename().string();
  return name.empty() ? input : name;
}

// METRO errors of a reconstruction against its source, into `r`.
Status Evaluate(const std::vector<Mesh>& source, const MetricOptions& metrics, Progress& progress, CodingResult* r) {
  auto t0 = Clock::now();
  std::vector<const Mesh*> decoded;
  std::vector<FrameInfo> infos;
  for (const EncodedFrame& f : r->frames) {
    decoded.push_back(&f.mesh);
    infos.push_back(f.info);
  }
  EDMC_ASSIGN_OR_RETURN(SequenceEvaluation e,
                        EvaluateSequence(source, decoded, infos, 8 * r->stream_bytes, metrics, &progress));
  r->frame_errors.clear();
  for (const FrameEvaluation& f : e.frames) r->frame_errors.push_back(f.error);
  r->summary = e.summary;
  r->evaluated = true;
  r->evaluate_seconds = SecondsSince(t0);
  return Status::Ok();
}

// The per-vertex heatmaps of both directions (ComputeHeatmaps), timed.
Status Heatmaps(const std::vector<Mesh>& source, Progress& progress, CodingResult* r) {
  const auto t0 = Clock::now();
  if (!ComputeHeatmaps(source, r, &progress)) return Cancelled();
  r->heatmap_seconds = SecondsSince(t0);
  return Status::Ok();
}

bool SameBox(const Aabb& a, const Aabb& b, float diag) {
  if (!a.valid() || !b.valid()) return false;
  const float tol = 0.01f * diag;
  return (a.min - b.min).norm() <= tol && (a.max - b.max).norm() <= tol;
}

// The encoder settings a stream was made with, as far as its header tells (the studio's encoder
// panel takes them over, so Encode reproduces the stream).
EncoderSettings SettingsOf(const SequenceHeader& h, const std::vector<ReconstructedFrame>& frames) {
  EncoderSettings s;
  s.gof_size = int(std::max<uint32_t>(1, h.gof_size));
  s.intra_only = h.gof_size <= 1;
  s.iframe.qp = h.qp;
  s.iframe.level = h.level;
  s.binding_q = std::clamp(int(h.binding_q), 1, 8);
  s.rt_coding = h.rt_coding;
  for (const ReconstructedFrame& f : frames)
    if (f.model) {
      s.nodes = std::max(4, int(f.model->node_vertices.size()));
      break;
    }
  // Residuals: none sent is "off"; the I-frames' quantisation step is "auto"; else the first step.
  s.residual = EncoderSettings::Residual::kOff;
  const Vec3 e = h.bbox.extent();
  const float auto_step = std::max({e.x(), e.y(), e.z()}) / float((1 << std::clamp(int(h.qp), 1, 30)) - 1);
  for (const ReconstructedFrame& f : frames)
    if (f.residual_step > 0) {
      const bool is_auto = std::abs(f.residual_step - auto_step) <= 1e-3f * auto_step;
      s.residual = is_auto ? EncoderSettings::Residual::kAuto : EncoderSettings::Residual::kStep;
      if (!is_auto && h.bbox.diagonal() > 0) s.residual_step_over_diag = f.residual_step / h.bbox.diagonal();
      break;
    }
  return s;
}

// What the node sets of a stream say (format 1.1): the layout the encoder used, and the key
// frame each optimised set was fitted to (marked on its GoF's I-frame, as the encoder does).
void NodeSetFacts(const StreamContent& content, CodingResult* r) {
  bool layout_known = false;
  for (const GofEntry& g : content.gofs) {
    if (g.frame_count < 2 || g.first_frame + 1 >= content.frames.size()) continue;
    const uint32_t id = content.frames[g.first_frame + 1].node_set;
    auto it = std::find_if(content.node_sets.begin(), content.node_sets.end(), [id](const NodeSet& n) { return n.id == id; });
    const NodeSet* set = it == content.node_sets.end() ? nullptr : &*it;
    if (!set || set->carried_from) continue;
    if (!layout_known && set->layout <= format::NodeLayout::kAdmm) {
      r->settings.node_layout = EncoderSettings::NodeLayout(set->layout);
      layout_known = true;
    }
    if (set->key_frame != UINT32_MAX && g.first_frame < r->frames.size())
      r->frames[g.first_frame].key_frame = set->key_frame;
  }
}

}  // namespace

bool IsStreamPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".edm";
}

Expected<LoadedSequence> LoadSequenceJob(const std::string& input, const FrameRange& range, Progress& progress) {
  auto report = [&progress](size_t done, size_t total) {
    Report(&progress, Stage::kLoading, int(done), int(total));
    return !progress.cancelled();
  };
  Report(&progress, Stage::kLoading, 0, 0);
  EDMC_ASSIGN_OR_RETURN(Sequence loaded, LoadSequence(input, range, report));
  LoadedSequence s = MakeLoadedSequence(std::move(loaded.frames), input, ShortName(input));
  s.paths = std::move(loaded.paths);
  for (const std::string& p : s.paths) s.file_numbers.push_back(FileNumber(p));
  return s;
}

LoadedSequence MakeLoadedSequence(std::vector<Mesh> frames, std::string input, std::string name) {
  LoadedSequence s;
  s.input = std::move(input);
  s.name = std::move(name);
  s.frames = std::move(frames);
  for (const Mesh& m : s.frames) {
    s.box.extend(BoundingBox(m));
    s.vertices += m.vertex_count();
  }
  s.diag = s.box.diagonal();
  return s;
}

Expected<CodingResult> EncodeJob(const LoadedSequence& sequence, const EncoderSettings& settings,
                                 const MetricOptions& metrics, Progress& progress, bool timed_decode) {
  EncoderSettings s = settings;
  const auto t0 = Clock::now();
  s.vertex_errors = true;  // the heatmap
  EDMC_ASSIGN_OR_RETURN(EncodeResult encoded, EncodeSequence(sequence.frames, s, &progress));
  CodingResult r;
  r.label = DescribeSettings(settings);
  r.from_encoder = true;
  r.settings = settings;
  r.stream_bytes = encoded.stream.size();
  r.source_vertices = encoded.source_vertices;
  r.encode_seconds = encoded.seconds;
  if (timed_decode) {
    // Decoding our own stream times the decoder and proves the stream reads back.
    EDMC_ASSIGN_OR_RETURN(DecodeResult decoded, DecodeSequence(encoded.stream, &progress));
    r.decode_seconds = decoded.seconds;
  }
  r.frames = std::move(encoded.frames);
  EDMC_RETURN_IF_ERROR(Evaluate(sequence.frames, metrics, progress, &r));
  EDMC_RETURN_IF_ERROR(Heatmaps(sequence.frames, progress, &r));
  PrepareDerivedData(&r, &sequence.frames);
  r.job_seconds = SecondsSince(t0);
  return r;
}

Expected<CodingResult> DecodeJob(const std::string& path, const LoadedSequence* source, bool check_box,
                                 const MetricOptions& metrics, Progress& progress, std::string* note) {
  const auto t0 = Clock::now();
  Report(&progress, Stage::kDecoding, 0, 0);
  EDMC_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, ReadFileBytes(path));
  Expected<DecodeResult> decoded = DecodeSequence(bytes, &progress);
  if (!decoded.ok()) return decoded.status().WithContext(path);
  CodingResult r;
  r.label = "decoded " + ShortName(path);
  r.stream_bytes = decoded->stream_bytes;
  r.source_vertices = decoded->header.source_vertices;
  r.decode_seconds = decoded->seconds;
  r.settings = SettingsOf(decoded->header, decoded->frames);
  for (ReconstructedFrame& f : decoded->frames) {
    EncodedFrame e;
    static_cast<ReconstructedFrame&>(e) = std::move(f);
    r.frames.push_back(std::move(e));
  }
  if (Expected<ParsedStream> parsed = ParseStream(bytes.data(), bytes.size()); parsed.ok())
    NodeSetFacts(parsed->content, &r);
  std::string why;
  if (source && source->frames.size() != r.frames.size())
    why = "the source has " + std::to_string(source->frames.size()) + " frames, the stream " +
          std::to_string(r.frames.size());
  else if (source && check_box && !SameBox(source->box, decoded->header.bbox, float(source->diag)))
    why = "the open sequence's bounding box differs from the stream's";
  if (source && why.empty()) {
    EDMC_RETURN_IF_ERROR(Evaluate(source->frames, metrics, progress, &r));
    EDMC_RETURN_IF_ERROR(Heatmaps(source->frames, progress, &r));  // also the vertex errors
  } else if (source && note) {
    *note = why + ": no error heatmap";
  }
  PrepareDerivedData(&r, source && why.empty() ? &source->frames : nullptr);
  r.job_seconds = SecondsSince(t0);
  return r;
}

Expected<DracoProbe> ProbeDraco(const LoadedSequence& sequence, EncoderSettings s, int qp, bool measure,
                                const MetricOptions& metrics, Progress& progress) {
  s.intra_only = true;
  s.iframe.qp = qp;
  s.vertex_errors = false;
  s.keep_frames = measure;  // the rate alone needs no frames
  EDMC_ASSIGN_OR_RETURN(EncodeResult encoded, EncodeSequence(sequence.frames, s, &progress));
  DracoProbe p{qp, encoded.bpvf(), 0};
  if (!measure) return p;
  std::vector<const Mesh*> decoded;
  std::vector<FrameInfo> infos;
  for (const EncodedFrame& f : encoded.frames) decoded.push_back(&f.mesh), infos.push_back(f.info);
  EDMC_ASSIGN_OR_RETURN(SequenceEvaluation e,
                        EvaluateSequence(sequence.frames, decoded, infos, 8 * encoded.stream.size(), metrics, &progress));
  p.rmse = e.summary.rmse_seq;
  return p;
}

std::vector<RdPoint> PlanRdSweep(const EncoderSettings& base, size_t min_vertices) {
  std::vector<RdPoint> plan;
  const int limit = int(std::min<size_t>(min_vertices / 4, 100000));
  for (int nodes : {25, 50, 100, 200, 400})
    if (nodes <= limit) plan.push_back({RdPoint::kDeformation, nodes, base.iframe.qp});
  // The residual curve (method.md 7): the base node count at steps around the I-frames' own
  // quantisation step (qp 10 on a person: ~6e-4 of the diagonal), halving from 4e-3.
  if (!base.intra_only)
    for (float step : kRdResidualSteps)
      plan.push_back({RdPoint::kResidual, std::min(base.nodes, std::max(4, limit)), base.iframe.qp, step});
  for (int dq : {-2, 0, 2}) {
    const int qp = std::clamp(base.iframe.qp + dq, 4, 20);
    if (std::none_of(plan.begin(), plan.end(), [&](const RdPoint& p) { return p.kind == RdPoint::kIntra && p.qp == qp; }))
      plan.push_back({RdPoint::kIntra, 0, qp});
  }
  return plan;
}

EncoderSettings RdPointSettings(const EncoderSettings& base, const RdPoint& point) {
  EncoderSettings s = base;
  s.iframe.qp = point.qp;
  s.intra_only = point.kind == RdPoint::kIntra;
  if (!s.intra_only) s.nodes = point.nodes;
  if (point.kind == RdPoint::kResidual) {
    s.residual = EncoderSettings::Residual::kStep;
    s.residual_step_over_diag = point.residual_step;
    s.max_error_over_diag = 0;  // a quality target would pick the steps itself
  } else if (point.kind == RdPoint::kDeformation && s.residual == EncoderSettings::Residual::kStep) {
    s.residual = EncoderSettings::Residual::kAuto;  // fixed steps have their own curve
  }
  return s;
}

int FileNumber(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  size_t i = stem.size();
  while (i > 0 && std::isdigit(static_cast<unsigned char>(stem[i - 1]))) --i;
  if (i == stem.size() || stem.size() - i > 9) return -1;
  return std::stoi(stem.substr(i));
}

namespace {

// A step or a fraction of the diagonal short enough for a run name: 0.02, 5e-4, 2.5e-4.
std::string Short(double v) {
  char buf[32];
  if (!(v > 0) || v >= 0.01) {
    std::snprintf(buf, sizeof buf, "%.2g", v);
    return buf;
  }
  int exponent = int(std::floor(std::log10(v)));
  double mantissa = v / std::pow(10.0, exponent);
  if (mantissa >= 9.95) mantissa /= 10, ++exponent;  // 9.99e-5 rounds to 1e-4
  std::snprintf(buf, sizeof buf, "%.2ge%d", mantissa, exponent);
  return buf;
}

}  // namespace

std::string ResidualName(const EncoderSettings& s) {
  switch (s.residual) {
    case EncoderSettings::Residual::kOff: return "off";
    case EncoderSettings::Residual::kStep: return Short(s.residual_step_over_diag);
    case EncoderSettings::Residual::kAuto: break;
  }
  return "auto";
}

std::string PatchesName(const EncoderSettings& s) { return !s.patches ? "off" : s.patches_always ? "always" : "auto"; }

std::string RefineName(const EncoderSettings& s) {
  if (s.refine_levels <= 0) return "off";
  const std::string mode = s.refine_always ? "always" : "auto";
  return s.refine_levels == EncoderSettings{}.refine_levels ? mode : mode + " " + std::to_string(s.refine_levels);
}

std::string DescribeSettings(const EncoderSettings& s) {
  if (s.intra_only) return "Draco, qp " + std::to_string(s.iframe.qp);
  // Defaults (uniform nodes, auto residual, no target) are left out: names stay short.
  std::string nodes = std::to_string(s.nodes) + " nodes";
  if (s.node_layout == EncoderSettings::NodeLayout::kAdmm)
    nodes = s.lambda > 0 ? "ADMM lambda " + Short(s.lambda) + " (>= " + std::to_string(s.nodes) + " nodes)"
                         : std::to_string(s.nodes) + " ADMM nodes";
  else if (s.node_layout == EncoderSettings::NodeLayout::kSimplify)
    nodes = std::to_string(s.nodes) + " simplify nodes";
  std::string name = "GoF " + std::to_string(s.gof_size) + ", " + nodes + ", qp " + std::to_string(s.iframe.qp);
  if (s.residual == EncoderSettings::Residual::kOff) name += ", no residual";
  else if (s.residual == EncoderSettings::Residual::kStep) name += ", residual " + ResidualName(s);
  if (s.max_error_over_diag > 0) name += ", max error " + Short(s.max_error_over_diag);
  if (PatchesName(s) != "auto") name += ", patches " + PatchesName(s);
  if (RefineName(s) != "auto") name += ", refine " + RefineName(s);
  if (FixedGofs(s)) name += ", fixed GoFs";
  else if (!s.mode_decision) name += ", no I/P decision";
  return name;
}

bool FixedGofs(const EncoderSettings& s) {
  return !s.intra_only && !s.mode_decision && !(s.max_drift_over_diag > 0) && !(s.max_error_over_diag > 0);
}

EncoderSettings WithFixedGofs(EncoderSettings s) {
  s.mode_decision = false;
  s.max_drift_over_diag = 0;
  s.max_error_over_diag = 0;  // a quality target cuts GoFs too
  return s;
}

namespace {

// NextRateProbe's search on any value that runs roughly linearly in qp (`slope` per qp bit
// before two probes tell the local one; the local slope keeps the sign of `slope`).
int NextProbe(const std::vector<std::pair<int, double>>& probes, double target, int start_qp, int min_qp, int max_qp,
              double slope) {
  auto clamp = [&](long q) { return int(std::clamp<long>(q, min_qp, max_qp)); };
  if (probes.empty()) return clamp(start_qp);
  // The two probes nearest the target give the local slope (value per qp bit).
  std::vector<std::pair<int, double>> p = probes;
  std::sort(p.begin(), p.end(), [&](const auto& x, const auto& y) { return std::abs(x.second - target) < std::abs(y.second - target); });
  const auto [q0, b0] = p[0];
  const double sign = slope < 0 ? -1 : 1;
  if (p.size() > 1 && p[1].first != q0)
    slope = sign * std::max(0.3, sign * (p[1].second - b0) / double(p[1].first - q0));  // never flat
  int q = clamp(std::lround(q0 + (target - b0) / slope));
  if (q == q0) q = clamp(q0 + ((target > b0) == (slope > 0) ? 1 : -1));  // the neighbour on the target's side
  const bool probed = std::any_of(probes.begin(), probes.end(), [q](const auto& x) { return x.first == q; });
  return probed ? -1 : q;
}

}  // namespace

int NextRateProbe(const std::vector<std::pair<int, double>>& probes, double target, int start_qp, int min_qp, int max_qp) {
  return NextProbe(probes, target, start_qp, min_qp, max_qp, kDracoBpvfPerQp);
}

int NextQualityProbe(const std::vector<std::pair<int, double>>& probes, double target_rmse, int start_qp, int min_qp,
                     int max_qp) {
  if (!(target_rmse > 0)) return -1;
  std::vector<std::pair<int, double>> logs;
  for (const auto& [qp, rmse] : probes) logs.push_back({qp, std::log2(std::max(rmse, 1e-30))});
  return NextProbe(logs, std::log2(target_rmse), start_qp, min_qp, max_qp, kDracoLog2RmsePerQp);
}

std::pair<int, double> NearestProbe(const std::vector<std::pair<int, double>>& probes, double target, bool log) {
  auto gap = [&](double v) { return log ? std::abs(std::log(std::max(v, 1e-30) / target)) : std::abs(v - target); };
  return *std::min_element(probes.begin(), probes.end(), [&](const auto& x, const auto& y) { return gap(x.second) < gap(y.second); });
}

}  // namespace edmc::studio
