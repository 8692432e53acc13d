#pragma once
// The part of the blobs' vorticity that lies inside the body. A Gaussian blob released just above a wall has
// part of its core behind the wall, where the true flow is the body's rigid motion and carries no vorticity; the
// impulse of all vorticity must not count that part. For a blob of circulation Gamma and core sigma at x_k,
//   m0 = int_A zeta dA,   m1 = int_A zeta (y - x_k) dA,   zeta = exp(-|y - x_k|^2 / sigma^2) / (pi sigma^2),
// over the body's section A, turned into integrals along its contour by Green's theorem (int_A dQ/dx dA =
// contour int Q dz, counter-clockwise) with the Gaussian's x-antiderivatives (erf, and the Gaussian itself for the
// first moment, and u^2 g(u) -> sigma^2 (G(u) - u g(u)) / 2 for the second), each panel by Gauss-Legendre quadrature
// fine enough for the core. Its impulse is then rho Gamma (m0 (z_k, -x_k) + (m1_z, -m1_x)).
#include "vortex/blobs/VortexBlobs.hpp"
#include "vortex/panels/BodyContour.hpp"

namespace op::vortex {

struct InteriorMoments {
    double m0 = 0.0;         // fraction of the blob inside the body
    Vec2 m1 = Vec2::Zero();  // first moment of that fraction about the blob's centre
    double m2 = 0.0;         // its second moment, int_A zeta |y - x_k|^2 dA
};

// The blob at x (world frame) against the contour placed at bodyPosition (not turned).
InteriorMoments interiorMoments(const BodyContour& contour, const Vec2& bodyPosition, const Vec2& x, double sigma);

// The blobs' circulation inside the body, and per unit density the impulse of that vorticity, sum Gamma (m0 (z, -x) +
// (m1_z, -m1_x)), and its angular impulse about the origin, sum Gamma (m0 |x|^2 + 2 x . m1 + m2) / 2.
struct InteriorImpulse {
    double circulation = 0.0;  // sum Gamma m0
    Vec2 linear = Vec2::Zero();
    double angular = 0.0;
};
InteriorImpulse interiorImpulse(const BodyContour& contour, const Vec2& bodyPosition, const VortexBlobs& blobs);

}  // namespace op::vortex
