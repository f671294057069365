// The sequence decoder: rebuilds every frame from the stream alone, bit-identical to the
// encoder's closed-loop reconstruction. GoFs decode independently, so any GoF can be sought.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "codec/reconstruction.h"
#include "codec/core/progress.h"
#include "codec/entropy/rt_coding.h"
#include "codec/stream/stream.h"

namespace edmc {

// A parsed, validated stream ready to decode from any GoF.
struct ParsedStream {
  StreamContent content;
  // The TABL chunks are checked by ParseStream but read again by the GoF that uses them: held
  // all at once, a crafted stream of a million tiny tables would take tens of GB.
  uint64_t stream_bytes = 0;
};
Expected<ParsedStream> ParseStream(const uint8_t* data, size_t size);

// Decodes the frames of GoF `gof` (kCorruptStream when a frame cannot be decoded).
Expected<std::vector<ReconstructedFrame>> DecodeGof(const ParsedStream& stream, size_t gof);

// Decodes frames [first, end) in order through the GoF index: only the GoFs that hold them are
// decoded (seeking), one at a time, and each frame is handed to `sink` and then dropped, so
// memory follows the GoF, not the sequence. A sink error stops the decode and is returned.
using FrameSink = std::function<Status(ReconstructedFrame&& frame)>;
Status DecodeFrames(const ParsedStream& stream, size_t first, size_t end, const FrameSink& sink,
                    Progress* progress = nullptr);

struct DecodeResult {
  SequenceHeader header;
  std::vector<ReconstructedFrame> frames;
  uint64_t stream_bytes = 0;
  double seconds = 0;
  double bpvf() const {
    return header.source_vertices ? 8.0 * double(stream_bytes) / double(header.source_vertices) : 0;
  }
};
Expected<DecodeResult> DecodeSequence(const uint8_t* data, size_t size, Progress* progress = nullptr);
inline Expected<DecodeResult> DecodeSequence(const std::vector<uint8_t>& bytes, Progress* progress = nullptr) {
  return DecodeSequence(bytes.data(), bytes.size(), progress);
}

// Frame facts (type, GoF, bits, source vertices) without decoding any mesh: for `edmc info`.
std::vector<FrameInfo> DescribeFrames(const StreamContent& content);

}  // namespace edmc
