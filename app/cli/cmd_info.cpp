// edmc info IN.edm
#include <cstdio>

#include "app/cli/commands.h"
#include "app/common/args.h"
#include "app/common/bits_split.h"
#include "app/common/exit_codes.h"
#include "codec/decoder.h"
#include "codec/frame_edits.h"
#include "codec/core/file_util.h"

namespace edmc::cli {

namespace {

CommandSpec InfoSpec() {
  return {"info", "IN.edm", "Prints the sequence header, the GoF index and every frame's type and size.", 1, {}};
}

const char* CodingName(format::RtCoding c) {
  return c == format::RtCoding::kHuffmanFloat ? "huffman (float32, paper mode)" : "adaptive (quantised)";
}

void PrintHeader(const StreamContent& s, uint64_t bytes) {
  const SequenceHeader& h = s.header;
  std::printf("stream      %llu bytes, format %u.%u\n", (unsigned long long)bytes, format::kVersionMajor,
              s.version_minor);
  std::printf("frames      %u in %zu GoFs (nominal GoF %u)\n", h.frame_count, s.gofs.size(), h.gof_size);
  std::printf("I-frames    Draco qp %u, level %u\n", h.qp, h.level);
  std::printf("P-frames    binding q %u, R/T coding %s", h.binding_q, CodingName(h.rt_coding));
  if (h.rt_coding == format::RtCoding::kQuantizedAdaptive)
    std::printf(", steps %.3g rad / %.3g", h.rotation_step, h.translation_step);
  std::printf("\nvertices    %llu source vertices in all, bpvf %.4f\n", (unsigned long long)h.source_vertices,
              h.source_vertices ? 8.0 * double(bytes) / double(h.source_vertices) : 0.0);
  std::printf("bbox        [%.4g %.4g %.4g] - [%.4g %.4g %.4g], diagonal %.4g\n", h.bbox.min.x(), h.bbox.min.y(),
              h.bbox.min.z(), h.bbox.max.x(), h.bbox.max.y(), h.bbox.max.z(), h.bbox.diagonal());
  size_t table_bytes = 0;
  for (const std::vector<uint8_t>& t : s.tables) table_bytes += t.size();
  if (!s.tables.empty()) std::printf("tables      %zu (one per segment), %zu bytes\n", s.tables.size(), table_bytes);
  if (h.segment_frames) std::printf("segments    every %u frames; first frame %u of the source\n", h.segment_frames, h.first_frame);
}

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

void PrintGofs(const StreamContent& s) {
  std::printf("\n  gof  first  frames      offset  set  layout    nodes  key_frame\n");
  for (size_t g = 0; g < s.gofs.size(); ++g) {
    const GofEntry& e = s.gofs[g];
    std::printf("%5zu %6u %7u %11llu", g, e.first_frame, e.frame_count, (unsigned long long)e.offset);
    const NodeSet* n = e.frame_count > 1 ? FindSet(s, s.frames[e.first_frame + 1].node_set) : nullptr;
    if (!n) {
      std::printf("    -\n");
      continue;
    }
    const bool carried = n->layout == format::NodeLayout::kCarried;
    std::string key = n->key_frame == UINT32_MAX ? "-" : std::to_string(n->key_frame);
    if (carried) key = "from set " + std::to_string(n->carried_from);
    std::printf(" %4u  %-8s %s%5zu  %s\n", n->id, format::NodeLayoutName(n->layout), carried ? "<=" : "  ", NodeCount(s, *n),
                key.c_str());
  }
}

// Per frame: the bits of its chunks, split into motion (I-frame geometry, or R/T and node sets),
// displacement (residuals, refinement) and patch (patch, deleted faces), each also per source
// vertex, and what the reconstruction's edits did (read from the chunks' headers).
Status PrintFrames(const StreamContent& s) {
  std::printf("\nframe type  gof      bytes  src_verts    bpvf  motion_bpvf  displacement_bpvf  patch_bpvf"
              "  split_edges  deleted_faces  patch_vertices\n");
  uint64_t motion = 0, residual = 0, patch = 0, vertices = 0;
  const std::vector<FrameInfo> frames = DescribeFrames(s);
  for (size_t i = 0; i < frames.size(); ++i) {
    const FrameInfo& f = frames[i];
    const double v = f.source_vertices ? double(f.source_vertices) : 1.0;
    const BitsSplit split = SplitBits(f);
    Expected<EditCounts> edits = CountFrameEdits(s.frames[i]);
    if (!edits.ok()) return edits.status().WithContext("frame " + std::to_string(i));
    std::printf("%5u    %c %4u %10llu %10u %7.3f %12.3f %18.3f %11.3f %12llu %14llu %15llu\n", f.index,
                FrameTypeLetter(f.type), f.gof, (unsigned long long)(f.bits / 8), f.source_vertices, double(f.bits) / v,
                double(split.motion) / v, double(split.residual) / v, double(split.patch) / v,
                (unsigned long long)edits->split_edges, (unsigned long long)edits->deleted_faces,
                (unsigned long long)edits->patch_vertices);
    if (f.type == format::FrameType::kPredicted)
      motion += split.motion, residual += split.residual, patch += split.patch, vertices += f.source_vertices;
  }
  if (vertices)
    std::printf("\nP-frames    %.3f bpvf motion + %.3f bpvf displacement + %.3f bpvf patch\n",
                double(motion) / double(vertices), double(residual) / double(vertices), double(patch) / double(vertices));
  return Status::Ok();
}

}  // namespace

int RunInfo(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(InfoSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  const std::string& path = args->positionals()[0];
  Expected<MappedFile> bytes = MappedFile::Open(path, format::kMaxStreamFileBytes);
  if (!bytes.ok()) return Fail(bytes.status());  // a missing input is exit 2, as in every command
  Expected<ParsedStream> s = ParseStream(bytes->data(), bytes->size());
  if (!s.ok()) return Fail(s.status().WithContext(path));
  PrintHeader(s->content, bytes->size());
  PrintGofs(s->content);
  if (Status st = PrintFrames(s->content); !st.ok()) return Fail(st.WithContext(path));
  return kExitOk;
}

int RunBench(int argc, char** argv) {
  (void)argc;
  (void)argv;
  return Fail(UsageError("edmc bench: use the edmc-bench program (see docs/results.md)"));
}

}  // namespace edmc::cli
