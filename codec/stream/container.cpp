#include "codec/stream/container.h"

#include <cstring>

#include "codec/core/byte_io.h"
#include "codec/core/crc32.h"
#include "codec/core/format.h"

namespace edmc {

namespace {

uint32_t ChunkCrc(const uint8_t* type_and_length, const uint8_t* payload, size_t size) {
  return Crc32(payload, size, Crc32(type_and_length, 8));
}

bool IsKnownChunk(uint32_t type) {
  using namespace format;
  for (uint32_t t : {kChunkSequenceHeader, kChunkGofIndex, kChunkEntropyTables, kChunkNodeSet,
                     kChunkIFrame, kChunkPFrame, kChunkResidual, kChunkTangential, kChunkRefinement, kChunkDeletedFaces,
                     kChunkPatch, kChunkEnd})
    if (t == type) return true;
  return false;
}

std::string At(size_t offset) { return " at byte " + std::to_string(offset); }

Status CheckFileHeader(const uint8_t* data, size_t size) {
  if (size < kFileHeaderBytes)
    return CorruptStream("truncated file header: " + std::to_string(size) + " of 16 bytes");
  if (std::memcmp(data, format::kMagic, 8) != 0) return CorruptStream("not an .edm stream (bad magic)");
  ByteReader r(data + 8, 8);
  uint16_t major = *r.U16("version");
  uint16_t minor = *r.U16("version");
  uint32_t crc = *r.U32("header crc");
  if (crc != Crc32(data, 12)) return CorruptStream("file header checksum mismatch");
  if (major != format::kVersionMajor)
    return CorruptStream("unsupported stream version " + std::to_string(major) + "." +
                         std::to_string(minor) + " (this decoder reads " +
                         std::to_string(format::kVersionMajor) + ".x)");
  return Status::Ok();
}

}  // namespace

std::string ChunkTypeName(uint32_t type) {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    char c = char((type >> (8 * i)) & 0xff);
    if (c < 0x20 || c > 0x7e) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08x", type);
      return hex;
    }
    name += c;
  }
  return name;
}

std::vector<uint8_t> FileHeaderBytes(uint16_t minor) {
  ByteWriter w;
  w.Bytes(format::kMagic, 8);
  w.U16(format::kVersionMajor);
  w.U16(minor);
  w.U32(Crc32(w.bytes().data(), 12));
  return w.take();
}

std::vector<uint8_t> ChunkBytes(uint32_t type, const std::vector<uint8_t>& payload) {
  ByteWriter w;
  w.U32(type);
  w.U32(uint32_t(payload.size()));
  w.Bytes(payload.data(), payload.size());
  w.U32(ChunkCrc(w.bytes().data(), payload.data(), payload.size()));
  return w.take();
}

ContainerWriter::ContainerWriter() : bytes_(FileHeaderBytes()) {}

size_t ContainerWriter::AddChunk(uint32_t type, const std::vector<uint8_t>& payload) {
  const size_t offset = bytes_.size();
  const std::vector<uint8_t> chunk = ChunkBytes(type, payload);
  bytes_.insert(bytes_.end(), chunk.begin(), chunk.end());
  return offset;
}

void ContainerWriter::ReplacePayload(size_t offset, const std::vector<uint8_t>& payload) {
  uint8_t* chunk = bytes_.data() + offset;
  std::memcpy(chunk + 8, payload.data(), payload.size());
  uint32_t crc = ChunkCrc(chunk, payload.data(), payload.size());
  for (int i = 0; i < 4; ++i) chunk[8 + payload.size() + i] = uint8_t(crc >> (8 * i));
}

std::vector<uint8_t> ContainerWriter::Finish() {
  AddChunk(format::kChunkEnd, {});
  return std::move(bytes_);
}

Expected<std::vector<ChunkView>> ParseContainer(const uint8_t* data, size_t size) {
  EDMC_RETURN_IF_ERROR(CheckFileHeader(data, size));
  std::vector<ChunkView> chunks;
  size_t pos = kFileHeaderBytes;
  while (true) {
    if (pos == size) return CorruptStream("truncated stream: no END chunk after byte " + std::to_string(pos));
    ByteReader r(data + pos, size - pos);
    EDMC_RETURN_IF_ERROR(r.Need(8, ("chunk header" + At(pos)).c_str()));
    ChunkView c;
    c.type = *r.U32("type");
    c.size = *r.U32("length");
    c.offset = pos;
    std::string name = ChunkTypeName(c.type);
    if (c.size > format::kMaxChunkBytes || c.size + 4 > r.remaining())
      return CorruptStream("truncated " + name + " chunk" + At(pos) + ": declares " +
                           std::to_string(c.size) + " bytes, " + std::to_string(r.remaining()) + " left");
    c.data = data + pos + 8;
    ByteReader crc_reader(c.data + c.size, 4);
    if (*crc_reader.U32("crc") != ChunkCrc(data + pos, c.data, c.size))
      return CorruptStream("checksum mismatch in " + name + " chunk" + At(pos));
    if (!IsKnownChunk(c.type) && !format::IsOptionalChunk(c.type))
      return CorruptStream("unsupported critical chunk " + name + At(pos));
    pos += c.total_bytes();
    if (c.type == format::kChunkEnd) {
      if (pos != size) return CorruptStream(std::to_string(size - pos) + " trailing bytes after END");
      return chunks;
    }
    if (IsKnownChunk(c.type)) chunks.push_back(c);
  }
}

}  // namespace edmc
