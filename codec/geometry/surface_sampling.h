// Area-uniform random points on a triangle mesh, reproducible on every machine: the sample set
// of the METRO surface distance (method.md section 8; Cignoni, Rocchini, Scopigno, "Metro:
// measuring error on simplified surfaces", Computer Graphics Forum 17(2), 1998).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

// Returns samples_per_face * face_count points (at least 1 when the mesh has any area; none when
// it has no face of positive area). Each point picks a face with probability proportional to its
// area, then uniform barycentric weights in it. The points come out grouped by face in face
// order, so consecutive queries on them stay close in space (faster BVH queries).
// Same mesh and seed -> bit-identical points on every platform: the generator is splitmix64
// and the arithmetic is plain IEEE double (no std:: distributions, which differ by library).
// Faces with an out-of-range index or a non-finite corner count as zero area.
std::vector<Vec3> SampleSurface(const Mesh& mesh, int samples_per_face, uint64_t seed);
// The same with `count` points in all (none without area).
std::vector<Vec3> SampleSurfacePoints(const Mesh& mesh, size_t count, uint64_t seed);

}  // namespace edmc
