// The force by pressure integration with vorticity (BernoulliPressure.hpp) against the impulse force, where
// both are exact: no vorticity (the added-mass force), and an inviscid vortex pair beside a body (no creation,
// where F = -dI/dt holds for the discrete vortices and their bound sheet).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/panels/Circle.hpp"
#include "vortex/panels/FlatPlate.hpp"
#include "vortex/summation/DirectSummation.hpp"

using namespace op::vortex;
using op::Vec2;
constexpr double pi = std::numbers::pi;

namespace {

VortexFlow heavingFlow(BodyContour contour, const std::string& creation, double amplitude, double period, double core) {
    VortexFlowParameters p;
    p.core = core;
    p.releaseHeight = 0.5 * core;
    p.nu = 0.0;
    p.pressureForce = true;
    auto motion = selectBodyMotion(op::Dictionary::fromString("type heave; submergence 0; amplitude " +
                                                              std::to_string(amplitude) + "; period " +
                                                              std::to_string(period) + "; rampPeriods 1;"));
    return VortexFlow(std::move(contour), std::move(motion), std::make_unique<DirectSummation>(),
                      selectVorticityCreation(op::Dictionary::fromString("type " + creation + ";")),
                      std::make_unique<CoreSpreading>(), p);
}

}  // namespace

TEST_CASE("pressure force, no vorticity: the added-mass force, as the impulse gives it", "[vortex][pressure]") {
    VortexFlow flow = heavingFlow(FlatPlate(1.0, 0.01, 50, 2).contour(), "none", 0.05, 2.0, 0.02);
    const double ma = flow.potential().addedMass(1000.0)(1, 1), scale = ma * 0.05 * std::pow(pi, 2);
    double worst = 0.0;
    for (int s = 0; s < 200; ++s) {
        flow.step(0.01);
        if (!flow.hasBernoulliForce()) continue;
        const double t = flow.forceTime();
        // the mean of the two ends of a step against the midpoint value: (omega dt)^2 / 8 = 1.2e-4
        worst = std::max(worst, std::abs(flow.bernoulliForce().y() + ma * flow.motion().acceleration(t).y()) / scale);
        CHECK(std::abs(flow.bernoulliForce().x()) < 1e-9 * scale);
    }
    INFO("worst error relative to the force amplitude: " << worst);
    CHECK(worst < 3e-4);
}

namespace {

// The largest |F_pressure - F_impulse| over the pair's passage, and the largest |F_impulse|.
std::pair<double, double> pairBesideCircle(int panels, double amplitude) {
    VortexFlow flow = heavingFlow(Circle(0.5, panels).contour(), "none", amplitude, 2.0, 0.05);
    // a pair travelling toward the cylinder by its own induction (about Gamma / (2 pi d) = 0.16 m/s), 0.4 m off it
    flow.blobs().add(Vec2(-0.9, 0.15), 0.2, 0.05);
    flow.blobs().add(Vec2(-0.9, -0.05), -0.2, 0.05);
    double worst = 0.0, largest = 0.0;
    for (int s = 0; s < 360; ++s) {
        flow.step(0.005);
        if (!flow.hasBernoulliForce()) continue;
        worst = std::max(worst, (flow.bernoulliForce() - flow.force()).norm());
        largest = std::max(largest, flow.force().norm());
    }
    return {worst, largest};
}

}  // namespace

// Inviscid discrete vortices and the bound sheet: F = -dI/dt is exact for them (to the step's O(dt^2)), so the two
// forces must agree as the panels are refined, the pressure's panel error falling as h^2 (midpoint values of p).
TEST_CASE("pressure force, an inviscid vortex pair beside a circle at rest: converges to the impulse force",
          "[vortex][pressure]") {
    const auto [coarse, largest] = pairBesideCircle(100, 0.0);
    const auto [medium, largest2] = pairBesideCircle(200, 0.0);
    const auto [fine, largest3] = pairBesideCircle(400, 0.0);
    std::printf(
        "vortex pair by a circle at rest (largest |F| %.3f N/m): |F_pressure - F_impulse| / |F| = %.2e, "
        "%.2e, %.2e at 100, 200, 400 panels\n",
        largest3, coarse / largest, medium / largest2, fine / largest3);
    CHECK(largest3 > 3.0);
    CHECK(coarse / medium > 3.0);  // second order: 4 per halving
    CHECK(medium / fine > 3.0);
    CHECK(fine < 5e-3 * largest3);
}

TEST_CASE("pressure force, an inviscid vortex pair beside a heaving circle: equal to the impulse force",
          "[vortex][pressure]") {
    const auto [worst, largest] = pairBesideCircle(200, 0.1);
    std::printf("vortex pair by a heaving circle: largest |F| %.1f N/m, largest |F_pressure - F_impulse| %.2e\n",
                largest, worst);
    CHECK(largest > 100.0);
    CHECK(worst < 1e-3 * largest);
}
