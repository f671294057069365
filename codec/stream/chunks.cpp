#include "codec/stream/chunks.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "codec/core/byte_io.h"
#include "codec/core/format.h"

namespace edmc::chunks {

using namespace format;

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
  w.U32(h.first_frame);  // 1.1
  w.U32(h.segment_frames);
  return w.take();
}

namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The bounding box every bbox-relative step derives from: finite, within the coordinate range,
// not inverted and not a point.
Status CheckBox(const Aabb& b) {
  for (int i = 0; i < 3; ++i)
    if (!(std::fabs(b.min[i]) <= kMaxAbsCoordinate && std::fabs(b.max[i]) <= kMaxAbsCoordinate && b.min[i] <= b.max[i]))
      return CorruptStream("sequence header: bounding box [" + Number(b.min[i]) + ", " + Number(b.max[i]) + "] on axis " +
                           std::to_string(i) + " is not finite, inverted or beyond +-1e6");
  if (!(b.diagonal() > 0)) return CorruptStream("sequence header: the bounding box is a single point");
  return Status::Ok();
}

// Values an encoder can write (docs/hardening.md, "Stream plausibility"): a stream past them is
// implausible even with valid checksums, and is refused before any frame is decoded.
Status CheckHeaderRanges(const SequenceHeader& h) {
  if (h.gof_size < 1 || h.gof_size > kMaxFrames || h.segment_frames > kMaxFrames)
    return CorruptStream("sequence header: GoF size " + std::to_string(h.gof_size) + " or segment length " +
                         std::to_string(h.segment_frames) + " out of range");
  if (h.qp > 30 || h.level > 10)  // informative for the decoder (Draco carries its own), but Draco's range
    return CorruptStream("sequence header: Draco qp " + std::to_string(h.qp) + " / level " + std::to_string(h.level) +
                         " out of range (0..30 / 0..10)");
  EDMC_RETURN_IF_ERROR(CheckBox(h.bbox));
  if (h.rt_coding != RtCoding::kQuantizedAdaptive) {  // the steps are unused and written as 0
    if (h.rotation_step != 0 || h.translation_step != 0)
      return CorruptStream("sequence header: quantisation steps " + Number(h.rotation_step) + " / " +
                           Number(h.translation_step) + " in the Huffman mode (must be 0)");
    return Status::Ok();
  }
  // An encoder's steps: rotation in (0, 1) rad, translation in (0, 1) x the diagonal.
  if (!(h.rotation_step > 0 && h.rotation_step <= 1))
    return CorruptStream("sequence header: rotation step " + Number(h.rotation_step) + " rad out of range (0, 1]");
  if (!(h.translation_step > 0 && h.translation_step <= h.bbox.diagonal()))
    return CorruptStream("sequence header: translation step " + Number(h.translation_step) +
                         " out of range (0, bbox diagonal " + Number(h.bbox.diagonal()) + "]");
  return Status::Ok();
}

}  // namespace

Expected<SequenceHeader> DecodeHeader(const ChunkView& c) {
  if (c.size != kHeaderBytesV10 && c.size != kHeaderBytes)
    return CorruptStream("sequence header: " + std::to_string(c.size) + " bytes (expected " +
                         std::to_string(kHeaderBytesV10) + " or " + std::to_string(kHeaderBytes) + ")");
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
  if (c.size == kHeaderBytes) {
    EDMC_ASSIGN_OR_RETURN(h.first_frame, r.U32("first frame"));
    EDMC_ASSIGN_OR_RETURN(h.segment_frames, r.U32("segment length"));
  }
  if (h.frame_count == 0 || h.frame_count > kMaxFrames)
    return CorruptStream("sequence header: frame count " + std::to_string(h.frame_count) + " out of range");
  if (coding > uint8_t(RtCoding::kQuantizedAdaptive))
    return CorruptStream("sequence header: unknown R/T coding " + std::to_string(coding));
  h.rt_coding = RtCoding(coding);
  if (h.binding_q < 1 || h.binding_q > 16)
    return CorruptStream("sequence header: binding q " + std::to_string(h.binding_q) + " out of range");
  if (!r.at_end()) return CorruptStream("sequence header: unexpected trailing bytes");
  EDMC_RETURN_IF_ERROR(CheckHeaderRanges(h));
  return h;
}

// ---- GoF index ---------------------------------------------------------------------------------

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
  if (s.layout != NodeLayout::kUnknown) {  // 1.1: how it was chosen, and a carried set's origin
    w.U8(uint8_t(s.layout));
    w.VarU(s.key_frame == UINT32_MAX ? 0 : uint64_t(s.key_frame) + 1);
    if (s.layout == NodeLayout::kCarried) w.VarU(s.carried_from);
  }
  return w.take();
}

Expected<NodeSet> DecodeNodeSet(const ChunkView& c) {
  ByteReader r(c.data, c.size);
  NodeSet s;
  EDMC_ASSIGN_OR_RETURN(uint64_t id, r.VarU("node set id"));
  EDMC_ASSIGN_OR_RETURN(uint64_t n, r.Count("node count", 1));
  if (id == 0 || id > kMaxNodeSets || n > kMaxNodes)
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
  if (!r.at_end()) {
    EDMC_ASSIGN_OR_RETURN(uint8_t layout, r.U8("node layout"));
    EDMC_ASSIGN_OR_RETURN(uint64_t key, r.VarU("key frame"));
    if (layout > uint8_t(NodeLayout::kCarried) || key > kMaxFrames)
      return CorruptStream("node set " + std::to_string(id) + ": layout or key frame out of range");
    s.layout = NodeLayout(layout);
    s.key_frame = key == 0 ? UINT32_MAX : uint32_t(key - 1);
    if (s.layout == NodeLayout::kCarried) {
      EDMC_ASSIGN_OR_RETURN(uint64_t from, r.VarU("carried node set"));
      if (from == 0 || from >= id || n != 0)
        return CorruptStream("node set " + std::to_string(id) + ": carried from set " + std::to_string(from) +
                             " (must be an earlier set, and send no indices)");
      s.carried_from = uint32_t(from);
    }
  }
  if (n == 0 && s.carried_from == 0) return CorruptStream("node set " + std::to_string(id) + " has no nodes");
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
    if (set > kMaxNodeSets) return CorruptStream("frame " + std::to_string(index) + ": node set id out of range");
    f.node_set = uint32_t(set);
  }
  f.payload.assign(r.cursor(), r.cursor() + r.remaining());
  f.chunk_bytes = c.total_bytes();
  return f;
}

}  // namespace edmc::chunks
