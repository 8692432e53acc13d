// The pressure force with vorticity (BernoulliPressure.hpp) on attached flow: a circular cylinder heaving at
// KC = 2 pi A / D = 0.06 in Case 2 (the whole slip released as blobs every step). The flow stays attached, so
// the inertia is the potential added mass with the Stokes-layer correction of Stokes (1851) and Wang (1968),
// C_a = 1 + 4 / sqrt(pi beta), beta = D^2 / (nu T) [lit: the oscillating-cylinder expansion, C_M = C_a + 1];
// at beta = 5e5 the correction is 0.3 %, inside the 1 % asserted. The impulse force of the same run is printed
// beside it: it counts the near-wall blobs' vorticity differently and is far off here (see the test's output).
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

TEST_CASE("pressure force, attached flow: a cylinder at KC = 0.06 in Case 2 has the Stokes-Wang added mass",
          "[vortex][pressure]") {
    const double R = 0.5, A = 0.01, T = 2.0, nu = 1e-6, rho = 1000.0, dt = 0.04;
    VortexFlowParameters p;
    p.rho = rho;
    p.nu = nu;
    p.core = 0.04;
    p.releaseHeight = 0.02;
    auto motion = selectBodyMotion(op::Dictionary::fromString("type heave; submergence 0; amplitude " +
                                                              std::to_string(A) + "; period 2; rampPeriods 1;"));
    VortexFlow flow(Circle(R, 40).contour(), std::move(motion), std::make_unique<Treecode>(0.5, 10),
                    selectVorticityCreation(op::Dictionary::fromString("type faceSheet;")),
                    std::make_unique<CoreSpreading>(), p);
    // least-squares inertia over the second period (the first is the ramp): C_a = -int F a dt / int a^2 dt / m
    double pressureWork = 0.0, impulseWork = 0.0, aa = 0.0;
    for (int s = 0; s < static_cast<int>(std::lround(2.0 * T / dt)); ++s) {
        flow.step(dt);
        const double t = flow.forceTime();
        if (!flow.hasBernoulliForce() || t < T) continue;
        const double a = flow.motion().acceleration(t).y();
        pressureWork -= flow.bernoulliForce().y() * a;
        impulseWork -= flow.force().y() * a;
        aa += a * a;
    }
    const double m = rho * pi * R * R, beta = 4 * R * R / (nu * T);
    const double expected = 1.0 + 4.0 / std::sqrt(pi * beta);
    const double pressureCa = pressureWork / aa / m, impulseCa = impulseWork / aa / m;
    std::printf(
        "cylinder, Case 2, KC = %.2f, beta = %.0f: C_a by pressure %.4f, by impulse %.4f, Stokes-Wang %.4f "
        "(%zu blobs)\n",
        2 * pi * A / (2 * R), beta, pressureCa, impulseCa, expected, flow.blobs().size());
    CHECK(flow.blobs().size() > 3000);  // the slip was released: this is Case 2, not the potential flow
    CHECK(pressureCa == Approx(expected).epsilon(0.01));
}
