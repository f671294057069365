#include "tests/fuzz/stream_reseal.h"

#include <cstring>

#include "codec/core/crc32.h"
#include "codec/core/format.h"
#include "codec/stream/chunks.h"
#include "codec/stream/container.h"

namespace edmc::fuzz {

namespace {

struct RawChunk {
  uint32_t type = 0;
  std::vector<uint8_t> payload;
};

uint32_t Le32(const uint8_t* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24; }

// The chunks as laid out, lengths trusted only as far as the bytes go; stops at END.
std::vector<RawChunk> SplitChunks(const uint8_t* data, size_t size) {
  std::vector<RawChunk> chunks;
  size_t pos = kFileHeaderBytes;
  while (pos + 8 <= size) {
    RawChunk c;
    c.type = Le32(data + pos);
    const size_t left = size - pos - 8, length = std::min<size_t>(Le32(data + pos + 4), left);
    c.payload.assign(data + pos + 8, data + pos + 8 + length);
    pos += 8 + length + 4;  // the old CRC is dropped
    if (c.type == format::kChunkEnd) break;
    chunks.push_back(std::move(c));
  }
  return chunks;
}

// LEB128 varint at *pos, or false.
bool ReadVar(const std::vector<uint8_t>& b, size_t* pos, uint64_t* v) {
  *v = 0;
  for (int shift = 0; shift < 64 && *pos < b.size(); shift += 7) {
    const uint8_t byte = b[(*pos)++];
    *v |= uint64_t(byte & 0x7f) << shift;
    if (!(byte & 0x80)) return true;
  }
  return false;
}

void WriteVar(std::vector<uint8_t>* out, uint64_t v) {
  do {
    out->push_back(uint8_t((v & 0x7f) | (v >= 0x80 ? 0x80 : 0)));
    v >>= 7;
  } while (v);
}

// Frame chunks get their position as index; returns their source vertices (0 if unreadable).
uint64_t FixFrame(RawChunk* c, uint32_t index) {
  size_t pos = 0;
  uint64_t old_index = 0, verts = 0;
  if (!ReadVar(c->payload, &pos, &old_index) || !ReadVar(c->payload, &pos, &verts)) return 0;
  std::vector<uint8_t> fixed;
  WriteVar(&fixed, index);
  WriteVar(&fixed, verts);
  fixed.insert(fixed.end(), c->payload.begin() + long(pos), c->payload.end());
  c->payload = std::move(fixed);
  return verts;
}

void Put(std::vector<uint8_t>* b, size_t at, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) (*b)[at + size_t(i)] = uint8_t(v >> (8 * i));
}

}  // namespace

std::vector<uint8_t> Reseal(const uint8_t* data, size_t size) {
  std::vector<RawChunk> chunks = SplitChunks(data, size);
  uint32_t frames = 0;
  uint64_t vertices = 0;
  std::vector<GofEntry> gofs;
  for (RawChunk& c : chunks) {
    if (c.type != format::kChunkIFrame && c.type != format::kChunkPFrame) continue;
    if (c.type == format::kChunkIFrame || gofs.empty()) gofs.push_back({frames, 0, 0});
    ++gofs.back().frame_count;
    vertices += FixFrame(&c, frames++);
  }
  const bool indexed = chunks.size() >= 2 && chunks[1].type == format::kChunkGofIndex;
  if (indexed) chunks[1].payload = chunks::EncodeGofIndex(gofs);  // its size is final now: offsets follow
  if (!chunks.empty() && chunks[0].type == format::kChunkSequenceHeader &&
      (chunks[0].payload.size() == chunks::kHeaderBytes || chunks[0].payload.size() == chunks::kHeaderBytesV10)) {
    Put(&chunks[0].payload, 0, frames, 4);
    Put(&chunks[0].payload, 20, vertices, 8);
  }
  size_t offset = kFileHeaderBytes, g = 0;
  for (const RawChunk& c : chunks) {
    if (c.type == format::kChunkIFrame && g < gofs.size()) gofs[g++].offset = offset;
    offset += c.payload.size() + kChunkOverheadBytes;
  }
  if (indexed) chunks[1].payload = chunks::EncodeGofIndex(gofs);
  std::vector<uint8_t> out = FileHeaderBytes();
  if (size >= kFileHeaderBytes) {  // the input's version (a seed of an older format stays one)
    std::copy(data + 8, data + 12, out.begin() + 8);
    const uint32_t crc = Crc32(out.data(), 12);
    for (int k = 0; k < 4; ++k) out[size_t(12 + k)] = uint8_t(crc >> (8 * k));
  }
  for (const RawChunk& c : chunks) {
    const std::vector<uint8_t> bytes = ChunkBytes(c.type, c.payload);
    out.insert(out.end(), bytes.begin(), bytes.end());
  }
  const std::vector<uint8_t> end = ChunkBytes(format::kChunkEnd, {});
  out.insert(out.end(), end.begin(), end.end());
  return out;
}

}  // namespace edmc::fuzz
