// The meaning of the .edm chunks (docs/format.md): sequence header, GoF index, entropy tables,
// node sets and frames. WriteStream and ReadStream mirror each other step by step; ReadStream
// checks every field before use, so a decoder never sees an inconsistent stream.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/format.h"
#include "codec/geometry/mesh.h"
#include "codec/core/status.h"
#include "codec/entropy/rt_coding.h"

namespace edmc {

struct SequenceHeader {
  uint32_t frame_count = 0;
  uint32_t gof_size = 0;      // nominal GoF length the encoder was asked for
  uint8_t qp = 0;             // Draco position quantisation bits of the I-frames
  uint8_t level = 0;          // Draco compression level
  uint8_t binding_q = 4;      // nearest nodes per vertex (method.md 3)
  format::RtCoding rt_coding = format::RtCoding::kHuffmanFloat;
  float rotation_step = 0;    // quantisation steps (kQuantizedAdaptive only)
  float translation_step = 0;
  uint64_t source_vertices = 0;  // sum over frames (bpvf denominator)
  Aabb bbox;                  // of the whole source sequence (every shard of it: --bbox-from)
  // Since 1.1 (older streams read as 0 and 0):
  uint32_t first_frame = 0;     // position of frame 0 in the source sequence (shards)
  uint32_t segment_frames = 0;  // a segment (no state carried into it) starts every this many frames; 0 = one segment

  RtParams rt() const { return {rt_coding, rotation_step, translation_step}; }
};

struct GofEntry {
  uint32_t first_frame = 0;
  uint32_t frame_count = 0;
  uint64_t offset = 0;  // file offset of the GoF's I-frame chunk
};

struct NodeSet {
  uint32_t id = 0;
  std::vector<uint32_t> vertices;  // sorted ascending, indices into the GoF's decoded I-frame
  // Since 1.1 (informative, except `carried_from`):
  format::NodeLayout layout = format::NodeLayout::kUnknown;
  uint32_t key_frame = UINT32_MAX;  // the frame an optimised layout was fitted to
  // Node-set reuse (method.md 2): nonzero = this set is set `carried_from` moved onto this GoF's
  // I-frame (no indices are sent; `vertices` is empty and the decoder derives them: each node's
  // position in the previous GoF's last frame, snapped to the nearest vertex of the new I-frame).
  uint32_t carried_from = 0;
};

struct FrameChunk {
  format::FrameType type = format::FrameType::kIntra;
  uint32_t index = 0;
  uint32_t source_vertices = 0;  // of the source frame (for bpvf)
  uint32_t node_set = 0;         // P-frames: id of the NodeSet they use
  uint32_t tables = 0;           // P-frames: 1-based index into StreamContent::tables, 0 = none
  std::vector<uint8_t> payload;  // Draco bytes (I) or coded R/T (P)
  std::vector<uint8_t> residual; // P-frames: the RSDL chunk's payload, empty = no residuals
  std::vector<uint8_t> tangential; // P-frames since 1.3: the RTAN payload (needs an RSDL), empty = none
  // P-frames since 1.2, each empty when absent: the RFIN, DELF and PTCH payloads (method.md 7).
  std::vector<uint8_t> refinement, deletion, patch;
  uint64_t chunk_bytes = 0;      // on disk, with chunk overhead (filled by ReadStream/WriteStream)
  uint64_t residual_bytes = 0;   // of them, the RSDL chunk
  uint64_t tangential_bytes = 0; // the RTAN chunk
  uint64_t refinement_bytes = 0, deletion_bytes = 0, patch_bytes = 0;  // and the edit chunks
};

struct StreamContent {
  uint16_t version_minor = format::kVersionMinor;  // of the file read (ReadStream)
  SequenceHeader header;
  std::vector<GofEntry> gofs;       // derived from frames on write
  std::vector<std::vector<uint8_t>> tables;  // entropy tables (TABL), one per segment that needs them
  std::vector<NodeSet> node_sets;
  std::vector<FrameChunk> frames;
};

// Lays out chunks: SEQH, GOFX, then per GoF: the TABL its P-frames use (where first used), IFRM,
// and per P-frame the NODE set it uses (where first used) and the PFRM; END. Fills gofs and
// each frame's chunk_bytes. The same layout as StreamWriter (codec/stream/stream_writer.h).
std::vector<uint8_t> WriteStream(StreamContent& content);

// Parses and validates the whole stream (structure, ranges, consistency of frames, GoFs, nodes).
Expected<StreamContent> ReadStream(const uint8_t* data, size_t size);
inline Expected<StreamContent> ReadStream(const std::vector<uint8_t>& bytes) {
  return ReadStream(bytes.data(), bytes.size());
}

// Splits frame types into GoFs: a GoF starts at every I-frame.
std::vector<GofEntry> GofsFromFrames(const std::vector<FrameChunk>& frames);

}  // namespace edmc
