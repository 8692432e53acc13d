#pragma once
// The Gaussian vortex blob (see VortexBlobs.hpp): its vorticity and the velocity it induces at a point.
#include <cmath>
#include <numbers>

#include "core/Vector.hpp"

namespace op::vortex {

// 1 - exp(-x), the fraction of a blob's circulation within sqrt(x) cores. Beyond x = 54 ln 2 = 37.4 it rounds to
// 1 exactly; returning 1 there skips exp, whose underflow path in glibc is slow (most pairs of a large sum are far).
inline double gaussianCoreFactor(double x) {
    return x < 38.0 ? 1.0 - std::exp(-x) : 1.0;
}

// Velocity induced at `separation` from the blob's centre; zero at the centre itself.
inline Vec2 blobVelocity(const Vec2& separation, double gamma, double sigma) {
    const double r2 = separation.squaredNorm();
    if (r2 == 0.0) return Vec2::Zero();
    const double factor = gamma * gaussianCoreFactor(r2 / (sigma * sigma)) / (2.0 * std::numbers::pi * r2);
    return {-factor * separation.y(), factor * separation.x()};
}

// Vorticity at squared distance r2 from the centre, the curl of blobVelocity:
// (1/r) d(r u_theta)/dr = Gamma / (pi sigma^2) exp(-r^2 / sigma^2), which integrates to Gamma.
inline double blobVorticity(double r2, double gamma, double sigma) {
    return gamma / (std::numbers::pi * sigma * sigma) * std::exp(-r2 / (sigma * sigma));
}

// Beyond this many cores a blob's vorticity is below exp(-36) = 2.3e-16 of its peak, and the circulation outside
// the same radius the same fraction of Gamma: zero in double precision, so sums over blobs may stop there.
inline constexpr double blobVorticityCutoff = 6.0;

}  // namespace op::vortex
