// A Lamb-Oseen vortex carried by blobs, convected by their own velocity and diffused by core spreading, against
// the exact solution u_theta = Gamma / (2 pi r) (1 - exp(-r^2 / (4 nu t))).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "LambOseenByExchange.hpp"
#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
using op::Vec2;
constexpr double pi = std::numbers::pi;

namespace {

// Blobs of core sigma0 on a grid of spacing h carrying the Lamb-Oseen vorticity of time t0 - sigma0^2/(4 nu):
// convolved with their Gaussian cores they give the vortex at t0.
VortexBlobs lambOseenBlobs(double gamma, double nu, double t0, double h, double sigma0) {
    const double s2 = 4 * nu * t0 - sigma0 * sigma0;
    const double extent = 6.0 * std::sqrt(s2);
    VortexBlobs blobs;
    const int n = static_cast<int>(std::ceil(extent / h));
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            const Vec2 x(i * h, j * h);
            blobs.add(x, gamma / (pi * s2) * std::exp(-x.squaredNorm() / s2) * h * h, sigma0);
        }
    return blobs;
}

// RK2 (midpoint) convection by the blobs' own velocity, then core spreading over the step.
void advance(VortexBlobs& blobs, Diffusion& diffusion, double nu, double t0, double t1, int steps) {
    const Treecode tree(0.4, 12);
    const double dt = (t1 - t0) / steps;
    std::vector<Vec2> u;
    for (int s = 0; s < steps; ++s) {
        tree.velocities(blobs, blobs.position, u);
        VortexBlobs mid = blobs;
        for (std::size_t k = 0; k < blobs.size(); ++k) mid.position[k] += 0.5 * dt * u[k];
        diffusion.diffuse(mid, nu, 0.5 * dt);
        tree.velocities(mid, mid.position, u);
        for (std::size_t k = 0; k < blobs.size(); ++k) blobs.position[k] += dt * u[k];
        diffusion.diffuse(blobs, nu, dt);
    }
}

}  // namespace

TEST_CASE("Lamb-Oseen vortex: core spreading follows the exact diffusion", "[vortex][diffusion]") {
    const double gamma = 1.0, nu = 0.01, t0 = 0.25, t1 = 0.5;  // core radius sqrt(4 nu t) from 0.1 to 0.14
    VortexBlobs blobs = lambOseenBlobs(gamma, nu, t0, 0.03, 0.04);
    INFO(blobs.size() << " blobs");
    const double initialError = lambOseen::maxSwirlError(blobs, gamma, nu, t0);
    CHECK(initialError < 1e-3);  // the grid quadrature of an overlapping Gaussian field (h / sigma = 3/4)

    const VortexBlobs initial = blobs;
    CoreSpreading spreading;
    advance(blobs, spreading, nu, t0, t1, 20);
    const double error = lambOseen::maxSwirlError(blobs, gamma, nu, t1);
    CAPTURE(initialError, error);
    // what remains is mostly Heun's second-order time error: 2.7e-3 with 10 steps, 7e-4 with 20
    CHECK(error < 2e-3);
    CHECK(blobs.totalCirculation() == Approx(gamma).epsilon(1e-12));

    // Without diffusion the axisymmetric vortex would keep its t0 profile, far from the exact t1 one: the test can
    // fail (convection alone only rotates it).
    CHECK(lambOseen::maxSwirlError(initial, gamma, nu, t1) > 0.05);
}

TEST_CASE("core splitting keeps circulation and the first and second moments", "[vortex][diffusion]") {
    VortexBlobs blobs;
    blobs.add(Vec2(0.3, -0.1), 0.7, 0.05);
    blobs.add(Vec2(-0.2, 0.4), -0.4, 0.02);
    auto moments = [](const VortexBlobs& b) {
        double g = 0, m2 = 0;
        Vec2 m1 = Vec2::Zero();
        for (std::size_t k = 0; k < b.size(); ++k) {
            g += b.circulation[k];
            m1 += b.circulation[k] * b.position[k];
            m2 += b.circulation[k] * (b.position[k].squaredNorm() + b.core[k] * b.core[k]);
        }
        return std::make_tuple(g, m1, m2);
    };
    const double nu = 1e-3, dt = 0.2;
    auto [g0, m10, m20] = moments(blobs);
    CoreSpreading(0.04).diffuse(blobs, nu, dt);  // the first blob grows past 0.04 and splits, the second not
    REQUIRE(blobs.size() == 6);
    auto [g1, m11, m21] = moments(blobs);
    CHECK(g1 == Approx(g0).epsilon(1e-14));
    CHECK((m11 - m10).norm() < 1e-14);
    // the second moment grows by exactly 4 nu dt per unit circulation under diffusion
    CHECK(m21 == Approx(m20 + 4 * nu * dt * g0).epsilon(1e-12));
    for (double s : blobs.core) CHECK(s <= 0.04);
}
