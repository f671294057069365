#include "codec/geometry/point_index.h"

#include <algorithm>

#include <nanoflann.hpp>

namespace edmc {

namespace {
// nanoflann's dataset interface over the points.
struct Cloud {
  const std::vector<Vec3>* pts;
  size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return (*pts)[i][Eigen::Index(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3, uint32_t>;
}  // namespace

struct PointIndex::Tree {
  Cloud cloud;
  KdTree tree;
  explicit Tree(const std::vector<Vec3>* pts) : cloud{pts}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

PointIndex::PointIndex() = default;
PointIndex::PointIndex(std::vector<Vec3> points) : points_(std::move(points)) {
  if (!points_.empty()) tree_ = std::make_unique<Tree>(&points_);
}
PointIndex::PointIndex(PointIndex&& o) noexcept : points_(std::move(o.points_)), tree_(std::move(o.tree_)) {
  if (tree_) tree_->cloud.pts = &points_;  // the moved vector keeps its buffer
}
PointIndex& PointIndex::operator=(PointIndex&& o) noexcept {
  points_ = std::move(o.points_);
  tree_ = std::move(o.tree_);
  if (tree_) tree_->cloud.pts = &points_;
  return *this;
}
PointIndex::~PointIndex() = default;

uint32_t PointIndex::Nearest(const Vec3& query, float* distance2) const {
  if (!tree_ || !query.allFinite()) return UINT32_MAX;
  uint32_t index = UINT32_MAX;
  float d2 = 0;
  if (tree_->tree.knnSearch(query.data(), 1, &index, &d2) != 1) return UINT32_MAX;
  if (distance2) *distance2 = d2;
  return index;
}

std::vector<PointIndex::Neighbour> PointIndex::Nearest(const Vec3& query, size_t k) const {
  std::vector<Neighbour> out;
  if (!tree_ || !query.allFinite() || k == 0) return out;
  k = std::min(k, points_.size());
  std::vector<uint32_t> index(k);
  std::vector<float> d2(k);
  k = tree_->tree.knnSearch(query.data(), k, index.data(), d2.data());
  for (size_t i = 0; i < k; ++i) out.push_back({index[i], d2[i]});
  // Equal distances in the order of the index, whatever order the tree met them in.
  std::sort(out.begin(), out.end(), [](const Neighbour& a, const Neighbour& b) {
    return a.distance2 < b.distance2 || (a.distance2 == b.distance2 && a.index < b.index);
  });
  return out;
}

}  // namespace edmc
