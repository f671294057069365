// Test meshes built in code (pmp-library style: tests generate their own geometry).
// Spheres and capsules are "lathed": a bottom pole, a stack of circles along an axis, a top
// pole, stitched into triangles with outward (counter-clockwise seen from outside) winding.
#include "tests/support/mesh_generators.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace edmc::test {

namespace {

constexpr float kPi = 3.14159265358979f;

struct Circle {
  Vec3 center;
  float radius;
};

// Unit vectors u, v with u x v = axis, so increasing angle runs counter-clockwise around axis.
void OrthonormalBasis(const Vec3& axis, Vec3* u, Vec3* v) {
  Vec3 helper = std::abs(axis.x()) < 0.9f ? Vec3::UnitX() : Vec3::UnitY();
  *u = (helper - axis * axis.dot(helper)).normalized();
  *v = axis.cross(*u);
}

// Vertex 0 = bottom pole, then `segments` vertices per circle, then the top pole.
Mesh Lathe(const Vec3& bottom, const std::vector<Circle>& circles, const Vec3& top,
           const Vec3& axis, int segments) {
  Vec3 u, v;
  OrthonormalBasis(axis, &u, &v);
  Mesh mesh;
  mesh.positions.push_back(bottom);
  for (const Circle& c : circles) {
    for (int j = 0; j < segments; ++j) {
      float phi = 2 * kPi * float(j) / float(segments);
      mesh.positions.push_back(c.center + c.radius * (std::cos(phi) * u + std::sin(phi) * v));
    }
  }
  mesh.positions.push_back(top);

  const auto n = uint32_t(segments);
  const auto ring = [&](size_t k, uint32_t j) { return uint32_t(1 + k * n + j % n); };
  const uint32_t top_index = uint32_t(mesh.positions.size() - 1);
  for (uint32_t j = 0; j < n; ++j) mesh.faces.push_back({0, ring(0, j + 1), ring(0, j)});
  for (size_t k = 0; k + 1 < circles.size(); ++k) {
    for (uint32_t j = 0; j < n; ++j) {
      mesh.faces.push_back({ring(k, j), ring(k, j + 1), ring(k + 1, j + 1)});
      mesh.faces.push_back({ring(k, j), ring(k + 1, j + 1), ring(k + 1, j)});
    }
  }
  const size_t last = circles.size() - 1;
  for (uint32_t j = 0; j < n; ++j) mesh.faces.push_back({ring(last, j), ring(last, j + 1), top_index});
  return mesh;
}

void Subdivide(Mesh* mesh) {
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;  // ordered: deterministic
  auto midpoint = [&](uint32_t a, uint32_t b) {
    auto key = std::minmax(a, b);
    auto [it, inserted] = midpoints.try_emplace({key.first, key.second}, 0);
    if (inserted) {
      it->second = uint32_t(mesh->positions.size());
      mesh->positions.push_back((0.5f * (mesh->positions[a] + mesh->positions[b])).normalized());
    }
    return it->second;
  };
  std::vector<Face> faces;
  faces.reserve(mesh->faces.size() * 4);
  for (const Face& f : mesh->faces) {
    uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
    faces.push_back({f[0], ab, ca});
    faces.push_back({f[1], bc, ab});
    faces.push_back({f[2], ca, bc});
    faces.push_back({ab, bc, ca});
  }
  mesh->faces = std::move(faces);
}

}  // namespace

Mesh MakeIcosphere(int subdivisions, float radius, Vec3 center) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  Mesh mesh;
  mesh.positions = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : mesh.positions) p.normalize();
  mesh.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int i = 0; i < std::max(0, subdivisions); ++i) Subdivide(&mesh);
  for (Vec3& p : mesh.positions) p = center + radius * p;
  return mesh;
}

Mesh MakeUvSphere(int rings, int segments, float radius, Vec3 center) {
  rings = std::max(rings, 2);
  segments = std::max(segments, 3);
  std::vector<Circle> circles;
  for (int i = 1; i < rings; ++i) {
    float theta = -kPi / 2 + kPi * float(i) / float(rings);  // latitude
    circles.push_back({center + Vec3(0, radius * std::sin(theta), 0), radius * std::cos(theta)});
  }
  return Lathe(center - Vec3(0, radius, 0), circles, center + Vec3(0, radius, 0), Vec3::UnitY(),
               segments);
}

Mesh MakeCapsule(Vec3 a, Vec3 b, float radius, int rings, int segments) {
  rings = std::max(rings, 1);
  segments = std::max(segments, 3);
  Vec3 d = b - a;
  const bool has_cylinder = d.norm() > 1e-6f * std::max(radius, 1e-12f);
  Vec3 axis = has_cylinder ? Vec3(d.normalized()) : Vec3::UnitY();
  std::vector<Circle> circles;
  // Bottom cap from just above its pole up to the equator at a, then the top cap from the
  // equator at b (skipped when a == b: it would repeat a's equator) towards its pole.
  for (int i = 1; i <= rings; ++i) {
    float theta = -kPi / 2 + (kPi / 2) * float(i) / float(rings);
    circles.push_back({a + axis * (radius * std::sin(theta)), radius * std::cos(theta)});
  }
  for (int i = has_cylinder ? 0 : 1; i < rings; ++i) {
    float theta = (kPi / 2) * float(i) / float(rings);
    circles.push_back({b + axis * (radius * std::sin(theta)), radius * std::cos(theta)});
  }
  return Lathe(a - axis * radius, circles, b + axis * radius, axis, segments);
}

Mesh MergeMeshes(const std::vector<Mesh>& parts) {
  Mesh merged;
  for (const Mesh& part : parts) {
    const auto offset = uint32_t(merged.positions.size());
    merged.positions.insert(merged.positions.end(), part.positions.begin(), part.positions.end());
    for (const Face& f : part.faces) merged.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  }
  return merged;
}

namespace {

// Direction of a limb hanging down, swung forward (towards +z) by `angle` radians about the
// x axis, splayed sideways by `splay` (x component before normalising).
Vec3 LimbDirection(float angle, float splay) {
  return Vec3(splay, -std::cos(angle), std::sin(angle)).normalized();
}

struct LimbPose {
  float upper_angle;  // swing of the upper segment
  float lower_angle;  // swing of the lower segment (knee bends back, elbow forward)
};

// A two-segment limb from `root`: upper and lower capsules meeting at the joint.
void AddLimb(const Vec3& root, const LimbPose& pose, float splay, float upper_length,
             float lower_length, float upper_radius, float lower_radius, int rings, int segments,
             std::vector<Mesh>* parts) {
  Vec3 joint = root + upper_length * LimbDirection(pose.upper_angle, splay);
  Vec3 end = joint + lower_length * LimbDirection(pose.lower_angle, splay);
  parts->push_back(MakeCapsule(root, joint, upper_radius, rings, segments));
  parts->push_back(MakeCapsule(joint, end, lower_radius, rings, segments));
}

}  // namespace

Mesh MakeFigure(float phase, int resolution) {
  resolution = std::max(resolution, 1);
  const int rings = 3 + resolution;
  const int segments = 8 + 4 * resolution;
  // Everything is a smooth periodic function of the phase, so the cycle loops without a jump.
  const float s = std::sin(2 * kPi * phase);
  const float c = std::cos(2 * kPi * phase);
  const float bob = 0.015f * c * c;  // the body rises twice per cycle, at mid-stance
  const float hip = 0.42f * s;       // ~24 degrees of leg swing
  const float knee = 0.25f + 0.2f * (1 - c) * 0.5f;
  const float shoulder = 0.35f * s;  // arms swing against the legs

  std::vector<Mesh> parts;
  const Vec3 pelvis(0, 0.95f + bob, 0);
  parts.push_back(MakeCapsule(pelvis + Vec3(0, 0.05f, 0), pelvis + Vec3(0, 0.47f, 0), 0.16f, rings,
                              segments));
  parts.push_back(MakeUvSphere(2 * rings, segments, 0.115f, pelvis + Vec3(0, 0.74f, 0)));
  for (int side : {-1, 1}) {
    const float sign = float(side);
    // The left leg (side -1) swings with +hip, the right with -hip; each arm opposes its leg.
    const float leg = side < 0 ? hip : -hip;
    const float leg_knee = side < 0 ? knee : 0.25f + 0.2f * (1 + c) * 0.5f;
    AddLimb(pelvis + Vec3(0.1f * sign, 0, 0), {leg, leg - leg_knee}, 0.02f * sign, 0.45f, 0.45f,
            0.075f, 0.055f, rings, segments, &parts);
    const float arm = side < 0 ? -shoulder : shoulder;
    AddLimb(pelvis + Vec3(0.22f * sign, 0.45f, 0), {arm, arm + 0.3f + 0.15f * (1 + s * sign)},
            0.12f * sign, 0.3f, 0.27f, 0.05f, 0.04f, rings, segments, &parts);
  }
  return MergeMeshes(parts);
}

std::vector<Mesh> MakeFigureSequence(int frames, bool changing_topology) {
  std::vector<Mesh> sequence;
  for (int f = 0; f < frames; ++f) {
    const int resolution = changing_topology ? 1 + f % 4 : 2;
    sequence.push_back(MakeFigure(float(f) / float(frames), resolution));
  }
  return sequence;
}

}  // namespace edmc::test
