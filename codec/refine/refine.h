// A refined reference (method.md 7, issue 16 item 1): adaptive midpoint subdivision of the
// reconstruction with one displacement per new vertex, as in V-DMC's subdivision + displacement
// coding (a lifting scheme: the coarse vertices are corrected first, by the residuals; a new
// vertex is predicted at the midpoint of its corrected edge and only the rest is sent).
//
// Inside a GoF every P-frame's reconstruction is a different sampling of the surface than the
// source (the decoded I-frame's vertices, moved): even with every vertex snapped onto the
// source, the faces between them cut through its curvature and noise. Halving the edges where
// that costs the most lowers this floor. The refined vertices then belong to the reconstruction
// (their bindings merged from the edge's ends), so the next P-frames move and correct them like
// any other vertex: a refinement is sent once and inherited by the rest of the GoF.
//
// Candidates are the welded edges of the reconstruction no shorter than a length the stream
// gives, in the residual topology's coding order (by later end, then earlier end). Each sends a
// quantised distance along the midpoint's normal (dead zone); an edge is split exactly when that
// value is not zero, so the significance flags are the refinement mask and cost little where the
// surface is already flat. A face with 1, 2 or 3 split edges becomes 2, 3 or 4 faces (no
// T-junctions: an edge is split for both of its faces).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/deform/deformation.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/surface_index.h"
#include "codec/residual/residual.h"

namespace edmc {

// The candidate edges of a reconstruction, as both sides list them.
struct EdgeCandidates {
  std::vector<uint32_t> edge;     // index into topo.earlier of each candidate, in coding order
  std::vector<uint32_t> earlier;  // per candidate: the slot coded first ...
  std::vector<uint32_t> later;    // ... and the other one
};
// Every welded edge (topo.earlier) whose length in `frame` is at least min_length.
EdgeCandidates ListEdgeCandidates(const Mesh& frame, const ResidualTopology& topo, float min_length);

// One refinement as the RFIN chunk carries it.
struct Refinement {
  float step = 0;          // of the displacements, scene units (> 0)
  float min_length = 0;    // candidate edges are at least this long (scene units)
  std::vector<int32_t> q;  // one per candidate; non-zero = split, displaced q * step along the normal
  size_t splits() const;
};

// Encoder: the distance along each candidate's midpoint normal to the source, dead-zone
// quantised with `options` (its step and rounding); 0 (no split) where it is below min_split
// (scene units; a split pays only where the midpoint misses by enough), at least one step where
// it is not. `normals`: WeldedNormals of `frame`. When more than `max_splits` are non-zero, the
// smallest |distance| are zeroed (ties: later candidates first). Deterministic for any thread count.
std::vector<int32_t> ComputeRefinement(const Mesh& frame, const std::vector<Vec3>& normals, const ResidualTopology& topo,
                                       const EdgeCandidates& candidates, const SurfaceIndex& source,
                                       const ResidualOptions& options, size_t max_splits, float min_split = 0);

// The RFIN payload: f32 step, f32 minimum length, varint candidate count, varint split count,
// then one range-coder stream of a significance bit per candidate and, for each non-zero value, a
// sign and |q| - 1. Contexts: this frame's residuals at the edge's ends (`residual`, per slot, may
// be empty) and whether an already-coded edge at either end was split. docs/format.md has details.
std::vector<uint8_t> EncodeRefinement(const Refinement& r, const EdgeCandidates& candidates,
                                      const std::vector<int32_t>& residual, size_t slots);
// The fields before the coded values (`edmc info` reads them without decoding any mesh; the
// decoder lists the candidates from min_length, then decodes). kCorruptStream when out of range.
struct RefinementHeader {
  float step = 0, min_length = 0;
  uint64_t candidates = 0, splits = 0;
};
Expected<RefinementHeader> ReadRefinementHeader(const std::vector<uint8_t>& payload);
// kCorruptStream for a payload that does not fit (counts, step, values, bytes).
Expected<Refinement> DecodeRefinement(const std::vector<uint8_t>& payload, const EdgeCandidates& candidates,
                                      const std::vector<int32_t>& residual, size_t slots);

// Both sides: appends one vertex per split edge (at the midpoint of its ends in `frame`, moved
// q * step along the normalised sum of their normals; bindings merged from the ends) and splits
// every face that has a split edge. Children replace their parent in the face order; their tag in
// *face_tags (if given; empty meaning all 0) is `tag`.
void ApplyRefinement(Mesh* frame, Binding* binding, const std::vector<Vec3>& normals, const ResidualTopology& topo,
                     const EdgeCandidates& candidates, const Refinement& r, std::vector<uint8_t>* face_tags, uint8_t tag);

}  // namespace edmc
