#include "app/cli/stream_facts.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli/report_file.h"

namespace edmc::cli {

namespace {

using Json = nlohmann::ordered_json;

const NodeSet* FindSet(const StreamContent& s, uint32_t id) {
  for (const NodeSet& n : s.node_sets)
    if (n.id == id) return &n;
  return nullptr;
}

// A carried set sends no indices: its node count is its origin's (less merged duplicates,
// which only the decoder's carry finds).
size_t NodeCount(const StreamContent& s, const NodeSet& n) {
  const NodeSet* origin = &n;
  while (origin && origin->layout == format::NodeLayout::kCarried) origin = FindSet(s, origin->carried_from);
  return origin ? origin->vertices.size() : 0;
}

GofRow Gof(const StreamContent& s, size_t g) {
  GofRow row;
  row.entry = s.gofs[g];
  row.nodes = row.entry.frame_count > 1 ? FindSet(s, s.frames[row.entry.first_frame + 1].node_set) : nullptr;
  if (!row.nodes) return row;
  row.node_count = NodeCount(s, *row.nodes);
  row.key = row.nodes->key_frame == UINT32_MAX ? "-" : std::to_string(row.nodes->key_frame);
  if (row.nodes->layout == format::NodeLayout::kCarried) row.key = "from set " + std::to_string(row.nodes->carried_from);
  return row;
}

const char* CodingName(format::RtCoding c) {
  return c == format::RtCoding::kHuffmanFloat ? "huffman (float32, paper mode)" : "adaptive (quantised)";
}

double PerVertex(uint64_t bits, uint64_t vertices) { return double(bits) / (vertices ? double(vertices) : 1.0); }

double Bpvf(const StreamFacts& f) {
  const uint64_t v = f.content->header.source_vertices;
  return v ? 8.0 * double(f.bytes) / double(v) : 0.0;
}

std::string HeaderTable(const StreamFacts& f) {
  const SequenceHeader& h = f.content->header;
  std::string out = Format("stream      %llu bytes, format %u.%u\n", (unsigned long long)f.bytes, format::kVersionMajor,
                           f.content->version_minor);
  out += Format("frames      %u in %zu GoFs (nominal GoF %u)\n", h.frame_count, f.gofs.size(), h.gof_size);
  out += Format("I-frames    Draco qp %u, level %u\n", h.qp, h.level);
  out += Format("P-frames    binding q %u, R/T coding %s", h.binding_q, CodingName(h.rt_coding));
  if (h.rt_coding == format::RtCoding::kQuantizedAdaptive)
    out += Format(", steps %.3g rad / %.3g", h.rotation_step, h.translation_step);
  out += Format("\nvertices    %llu source vertices in all, bpvf %.4f\n", (unsigned long long)h.source_vertices, Bpvf(f));
  out += Format("bbox        [%.4g %.4g %.4g] - [%.4g %.4g %.4g], diagonal %.4g\n", h.bbox.min.x(), h.bbox.min.y(),
                h.bbox.min.z(), h.bbox.max.x(), h.bbox.max.y(), h.bbox.max.z(), h.bbox.diagonal());
  if (!f.content->tables.empty())
    out += Format("tables      %zu (one per segment), %zu bytes\n", f.content->tables.size(), f.table_bytes);
  if (h.segment_frames) out += Format("segments    every %u frames; first frame %u of the source\n", h.segment_frames, h.first_frame);
  return out;
}

std::string GofTable(const StreamFacts& f) {
  std::string out = "\n  gof  first  frames      offset  set  layout    nodes  key_frame\n";
  for (size_t g = 0; g < f.gofs.size(); ++g) {
    const GofRow& r = f.gofs[g];
    out += Format("%5zu %6u %7u %11llu", g, r.entry.first_frame, r.entry.frame_count, (unsigned long long)r.entry.offset);
    if (!r.nodes) {
      out += "    -\n";
      continue;
    }
    const bool carried = r.nodes->layout == format::NodeLayout::kCarried;
    out += Format(" %4u  %-8s %s%5zu  %s\n", r.nodes->id, format::NodeLayoutName(r.nodes->layout), carried ? "<=" : "  ",
                  r.node_count, r.key.c_str());
  }
  return out;
}

// Per frame: the bits of its chunks, split into motion (I-frame geometry, or R/T and node sets),
// displacement (residuals, refinement) and patch (patch, deleted faces), each also per source
// vertex, and what the reconstruction's edits did (read from the chunks' headers).
std::string FrameTable(const StreamFacts& f) {
  std::string out = "\nframe type  gof      bytes  src_verts    bpvf  motion_bpvf  displacement_bpvf  patch_bpvf"
                    "  split_edges  deleted_faces  patch_vertices\n";
  for (const FrameRow& r : f.frames) {
    const uint32_t v = r.info.source_vertices;
    out += Format("%5u    %c %4u %10llu %10u %7.3f %12.3f %18.3f %11.3f %12llu %14llu %15llu\n", r.info.index,
                  FrameTypeLetter(r.info.type), r.info.gof, (unsigned long long)(r.info.bits / 8), v,
                  PerVertex(r.info.bits, v), PerVertex(r.split.motion, v), PerVertex(r.split.residual, v),
                  PerVertex(r.split.patch, v), (unsigned long long)r.edits.split_edges,
                  (unsigned long long)r.edits.deleted_faces, (unsigned long long)r.edits.patch_vertices);
  }
  if (f.p_frame_vertices)
    out += Format("\nP-frames    %.3f bpvf motion + %.3f bpvf displacement + %.3f bpvf patch\n",
                  PerVertex(f.p_frames.motion, f.p_frame_vertices), PerVertex(f.p_frames.residual, f.p_frame_vertices),
                  PerVertex(f.p_frames.patch, f.p_frame_vertices));
  return out;
}

Json Vector(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// The header, with the keys of edmc.info() in Python where they overlap.
Json HeaderJson(const StreamFacts& f) {
  const SequenceHeader& h = f.content->header;
  Json j;
  j["bytes"] = f.bytes;
  j["format"] = std::to_string(format::kVersionMajor) + "." + std::to_string(f.content->version_minor);
  j["frames"] = h.frame_count;
  j["gofs"] = f.gofs.size();
  j["gof_size"] = h.gof_size;
  j["qp"] = h.qp;
  j["level"] = h.level;
  j["binding_q"] = h.binding_q;
  j["rt_coding"] = h.rt_coding == format::RtCoding::kHuffmanFloat ? "huffman" : "adaptive";
  j["rotation_step"] = h.rotation_step;
  j["translation_step"] = h.translation_step;
  j["source_vertices"] = h.source_vertices;
  j["bpvf"] = Bpvf(f);
  j["bbox_min"] = Vector(h.bbox.min);
  j["bbox_max"] = Vector(h.bbox.max);
  j["bbox_diagonal"] = h.bbox.diagonal();
  j["tables"] = f.content->tables.size();
  j["table_bytes"] = f.table_bytes;
  j["first_frame"] = h.first_frame;
  j["segment_frames"] = h.segment_frames;
  return j;
}

Json GofJson(const GofRow& r, size_t g) {
  Json j{{"gof", g}, {"first_frame", r.entry.first_frame}, {"frames", r.entry.frame_count}, {"offset", r.entry.offset}};
  j["node_set"] = r.nodes ? Json(r.nodes->id) : Json(nullptr);
  j["layout"] = r.nodes ? Json(format::NodeLayoutName(r.nodes->layout)) : Json(nullptr);
  j["nodes"] = r.node_count;
  j["key_frame"] = r.nodes && r.nodes->key_frame != UINT32_MAX && r.nodes->layout != format::NodeLayout::kCarried
                       ? Json(r.nodes->key_frame) : Json(nullptr);
  j["carried_from"] = r.nodes && r.nodes->layout == format::NodeLayout::kCarried ? Json(r.nodes->carried_from) : Json(nullptr);
  return j;
}

Json FrameJson(const FrameRow& r) {
  const uint32_t v = r.info.source_vertices;
  return Json{{"index", r.info.index},
              {"type", std::string(1, FrameTypeLetter(r.info.type))},
              {"gof", r.info.gof},
              {"bits", r.info.bits},
              {"residual_bits", r.info.residual_bits},
              {"source_vertices", v},
              {"bytes", r.info.bits / 8},
              {"bpvf", PerVertex(r.info.bits, v)},
              {"motion_bpvf", PerVertex(r.split.motion, v)},
              {"displacement_bpvf", PerVertex(r.split.residual, v)},
              {"patch_bpvf", PerVertex(r.split.patch, v)},
              {"split_edges", r.edits.split_edges},
              {"deleted_faces", r.edits.deleted_faces},
              {"patch_vertices", r.edits.patch_vertices}};
}

}  // namespace

Expected<StreamFacts> GatherFacts(const StreamContent& s, uint64_t bytes) {
  StreamFacts f;
  f.content = &s;
  f.bytes = bytes;
  for (const std::vector<uint8_t>& t : s.tables) f.table_bytes += t.size();
  for (size_t g = 0; g < s.gofs.size(); ++g) f.gofs.push_back(Gof(s, g));
  const std::vector<FrameInfo> frames = DescribeFrames(s);
  for (size_t i = 0; i < frames.size(); ++i) {
    Expected<EditCounts> edits = CountFrameEdits(s.frames[i]);
    if (!edits.ok()) return edits.status().WithContext("frame " + std::to_string(i));
    const FrameRow row{frames[i], SplitBits(frames[i]), *edits};
    if (row.info.type == format::FrameType::kPredicted) {
      f.p_frames.motion += row.split.motion, f.p_frames.residual += row.split.residual, f.p_frames.patch += row.split.patch;
      f.p_frame_vertices += row.info.source_vertices;
    }
    f.frames.push_back(row);
  }
  return f;
}

std::string InfoTable(const StreamFacts& f) { return HeaderTable(f) + GofTable(f) + FrameTable(f); }

std::string InfoJson(const StreamFacts& f) {
  Json j = HeaderJson(f);
  Json gofs = Json::array(), frames = Json::array();
  for (size_t g = 0; g < f.gofs.size(); ++g) gofs.push_back(GofJson(f.gofs[g], g));
  for (const FrameRow& r : f.frames) frames.push_back(FrameJson(r));
  j["gof_table"] = std::move(gofs);
  j["frame_table"] = std::move(frames);
  const uint64_t v = f.p_frame_vertices;
  j["p_frames"] = v ? Json{{"motion_bpvf", PerVertex(f.p_frames.motion, v)},
                           {"displacement_bpvf", PerVertex(f.p_frames.residual, v)},
                           {"patch_bpvf", PerVertex(f.p_frames.patch, v)}}
                    : Json(nullptr);
  return j.dump(2) + "\n";
}

}  // namespace edmc::cli
