#include "codec/stream/stream.h"

#include <cmath>
#include <map>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/stream/chunks.h"
#include "codec/stream/container.h"
#include "codec/stream/stream_writer.h"

namespace edmc {

using namespace format;

namespace {

// ---- consistency ---------------------------------------------------------------------------------

Status CheckFrames(const StreamContent& s) {
  if (s.frames.size() != s.header.frame_count)
    return CorruptStream("stream holds " + std::to_string(s.frames.size()) + " frames, header says " +
                         std::to_string(s.header.frame_count));
  uint64_t verts = 0;
  std::map<uint32_t, bool> sets;
  for (const NodeSet& n : s.node_sets) sets[n.id] = true;
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const FrameChunk& f = s.frames[i];
    if (f.index != i) return CorruptStream("frame " + std::to_string(i) + " is out of order (says " + std::to_string(f.index) + ")");
    if (i == 0 && f.type != FrameType::kIntra) return CorruptStream("first frame is not an I-frame");
    if (f.type == FrameType::kPredicted && !sets.count(f.node_set))
      return CorruptStream("frame " + std::to_string(i) + " uses node set " + std::to_string(f.node_set) + ", which is not defined");
    verts += f.source_vertices;
  }
  if (verts != s.header.source_vertices) return CorruptStream("source vertex counts do not add up to the header's total");
  return Status::Ok();
}

Status CheckGofs(const std::vector<GofEntry>& declared, const std::vector<GofEntry>& actual) {
  if (declared.size() != actual.size())
    return CorruptStream("GoF index lists " + std::to_string(declared.size()) + " GoFs, stream has " + std::to_string(actual.size()));
  for (size_t g = 0; g < actual.size(); ++g)
    if (declared[g].first_frame != actual[g].first_frame || declared[g].frame_count != actual[g].frame_count ||
        declared[g].offset != actual[g].offset)
      return CorruptStream("GoF index entry " + std::to_string(g) + " does not match the stream");
  return Status::Ok();
}

// True if the P-frames of the GoF that starts at *iframe (and runs to the next I-frame) use
// tables number `index` (1-based).
bool NeedsTables(const StreamContent& s, const FrameChunk* iframe, uint32_t index) {
  const FrameChunk* end = s.frames.data() + s.frames.size();
  for (const FrameChunk* f = iframe + 1; f < end && f->type == FrameType::kPredicted; ++f)
    if (f->tables == index) return true;
  return false;
}

// The chunks that may follow a PFRM, in the order they must come (each at most once).
constexpr uint32_t kFrameEdits[] = {kChunkResidual, kChunkTangential, kChunkRefinement, kChunkDeletedFaces, kChunkPatch};
int EditRank(uint32_t type) {
  for (int k = 0; k < 5; ++k)
    if (kFrameEdits[k] == type) return k;
  return -1;
}
bool IsFrameEdit(uint32_t type) { return EditRank(type) >= 0; }

// Attaches chunk i (RSDL, RTAN, RFIN, DELF or PTCH) to the P-frame it follows.
Status AttachEdit(const std::vector<ChunkView>& chunks, size_t i, StreamContent& s) {
  const ChunkView& c = chunks[i];
  const uint32_t before = chunks[i - 1].type;
  const bool follows = !s.frames.empty() && (before == kChunkPFrame || EditRank(before) >= 0) &&
                       (before == kChunkPFrame || EditRank(before) < EditRank(c.type));
  if (!follows)
    return CorruptStream(ChunkTypeName(c.type) + " chunk at byte " + std::to_string(c.offset) +
                         " does not follow a P-frame (or its edits in the order RSDL, RTAN, RFIN, DELF, PTCH)");
  FrameChunk& f = s.frames.back();
  std::vector<uint8_t>* payload[] = {&f.residual, &f.tangential, &f.refinement, &f.deletion, &f.patch};
  uint64_t* bytes[] = {&f.residual_bytes, &f.tangential_bytes, &f.refinement_bytes, &f.deletion_bytes, &f.patch_bytes};
  const int k = EditRank(c.type);
  if (c.size == 0) return CorruptStream(ChunkTypeName(c.type) + " chunk at byte " + std::to_string(c.offset) + " is empty");
  if (c.type == kChunkTangential && before != kChunkResidual)
    return CorruptStream("RTAN chunk at byte " + std::to_string(c.offset) + " does not follow its P-frame's RSDL");
  payload[k]->assign(c.data, c.data + c.size);
  *bytes[k] = c.total_bytes();
  f.chunk_bytes += c.total_bytes();
  return Status::Ok();
}

bool NextIsIFrame(const std::vector<ChunkView>& chunks, size_t i) {
  for (size_t k = i + 1; k < chunks.size(); ++k) {
    if (chunks[k].type == kChunkIFrame) return true;
    if (chunks[k].type == kChunkPFrame) return false;
  }
  return false;
}

}  // namespace

std::vector<GofEntry> GofsFromFrames(const std::vector<FrameChunk>& frames) {
  std::vector<GofEntry> gofs;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].type == FrameType::kIntra || gofs.empty()) gofs.push_back({uint32_t(i), 0, 0});
    gofs.back().frame_count++;
  }
  return gofs;
}

std::vector<uint8_t> WriteStream(StreamContent& s) {
  Expected<StreamWriter> made = StreamWriter::Create(/*temp_file=*/false);
  StreamWriter& out = *made;  // an in-memory writer cannot fail to start, nor to append
  std::map<uint32_t, const NodeSet*> pending_sets;
  for (const NodeSet& n : s.node_sets) pending_sets[n.id] = &n;
  uint32_t tables_written = 0;
  for (FrameChunk& f : s.frames) {
    if (f.type == FrameType::kIntra) {
      // A segment's tables come before its first GoF that needs them (tables are 1-based).
      while (tables_written < s.tables.size() && NeedsTables(s, &f, tables_written + 1))
        (void)out.AddTables(s.tables[tables_written++]);
    }
    if (f.type == FrameType::kPredicted && pending_sets.count(f.node_set)) {  // a set precedes first use
      (void)out.AddNodeSet(*pending_sets[f.node_set]);
      pending_sets.erase(f.node_set);
    }
    f.chunk_bytes = *out.AddFrame(f);
    auto on_disk = [](const std::vector<uint8_t>& p) { return p.empty() ? 0 : p.size() + kChunkOverheadBytes; };
    f.residual_bytes = on_disk(f.residual);
    f.tangential_bytes = on_disk(f.tangential);
    f.refinement_bytes = on_disk(f.refinement);
    f.deletion_bytes = on_disk(f.deletion);
    f.patch_bytes = on_disk(f.patch);
  }
  s.gofs = out.gofs();
  std::vector<uint8_t> bytes = *out.FinishToMemory(s.header);
  const size_t body_start = bytes.size() - out.body_bytes() - kChunkOverheadBytes;
  for (GofEntry& g : s.gofs) g.offset += body_start;
  return bytes;
}

Expected<StreamContent> ReadStream(const uint8_t* data, size_t size) {
  EDMC_ASSIGN_OR_RETURN(std::vector<ChunkView> chunks, ParseContainer(data, size));
  if (chunks.size() < 2 || chunks[0].type != kChunkSequenceHeader || chunks[1].type != kChunkGofIndex)
    return CorruptStream("stream does not start with a sequence header and a GoF index");
  StreamContent s;
  s.version_minor = uint16_t(data[10] | data[11] << 8);  // ParseContainer checked the file header
  EDMC_ASSIGN_OR_RETURN(s.header, chunks::DecodeHeader(chunks[0]));
  EDMC_ASSIGN_OR_RETURN(std::vector<GofEntry> declared, chunks::DecodeGofIndex(chunks[1]));
  uint64_t pending_bytes = 0;  // node sets and tables, charged to the next frame
  bool tables_open = false;    // a TABL may only come before an IFRM
  for (size_t i = 2; i < chunks.size(); ++i) {
    const ChunkView& c = chunks[i];
    if (c.type == kChunkEntropyTables) {
      if (tables_open || (!s.frames.empty() && !NextIsIFrame(chunks, i)))
        return CorruptStream("misplaced entropy tables chunk at byte " + std::to_string(c.offset));
      if (s.tables.size() >= kMaxFrames) return CorruptStream("too many entropy tables");
      s.tables.emplace_back(c.data, c.data + c.size);
      tables_open = true;
      pending_bytes += c.total_bytes();
    } else if (IsFrameEdit(c.type)) {
      EDMC_RETURN_IF_ERROR(AttachEdit(chunks, i, s));
    } else if (c.type == kChunkNodeSet) {
      EDMC_ASSIGN_OR_RETURN(NodeSet n, chunks::DecodeNodeSet(c));
      for (const NodeSet& o : s.node_sets)
        if (o.id == n.id) return CorruptStream("node set " + std::to_string(n.id) + " defined twice");
      s.node_sets.push_back(std::move(n));
      pending_bytes += c.total_bytes();
    } else if (c.type == kChunkIFrame || c.type == kChunkPFrame) {
      if (s.frames.size() >= s.header.frame_count) return CorruptStream("more frames than the header declares");
      EDMC_ASSIGN_OR_RETURN(FrameChunk f, chunks::DecodeFrame(c));
      if (f.type == FrameType::kPredicted) f.tables = uint32_t(s.tables.size());
      if (f.type == FrameType::kPredicted && f.tables == 0 && s.header.rt_coding == RtCoding::kHuffmanFloat)
        return CorruptStream("P-frame chunk at byte " + std::to_string(c.offset) +
                             " is Huffman-coded, but no entropy tables come before it");
      f.chunk_bytes += pending_bytes;
      pending_bytes = 0;
      tables_open = false;
      s.frames.push_back(std::move(f));
    } else {
      return CorruptStream("misplaced " + ChunkTypeName(c.type) + " chunk at byte " + std::to_string(c.offset));
    }
  }
  EDMC_RETURN_IF_ERROR(CheckFrames(s));
  s.gofs = GofsFromFrames(s.frames);
  for (size_t g = 0, i = 2; i < chunks.size(); ++i)  // offsets of the I-frame chunks
    if (chunks[i].type == kChunkIFrame) s.gofs[g++].offset = chunks[i].offset;
  EDMC_RETURN_IF_ERROR(CheckGofs(declared, s.gofs));
  return s;
}

}  // namespace edmc
