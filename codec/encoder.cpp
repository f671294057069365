#include "codec/encoder.h"

#include <chrono>
#include <cmath>

#include "codec/geometry/bvh.h"
#include "codec/metrics/metro.h"
#include "codec/deform/uniform_nodes.h"
#include "codec/entropy/rt_coding.h"
#include "codec/stream/stream.h"

namespace edmc {

namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

SequenceHeader MakeHeader(const std::vector<Mesh>& source, const EncoderSettings& s) {
  SequenceHeader h;
  h.frame_count = uint32_t(source.size());
  h.gof_size = uint32_t(s.intra_only ? 1 : s.gof_size);
  h.qp = uint8_t(s.iframe.qp);
  h.level = uint8_t(s.iframe.level);
  h.binding_q = uint8_t(s.binding_q);
  h.rt_coding = s.rt_coding;
  for (const Mesh& m : source) {
    h.bbox.extend(BoundingBox(m));
    h.source_vertices += m.vertex_count();
  }
  if (s.rt_coding == format::RtCoding::kQuantizedAdaptive) {
    h.rotation_step = s.rotation_step;
    h.translation_step = s.translation_step_over_diag * h.bbox.diagonal();
  }
  return h;
}

// Frames since the GoF's I-frame decide the next frame's type; drift control may cut a GoF short.
bool StartsGof(size_t since_iframe, const EncoderSettings& s) {
  return s.intra_only || since_iframe % size_t(s.gof_size) == 0;
}

double RmsOverDiag(const std::vector<float>& d, double diag) {
  double sum = 0;
  for (float x : d) sum += double(x) * double(x);
  return d.empty() || diag <= 0 ? 0 : std::sqrt(sum / double(d.size())) / diag;
}

bool DriftControl(const EncoderSettings& s) { return s.max_drift_over_diag > 0; }

// The I-frame: Draco, then Draco's own decoding of it is the reconstruction (it reorders vertices).
Expected<EncodedFrame> EncodeIntra(const Mesh& source, const EncoderSettings& s, FrameChunk* chunk) {
  EDMC_ASSIGN_OR_RETURN(chunk->payload, EncodeIFrame(source, s.iframe));
  EncodedFrame f;
  EDMC_ASSIGN_OR_RETURN(f.mesh, DecodeIFrame(chunk->payload.data(), chunk->payload.size(),
                                             MaxIFrameVertices(source.vertex_count())));
  return f;
}

// Closed loop: D fits GT(M'_{t-1}) to the source M_t; the reconstruction uses the values the
// decoder will read (quantised in the quantised mode).
Expected<EncodedFrame> EncodePredicted(const Mesh& source, const TriangleBvh& source_bvh, const EncodedFrame& previous,
                                       const EncoderSettings& s, const SequenceHeader& h, Progress* progress) {
  const GofModel& model = *previous.model;
  EDMC_ASSIGN_OR_RETURN(SolveResult solved,
                        SolveDeformation(previous.mesh, model.node_vertices, model.binding, model.graph, source,
                                         source_bvh, s.solver, progress ? &progress->cancel : nullptr));
  EncodedFrame f;
  f.model = previous.model;
  f.solve = solved.stats;
  f.transforms = QuantizeTransforms(solved.transforms, h.rt());
  f.mesh = PredictFrame(previous.mesh, model, f.transforms);
  return f;
}

Expected<EncodedFrame> EncodeFrame(const std::vector<Mesh>& source, size_t t, bool intra,
                                   const EncodedFrame* previous, const EncoderSettings& s, const SequenceHeader& h,
                                   FrameChunk* chunk, Progress* progress) {
  const Mesh& src = source[t];
  if (src.empty()) return BadInput("frame " + std::to_string(t) + " is empty");
  // The source's BVH serves the solver (P-frames) and the per-vertex error map.
  bool error_map = s.vertex_errors || DriftControl(s);
  TriangleBvh bvh = !intra || error_map ? TriangleBvh(src) : TriangleBvh();
  Expected<EncodedFrame> coded = intra ? EncodeIntra(src, s, chunk)
                                       : EncodePredicted(src, bvh, *previous, s, h, progress);
  if (!coded.ok()) return coded.status().WithContext("frame " + std::to_string(t));
  EncodedFrame& f = coded.value();
  bool has_pframes = intra && !s.intra_only && s.gof_size > 1 && t + 1 < source.size();
  if (has_pframes)  // key nodes laid on the decoded I-frame (method.md 3)
    f.model = std::make_shared<GofModel>(
        BuildGofModel(f.mesh, SampleUniformNodes(f.mesh, s.nodes), s.binding_q, /*with_graph=*/true));
  if (error_map) f.vertex_error = VertexDistances(f.mesh, bvh);
  chunk->type = intra ? format::FrameType::kIntra : format::FrameType::kPredicted;
  return coded;
}

// Second pass (method.md 6): the paper's Huffman tables need every P-frame's values first.
void EntropyPass(std::vector<EncodedFrame>& frames, StreamContent& content) {
  std::vector<const std::vector<NodeTransform>*> pframes;
  for (const EncodedFrame& f : frames)
    if (f.info.type == format::FrameType::kPredicted) pframes.push_back(&f.transforms);
  RtTablesPtr tables = TrainRtTables(pframes, content.header.rt(), &content.tables);
  const std::vector<NodeTransform>* previous = nullptr;
  for (size_t t = 0; t < frames.size(); ++t) {
    if (frames[t].info.type == format::FrameType::kIntra) {
      previous = nullptr;
      continue;
    }
    content.frames[t].payload = EncodeRt(frames[t].transforms, previous, tables.get(), content.header.rt());
    previous = &frames[t].transforms;
  }
}

}  // namespace

Expected<EncodeResult> EncodeSequence(const std::vector<Mesh>& source, const EncoderSettings& settings,
                                      Progress* progress) {
  auto t0 = Clock::now();
  EDMC_RETURN_IF_ERROR(ValidateSettings(settings));
  if (source.empty()) return BadInput("the sequence has no frames");
  StreamContent content;
  content.header = MakeHeader(source, settings);
  EncodeResult result;
  result.source_vertices = content.header.source_vertices;
  uint32_t gof = 0, node_set = 0;
  double diag = content.header.bbox.diagonal();
  for (size_t t = 0, since_iframe = 0; t < source.size(); ++t, ++since_iframe) {
    if (IsCancelled(progress)) return Cancelled();
    bool intra = StartsGof(since_iframe, settings);
    Report(progress, intra ? Stage::kIFrame : Stage::kPFrame, int(t), int(source.size()));
    auto tf = Clock::now();
    FrameChunk chunk;
    const EncodedFrame* previous = t ? &result.frames.back() : nullptr;
    EDMC_ASSIGN_OR_RETURN(EncodedFrame f,
                          EncodeFrame(source, t, intra, previous, settings, content.header, &chunk, progress));
    // Drift control (method.md 7): a P-frame that drifted past the bound is sent as an I-frame.
    if (!intra && DriftControl(settings) && RmsOverDiag(f.vertex_error, diag) > settings.max_drift_over_diag) {
      chunk = FrameChunk{};
      intra = true;
      EDMC_ASSIGN_OR_RETURN(f, EncodeFrame(source, t, intra, previous, settings, content.header, &chunk, progress));
    }
    if (intra) since_iframe = 0;
    if (!settings.vertex_errors) f.vertex_error.clear();
    if (chunk.type == format::FrameType::kIntra && t) ++gof;
    if (f.model && chunk.type == format::FrameType::kIntra)
      content.node_sets.push_back({++node_set, f.model->node_vertices});
    chunk.index = uint32_t(t);
    chunk.source_vertices = uint32_t(source[t].vertex_count());
    chunk.node_set = chunk.type == format::FrameType::kPredicted ? node_set : 0;
    f.info = {chunk.type, uint32_t(t), gof, chunk.source_vertices, 0};
    f.seconds = SecondsSince(tf);
    content.frames.push_back(std::move(chunk));
    result.frames.push_back(std::move(f));
  }
  Report(progress, Stage::kEntropy, 0, 1);
  EntropyPass(result.frames, content);
  result.stream = WriteStream(content);
  for (size_t t = 0; t < result.frames.size(); ++t) result.frames[t].info.bits = content.frames[t].chunk_bytes * 8;
  result.seconds = SecondsSince(t0);
  Report(progress, Stage::kDone, int(source.size()), int(source.size()));
  return result;
}

}  // namespace edmc
