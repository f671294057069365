// A decoded sequence measured against its source, whatever holds it: frame files, frames in
// memory, or an .edm stream decoded one GoF at a time (memory O(GoF)). `edmc eval` and the
// library's API (include/edmc/evaluate.h) both run this, so they report the same figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "codec/core/progress.h"
#include "codec/core/status.h"
#include "codec/decoder.h"
#include "codec/io/frame_source.h"
#include "codec/io/sequence.h"
#include "codec/metrics/evaluation.h"

namespace edmc {

struct EvaluationOptions {
  MetricOptions metro;
  // D1/D2 on request. An invalid box is measured over the source frames compared first (one
  // more pass over them), so the grid and the peak are the sequence's, as in V-DMC.
  std::optional<MpegOptions> mpeg;
};

// Decoded frame t against source frame t (the same count, else kBadInput).
Expected<SequenceEvaluation> EvaluateFrames(FrameSource& source, FrameSource& decoded, const EvaluationOptions& o,
                                            Progress* progress = nullptr);

// Stream frame stream_frames[i] (increasing) against source frame i; only the GoFs that hold them
// are decoded. The rate is `bits` when given (the whole stream), else the compared frames' bits.
Expected<SequenceEvaluation> EvaluateStream(FrameSource& source, const ParsedStream& stream,
                                            const std::vector<size_t>& stream_frames, std::optional<uint64_t> bits,
                                            const EvaluationOptions& o, Progress* progress = nullptr);

// A parsed stream against the sequence at `source` (folder, pattern, file): stream frame i is
// source position first_frame + i; `range` picks source positions (default: all the stream
// holds). The rate: `stream_bytes` * 8 for all of it, the compared frames' bits for a range.
Expected<SequenceEvaluation> EvaluateStreamAgainst(const std::string& source, const ParsedStream& stream,
                                                   uint64_t stream_bytes, const std::optional<FrameRange>& range,
                                                   const EvaluationOptions& o, Progress* progress = nullptr);

// SOURCE and DECODED as `edmc eval` takes them: sequences (folder, printf pattern, mesh file) or,
// for DECODED, an .edm stream (recognised by its magic, whatever its name). A stream's frame i is
// source position first_frame + i (the --frames it was encoded from); `range` picks source
// positions (default: every one, or every one the stream holds).
Expected<SequenceEvaluation> EvaluatePaths(const std::string& source, const std::string& decoded,
                                           const std::optional<FrameRange>& range, const EvaluationOptions& o,
                                           Progress* progress = nullptr);

// True when the file at `path` starts with the .edm magic.
bool IsStreamFile(const std::string& path);

}  // namespace edmc
