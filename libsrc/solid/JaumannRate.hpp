#pragma once
// The Jaumann (co-rotational) part of the stress rate, Gray, Monaghan & Swift (2001) eq. 2.6:
//   d sigma/dt = (constitutive rate) + W sigma - sigma W,   W = (L - L^T)/2,  L_ab = d u_a / d x_b,
// so that a rigid rotation turns the stress with the material instead of changing it.
#include <Eigen/Dense>

namespace op {

inline Eigen::Matrix3d jaumannRotated(const Eigen::Matrix3d& stress, const Eigen::Matrix3d& spin, double dt) {
    return stress + dt * (spin * stress - stress * spin);
}

}  // namespace op
