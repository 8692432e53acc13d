// Attached flow: a circular cylinder heaving at KC = 2 pi A / D = 0.06 in Case 2 (the whole slip released as blobs
// every step). The flow stays attached, so the inertia is the potential added mass with the Stokes-layer
// correction of Stokes (1851) and Wang (1968), C_a = 1 + 4 / sqrt(pi beta), beta = D^2 / (nu T) [lit: the
// oscillating-cylinder expansion, C_M = C_a + 1]; at beta = 5e5 the correction is 0.3 %.
//   - the pressure force (BernoulliPressure.hpp) has it within 1 % at the coarse resolution;
//   - the impulse force, leaving out the blobs' vorticity behind the wall (the default), converges to it at first
//     order in the core (the numerical layer, about a core thick, thickens the body), while counting that
//     vorticity (interiorVorticity include, the earlier builds) leaves C_a far off: why the default is exclude.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/panels/Circle.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
using op::Vec2;
constexpr double pi = std::numbers::pi;

namespace {

constexpr double R = 0.5, A = 0.01, T = 2.0, nu = 1e-6, rho = 1000.0;

struct Inertia {
    double pressure = 0.0, impulse = 0.0;
    std::size_t blobs = 0;
};

// C_a over the second period (the first is the ramp), least squares: -int F a dt / int a^2 dt / (rho pi R^2)
Inertia cylinderInertia(int panels, double dt, double core, bool excludeInterior, bool pressureForce) {
    VortexFlowParameters p;
    p.rho = rho;
    p.nu = nu;
    p.core = core;
    p.releaseHeight = 0.5 * core;
    p.pressureForce = pressureForce;
    p.excludeInteriorVorticity = excludeInterior;
    auto motion = selectBodyMotion(op::Dictionary::fromString("type heave; submergence 0; amplitude " +
                                                              std::to_string(A) + "; period 2; rampPeriods 1;"));
    VortexFlow flow(Circle(R, panels).contour(), std::move(motion), std::make_unique<Treecode>(0.5, 10),
                    selectVorticityCreation(op::Dictionary::fromString("type faceSheet;")),
                    std::make_unique<CoreSpreading>(), p);
    double pressureWork = 0.0, impulseWork = 0.0, aa = 0.0;
    for (int s = 0; s < static_cast<int>(std::lround(2.0 * T / dt)); ++s) {
        flow.step(dt);
        const double t = flow.forceTime();
        if (s < 1 || t < T) continue;
        const double a = flow.motion().acceleration(t).y();
        if (pressureForce) pressureWork -= flow.bernoulliForce().y() * a;
        impulseWork -= flow.force().y() * a;
        aa += a * a;
    }
    const double m = rho * pi * R * R;
    return {pressureWork / aa / m, impulseWork / aa / m, flow.blobs().size()};
}

}  // namespace

TEST_CASE("attached flow: a cylinder at KC = 0.06 in Case 2 has the Stokes-Wang added mass", "[vortex][pressure]") {
    const double beta = 4 * R * R / (nu * T), expected = 1.0 + 4.0 / std::sqrt(pi * beta);
    const Inertia coarse = cylinderInertia(40, 0.04, 0.04, true, true);
    const Inertia fine = cylinderInertia(80, 0.02, 0.02, true, false);
    const Inertia counted = cylinderInertia(40, 0.04, 0.04, false, false);
    std::printf("cylinder, Case 2, KC = %.2f, beta = %.0f, Stokes-Wang C_a %.4f: by pressure %.4f; by impulse %.4f "
                "(core R/12.5), %.4f (R/25); counting the vorticity behind the wall %.4f (%zu blobs)\n",
                2 * pi * A / (2 * R), beta, expected, coarse.pressure, coarse.impulse, fine.impulse, counted.impulse,
                coarse.blobs);
    CHECK(coarse.blobs > 3000);  // the slip was released: this is Case 2, not the potential flow
    CHECK(coarse.pressure == Approx(expected).epsilon(0.01));
    // first order in the core: the excess halves with it (measured 0.215 -> 0.105)
    const double coarseExcess = coarse.impulse - expected, fineExcess = fine.impulse - expected;
    CHECK(coarseExcess > 0.0);
    CHECK(fineExcess > 0.0);
    CHECK(coarseExcess / fineExcess > 1.6);
    CHECK(fineExcess < 0.15);
    CHECK(counted.impulse - expected > 3.0 * coarseExcess);
}
