// The payload of each .edm chunk (docs/format.md), encoder and decoder side by side. The
// decoders check every field before it is used; StreamWriter and ReadStream (stream.h) lay the
// chunks out and check that they fit together.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/stream/container.h"
#include "codec/stream/stream.h"

namespace edmc::chunks {

// SEQH. Version 1.0 wrote 52 bytes; 1.1 adds first frame and segment length (60 bytes).
constexpr size_t kHeaderBytesV10 = 52;
constexpr size_t kHeaderBytes = 60;
std::vector<uint8_t> EncodeHeader(const SequenceHeader& h);
Expected<SequenceHeader> DecodeHeader(const ChunkView& c);

// GOFX: u32 count, then 16 bytes per GoF.
constexpr size_t kGofEntryBytes = 16;
std::vector<uint8_t> EncodeGofIndex(const std::vector<GofEntry>& gofs);
Expected<std::vector<GofEntry>> DecodeGofIndex(const ChunkView& c);

// NODE: id, count, sorted indices as differences (method.md 6).
std::vector<uint8_t> EncodeNodeSet(const NodeSet& s);
Expected<NodeSet> DecodeNodeSet(const ChunkView& c);

// IFRM / PFRM: index, source vertex count, (P) node set id, then the payload.
std::vector<uint8_t> EncodeFrame(const FrameChunk& f);
Expected<FrameChunk> DecodeFrame(const ChunkView& c);

}  // namespace edmc::chunks
