// The edits of a P-frame's reconstruction after its residuals (method.md 7, issue 16): a
// refinement (RFIN), deleted faces (DELF) and a topology patch (PTCH), in this order. Both sides
// apply them with this code: the decoder from the stream, the encoder from the payloads it is
// about to write (so its reconstruction, which the next frame is predicted from, is the
// decoder's bit for bit).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "codec/core/status.h"
#include "codec/geometry/surface_index.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/patch/face_mask.h"
#include "codec/reconstruction.h"
#include "codec/settings.h"
#include "codec/stream/stream.h"

namespace edmc {

// A reconstruction keeps every vertex it ever had (ghosts too). The decoder refuses a stream
// whose reconstruction would pass this many times its source frame's vertices plus
// kReconstructionSlack (growth is bounded per frame, not only per GoF); the encoder starts a new
// GoF before it would (codec/encoder.cpp).
inline constexpr size_t kMaxReconstructionGrowth = 4;
inline constexpr size_t kReconstructionSlack = 4096;
inline size_t MaxReconstructionVertices(size_t source_vertices) {
  return kMaxReconstructionGrowth * source_vertices + kReconstructionSlack;
}

// Edits one frame in place, in the stream's order. `frame` must hold the corrected prediction
// (mesh, model, topology of its faces, residual values or none) and outlive the editor.
class FrameEditor {
 public:
  FrameEditor(ReconstructedFrame* frame, size_t source_vertices);

  Status Refine(const std::vector<uint8_t>& payload);
  Status DeleteFaces(const std::vector<uint8_t>& payload);
  Status AddPatch(const std::vector<uint8_t>& payload);
  // The model (with the new vertices' bindings) and the topology the next P-frame needs.
  void Finish();

  bool changed() const { return changed_; }

 private:
  Binding* MutableBinding();
  Status CheckGrowth() const;

  ReconstructedFrame* f_;
  size_t source_vertices_;
  std::shared_ptr<GofModel> model_;  // the frame's copy, made at the first edit that adds vertices
  bool changed_ = false;
};

// The decoder: every edit a P-frame chunk carries.
Status ApplyFrameEdits(const FrameChunk& chunk, ReconstructedFrame* frame);

// ---- the encoder's side ------------------------------------------------------------------------

struct EditOptions {
  int refine_levels = 0;       // 0 = no refinement
  float refine_step = 0;       // displacement step, scene units
  float rounding = 1.0f / 3;   // dead zone of the displacements
  float split_threshold = 0;   // an edge is split when its midpoint misses the source by this much
  float level_length = 0;      // edges at least this long are level-0 candidates (scene units)
  bool patches = false;        // deleted faces and patches
  float tau = 0;               // scene units: source regions farther than this are patched
  float delete_tau = 0;        // scene units: faces farther than this (by the rule) are deleted
  float keep_beyond = 0;       // scene units: a patch component this far is kept however small
  OffSurfaceRule rule = OffSurfaceRule::kAnyVertex;
  float max_distance = 0;      // a closest point farther than this is not trusted (displacements)
  GridSettings grid;           // the patches' Draco grid
  float refine_share = 1;      // of the room for refinement, the share this frame may use
  // false: half the room stays for patches (the gated default); true (--refine always): the
  // refinement takes every split it finds within the vertex bound.
  bool refine_whole_room = false;
  size_t max_live_vertices = 0;   // live vertices after the edits, at most
  size_t max_vertices = 0;        // every vertex (ghosts too), at most
};

// The edit options of a P-frame of a source with `source_vertices` vertices, from the settings
// (levels, thresholds that follow the quality knob, the vertex rule), the sequence's bbox (the
// patches' grid, the diagonal the thresholds are fractions of), the displacement step (the
// residuals') and the GoF's level-0 edge length.
EditOptions EditOptionsFor(const EncoderSettings& s, const Aabb& bbox, float step, float level_length,
                           size_t source_vertices);

// What one frame's edits did (the encoder's report; `edmc info` reads the same from the stream).
struct EditStats {
  size_t split_edges = 0, deleted_faces = 0, patch_vertices = 0, patch_components = 0;
  bool any() const { return split_edges || deleted_faces || patch_vertices; }
};

// The encoder decides a frame's edits in two steps, each applied through a FrameEditor (so the
// reconstruction is the decoder's) and writing its payloads into *chunk, so that it can weigh
// each against the frame without it:
// the refinement: the candidate edges whose midpoints miss the source by a displacement step or
// more (the largest first, within the vertex bounds) ...
Expected<EditStats> PlanRefinementEdit(const SurfaceIndex& source_index, const EditOptions& o, ReconstructedFrame* frame,
                                       FrameChunk* chunk);
// ... then coverage: the faces the rule finds farther than delete_tau from the source, and the
// source regions farther than tau from what is left, as a patch. frame_bvh is the tree of
// frame->mesh as it comes in (the encoder has it from its estimate).
Expected<EditStats> PlanCoverageEdits(const Mesh& source, const TriangleBvh& source_bvh, const TriangleBvh& frame_bvh,
                                      const EditOptions& o, ReconstructedFrame* frame, FrameChunk* chunk);

// Per-frame counts read from the edit payloads' headers alone (`edmc info`, no mesh decoded).
struct EditCounts {
  uint64_t split_edges = 0, deleted_faces = 0, patch_vertices = 0, patch_faces = 0;
};
Expected<EditCounts> CountFrameEdits(const FrameChunk& chunk);

}  // namespace edmc
