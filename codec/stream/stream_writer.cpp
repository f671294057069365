#include "codec/stream/stream_writer.h"

#include <algorithm>
#include <cstring>

#include "codec/core/file_util.h"
#include "codec/core/format.h"
#include "codec/stream/chunks.h"
#include "codec/stream/container.h"

namespace edmc {

using namespace format;

Expected<StreamWriter> StreamWriter::Create(bool temp_file) {
  StreamWriter w;
  if (temp_file) {
    w.file_.reset(std::tmpfile());
    if (!w.file_) return IoError(std::string("cannot create a temporary file for the stream: ") + std::strerror(errno));
  }
  return w;
}

StreamWriter::StreamWriter(StreamWriter&&) noexcept = default;
StreamWriter& StreamWriter::operator=(StreamWriter&&) noexcept = default;
StreamWriter::~StreamWriter() = default;

Status StreamWriter::Append(uint32_t type, const std::vector<uint8_t>& payload) {
  const std::vector<uint8_t> bytes = ChunkBytes(type, payload);
  if (file_) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), file_.get()) != bytes.size())
      return IoError(std::string("cannot write the stream's temporary file: ") + std::strerror(errno));
  } else {
    memory_.insert(memory_.end(), bytes.begin(), bytes.end());
  }
  body_bytes_ += bytes.size();
  return Status::Ok();
}

Status StreamWriter::AddTables(const std::vector<uint8_t>& payload) {
  const uint64_t before = body_bytes_;
  EDMC_RETURN_IF_ERROR(Append(kChunkEntropyTables, payload));
  pending_bytes_ += body_bytes_ - before;
  return Status::Ok();
}

Status StreamWriter::AddNodeSet(const NodeSet& set) {
  const uint64_t before = body_bytes_;
  EDMC_RETURN_IF_ERROR(Append(kChunkNodeSet, chunks::EncodeNodeSet(set)));
  pending_bytes_ += body_bytes_ - before;
  return Status::Ok();
}

Expected<uint64_t> StreamWriter::AddFrame(const FrameChunk& f) {
  const bool intra = f.type == FrameType::kIntra;
  if (intra || gofs_.empty()) gofs_.push_back({frames_, 0, body_bytes_});
  const uint64_t before = body_bytes_;
  EDMC_RETURN_IF_ERROR(Append(intra ? kChunkIFrame : kChunkPFrame, chunks::EncodeFrame(f)));
  if (!intra && !f.residual.empty()) EDMC_RETURN_IF_ERROR(Append(kChunkResidual, f.residual));
  if (!intra && !f.tangential.empty()) {
    EDMC_RETURN_IF_ERROR(Append(kChunkTangential, f.tangential));
    minor_ = std::max<uint16_t>(minor_, 3);
  }
  if (!intra && !f.refinement.empty()) EDMC_RETURN_IF_ERROR(Append(kChunkRefinement, f.refinement));
  if (!intra && !f.deletion.empty()) EDMC_RETURN_IF_ERROR(Append(kChunkDeletedFaces, f.deletion));
  if (!intra && !f.patch.empty()) EDMC_RETURN_IF_ERROR(Append(kChunkPatch, f.patch));
  gofs_.back().frame_count++;
  ++frames_;
  const uint64_t bytes = body_bytes_ - before + pending_bytes_;  // node sets / tables charged here
  pending_bytes_ = 0;
  return bytes;
}

// File header, SEQH and GOFX, with the GoF offsets moved from body to file positions.
std::vector<uint8_t> StreamWriter::Prefix(const SequenceHeader& header) const {
  std::vector<uint8_t> prefix = FileHeaderBytes(minor_);
  const std::vector<uint8_t> seqh = ChunkBytes(kChunkSequenceHeader, chunks::EncodeHeader(header));
  prefix.insert(prefix.end(), seqh.begin(), seqh.end());
  const uint64_t body_start =
      prefix.size() + kChunkOverheadBytes + 4 + chunks::kGofEntryBytes * gofs_.size();
  std::vector<GofEntry> gofs = gofs_;
  for (GofEntry& g : gofs) g.offset += body_start;
  const std::vector<uint8_t> gofx = ChunkBytes(kChunkGofIndex, chunks::EncodeGofIndex(gofs));
  prefix.insert(prefix.end(), gofx.begin(), gofx.end());
  return prefix;
}

Expected<std::vector<uint8_t>> StreamWriter::FinishToMemory(const SequenceHeader& header) {
  if (file_) return InternalError("stream writer: the body is in a file");
  std::vector<uint8_t> out = Prefix(header);
  out.insert(out.end(), memory_.begin(), memory_.end());
  const std::vector<uint8_t> end = ChunkBytes(kChunkEnd, {});
  out.insert(out.end(), end.begin(), end.end());
  memory_.clear();
  return out;
}

Expected<uint64_t> StreamWriter::FinishToFile(const SequenceHeader& header, const std::string& path, bool overwrite) {
  EDMC_ASSIGN_OR_RETURN(AtomicFile out, AtomicFile::Open(path, overwrite));
  const std::vector<uint8_t> prefix = Prefix(header);
  EDMC_RETURN_IF_ERROR(out.Write(prefix.data(), prefix.size()));
  if (file_) {  // copy the body in blocks: memory stays flat whatever the stream's size
    if (std::fflush(file_.get()) != 0 || std::fseek(file_.get(), 0, SEEK_SET) != 0)
      return IoError(path + ": cannot read back the stream's temporary file");
    std::vector<uint8_t> block(1 << 20);
    size_t n;
    while ((n = std::fread(block.data(), 1, block.size(), file_.get())) > 0)
      EDMC_RETURN_IF_ERROR(out.Write(block.data(), n));
    if (std::ferror(file_.get())) return IoError(path + ": cannot read back the stream's temporary file");
  } else {
    EDMC_RETURN_IF_ERROR(out.Write(memory_.data(), memory_.size()));
  }
  const std::vector<uint8_t> end = ChunkBytes(kChunkEnd, {});
  EDMC_RETURN_IF_ERROR(out.Write(end.data(), end.size()));
  EDMC_RETURN_IF_ERROR(out.Commit());
  return uint64_t(prefix.size() + body_bytes_ + end.size());
}

}  // namespace edmc
