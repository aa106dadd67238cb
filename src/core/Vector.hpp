#pragma once
// Space dimension and the small fixed-size types every area shares. The code is 2D
// (plane strain) for now; keeping `dim` a compile-time constant lets 3D follow without
// a rewrite (doc/theory.md, "Equations").
#include <Eigen/Core>

namespace pfem {

inline constexpr int dim = 2;
using Vector = Eigen::Matrix<double, dim, 1>;
using Tensor = Eigen::Matrix<double, dim, dim>;

}  // namespace pfem
