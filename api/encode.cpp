// The public API's encoder (include/edmc/encode.h): options onto EncoderSettings as the CLI's
// flags map them (app/common/encoder_flags.cpp), then the codec's EncodeSequence.
#include "edmc/encode.h"

#include <cmath>
#include <cstdlib>

#include "api/convert.h"
#include "codec/core/parallel.h"
#include "codec/encoder.h"
#include "codec/io/sequence.h"

namespace edmc::api {
namespace {

edmc::Status ParseLayout(const std::string& name, EncoderSettings* s) {
  for (auto l : {EncoderSettings::NodeLayout::kUniform, EncoderSettings::NodeLayout::kSimplify,
                 EncoderSettings::NodeLayout::kAdmm})
    if (name == NodeLayoutName(l)) return s->node_layout = l, edmc::Status::Ok();
  return UsageError("node_layout must be uniform, simplify or admm (got '" + name + "')");
}

edmc::Status ParseResidual(const std::string& text, EncoderSettings* s) {
  if (text == "off") s->residual = EncoderSettings::Residual::kOff;
  else if (text == "auto") s->residual = EncoderSettings::Residual::kAuto;
  else {
    char* end = nullptr;
    const float step = std::strtof(text.c_str(), &end);
    if (text.empty() || *end || !std::isfinite(step)) return UsageError("residual must be off, auto or a step (got '" + text + "')");
    s->residual = EncoderSettings::Residual::kStep;
    s->residual_step_over_diag = step;
  }
  return edmc::Status::Ok();
}

template <typename T, typename U>
void Set(const std::optional<U>& value, T* field) {
  if (value) *field = T(*value);
}

edmc::Expected<EncoderSettings> Settings(const EncodeOptions& o) {
  EncoderSettings s;
  s.vertex_errors = false;  // nothing here shows per-vertex errors or keeps reconstructions
  s.keep_frames = false;
  Set(o.gof, &s.gof_size);
  Set(o.nodes, &s.nodes);
  if (o.nodes) s.max_node_share = 0.25;  // as the CLI does for an explicit --nodes
  Set(o.qp, &s.iframe.qp);
  Set(o.level, &s.iframe.level);
  s.intra_only = o.intra;
  if (o.node_layout) EDMC_RETURN_IF_ERROR(ParseLayout(*o.node_layout, &s));
  if (o.lambda) s.lambda = double(float(*o.lambda));  // the CLI reads --lambda as a float
  if (o.key_frame) {
    if (*o.key_frame == "middle") s.key_frame = EncoderSettings::KeyFrame::kMiddle;
    else if (*o.key_frame == "farthest") s.key_frame = EncoderSettings::KeyFrame::kFarthest;
    else return UsageError("key_frame must be middle or farthest (got '" + *o.key_frame + "')");
  }
  Set(o.node_reuse, &s.node_reuse);
  if (o.residual) EDMC_RETURN_IF_ERROR(ParseResidual(*o.residual, &s));
  Set(o.max_error, &s.max_error_over_diag);
  Set(o.max_drift, &s.max_drift_over_diag);
  if (o.no_mode_decision) s.mode_decision = false;
  if (o.rt) {
    if (*o.rt == "adaptive") s.rt_coding = format::RtCoding::kQuantizedAdaptive;
    else if (*o.rt == "huffman") s.rt_coding = format::RtCoding::kHuffmanFloat;
    else return UsageError("rt must be adaptive or huffman (got '" + *o.rt + "')");
  }
  Set(o.segment, &s.segment_frames);
  s.threads = o.threads;
  EDMC_RETURN_IF_ERROR(ValidateSettings(s));
  return s;
}

Encoded Summary(EncodeResult&& r) {
  Encoded e;
  e.stream = std::move(r.stream);
  e.bytes = r.stream_bytes;
  e.frames = r.frames.size();
  e.source_vertices = r.source_vertices;
  e.bpvf = r.bpvf();
  e.seconds = r.seconds;
  return e;
}

}  // namespace

Result<Encoded> Encode(const std::vector<Frame>& frames, const EncodeOptions& options, Progress* progress) {
  edmc::Expected<EncoderSettings> s = Settings(options);
  if (!s.ok()) return ToApi(s.status());
  edmc::Expected<std::vector<Mesh>> meshes = ToMeshes(frames, "encode");
  if (!meshes.ok()) return ToApi(meshes.status());
  edmc::Expected<EncodeResult> r = InternalError("not run");
  RunWithThreads(s->threads, [&] { r = edmc::EncodeSequence(*meshes, *s, Internal(progress)); });
  if (!r.ok()) return ToApi(r.status());
  return Summary(std::move(r).value());
}

Result<Encoded> EncodeSequence(const std::string& input, const EncodeOptions& options, const std::string& output,
                               bool overwrite, Progress* progress) {
  edmc::Expected<EncoderSettings> s = Settings(options);
  if (!s.ok()) return ToApi(s.status());
  edmc::Expected<std::vector<std::string>> paths = ListSequenceFrames(input, FrameRange{});
  if (!paths.ok()) return ToApi(paths.status());
  edmc::Expected<EncodeResult> r = InternalError("not run");
  RunWithThreads(s->threads, [&] {
    FileFrames frames(*paths, size_t(s->gof_size) + 1);
    r = edmc::EncodeSequence(frames, *s, EncodeTarget{output, overwrite}, Internal(progress));
  });
  if (!r.ok()) return ToApi(r.status());
  return Summary(std::move(r).value());
}

}  // namespace edmc::api
