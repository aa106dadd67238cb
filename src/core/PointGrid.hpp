#pragma once
// A uniform bucket grid over points, for neighbour queries within a radius (contact
// detection, wall proximity). Built in O(n); a query visits the cells the radius covers.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Vector.hpp"

namespace pfem {

class PointGrid {
 public:
  // cellSize should be about the query radius.
  void build(const std::vector<Vector>& points, double cellSize) {
    cell_ = cellSize;
    lower_ = Vector::Constant(1e300);
    Vector upper = Vector::Constant(-1e300);
    for (const Vector& p : points) {
      lower_ = lower_.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
    if (points.empty()) lower_ = upper = Vector::Zero();
    nx_ = std::max(1, int((upper.x() - lower_.x()) / cell_) + 1);
    ny_ = std::max(1, int((upper.y() - lower_.y()) / cell_) + 1);
    start_.assign(std::size_t(nx_) * ny_ + 1, 0);
    std::vector<int> cellOf(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      cellOf[i] = cellIndex(points[i]);
      ++start_[cellOf[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(points.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) items_[fill[cellOf[i]]++] = int(i);
  }

  // Calls visit(index) for every point in the cells within `radius` of q (a superset of
  // the points within the radius: the caller checks the distance).
  template <class Visit>
  void forEachNear(const Vector& q, double radius, Visit&& visit) const {
    const int i0 = std::max(0, int(std::floor((q.x() - radius - lower_.x()) / cell_)));
    const int i1 = std::min(nx_ - 1, int(std::floor((q.x() + radius - lower_.x()) / cell_)));
    const int j0 = std::max(0, int(std::floor((q.y() - radius - lower_.y()) / cell_)));
    const int j1 = std::min(ny_ - 1, int(std::floor((q.y() + radius - lower_.y()) / cell_)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const int c = j * nx_ + i;
        for (int k = start_[c]; k < start_[c + 1]; ++k) visit(items_[k]);
      }
  }

 private:
  int cellIndex(const Vector& p) const {
    const int i = std::clamp(int((p.x() - lower_.x()) / cell_), 0, nx_ - 1);
    const int j = std::clamp(int((p.y() - lower_.y()) / cell_), 0, ny_ - 1);
    return j * nx_ + i;
  }
  double cell_ = 1.0;
  Vector lower_ = Vector::Zero();
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;
};

}  // namespace pfem
