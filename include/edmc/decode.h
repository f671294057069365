// edmc public API: reading .edm streams. A stream is parsed and checked once (Open); its groups
// of frames then decode independently, so a caller holds one GoF at a time:
//
//   auto d = edmc::api::Decoder::OpenFile("seq.edm");
//   for (size_t g = 0; d.ok() && g < d->gof_count(); ++g)
//     for (edmc::api::DecodedFrame& f : d->DecodeGof(g).value()) use(f.mesh);
//
// The frames are bit for bit the encoder's reconstruction, and the same as `edmc decode` writes.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "edmc/export.h"
#include "edmc/frame.h"
#include "edmc/status.h"

namespace edmc::api {

// The header and frame table of a stream (edmc info).
struct StreamInfo {
  uint64_t bytes = 0;
  uint32_t frames = 0;
  uint32_t gofs = 0;
  uint32_t gof_size = 0;         // the nominal GoF the encoder was asked for
  uint32_t qp = 0, level = 0;    // of the Draco I-frames
  std::string rt_coding;         // "adaptive" or "huffman"
  uint64_t source_vertices = 0;  // sum over frames: the bpvf denominator
  double bpvf = 0;
  std::array<float, 3> bbox_min{}, bbox_max{};  // of the source sequence
  uint32_t first_frame = 0;      // position of frame 0 in the source (shards)
  uint32_t segment_frames = 0;   // a segment starts every this many frames (0 = one)
  uint32_t version_minor = 0;    // of the format (major 1)
  std::vector<FrameFacts> frame_facts;
};

class EDMC_API Decoder {
 public:
  // kCorruptStream (the message names the chunk and offset) for anything that is not a valid
  // stream; kBadInput for a missing file.
  static Result<Decoder> Open(std::vector<uint8_t> bytes);
  static Result<Decoder> OpenFile(const std::string& path);
  Decoder(Decoder&&) noexcept;
  Decoder& operator=(Decoder&&) noexcept;
  ~Decoder();

  const StreamInfo& info() const;
  size_t frame_count() const;
  size_t gof_count() const;
  // The frames of group g (< gof_count()), in order.
  Result<std::vector<DecodedFrame>> DecodeGof(size_t g, Progress* progress = nullptr) const;
  // Every frame in order, one GoF at a time; a sink error stops the decode and is returned.
  Status DecodeAll(const std::function<Status(DecodedFrame&&)>& sink, Progress* progress = nullptr) const;

 private:
  struct Impl;
  explicit Decoder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Stream facts without decoding a mesh.
EDMC_API Result<StreamInfo> Info(const std::string& path);

}  // namespace edmc::api
