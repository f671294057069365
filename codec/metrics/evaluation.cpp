#include "codec/metrics/evaluation.h"

#include "codec/geometry/topology.h"

#include <string>

namespace edmc {

Status SequenceEvaluator::Add(const Mesh& source, const Mesh& decoded, FrameInfo info) {
  const size_t t = e_.frames.size();
  if (source.empty() || decoded.empty()) return BadInput("frame " + std::to_string(t) + " is empty");
  FrameEvaluation f;
  f.info = info;
  f.info.index = uint32_t(t);
  f.info.source_vertices = uint32_t(source.vertex_count());
  f.decoded_vertices = uint32_t(ReferencedVertexCount(decoded));  // a reconstruction's ghosts are not output
  f.error = CompareFrames(source, decoded, options_);
  if (mpeg_) {
    Expected<MpegFrameError> m = CompareFramesMpeg(source, decoded, *mpeg_);
    if (!m.ok()) return m.status().WithContext("frame " + std::to_string(t));
    f.mpeg = *m;
    mpeg_errors_.push_back(*m);
  }
  box_.extend(BoundingBox(source));
  e_.source_vertices += source.vertex_count();
  errors_.push_back(f.error);
  e_.frames.push_back(f);
  return Status::Ok();
}

SequenceEvaluation SequenceEvaluator::Finish(uint64_t stream_bits) const {
  SequenceEvaluation e = e_;
  e.summary = SummarizeSequence(errors_, box_.diagonal());
  if (mpeg_) e.mpeg = SummarizeMpeg(mpeg_errors_, *mpeg_);
  e.bits = stream_bits;
  return e;
}

Expected<SequenceEvaluation> EvaluateSequence(const std::vector<Mesh>& source, const std::vector<const Mesh*>& decoded,
                                              const std::vector<FrameInfo>& infos, uint64_t stream_bits,
                                              const MetricOptions& options, Progress* progress,
                                              const MpegOptions* mpeg) {
  if (source.size() != decoded.size())
    return BadInput("the source has " + std::to_string(source.size()) + " frames, the decoded sequence " +
                    std::to_string(decoded.size()));
  if (!infos.empty() && infos.size() != source.size()) return InternalError("frame info count mismatch");
  std::optional<MpegOptions> m;
  if (mpeg) {
    m = *mpeg;
    if (!m->box.valid())
      for (const Mesh& frame : source) m->box.extend(BoundingBox(frame));
  }
  SequenceEvaluator evaluator(options, m);
  for (size_t t = 0; t < source.size(); ++t) {
    if (IsCancelled(progress)) return Cancelled();
    Report(progress, Stage::kEvaluating, int(t), int(source.size()));
    EDMC_RETURN_IF_ERROR(evaluator.Add(source[t], *decoded[t], infos.empty() ? FrameInfo{} : infos[t]));
  }
  return evaluator.Finish(stream_bits);
}

}  // namespace edmc
