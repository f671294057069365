// Area-uniform surface sampling (see surface_sampling.h). Faces are drawn by inverting the
// cumulative area; inside a face, (1 - sqrt(r1), sqrt(r1)(1 - r2), sqrt(r1) r2) is uniform
// (Osada, Funkhouser, Chazelle, Dobkin, "Shape distributions", ACM TOG 21(4), 2002, eq. 1).
#include "codec/geometry/surface_sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace edmc {
namespace {

// splitmix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", 2014):
// tiny, full 64-bit state, and fully specified, so every platform sees the same stream.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits: exact in double, no rounding up to 1.
  double Uniform() { return double(Next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

bool UsableFace(const Mesh& mesh, const Face& f) {
  for (uint32_t v : f) {
    if (v >= mesh.positions.size() || !mesh.positions[v].allFinite()) return false;
  }
  return true;
}

double FaceArea(const Mesh& mesh, const Face& f) {
  if (!UsableFace(mesh, f)) return 0;
  Eigen::Vector3d a = mesh.positions[f[0]].cast<double>();
  Eigen::Vector3d ab = mesh.positions[f[1]].cast<double>() - a;
  Eigen::Vector3d ac = mesh.positions[f[2]].cast<double>() - a;
  return 0.5 * ab.cross(ac).norm();
}

// Running sum of face areas; cumulative[i] covers faces 0..i.
std::vector<double> CumulativeArea(const Mesh& mesh) {
  std::vector<double> cumulative(mesh.faces.size());
  double sum = 0;
  for (size_t i = 0; i < mesh.faces.size(); ++i) {
    sum += FaceArea(mesh, mesh.faces[i]);
    cumulative[i] = sum;
  }
  return cumulative;
}

// `count` face indices drawn proportionally to area, sorted (the multiset is what matters;
// sorting makes the later queries spatially coherent).
std::vector<uint32_t> DrawFaces(const std::vector<double>& cumulative, size_t count,
                                SplitMix64& rng) {
  const double total = cumulative.back();
  std::vector<uint32_t> faces(count);
  for (uint32_t& f : faces) {
    // upper_bound skips zero-area faces: their cumulative value equals their predecessor's.
    double u = rng.Uniform() * total;
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
    f = static_cast<uint32_t>(std::min<size_t>(it - cumulative.begin(), cumulative.size() - 1));
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

Vec3 PointInFace(const Mesh& mesh, const Face& f, SplitMix64& rng) {
  double s = std::sqrt(rng.Uniform());
  double r = rng.Uniform();
  double wb = s * (1 - r), wc = s * r;
  Eigen::Vector3d a = mesh.positions[f[0]].cast<double>();
  Eigen::Vector3d p = a + wb * (mesh.positions[f[1]].cast<double>() - a) +
                      wc * (mesh.positions[f[2]].cast<double>() - a);
  return p.cast<float>();
}

}  // namespace

std::vector<Vec3> SampleSurface(const Mesh& mesh, int samples_per_face, uint64_t seed) {
  return SampleSurfacePoints(mesh, std::max<size_t>(1, size_t(std::max(samples_per_face, 0)) * mesh.faces.size()), seed);
}

std::vector<Vec3> SampleSurfacePoints(const Mesh& mesh, size_t count, uint64_t seed) {
  if (mesh.faces.empty() || count == 0) return {};
  std::vector<double> cumulative = CumulativeArea(mesh);
  if (!(cumulative.back() > 0) || !std::isfinite(cumulative.back())) return {};
  SplitMix64 rng(seed);
  std::vector<uint32_t> faces = DrawFaces(cumulative, count, rng);
  std::vector<Vec3> points;
  points.reserve(count);
  for (uint32_t f : faces) points.push_back(PointInFace(mesh, mesh.faces[f], rng));
  return points;
}

}  // namespace edmc
