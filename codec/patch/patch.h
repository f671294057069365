// Topology patches (method.md 7, issue 16 item 2). Inside a GoF the reconstruction keeps the
// I-frame's connectivity, so surface that appears in the capture (a hand coming out from behind
// the body, a sleeve opening, arms that separate) is never covered by moving vertices. The encoder
// finds the source regions the reconstruction does not cover and sends them as one small mesh,
// coded by Draco on the sequence's quantisation grid (the PTCH chunk). Both sides append it to
// the reconstruction; each patch vertex moves from then on like the nearest reference vertex
// whose normal agrees, so later P-frames carry the patch with its neighbours' motion, and the
// next frame is predicted from the patched surface (closed loop).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/deform/deformation.h"
#include "codec/geometry/bvh.h"
#include "codec/geometry/mesh.h"
#include "codec/iframe/draco_iframe.h"

namespace edmc {

struct PatchOptions {
  float tau = 0;              // a source vertex farther than this from the reconstruction is uncovered
  size_t min_faces = 10;      // smaller components are dropped ...
  float keep_beyond = 0;      // ... unless some vertex is farther than this (0: always dropped)
  int grow_rings = 1;         // kept regions grow by this many rings of source faces (overlap, no crack)
  size_t max_vertices = 0;    // the largest components first, while their vertices fit (0: no bound)
};

// Statistics of what FindUncoveredRegions kept.
struct PatchRegions {
  Mesh mesh;                  // the kept source faces and their vertices (compacted, source order)
  size_t components = 0;      // kept
  size_t dropped = 0;         // components below min_faces
  float max_distance = 0;     // of a kept vertex to the reconstruction
};

// Encoder: source faces whose three vertices all lie farther than tau from the reconstruction
// (indexed by `reconstruction`, whose unreferenced vertices are not surface), in connected
// components (through shared, welded vertices); small ones dropped, the rest grown by rings.
// Exact closest points (the reconstruction's BVH): an approximate one that overstates distances
// by a fraction of an edge would patch surface that is covered.
PatchRegions FindUncoveredRegions(const Mesh& source, const TriangleBvh& reconstruction, const PatchOptions& o);

// The PTCH payload: `varint` vertex count, `varint` face count (of the patch as Draco decodes
// it), then a Draco mesh on the sequence grid (iframe/draco_iframe.h, EncodeMeshOnGrid).
Expected<std::vector<uint8_t>> EncodePatch(const Mesh& regions, const GridSettings& grid);
struct PatchHeader {
  uint64_t vertices = 0, faces = 0;
};
Expected<PatchHeader> ReadPatchHeader(const std::vector<uint8_t>& payload);
// Safe on untrusted input: kCorruptStream when the counts pass max_vertices (or 8x that for
// faces), Draco fails, or the decoded mesh does not have the counts the header gives.
Expected<Mesh> DecodePatch(const std::vector<uint8_t>& payload, size_t max_vertices);

// Both sides: appends `patch` (its vertices after the reference's, its faces after its faces,
// tagged `tag` in *face_tags, if given: one tag per face, empty meaning all 0) and a binding for every patch vertex: that
// of the nearest reference vertex in a face whose area-weighted normal agrees with the patch
// vertex's (positive dot product; among its 8 nearest, nearest first, ties to the lower index;
// the nearest when none agrees). Deterministic.
void AppendPatch(Mesh* reference, Binding* binding, const Mesh& patch, std::vector<uint8_t>* face_tags, uint8_t tag);

}  // namespace edmc
