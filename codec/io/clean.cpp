// Mesh validation and cleaning (see mesh_clean.h for what is dropped and why).
#include "codec/io/clean.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

namespace edmc {

size_t MeshCleanReport::dropped() const {
  return degenerate_faces + duplicate_faces + unreferenced_vertices;
}

void MeshCleanReport::Add(const MeshCleanReport& other) {
  polygons_triangulated += other.polygons_triangulated;
  degenerate_faces += other.degenerate_faces;
  duplicate_faces += other.duplicate_faces;
  unreferenced_vertices += other.unreferenced_vertices;
}

namespace {

std::string CountOf(size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace

std::string MeshCleanReport::Summary() const {
  std::string items;
  auto add = [&](size_t n, const char* singular, const char* plural) {
    if (n == 0) return;
    items += (items.empty() ? "" : ", ") + CountOf(n, singular, plural);
  };
  add(degenerate_faces, "degenerate face", "degenerate faces");
  add(duplicate_faces, "duplicate face", "duplicate faces");
  add(unreferenced_vertices, "unreferenced vertex", "unreferenced vertices");
  return items.empty() ? "" : "dropped " + items;
}

namespace {

bool IsDegenerate(const Mesh& mesh, const Face& f) {
  const size_t n = mesh.positions.size();
  if (f[0] >= n || f[1] >= n || f[2] >= n) return true;
  if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) return true;
  // Double precision, so only truly collinear (or coincident) corners count as zero area.
  const Eigen::Vector3d a = mesh.positions[f[0]].cast<double>();
  const Eigen::Vector3d ab = mesh.positions[f[1]].cast<double>() - a;
  const Eigen::Vector3d ac = mesh.positions[f[2]].cast<double>() - a;
  return ab.cross(ac).squaredNorm() == 0.0;
}

struct SortedFaceHash {
  size_t operator()(const Face& f) const {
    uint64_t h = f[0];
    h = h * 0x9E3779B97F4A7C15ull ^ f[1];
    h = h * 0x9E3779B97F4A7C15ull ^ f[2];
    return size_t(h ^ (h >> 29));
  }
};

Face Sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Renumbers vertices in their original order, skipping the unused ones.
void DropUnreferenced(Mesh* mesh, MeshCleanReport* report) {
  constexpr uint32_t kUnused = UINT32_MAX;
  std::vector<uint32_t> remap(mesh->positions.size(), kUnused);
  for (const Face& f : mesh->faces)
    for (uint32_t v : f) remap[v] = 0;
  uint32_t next = 0;
  for (size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] == kUnused) continue;
    remap[v] = next;
    mesh->positions[next++] = mesh->positions[v];
  }
  report->unreferenced_vertices += mesh->positions.size() - next;
  mesh->positions.resize(next);
  for (Face& f : mesh->faces)
    for (uint32_t& v : f) v = remap[v];
}

}  // namespace

Mesh CleanMesh(Mesh mesh, MeshCleanReport* report) {
  MeshCleanReport local;
  std::unordered_set<Face, SortedFaceHash> seen;
  seen.reserve(mesh.faces.size());
  size_t kept = 0;
  for (const Face& f : mesh.faces) {
    if (IsDegenerate(mesh, f)) {
      ++local.degenerate_faces;
    } else if (!seen.insert(Sorted(f)).second) {
      ++local.duplicate_faces;
    } else {
      mesh.faces[kept++] = f;
    }
  }
  mesh.faces.resize(kept);
  DropUnreferenced(&mesh, &local);
  if (report) report->Add(local);
  return mesh;
}

Status ValidateMesh(const Mesh& mesh, const std::string& name) {
  const std::string prefix = name.empty() ? "" : name + ": ";
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      const float value = mesh.positions[v][k];
      if (!std::isfinite(value))
        return BadInput(prefix + "vertex " + std::to_string(v) + ": " + kAxis[k] + " is " +
                        (std::isnan(value) ? "nan" : "infinite"));
    }
  }
  for (size_t i = 0; i < mesh.faces.size(); ++i) {
    for (uint32_t index : mesh.faces[i]) {
      if (index >= mesh.positions.size())
        return BadInput(prefix + "face " + std::to_string(i) + ": index " + std::to_string(index) +
                        " out of range (" + std::to_string(mesh.positions.size()) + " vertices)");
    }
  }
  return Status::Ok();
}

}  // namespace edmc

namespace edmc {

Status CheckCoordinateRange(const Mesh& mesh, const std::string& name) {
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!(std::fabs(mesh.positions[v][k]) <= format::kMaxAbsCoordinate)) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", double(mesh.positions[v][k]));
        return BadInput((name.empty() ? "" : name + ": ") + "vertex " + std::to_string(v) + ": " + kAxis[k] + " = " +
                        value + " is outside the input range +-1e6 scene units (docs/hardening.md)");
      }
  return Status::Ok();
}

}  // namespace edmc
