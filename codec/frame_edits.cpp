#include "codec/frame_edits.h"

#include <algorithm>
#include <optional>
#include <string>

#include "codec/geometry/topology.h"
#include "codec/patch/face_mask.h"
#include "codec/patch/patch.h"
#include "codec/refine/refine.h"

namespace edmc {

FrameEditor::FrameEditor(ReconstructedFrame* frame, size_t source_vertices)
    : f_(frame), source_vertices_(source_vertices) {}

Binding* FrameEditor::MutableBinding() {
  if (!model_) {
    model_ = std::make_shared<GofModel>(*f_->model);
    f_->model = model_;
  }
  return &model_->binding;
}

Status FrameEditor::CheckGrowth() const {
  const size_t bound = MaxReconstructionVertices(source_vertices_);
  if (f_->mesh.vertex_count() > bound)
    return CorruptStream("the reconstruction grows to " + std::to_string(f_->mesh.vertex_count()) +
                         " vertices, more than " + std::to_string(bound) + " for a source of " +
                         std::to_string(source_vertices_));
  return Status::Ok();
}

Status FrameEditor::Refine(const std::vector<uint8_t>& payload) {
  if (!f_->model || !f_->topology) return CorruptStream("refinement of a frame without a model");
  const ResidualTopology& topo = *f_->topology;
  EDMC_ASSIGN_OR_RETURN(const RefinementHeader h, ReadRefinementHeader(payload));
  const EdgeCandidates candidates = ListEdgeCandidates(f_->mesh, topo, h.min_length);
  const std::vector<int32_t>& residual = f_->residual.size() == topo.order.size() ? f_->residual : std::vector<int32_t>();
  EDMC_ASSIGN_OR_RETURN(const Refinement r, DecodeRefinement(payload, candidates, residual, topo.order.size()));
  if (f_->mesh.vertex_count() + r.splits() > MaxReconstructionVertices(source_vertices_))
    return CorruptStream("refinement: " + std::to_string(r.splits()) + " new vertices pass the reconstruction's bound");
  ApplyRefinement(&f_->mesh, MutableBinding(), WeldedNormals(f_->mesh, topo), topo, candidates, r, &f_->face_origin,
                  uint8_t(FaceOrigin::kRefined));
  changed_ = true;
  return CheckGrowth();
}

Status FrameEditor::DeleteFaces(const std::vector<uint8_t>& payload) {
  EDMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> mask, DecodeFaceMask(payload, f_->mesh.face_count()));
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) f_->deleted_faces.push_back(f_->mesh.faces[i]);
  edmc::DeleteFaces(&f_->mesh, mask, &f_->face_origin);
  changed_ = true;
  return Status::Ok();
}

Status FrameEditor::AddPatch(const std::vector<uint8_t>& payload) {
  if (!f_->model) return CorruptStream("patch of a frame without a model");
  const size_t room = MaxReconstructionVertices(source_vertices_) - std::min(f_->mesh.vertex_count(),
                                                                             MaxReconstructionVertices(source_vertices_));
  EDMC_ASSIGN_OR_RETURN(const Mesh patch, DecodePatch(payload, room));
  AppendPatch(&f_->mesh, MutableBinding(), patch, &f_->face_origin, uint8_t(FaceOrigin::kPatch));
  changed_ = true;
  return CheckGrowth();
}

void FrameEditor::Finish() {
  if (!changed_ || !f_->topology) return;
  f_->topology = std::make_shared<const ResidualTopology>(UpdateResidualTopology(*f_->topology, f_->mesh));
  // A frame whose faces are all from the reference keeps no tags.
  bool tagged = false;
  for (uint8_t t : f_->face_origin) tagged |= t != 0;
  if (!tagged) f_->face_origin.clear();
}

Status ApplyFrameEdits(const FrameChunk& chunk, ReconstructedFrame* frame) {
  FrameEditor editor(frame, chunk.source_vertices);
  if (!chunk.refinement.empty()) EDMC_RETURN_IF_ERROR(editor.Refine(chunk.refinement).WithContext("RFIN"));
  if (!chunk.deletion.empty()) EDMC_RETURN_IF_ERROR(editor.DeleteFaces(chunk.deletion).WithContext("DELF"));
  if (!chunk.patch.empty()) EDMC_RETURN_IF_ERROR(editor.AddPatch(chunk.patch).WithContext("PTCH"));
  editor.Finish();
  return Status::Ok();
}

namespace {

// The refinement of one frame, when some candidate edge is split.
Expected<std::vector<uint8_t>> PlanRefinement(const SurfaceIndex& source, const EditOptions& o, size_t budget,
                                              const ReconstructedFrame& f) {
  const ResidualTopology& topo = *f.topology;
  const float min_length = 0.7f * o.level_length / float(1 << (o.refine_levels - 1));
  const EdgeCandidates candidates = ListEdgeCandidates(f.mesh, topo, min_length);
  const std::vector<Vec3> normals = WeldedNormals(f.mesh, topo);
  ResidualOptions ro;
  ro.step = o.refine_step;
  ro.rounding = o.rounding;
  ro.max_distance = o.max_distance;
  Refinement r{o.refine_step, min_length,
               ComputeRefinement(f.mesh, normals, topo, candidates, source, ro, budget, o.split_threshold)};
  if (r.splits() == 0) return std::vector<uint8_t>();
  const std::vector<int32_t>& residual = f.residual.size() == topo.order.size() ? f.residual : std::vector<int32_t>();
  return EncodeRefinement(r, candidates, residual, topo.order.size());
}

}  // namespace

namespace {

// Vertices the frame may still gain: the live bound and the bound on every vertex, ghosts too.
size_t Room(const Mesh& m, const EditOptions& o) {
  const size_t live = ReferencedVertexCount(m), all = m.vertex_count();
  return std::min(o.max_live_vertices - std::min(live, o.max_live_vertices), o.max_vertices - std::min(all, o.max_vertices));
}

}  // namespace

EditOptions EditOptionsFor(const EncoderSettings& s, const Aabb& bbox, float step, float level_length,
                           size_t source_vertices) {
  EditOptions o;
  const double diag = bbox.diagonal();
  o.refine_levels = s.refine_levels;
  o.refine_step = step;
  o.rounding = s.residual_rounding;
  o.split_threshold = (1 - o.rounding) * o.refine_step;
  o.level_length = level_length;
  o.patches = s.patches;
  o.tau = float(s.PatchThreshold() * diag);
  o.rule = s.deletion_rule;
  o.max_distance = float(0.05 * diag);
  o.grid.qp = s.iframe.qp;
  o.grid.level = s.iframe.level;
  o.grid.origin = bbox.min;
  const Vec3 e = bbox.extent();
  o.grid.range = std::max({e.x(), e.y(), e.z()});
  o.delete_tau = float(s.DeleteThreshold() * diag);
  o.keep_beyond = std::max(o.delete_tau, o.tau);
  o.max_live_vertices = size_t(double(s.VertexGrowth()) * double(source_vertices));
  o.max_vertices = MaxReconstructionVertices(source_vertices) * 3 / 4;  // the decoder's bound, with a margin
  // --refine always: wherever found, within the vertex rule. On dancer at --qp 12 with 3x the
  // source's vertices this puts the P-frames at 1.3-1.4e-4 of the diagonal (against 1.9-2.5e-4
  // rationed), 11.6 bpvf at 1.07e-4 for the sequence (docs/results.md, issue 23).
  if (s.RefineEverywhere()) {
    o.refine_whole_room = true;
    o.max_vertices = MaxReconstructionVertices(source_vertices);
  }
  return o;
}

Expected<EditStats> PlanRefinementEdit(const SurfaceIndex& source_index, const EditOptions& o, ReconstructedFrame* f,
                                       FrameChunk* chunk) {
  EditStats stats;
  if (o.refine_levels <= 0 || !f->topology) return stats;
  FrameEditor editor(f, chunk->source_vertices);
  // Half the room stays for patches (new surface matters more per vertex than resolution), and
  // the frame takes its share of the rest: a GoF's first frames would otherwise spend the whole
  // bound on refinement and leave its later frames nothing to patch with.
  // --refine always (refine_whole_room): the whole room, whatever this frame's share.
  const double share = o.refine_whole_room ? 1.0 : 0.5 * double(std::clamp(o.refine_share, 0.0f, 1.0f));
  const size_t budget = size_t(double(Room(f->mesh, o)) * share);
  EDMC_ASSIGN_OR_RETURN(chunk->refinement, PlanRefinement(source_index, o, budget, *f));
  if (chunk->refinement.empty()) return stats;
  EDMC_RETURN_IF_ERROR(editor.Refine(chunk->refinement));
  EDMC_ASSIGN_OR_RETURN(const RefinementHeader h, ReadRefinementHeader(chunk->refinement));
  stats.split_edges = h.splits;
  editor.Finish();
  return stats;
}

Expected<EditStats> PlanCoverageEdits(const Mesh& source, const TriangleBvh& source_bvh, const TriangleBvh& frame_bvh,
                                      const EditOptions& o, ReconstructedFrame* f, FrameChunk* chunk) {
  EditStats stats;
  if (!o.patches) return stats;
  FrameEditor editor(f, chunk->source_vertices);
  const std::vector<uint8_t> off = FindOffSurfaceFaces(f->mesh, source_bvh, o.delete_tau, o.rule);
  const size_t deleted = size_t(std::count(off.begin(), off.end(), uint8_t(1)));
  if (deleted > 0 && deleted < f->mesh.face_count()) {
    chunk->deletion = EncodeFaceMask(off);
    EDMC_RETURN_IF_ERROR(editor.DeleteFaces(chunk->deletion));
    stats.deleted_faces = deleted;
  }
  // What is left of the reconstruction: the caller's tree unless faces were deleted.
  std::optional<TriangleBvh> cleaned;
  if (stats.deleted_faces) cleaned.emplace(f->mesh);
  const TriangleBvh& reconstruction = cleaned ? *cleaned : frame_bvh;
  PatchOptions po;
  po.tau = o.tau;
  po.keep_beyond = o.keep_beyond;
  po.max_vertices = Room(f->mesh, o);
  const PatchRegions regions = FindUncoveredRegions(source, reconstruction, po);
  if (!regions.mesh.empty()) {
    EDMC_ASSIGN_OR_RETURN(chunk->patch, EncodePatch(regions.mesh, o.grid));
    EDMC_RETURN_IF_ERROR(editor.AddPatch(chunk->patch));
    EDMC_ASSIGN_OR_RETURN(const PatchHeader h, ReadPatchHeader(chunk->patch));
    stats.patch_vertices = h.vertices;
    stats.patch_components = regions.components;
  }
  editor.Finish();
  return stats;
}

Expected<EditCounts> CountFrameEdits(const FrameChunk& chunk) {
  EditCounts c;
  if (!chunk.refinement.empty()) {
    EDMC_ASSIGN_OR_RETURN(const RefinementHeader h, ReadRefinementHeader(chunk.refinement));
    c.split_edges = h.splits;
  }
  if (!chunk.deletion.empty()) {
    EDMC_ASSIGN_OR_RETURN(c.deleted_faces, DeletedFaceCount(chunk.deletion));
  }
  if (!chunk.patch.empty()) {
    EDMC_ASSIGN_OR_RETURN(const PatchHeader h, ReadPatchHeader(chunk.patch));
    c.patch_vertices = h.vertices;
    c.patch_faces = h.faces;
  }
  return c;
}

}  // namespace edmc
