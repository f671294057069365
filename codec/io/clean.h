// Validation and cleaning of loaded meshes: what every reader runs before a mesh enters the codec.
// Draco and the deformation solver both assume indices in range, finite coordinates, no faces of
// zero area and no unused vertices (unused ones would get normals of zero and key-node weights
// from nowhere), so the readers normalise here once.
#pragma once

#include <cstddef>
#include <string>

#include "codec/geometry/mesh.h"
#include "codec/core/format.h"
#include "codec/core/status.h"

namespace edmc {

struct MeshCleanReport {
  size_t polygons_triangulated = 0;  // polygons with >3 corners, fan-triangulated
  size_t degenerate_faces = 0;       // fewer than 3 corners, repeated index, or zero area
  size_t duplicate_faces = 0;        // same vertex set as an earlier face (any order/orientation)
  size_t unreferenced_vertices = 0;

  // Faces and vertices removed (triangulation removes nothing, so it is not counted).
  size_t dropped() const;
  void Add(const MeshCleanReport& other);
  // "" when nothing was dropped, else e.g. "dropped 3 degenerate faces, 1 duplicate face,
  // 5 unreferenced vertices" (only the non-zero items).
  std::string Summary() const;
};

// Drops degenerate faces, then duplicate faces (the first occurrence stays), then unreferenced
// vertices, compacting indices and keeping the order of what remains. Counts are *added* to
// *report (may be null), so one report can sum a whole sequence. Expects a mesh that passed
// ValidateMesh; a face with an out-of-range index is dropped as degenerate rather than read.
// Deterministic: the result depends only on the input.
Mesh CleanMesh(Mesh mesh, MeshCleanReport* report);

// Ok, or kBadInput "<name>: vertex 3: x = 1e+30 is outside the input range ..." for the first
// coordinate past format::kMaxAbsCoordinate (+-1e6: a 1e30 would overflow the squared distances
// the solver and the metrics sum).
Status CheckCoordinateRange(const Mesh& mesh, const std::string& name);

// Ok, or kBadInput "<name>: face 12: index 99 out of range (50 vertices)" /
// "<name>: vertex 3: y is nan" for the first bad element. Does not require a non-empty mesh.
Status ValidateMesh(const Mesh& mesh, const std::string& name);

}  // namespace edmc
