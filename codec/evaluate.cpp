#include "codec/evaluate.h"

#include <cstring>
#include <fstream>

#include "codec/core/file_util.h"
#include "codec/core/format.h"

namespace edmc {
namespace {

// The MPEG options with their box: the given one, or the source frames' (a pass over them).
Expected<std::optional<MpegOptions>> WithSequenceBox(FrameSource& source, const EvaluationOptions& o,
                                                     Progress* progress) {
  if (!o.mpeg || o.mpeg->box.valid()) return o.mpeg;
  MpegOptions m = *o.mpeg;
  for (size_t t = 0; t < source.size(); ++t) {
    if (IsCancelled(progress)) return Cancelled();
    Report(progress, Stage::kLoading, int(t), int(source.size()));
    EDMC_ASSIGN_OR_RETURN(const Mesh* frame, source.Get(t));
    m.box.extend(BoundingBox(*frame));
    source.Release(t + 1);
  }
  return std::optional<MpegOptions>(m);
}

}  // namespace

bool IsStreamFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, 8) && !std::memcmp(head, format::kMagic, 8);
}

Expected<SequenceEvaluation> EvaluateFrames(FrameSource& source, FrameSource& decoded, const EvaluationOptions& o,
                                            Progress* progress) {
  if (source.size() != decoded.size())
    return BadInput("the source has " + std::to_string(source.size()) + " frames, the decoded sequence " +
                    std::to_string(decoded.size()));
  EDMC_ASSIGN_OR_RETURN(std::optional<MpegOptions> mpeg, WithSequenceBox(source, o, progress));
  SequenceEvaluator evaluator(o.metro, mpeg);
  for (size_t t = 0; t < source.size(); ++t) {
    if (IsCancelled(progress)) return Cancelled();
    Report(progress, Stage::kEvaluating, int(t), int(source.size()));
    EDMC_ASSIGN_OR_RETURN(const Mesh* a, source.Get(t));
    EDMC_ASSIGN_OR_RETURN(const Mesh* b, decoded.Get(t));
    EDMC_RETURN_IF_ERROR(evaluator.Add(*a, *b, FrameInfo{}));
    source.Release(t + 1);
    decoded.Release(t + 1);
  }
  return evaluator.Finish(0);
}

Expected<SequenceEvaluation> EvaluateStream(FrameSource& source, const ParsedStream& stream,
                                            const std::vector<size_t>& stream_frames, std::optional<uint64_t> bits,
                                            const EvaluationOptions& o, Progress* progress) {
  const size_t frames = stream.content.frames.size();
  if (stream_frames.size() != source.size()) return InternalError("stream frame list and source differ in length");
  if (stream_frames.empty()) return BadInput("no frames to compare");
  for (size_t i = 0; i < stream_frames.size(); ++i)
    if (stream_frames[i] >= frames || (i && stream_frames[i] <= stream_frames[i - 1]))
      return InternalError("stream frames must increase and lie in the stream");
  EDMC_ASSIGN_OR_RETURN(std::optional<MpegOptions> mpeg, WithSequenceBox(source, o, progress));
  SequenceEvaluator evaluator(o.metro, mpeg);
  size_t next = 0;  // index into stream_frames
  uint64_t frame_bits = 0;
  EDMC_RETURN_IF_ERROR(DecodeFrames(stream, stream_frames.front(), stream_frames.back() + 1,
                                    [&](ReconstructedFrame&& f) -> Status {
    if (next == stream_frames.size() || f.info.index != stream_frames[next]) return Status::Ok();  // not compared
    Report(progress, Stage::kEvaluating, int(next), int(stream_frames.size()));
    EDMC_ASSIGN_OR_RETURN(const Mesh* src, source.Get(next));
    EDMC_RETURN_IF_ERROR(evaluator.Add(*src, f.mesh, f.info));
    frame_bits += f.info.bits;
    source.Release(++next);
    return Status::Ok();
  }, progress));
  return evaluator.Finish(bits.value_or(frame_bits));
}

Expected<SequenceEvaluation> EvaluatePaths(const std::string& source, const std::string& decoded,
                                           const std::optional<FrameRange>& range, const EvaluationOptions& o,
                                           Progress* progress) {
  if (!IsStreamFile(decoded)) {
    const FrameRange all = range.value_or(FrameRange{});
    EDMC_ASSIGN_OR_RETURN(std::vector<std::string> source_paths, ListSequenceFrames(source, all));
    EDMC_ASSIGN_OR_RETURN(std::vector<std::string> decoded_paths, ListSequenceFrames(decoded, all));
    FileFrames a(std::move(source_paths), 2), b(std::move(decoded_paths), 2);
    return EvaluateFrames(a, b, o, progress);
  }
  EDMC_ASSIGN_OR_RETURN(const MappedFile bytes, MappedFile::Open(decoded, format::kMaxStreamFileBytes));
  Expected<ParsedStream> stream = ParseStream(bytes.data(), bytes.size());
  if (!stream.ok()) return stream.status().WithContext(decoded);
  return EvaluateStreamAgainst(source, *stream, bytes.size(), range, o, progress);
}

Expected<SequenceEvaluation> EvaluateStreamAgainst(const std::string& source, const ParsedStream& stream,
                                                   uint64_t stream_bytes, const std::optional<FrameRange>& range,
                                                   const EvaluationOptions& o, Progress* progress) {
  const size_t frames = stream.content.frames.size(), first = stream.content.header.first_frame;
  const FrameRange wanted = range.value_or(FrameRange{int64_t(first), int64_t(first + frames), 1});
  EDMC_ASSIGN_OR_RETURN(std::vector<std::string> paths, ListSequenceFrames(source, wanted));
  std::vector<size_t> stream_frames;  // the stream frame of each listed source path
  for (int64_t p = wanted.first; stream_frames.size() < paths.size(); p += wanted.step) {
    if (p < int64_t(first) || p >= int64_t(first + frames))
      return BadInput("the stream holds source frames " + std::to_string(first) + ".." + std::to_string(first + frames - 1) +
                      ", not frame " + std::to_string(p));
    stream_frames.push_back(size_t(p) - first);
  }
  FileFrames src(std::move(paths), 2);
  // The rate of what was compared: the whole stream, or for a part of it the chunks of its frames.
  return EvaluateStream(src, stream, stream_frames, range ? std::nullopt : std::optional<uint64_t>(stream_bytes * 8), o,
                        progress);
}

}  // namespace edmc
