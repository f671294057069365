// The triangle mesh every block of the codec works on: positions and faces, nothing else.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross() is defined here, not in Core
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace edmc {

using Vec3 = Eigen::Vector3f;  // 12 bytes, no alignment requirement: safe in std::vector
using Face = std::array<uint32_t, 3>;

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Face> faces;

  size_t vertex_count() const { return positions.size(); }
  size_t face_count() const { return faces.size(); }
  bool empty() const { return positions.empty() || faces.empty(); }
  // Contiguous xyz floats (Vec3 is exactly three floats).
  const float* position_data() const { return positions.empty() ? nullptr : positions[0].data(); }
};

struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<float>::max());
  Vec3 max = Vec3::Constant(std::numeric_limits<float>::lowest());

  bool valid() const { return (min.array() <= max.array()).all(); }
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    if (b.valid()) {
      extend(b.min);
      extend(b.max);
    }
  }
  Vec3 extent() const { return valid() ? Vec3(max - min) : Vec3::Zero(); }
  float diagonal() const { return extent().norm(); }
  Vec3 center() const { return valid() ? Vec3(0.5f * (min + max)) : Vec3::Zero(); }
};

Aabb BoundingBox(const Mesh& mesh);
// Area-weighted vertex normals, unit length (zero for isolated vertices).
std::vector<Vec3> VertexNormals(const Mesh& mesh);
// Unit face normals (zero for degenerate faces).
std::vector<Vec3> FaceNormals(const Mesh& mesh);
double SurfaceArea(const Mesh& mesh);
// Mean length of the faces' edges (each face's three, so inner edges count twice); 0 without faces.
float MeanEdgeLength(const Mesh& mesh);

}  // namespace edmc
