#include "codec/stream/stream.h"

#include <cmath>
#include <map>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/stream/container.h"

namespace edmc {

using namespace format;

namespace {

// ---- sequence header -------------------------------------------------------------------------

std::vector<uint8_t> EncodeHeader(const SequenceHeader& h) {
  ByteWriter w;
  w.U32(h.frame_count);
  w.U32(h.gof_size);
  w.U8(h.qp);
  w.U8(h.level);
  w.U8(h.binding_q);
  w.U8(uint8_t(h.rt_coding));
  w.F32(h.rotation_step);
  w.F32(h.translation_step);
  w.U64(h.source_vertices);
  for (int i = 0; i < 3; ++i) w.F32(h.bbox.min[i]);
  for (int i = 0; i < 3; ++i) w.F32(h.bbox.max[i]);
  return w.take();
}

Expected<SequenceHeader> DecodeHeader(const ChunkView& c) {
  ByteReader r(c.data, c.size);
  SequenceHeader h;
  EDMC_ASSIGN_OR_RETURN(h.frame_count, r.U32("frame count"));
  EDMC_ASSIGN_OR_RETURN(h.gof_size, r.U32("gof size"));
  EDMC_ASSIGN_OR_RETURN(h.qp, r.U8("qp"));
  EDMC_ASSIGN_OR_RETURN(h.level, r.U8("level"));
  EDMC_ASSIGN_OR_RETURN(h.binding_q, r.U8("binding q"));
  EDMC_ASSIGN_OR_RETURN(uint8_t coding, r.U8("rt coding"));
  EDMC_ASSIGN_OR_RETURN(h.rotation_step, r.F32("rotation step"));
  EDMC_ASSIGN_OR_RETURN(h.translation_step, r.F32("translation step"));
  EDMC_ASSIGN_OR_RETURN(h.source_vertices, r.U64("source vertices"));
  for (Vec3* corner : {&h.bbox.min, &h.bbox.max}) {
    for (int i = 0; i < 3; ++i) {
      EDMC_ASSIGN_OR_RETURN((*corner)[i], r.F32("bounding box"));
    }
  }
  if (h.frame_count == 0 || h.frame_count > kMaxFrames)
    return CorruptStream("sequence header: frame count " + std::to_string(h.frame_count) + " out of range");
  if (coding > uint8_t(RtCoding::kQuantizedAdaptive))
    return CorruptStream("sequence header: unknown R/T coding " + std::to_string(coding));
  h.rt_coding = RtCoding(coding);
  if (h.binding_q < 1 || h.binding_q > 16)
    return CorruptStream("sequence header: binding q " + std::to_string(h.binding_q) + " out of range");
  bool quantised = h.rt_coding == RtCoding::kQuantizedAdaptive;
  if (quantised && !(h.rotation_step > 0 && h.translation_step > 0 && std::isfinite(h.rotation_step) &&
                     std::isfinite(h.translation_step)))
    return CorruptStream("sequence header: invalid quantisation steps");
  if (!r.at_end()) return CorruptStream("sequence header: unexpected trailing bytes");
  return h;
}

// ---- GoF index ---------------------------------------------------------------------------------

constexpr size_t kGofEntryBytes = 16;

std::vector<uint8_t> EncodeGofIndex(const std::vector<GofEntry>& gofs) {
  ByteWriter w;
  w.U32(uint32_t(gofs.size()));
  for (const GofEntry& g : gofs) {
    w.U32(g.first_frame);
    w.U32(g.frame_count);
    w.U64(g.offset);
  }
  return w.take();
}

Expected<std::vector<GofEntry>> DecodeGofIndex(const ChunkView& c) {
  ByteReader r(c.data, c.size);
  EDMC_ASSIGN_OR_RETURN(uint32_t n, r.U32("gof count"));
  if (uint64_t(n) * kGofEntryBytes != r.remaining())
    return CorruptStream("GoF index: " + std::to_string(n) + " entries do not match its " +
                         std::to_string(c.size) + " bytes");
  std::vector<GofEntry> gofs(n);
  for (GofEntry& g : gofs) {
    g.first_frame = *r.U32("gof");
    g.frame_count = *r.U32("gof");
    g.offset = *r.U64("gof");
  }
  return gofs;
}

// ---- node sets: sorted indices sent as differences (method.md 6) --------------------------------

std::vector<uint8_t> EncodeNodeSet(const NodeSet& s) {
  ByteWriter w;
  w.VarU(s.id);
  w.VarU(s.vertices.size());
  uint32_t prev = 0;
  for (uint32_t v : s.vertices) {
    w.VarU(v - prev);
    prev = v;
  }
  return w.take();
}

Expected<NodeSet> DecodeNodeSet(const ChunkView& c) {
  ByteReader r(c.data, c.size);
  NodeSet s;
  EDMC_ASSIGN_OR_RETURN(uint64_t id, r.VarU("node set id"));
  EDMC_ASSIGN_OR_RETURN(uint64_t n, r.Count("node count", 1));
  if (id > kMaxNodes || n == 0 || n > kMaxNodes)
    return CorruptStream("node set: id " + std::to_string(id) + " / count " + std::to_string(n) + " out of range");
  s.id = uint32_t(id);
  s.vertices.reserve(n);
  uint64_t v = 0;
  for (uint64_t i = 0; i < n; ++i) {
    EDMC_ASSIGN_OR_RETURN(uint64_t d, r.VarU("node index delta"));
    if ((i > 0 && d == 0) || v + d >= kMaxVerticesPerFrame)
      return CorruptStream("node set " + std::to_string(id) + ": node " + std::to_string(i) +
                           " index not increasing or out of range");
    v += d;
    s.vertices.push_back(uint32_t(v));
  }
  if (!r.at_end()) return CorruptStream("node set: unexpected trailing bytes");
  return s;
}

// ---- frames --------------------------------------------------------------------------------------

std::vector<uint8_t> EncodeFrame(const FrameChunk& f) {
  ByteWriter w;
  w.VarU(f.index);
  w.VarU(f.source_vertices);
  if (f.type == FrameType::kPredicted) w.VarU(f.node_set);
  w.Bytes(f.payload.data(), f.payload.size());
  return w.take();
}

Expected<FrameChunk> DecodeFrame(const ChunkView& c) {
  ByteReader r(c.data, c.size);
  FrameChunk f;
  f.type = c.type == kChunkIFrame ? FrameType::kIntra : FrameType::kPredicted;
  EDMC_ASSIGN_OR_RETURN(uint64_t index, r.VarU("frame index"));
  EDMC_ASSIGN_OR_RETURN(uint64_t verts, r.VarU("source vertex count"));
  if (index >= kMaxFrames || verts > kMaxVerticesPerFrame)
    return CorruptStream("frame chunk at byte " + std::to_string(c.offset) + ": index or vertex count out of range");
  f.index = uint32_t(index);
  f.source_vertices = uint32_t(verts);
  if (f.type == FrameType::kPredicted) {
    EDMC_ASSIGN_OR_RETURN(uint64_t set, r.VarU("node set id"));
    if (set > kMaxNodes) return CorruptStream("frame " + std::to_string(index) + ": node set id out of range");
    f.node_set = uint32_t(set);
  }
  f.payload.assign(r.cursor(), r.cursor() + r.remaining());
  f.chunk_bytes = c.total_bytes();
  return f;
}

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
  ContainerWriter out;
  out.AddChunk(kChunkSequenceHeader, EncodeHeader(s.header));
  s.gofs = GofsFromFrames(s.frames);
  size_t index_at = out.AddChunk(kChunkGofIndex, EncodeGofIndex(s.gofs));  // offsets patched below
  if (!s.tables.empty()) out.AddChunk(kChunkEntropyTables, s.tables);
  std::map<uint32_t, const NodeSet*> pending;
  for (const NodeSet& n : s.node_sets) pending[n.id] = &n;
  size_t gof = 0;
  for (FrameChunk& f : s.frames) {
    size_t before = out.size();
    uint32_t type = f.type == FrameType::kIntra ? kChunkIFrame : kChunkPFrame;
    if (f.type == FrameType::kPredicted && pending.count(f.node_set)) {  // a set precedes first use
      out.AddChunk(kChunkNodeSet, EncodeNodeSet(*pending[f.node_set]));
      pending.erase(f.node_set);
    }
    size_t at = out.AddChunk(type, EncodeFrame(f));
    if (f.type == FrameType::kIntra) s.gofs[gof++].offset = at;
    f.chunk_bytes = out.size() - before;  // node sets are charged to the frame that needs them
  }
  out.ReplacePayload(index_at, EncodeGofIndex(s.gofs));
  return out.Finish();
}

Expected<StreamContent> ReadStream(const uint8_t* data, size_t size) {
  EDMC_ASSIGN_OR_RETURN(std::vector<ChunkView> chunks, ParseContainer(data, size));
  if (chunks.size() < 2 || chunks[0].type != kChunkSequenceHeader || chunks[1].type != kChunkGofIndex)
    return CorruptStream("stream does not start with a sequence header and a GoF index");
  StreamContent s;
  EDMC_ASSIGN_OR_RETURN(s.header, DecodeHeader(chunks[0]));
  EDMC_ASSIGN_OR_RETURN(std::vector<GofEntry> declared, DecodeGofIndex(chunks[1]));
  uint64_t pending_node_bytes = 0;
  for (size_t i = 2; i < chunks.size(); ++i) {
    const ChunkView& c = chunks[i];
    if (c.type == kChunkEntropyTables) {
      if (!s.frames.empty() || !s.tables.empty()) return CorruptStream("misplaced entropy tables chunk");
      s.tables.assign(c.data, c.data + c.size);
    } else if (c.type == kChunkNodeSet) {
      EDMC_ASSIGN_OR_RETURN(NodeSet n, DecodeNodeSet(c));
      for (const NodeSet& o : s.node_sets)
        if (o.id == n.id) return CorruptStream("node set " + std::to_string(n.id) + " defined twice");
      s.node_sets.push_back(std::move(n));
      pending_node_bytes += c.total_bytes();
    } else if (c.type == kChunkIFrame || c.type == kChunkPFrame) {
      if (s.frames.size() >= s.header.frame_count) return CorruptStream("more frames than the header declares");
      EDMC_ASSIGN_OR_RETURN(FrameChunk f, DecodeFrame(c));
      f.chunk_bytes += pending_node_bytes;
      pending_node_bytes = 0;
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
