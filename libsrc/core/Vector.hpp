#pragma once
// Fixed-size vector and tensor types used throughout the suite; Dim is 2 or 3.
#include <Eigen/Dense>  // Core plus LU (inverse, determinant) and Geometry (cross)

namespace op {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
using Tensor = Eigen::Matrix<double, Dim, Dim>;

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

}  // namespace op
