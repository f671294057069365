#include "app/studio/jobs.h"

#include <algorithm>
#include <cctype>
#include <chrono>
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
  return s;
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
  ComputeSignedErrors(sequence.frames, &r);
  PrepareDerivedData(&r);
  return r;
}

Expected<CodingResult> DecodeJob(const std::string& path, const LoadedSequence* source, bool check_box,
                                 const MetricOptions& metrics, Progress& progress, std::string* note) {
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
  std::string why;
  if (source && source->frames.size() != r.frames.size())
    why = "the source has " + std::to_string(source->frames.size()) + " frames, the stream " +
          std::to_string(r.frames.size());
  else if (source && check_box && !SameBox(source->box, decoded->header.bbox, float(source->diag)))
    why = "the open sequence's bounding box differs from the stream's";
  if (source && why.empty()) {
    for (size_t t = 0; t < r.frames.size(); ++t) {
      if (progress.cancelled()) return Cancelled();
      Report(&progress, Stage::kEvaluating, int(t), int(r.frames.size()));
      r.frames[t].vertex_error = VertexDistances(r.frames[t].mesh, TriangleBvh(source->frames[t]));
    }
    EDMC_RETURN_IF_ERROR(Evaluate(source->frames, metrics, progress, &r));
    ComputeSignedErrors(source->frames, &r);
  } else if (source && note) {
    *note = why + ": no error heatmap";
  }
  PrepareDerivedData(&r);
  return r;
}

std::vector<RdPoint> PlanRdSweep(const EncoderSettings& base, size_t min_vertices) {
  std::vector<RdPoint> plan;
  const int limit = int(std::min<size_t>(min_vertices / 4, 100000));
  for (int nodes : {25, 50, 100, 200, 400})
    if (nodes <= limit) plan.push_back({RdPoint::kDeformation, nodes, base.iframe.qp});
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
  return s;
}

int FileNumber(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  size_t i = stem.size();
  while (i > 0 && std::isdigit(static_cast<unsigned char>(stem[i - 1]))) --i;
  if (i == stem.size() || stem.size() - i > 9) return -1;
  return std::stoi(stem.substr(i));
}

std::string DescribeSettings(const EncoderSettings& s) {
  if (s.intra_only) return "Draco, qp " + std::to_string(s.iframe.qp);
  return "GoF " + std::to_string(s.gof_size) + ", " + std::to_string(s.nodes) + " nodes, qp " +
         std::to_string(s.iframe.qp);
}

}  // namespace edmc::studio
