// The chunk layer of the .edm container (docs/format.md): a 16-byte file header, then chunks of
// {type, length, payload, CRC-32}, closed by an END chunk. This layer knows nothing of frames;
// codec/stream/stream.h gives the chunks their meaning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/core/format.h"
#include "codec/core/status.h"

namespace edmc {

inline constexpr size_t kFileHeaderBytes = 16;  // magic 8, major 2, minor 2, crc 4
inline constexpr size_t kChunkOverheadBytes = 12;  // type 4, length 4, crc 4

struct ChunkView {
  uint32_t type = 0;
  const uint8_t* data = nullptr;  // payload, inside the parsed buffer
  size_t size = 0;                // payload bytes
  size_t offset = 0;              // of the chunk's type field from the start of the file
  size_t total_bytes() const { return size + kChunkOverheadBytes; }
};

std::string ChunkTypeName(uint32_t type);  // "SEQH", or hex for unprintable

// The 16-byte file header, and one chunk as it is laid out on disk (type, length, payload, CRC).
std::vector<uint8_t> FileHeaderBytes(uint16_t minor = format::kVersionMinor);
std::vector<uint8_t> ChunkBytes(uint32_t type, const std::vector<uint8_t>& payload);

class ContainerWriter {
 public:
  ContainerWriter();
  // Appends a chunk; returns its offset (for the GoF index).
  size_t AddChunk(uint32_t type, const std::vector<uint8_t>& payload);
  // Replaces the payload of the chunk at `offset` by one of the same size (and re-seals its CRC).
  void ReplacePayload(size_t offset, const std::vector<uint8_t>& payload);
  size_t size() const { return bytes_.size(); }
  // Appends the END chunk and returns the file.
  std::vector<uint8_t> Finish();

 private:
  std::vector<uint8_t> bytes_;
};

// Checks the file header, then every chunk (bounds, CRC, known critical type) up to END, which
// must be the last bytes. Returns the chunks without END. Errors are kCorruptStream naming the
// chunk and its offset. The views point into `data`, which must outlive them.
Expected<std::vector<ChunkView>> ParseContainer(const uint8_t* data, size_t size);

}  // namespace edmc
