#pragma once
// Space dimension and the small fixed-size types every area shares. The code is 2D
// (plane strain) for now; keeping `dim` a compile-time constant lets 3D follow without
// a rewrite (doc/theory.md, "Equations").
#include <Eigen/Core>
#include <cmath>

namespace pfem {

inline constexpr int dim = 2;
using Vector = Eigen::Matrix<double, dim, 1>;
using Tensor = Eigen::Matrix<double, dim, dim>;

// Signed area of the triangle (a, b, c): positive when counter-clockwise.
inline double triangleArea(const Vector& a, const Vector& b, const Vector& c) {
  const Vector e1 = b - a, e2 = c - a;
  return 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
}

// |gdot| = sqrt(2 D:D) of a strain rate D = sym(grad u): the shear rate of simple shear.
inline double shearRate(const Tensor& strainRate) {
  return std::sqrt(2.0 * strainRate.squaredNorm());
}

}  // namespace pfem
