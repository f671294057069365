#include "codec/decoder.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>

#include "codec/frame_edits.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/plausibility.h"
#include "codec/residual/residual_coding.h"
#include "codec/residual/tangential.h"

namespace edmc {

namespace {

using Clock = std::chrono::steady_clock;

const NodeSet* FindNodeSet(const StreamContent& s, uint32_t id) {
  for (const NodeSet& n : s.node_sets)
    if (n.id == id) return &n;
  return nullptr;
}

Expected<ReconstructedFrame> DecodeIntra(const FrameChunk& chunk) {
  ReconstructedFrame f;
  EDMC_ASSIGN_OR_RETURN(f.mesh, DecodeIFrame(chunk.payload.data(), chunk.payload.size(),
                                             MaxIFrameVertices(chunk.source_vertices)));
  return f;
}

// The GoF model is rebuilt from the decoded I-frame exactly as the encoder built it. A carried
// set takes the previous GoF's nodes from its last frame (`before`, null when there is none).
Expected<std::shared_ptr<const GofModel>> ModelFor(const ParsedStream& s, const FrameChunk& chunk,
                                                   const ReconstructedFrame& iframe, const ReconstructedFrame* before) {
  const NodeSet* set = FindNodeSet(s.content, chunk.node_set);
  std::vector<uint32_t> vertices = set->vertices;
  if (set->carried_from) {
    if (!before || !before->model || before->info.node_set != set->carried_from)
      return CorruptStream("node set " + std::to_string(set->id) + " is carried from set " +
                           std::to_string(set->carried_from) + ", which the previous GoF does not use");
    vertices = CarryNodes(before->mesh, before->model->node_vertices, iframe.mesh);
  }
  for (uint32_t v : vertices)
    if (v >= iframe.mesh.vertex_count())
      return CorruptStream("node set " + std::to_string(set->id) + " names vertex " + std::to_string(v) +
                           " of an I-frame with " + std::to_string(iframe.mesh.vertex_count()));
  return std::shared_ptr<const GofModel>(
      std::make_shared<GofModel>(BuildGofModel(iframe.mesh, std::move(vertices), s.content.header.binding_q, false)));
}

// What the frames of one GoF share while it is decoded.
struct GofState {
  const ReconstructedFrame* before = nullptr;  // the previous GoF's last frame (node-set reuse)
  RtTablesPtr tables;            // the entropy tables its P-frames use, and their 1-based index
  uint32_t tables_index = 0;
};

// The welds and coding order a P-frame's residuals and edits use: the previous frame's (it carries
// the edits before it), or, in a GoF not edited so far, the I-frame's, built at first need.
std::shared_ptr<const ResidualTopology> TopologyFor(const FrameChunk& chunk, const ReconstructedFrame& previous,
                                                    const ReconstructedFrame& iframe) {
  if (previous.topology) return previous.topology;
  const bool needed = !chunk.residual.empty() || !chunk.refinement.empty() || !chunk.deletion.empty() || !chunk.patch.empty();
  return needed ? std::make_shared<const ResidualTopology>(BuildResidualTopology(iframe.mesh)) : nullptr;
}

Expected<ReconstructedFrame> DecodePredicted(const ParsedStream& s, const FrameChunk& chunk,
                                             const ReconstructedFrame& previous, const ReconstructedFrame& iframe,
                                             const std::vector<NodeTransform>* previous_rt, GofState& gof) {
  ReconstructedFrame f;
  f.model = previous.model;
  if (!f.model || previous.info.node_set != chunk.node_set) {  // the GoF's first P-frame
    EDMC_ASSIGN_OR_RETURN(f.model, ModelFor(s, chunk, iframe, gof.before));
  }
  if (chunk.tables > 0 && gof.tables_index != chunk.tables) {  // read once per GoF (ParseStream checked them)
    EDMC_ASSIGN_OR_RETURN(gof.tables, ReadRtTables(s.content.tables[chunk.tables - 1], s.content.header.rt()));
    gof.tables_index = chunk.tables;
  }
  const RtTables* tables = chunk.tables > 0 ? gof.tables.get() : nullptr;
  EDMC_ASSIGN_OR_RETURN(f.transforms, DecodeRt(chunk.payload, f.model->node_vertices.size(), previous_rt, tables,
                                               s.content.header.rt()));
  f.mesh = PredictFrame(previous.mesh, *f.model, f.transforms);
  f.topology = TopologyFor(chunk, previous, iframe);
  if (!chunk.residual.empty()) {
    // Residuals (method.md 7): the decoder moves every vertex along the prediction's normal.
    const std::vector<int32_t>* previous_q = previous.residual.empty() ? nullptr : &previous.residual;
    EDMC_ASSIGN_OR_RETURN(ResidualFrame r, DecodeResidualPayload(chunk.residual, previous_q, *f.topology));
    const std::vector<Vec3> normals = WeldedNormals(f.mesh, *f.topology);
    f.predicted = f.mesh.positions;
    ApplyResiduals(&f.mesh, normals, r.q, r.step, *f.topology);
    if (!chunk.tangential.empty()) {  // 1.3: the tangent-plane part, in the same normals' frames
      Expected<TangentialFrame> t = DecodeTangentialPayload(chunk.tangential, r.q, *f.topology);
      if (!t.ok()) return t.status().WithContext("RTAN");
      ApplyTangentialResiduals(&f.mesh, normals, *t, *f.topology);
    }
    f.residual = std::move(r.q);
    f.residual_step = r.step;
  }
  EDMC_RETURN_IF_ERROR(ApplyFrameEdits(chunk, &f));  // refinement, deleted faces, patch (1.2)
  return f;
}

}  // namespace

Expected<ParsedStream> ParseStream(const uint8_t* data, size_t size) {
  ParsedStream s;
  EDMC_ASSIGN_OR_RETURN(s.content, ReadStream(data, size));
  for (size_t i = 0; i < s.content.tables.size(); ++i) {
    Status valid = ReadRtTables(s.content.tables[i], s.content.header.rt()).status();  // checked, then dropped
    if (!valid.ok()) return valid.WithContext("entropy tables " + std::to_string(i + 1));
  }
  s.stream_bytes = size;
  return s;
}

// One frame's facts; `gof` is the index of the GoF that holds it.
static FrameInfo DescribeFrame(const FrameChunk& c, uint32_t gof) {
  FrameInfo i{c.type, c.index, gof, c.source_vertices, c.chunk_bytes * 8, (c.residual_bytes + c.tangential_bytes) * 8,
              c.type == format::FrameType::kPredicted ? c.node_set : 0};
  i.refinement_bits = c.refinement_bytes * 8;
  i.deletion_bits = c.deletion_bytes * 8;
  i.patch_bits = c.patch_bytes * 8;
  return i;
}

std::vector<FrameInfo> DescribeFrames(const StreamContent& content) {
  std::vector<FrameInfo> out;
  for (uint32_t g = 0; g < content.gofs.size(); ++g)
    for (uint32_t t = content.gofs[g].first_frame; t < content.gofs[g].first_frame + content.gofs[g].frame_count; ++t)
      out.push_back(DescribeFrame(content.frames[t], g));
  return out;
}

namespace {

// True if GoF g's node set is carried over from the GoF before it.
bool Carried(const ParsedStream& s, size_t g) {
  const GofEntry& e = s.content.gofs[g];
  if (e.frame_count < 2) return false;
  const NodeSet* set = FindNodeSet(s.content, s.content.frames[e.first_frame + 1].node_set);
  return set && set->carried_from;
}

// Decodes GoF `gof` frame by frame: `sink` (may be null) gets a copy of each frame in [first,
// end) (the others are not copied) and *last becomes the GoF's last frame. Only the I-frame and
// the previous frame are held, so a GoF of thousands of P-frames decodes in the memory of two
// (hardening case 4).
Status DecodeGofFrames(const ParsedStream& s, size_t gof, const ReconstructedFrame* before, const FrameSink& sink,
                       std::optional<ReconstructedFrame>* last, size_t first = 0, size_t end = SIZE_MAX) {
  const GofEntry& g = s.content.gofs[gof];
  std::optional<ReconstructedFrame> iframe, previous;
  GofState state;
  state.before = before;
  for (uint32_t t = g.first_frame; t < g.first_frame + g.frame_count; ++t) {
    auto t0 = Clock::now();
    const FrameChunk& chunk = s.content.frames[t];
    const std::vector<NodeTransform>* previous_rt =
        t > g.first_frame + 1 ? &previous->transforms : nullptr;  // none before the first P-frame
    Expected<ReconstructedFrame> f = chunk.type == format::FrameType::kIntra
                                         ? DecodeIntra(chunk)
                                         : DecodePredicted(s, chunk, *previous, *iframe, previous_rt, state);
    if (!f.ok()) return f.status().WithContext("frame " + std::to_string(t));
    EDMC_RETURN_IF_ERROR(CheckDecodedFrame(f->mesh, s.content.header.bbox).WithContext("frame " + std::to_string(t)));
    f->info = DescribeFrame(chunk, uint32_t(gof));
    f->seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (t == g.first_frame) iframe = *f;
    if (sink && f->info.index >= first && f->info.index < end) EDMC_RETURN_IF_ERROR(sink(ReconstructedFrame(*f)));
    previous = std::move(f).value();
  }
  if (last) *last = std::move(previous);
  return Status::Ok();
}

// The last frame of the GoF before `gof`, if `gof` carries its node set from it: decoded along
// the chain of carried GoFs, front to back (a loop, not a recursion: chains can be long).
Expected<std::optional<ReconstructedFrame>> FrameBefore(const ParsedStream& s, size_t gof) {
  std::optional<ReconstructedFrame> last;
  if (gof == 0 || !Carried(s, gof)) return last;
  size_t first = gof - 1;
  while (first > 0 && Carried(s, first)) --first;
  for (size_t g = first; g < gof; ++g) {
    std::optional<ReconstructedFrame> before = std::move(last);
    EDMC_RETURN_IF_ERROR(DecodeGofFrames(s, g, before ? &*before : nullptr, nullptr, &last));
  }
  return last;
}

}  // namespace

Expected<std::vector<ReconstructedFrame>> DecodeGof(const ParsedStream& s, size_t gof) {
  if (gof >= s.content.gofs.size()) return UsageError("no GoF " + std::to_string(gof));
  EDMC_ASSIGN_OR_RETURN(std::optional<ReconstructedFrame> before, FrameBefore(s, gof));
  std::vector<ReconstructedFrame> frames;
  EDMC_RETURN_IF_ERROR(DecodeGofFrames(s, gof, before ? &*before : nullptr, [&](ReconstructedFrame&& f) {
    frames.push_back(std::move(f));
    return Status::Ok();
  }, nullptr));
  return frames;
}

Status DecodeFrames(const ParsedStream& s, size_t first, size_t end, const FrameSink& sink, Progress* progress) {
  end = std::min<size_t>(end, s.content.frames.size());
  std::vector<bool> needed(s.content.gofs.size(), false);
  for (size_t g = s.content.gofs.size(); g-- > 0;) {  // the GoFs that hold the frames, and those they carry from
    const GofEntry& gof = s.content.gofs[g];
    const bool holds = gof.first_frame + gof.frame_count > first && gof.first_frame < end;
    needed[g] = holds || (g + 1 < needed.size() && needed[g + 1] && Carried(s, g + 1));
  }
  std::optional<ReconstructedFrame> last;  // of the GoF decoded just before
  for (size_t g = 0; g < s.content.gofs.size(); ++g) {
    if (!needed[g]) {
      last.reset();
      continue;
    }
    if (IsCancelled(progress)) return Cancelled();
    Report(progress, Stage::kDecoding, int(s.content.gofs[g].first_frame), int(s.content.frames.size()));
    std::optional<ReconstructedFrame> before = std::move(last);
    EDMC_RETURN_IF_ERROR(DecodeGofFrames(s, g, before ? &*before : nullptr, sink, &last, first, end));
  }
  Report(progress, Stage::kDone, int(end), int(s.content.frames.size()));
  return Status::Ok();
}

Expected<DecodeResult> DecodeSequence(const uint8_t* data, size_t size, Progress* progress) {
  auto t0 = Clock::now();
  EDMC_ASSIGN_OR_RETURN(ParsedStream s, ParseStream(data, size));
  DecodeResult result;
  result.header = s.content.header;
  result.stream_bytes = size;
  EDMC_RETURN_IF_ERROR(DecodeFrames(s, 0, s.content.frames.size(), [&](ReconstructedFrame&& f) {
    result.frames.push_back(std::move(f));
    return Status::Ok();
  }, progress));
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace edmc
