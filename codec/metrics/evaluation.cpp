#include "codec/metrics/evaluation.h"

#include <string>

namespace edmc {

Expected<SequenceEvaluation> EvaluateSequence(const std::vector<Mesh>& source, const std::vector<const Mesh*>& decoded,
                                              const std::vector<FrameInfo>& infos, uint64_t stream_bits,
                                              const MetricOptions& options, Progress* progress) {
  if (source.size() != decoded.size())
    return BadInput("the source has " + std::to_string(source.size()) + " frames, the decoded sequence " +
                    std::to_string(decoded.size()));
  if (!infos.empty() && infos.size() != source.size()) return InternalError("frame info count mismatch");
  SequenceEvaluation e;
  Aabb box;
  std::vector<FrameError> errors;
  for (size_t t = 0; t < source.size(); ++t) {
    if (IsCancelled(progress)) return Cancelled();
    Report(progress, Stage::kEvaluating, int(t), int(source.size()));
    if (source[t].empty() || decoded[t]->empty()) return BadInput("frame " + std::to_string(t) + " is empty");
    FrameEvaluation f;
    f.info = infos.empty() ? FrameInfo{} : infos[t];
    f.info.index = uint32_t(t);
    f.info.source_vertices = uint32_t(source[t].vertex_count());
    f.decoded_vertices = uint32_t(decoded[t]->vertex_count());
    f.error = CompareFrames(source[t], *decoded[t], options);
    box.extend(BoundingBox(source[t]));
    e.source_vertices += source[t].vertex_count();
    errors.push_back(f.error);
    e.frames.push_back(f);
  }
  e.summary = SummarizeSequence(errors, box.diagonal());
  e.bits = stream_bits;
  return e;
}

}  // namespace edmc
