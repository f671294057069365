// Meshes built in code, so most tests need no files: spheres, capsules, and a walking
// capsule figure whose tessellation (and so vertex count and connectivity) can change per frame.
// Every generator is deterministic: the same arguments give bit-identical meshes.
#pragma once

#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc::test {

// Subdivided icosahedron, projected on the sphere. subdivisions >= 0 (clamped);
// 10 * 4^s + 2 vertices, 20 * 4^s faces; closed, manifold, outward (counter-clockwise) faces.
Mesh MakeIcosphere(int subdivisions, float radius, Vec3 center = Vec3::Zero());

// Latitude/longitude sphere around the y axis: `rings` latitude bands (>= 2), `segments`
// around (>= 3), both clamped. 2 + (rings - 1) * segments vertices; closed, manifold, outward.
Mesh MakeUvSphere(int rings, int segments, float radius, Vec3 center = Vec3::Zero());

// A cylinder from a to b with hemispherical caps: `rings` latitude rings per cap (>= 1),
// `segments` around (>= 3). Closed, manifold, outward. a == b gives a sphere.
Mesh MakeCapsule(Vec3 a, Vec3 b, float radius, int rings, int segments);

// Concatenates parts (indices offset); no welding.
Mesh MergeMeshes(const std::vector<Mesh>& parts);

// A human-like figure about 1.8 units tall (y up, feet near y = 0, walking towards +z):
// torso, head, and two-segment arms and legs, each part a closed capsule (parts overlap, as
// in a union of volumes). phase in [0, 1) is the walk cycle (periodic: phase 0 == phase 1);
// resolution >= 1 (clamped) sets the tessellation: 1 -> ~1.0k vertices, 2 -> ~1.6k,
// 3 -> ~2.4k, 4 -> ~3.4k.
Mesh MakeFigure(float phase, int resolution);

// `frames` evenly spaced phases of one walk cycle. changing_topology = false: every frame has
// resolution 2 (same vertex count and faces, only positions move). true: the resolution cycles
// 1, 2, 3, 4, 1, ... so consecutive frames differ in vertex count and connectivity, like a
// volumetric capture meshed per frame.
std::vector<Mesh> MakeFigureSequence(int frames, bool changing_topology);

}  // namespace edmc::test
