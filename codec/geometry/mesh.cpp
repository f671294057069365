#include "codec/geometry/mesh.h"

namespace edmc {

Aabb BoundingBox(const Mesh& mesh) {
  Aabb box;
  for (const Vec3& p : mesh.positions) box.extend(p);
  return box;
}

static Vec3 FaceCross(const Mesh& mesh, const Face& f) {
  const Vec3& a = mesh.positions[f[0]];
  return (mesh.positions[f[1]] - a).cross(mesh.positions[f[2]] - a);
}

std::vector<Vec3> FaceNormals(const Mesh& mesh) {
  std::vector<Vec3> normals(mesh.faces.size());
  for (size_t i = 0; i < mesh.faces.size(); ++i) {
    Vec3 n = FaceCross(mesh, mesh.faces[i]);
    float len = n.norm();
    normals[i] = len > 0 ? Vec3(n / len) : Vec3::Zero();
  }
  return normals;
}

std::vector<Vec3> VertexNormals(const Mesh& mesh) {
  // The unnormalised cross product is the area weight.
  std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
  for (const Face& f : mesh.faces) {
    Vec3 n = FaceCross(mesh, f);
    for (uint32_t v : f) normals[v] += n;
  }
  for (Vec3& n : normals) {
    float len = n.norm();
    n = len > 0 ? Vec3(n / len) : Vec3::Zero();
  }
  return normals;
}

double SurfaceArea(const Mesh& mesh) {
  double area = 0;
  for (const Face& f : mesh.faces) area += 0.5 * double(FaceCross(mesh, f).norm());
  return area;
}

float MeanEdgeLength(const Mesh& mesh) {
  double sum = 0;
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) sum += double((mesh.positions[f[size_t(k)]] - mesh.positions[f[size_t((k + 1) % 3)]]).norm());
  return mesh.faces.empty() ? 0.0f : float(sum / double(3 * mesh.faces.size()));
}

}  // namespace edmc
