#pragma once
// A rigid body's inertia tensor as a user gives it (constant/rigidBodies' inertia in 3D): refused unless it is one a
// rigid body can have, so that a mistyped entry stops the run instead of turning the body the wrong way.
#include <string>

#include <Eigen/Dense>

#include "core/dictionary/Dictionary.hpp"

namespace op {

// Fails at d's `key` (file, line) unless I is symmetric (to 1e-12 of its largest entry), positive definite, and its
// principal moments satisfy the triangle inequality I1 + I2 >= I3 (every mass distribution does).
void requirePhysicalInertia(const Dictionary& d, const std::string& key, const Eigen::Matrix3d& I);

}  // namespace op
