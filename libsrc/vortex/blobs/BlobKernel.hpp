#pragma once
// Velocity induced at a point by one Gaussian vortex blob (see VortexBlobs.hpp); zero at the blob's own centre.
#include <cmath>
#include <numbers>

#include "core/Vector.hpp"

namespace op::vortex {

inline Vec2 blobVelocity(const Vec2& separation, double gamma, double sigma) {
    const double r2 = separation.squaredNorm();
    if (r2 == 0.0) return Vec2::Zero();
    const double factor = gamma * (1.0 - std::exp(-r2 / (sigma * sigma))) / (2.0 * std::numbers::pi * r2);
    return {-factor * separation.y(), factor * separation.x()};
}

}  // namespace op::vortex
