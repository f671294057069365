// Rate and distortion of a coded sequence against its source (method.md 8): per-frame METRO
// errors, the paper's sequence RMSE, Hausdorff, bpvf, and on request MPEG's D1/D2 PSNR
// (mpeg_metrics.h). Shared by `edmc eval`, bench, studio and the library's API.
#pragma once

#include <optional>
#include <vector>

#include "codec/stream/frame_info.h"
#include "codec/metrics/metro.h"
#include "codec/metrics/mpeg_metrics.h"
#include "codec/core/progress.h"
#include "codec/core/status.h"

namespace edmc {

struct FrameEvaluation {
  FrameInfo info;           // bits are 0 when the decoded side is not a stream
  uint32_t decoded_vertices = 0;
  FrameError error;
  std::optional<MpegFrameError> mpeg;  // when the evaluator was given MPEG options
};

struct SequenceEvaluation {
  std::vector<FrameEvaluation> frames;
  SequenceError summary;
  uint64_t source_vertices = 0;
  uint64_t bits = 0;        // the whole stream, headers included (0 if unknown)
  std::optional<MpegSummary> mpeg;
  double bpvf() const { return source_vertices ? double(bits) / double(source_vertices) : 0; }
};

// A sequence's evaluation built frame by frame, so each frame can be dropped once compared
// (memory O(1) frames). Frames are numbered in the order they are added.
class SequenceEvaluator {
 public:
  // With `mpeg`, every frame also gets D1/D2; its box should be the source sequence's (each
  // frame's own box otherwise, mpeg_metrics.h).
  explicit SequenceEvaluator(const MetricOptions& options, std::optional<MpegOptions> mpeg = std::nullopt)
      : options_(options), mpeg_(std::move(mpeg)) {}
  // `info`: type and bits of the decoded frame (bits 0 when not from a stream). kBadInput for an
  // empty mesh.
  Status Add(const Mesh& source, const Mesh& decoded, FrameInfo info);
  SequenceEvaluation Finish(uint64_t stream_bits) const;
  size_t frames() const { return e_.frames.size(); }

 private:
  MetricOptions options_;
  std::optional<MpegOptions> mpeg_;
  SequenceEvaluation e_;
  std::vector<FrameError> errors_;
  std::vector<MpegFrameError> mpeg_errors_;
  Aabb box_;
};

// All at once. `infos` may be empty (decoded frames from files); `stream_bits` 0 if unknown.
// With `mpeg` whose box is invalid, the box of all source frames is used.
Expected<SequenceEvaluation> EvaluateSequence(const std::vector<Mesh>& source, const std::vector<const Mesh*>& decoded,
                                              const std::vector<FrameInfo>& infos, uint64_t stream_bits,
                                              const MetricOptions& options, Progress* progress = nullptr,
                                              const MpegOptions* mpeg = nullptr);

}  // namespace edmc
