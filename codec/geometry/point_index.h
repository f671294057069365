// Nearest-point queries over a fixed set of 3D points: a k-d tree (nanoflann, in Debian), built
// once. The solver asks it for the nearest deformed source vertex of every target vertex, and for
// the nearest target vertex of every source vertex, whose faces then give the closest surface
// point (codec/deform/solver_correspondences.cpp); key-node snapping uses it too.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

class PointIndex {
 public:
  PointIndex();
  explicit PointIndex(std::vector<Vec3> points);
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;
  ~PointIndex();

  // The nearest point's index (ties: the one the tree meets first, deterministic) and its squared
  // distance; UINT32_MAX when there are no points or the query is not finite. Thread-safe.
  uint32_t Nearest(const Vec3& query, float* distance2 = nullptr) const;
  // The k nearest points (fewer if there are fewer), nearest first, ties by index, as
  // (index, squared distance). Empty when the query is not finite. Thread-safe.
  struct Neighbour {
    uint32_t index;
    float distance2;
  };
  std::vector<Neighbour> Nearest(const Vec3& query, size_t k) const;
  size_t size() const { return points_.size(); }
  const std::vector<Vec3>& points() const { return points_; }

 private:
  struct Tree;
  std::vector<Vec3> points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace edmc
