// Bridge deletion (method.md 7, issue 16 item 3): faces of a reconstruction that lie off the
// source. Inside a GoF the reconstruction keeps the I-frame's connectivity, so where parts of the
// capture separate (arms that crossed, a hand leaving the hip) faces keep spanning the gap: their
// vertices sit on the source, their interiors do not, and no per-vertex residual can move them
// there. The encoder finds such faces by their surface samples and sends a mask (the DELF chunk);
// both sides drop them. Their vertices stay (as "ghosts" when no face is left on them): still
// deformed, never output, so vertex indices, key nodes and bindings keep their meaning.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/geometry/bvh.h"
#include "codec/geometry/mesh.h"

namespace edmc {

// Which points of a face must lie within the threshold of the source for the face to stay.
enum class OffSurfaceRule : uint8_t {
  kAnyVertex,  // a face with any vertex farther than tau goes
  kCentroid,   // its centroid
  kSamples,    // its centroid, edge midpoints or vertices (the strictest: catches bridges)
};

// Encoder: 1 for every face of `mesh` that the rule finds farther than `tau` (scene units) from
// the source surface, by exact closest points (SurfaceIndex's nearest-vertex one-ring can
// overstate a distance by a fraction of an edge, about the threshold itself, and a face deleted
// for that is a hole in a surface that was fine). Parallel over fixed chunks: the same for any
// thread count.
std::vector<uint8_t> FindOffSurfaceFaces(const Mesh& mesh, const TriangleBvh& source, float tau, OffSurfaceRule rule);

// The DELF payload: `varint` face count, `varint` deleted count (> 0), then one adaptive
// range-coded bit per face in face order (context: the two faces before it; Draco's traversal
// keeps neighbours close in that order).
std::vector<uint8_t> EncodeFaceMask(const std::vector<uint8_t>& deleted);
// The deleted count, read without decoding the mask (`edmc info`).
Expected<uint64_t> DeletedFaceCount(const std::vector<uint8_t>& payload);
// kCorruptStream unless the payload codes exactly `face_count` bits, as many set as it says.
Expected<std::vector<uint8_t>> DecodeFaceMask(const std::vector<uint8_t>& payload, size_t face_count);

// Both sides: removes the masked faces (the others keep their order), and the matching entries
// of `face_tags` when it is not empty.
void DeleteFaces(Mesh* mesh, const std::vector<uint8_t>& deleted, std::vector<uint8_t>* face_tags);

}  // namespace edmc
