// The vortex flow around a heaving plate in unbounded fluid: motion, Case 1 force, Kelvin's theorem, corner sign.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/panels/FlatPlate.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
using op::Vec2;
constexpr double pi = std::numbers::pi;

namespace {

std::unique_ptr<BodyMotion> heave(double amplitude, double period, double rampPeriods) {
    auto d =
        op::Dictionary::fromString("type heave; submergence 0; amplitude " + std::to_string(amplitude) + "; period " +
                                   std::to_string(period) + "; rampPeriods " + std::to_string(rampPeriods) + ";");
    return selectBodyMotion(d);
}

VortexFlow plateFlow(const std::string& creation, int facePanels, double amplitude, double period) {
    auto creationDict = op::Dictionary::fromString("type " + creation + ";");
    VortexFlowParameters p;
    p.rho = 1000.0;
    p.nu = 1e-6;
    p.core = 0.5 / facePanels;
    p.releaseHeight = 0.5 * p.core;
    return VortexFlow(FlatPlate(1.0, 0.01, facePanels, 2).contour(), heave(amplitude, period, 1.0),
                      std::make_unique<Treecode>(0.5, 10), selectVorticityCreation(creationDict),
                      std::make_unique<CoreSpreading>(), p);
}

}  // namespace

TEST_CASE("forced heave: ramped harmonic motion with consistent derivatives", "[vortex][motion]") {
    auto m = heave(0.1, 2.0, 1.0);
    CHECK(m->position(0.0).norm() == 0.0);
    CHECK(m->velocity(0.0).norm() == 0.0);
    for (double t : {0.3, 1.1, 2.5, 3.7}) {
        const double h = 1e-5;
        const Vec2 dv = (m->position(t + h) - m->position(t - h)) / (2 * h);
        const Vec2 da = (m->velocity(t + h) - m->velocity(t - h)) / (2 * h);
        CHECK((dv - m->velocity(t)).norm() < 1e-8);
        CHECK((da - m->acceleration(t)).norm() < 1e-7);
        CHECK(m->position(t).x() == 0.0);
    }
    // after the ramp: z = A sin(omega t)
    CHECK(m->position(2.5).y() == Approx(0.1 * std::sin(pi * 2.5)));
    auto bad = op::Dictionary::fromString("type heave;\namplitude 0.1;\nperiod -1;", "constant/motionProperties");
    CHECK_THROWS_WITH(selectBodyMotion(bad),
                      Catch::Contains("constant/motionProperties:3") && Catch::Contains("period"));
}

TEST_CASE("Case 1 (no vorticity): the force is the added-mass force -m_a dU/dt", "[vortex][flow]") {
    VortexFlow flow = plateFlow("none", 100, 0.05, 2.0);
    const double ma = flow.potential().addedMass(1000.0)(1, 1);
    CHECK(ma == Approx(1000.0 * pi * 0.25).epsilon(0.04));  // thickness e/B = 0.01 adds ~3 %
    const double dt = 0.01;
    double worst = 0.0;
    for (int s = 0; s < 300; ++s) {
        flow.step(dt);
        if (s < 1) continue;
        const double t = flow.forceTime();
        const double expected = -ma * flow.motion().acceleration(t).y();
        worst = std::max(worst, std::abs(flow.force().y() - expected) / (ma * 0.05 * std::pow(2 * pi / 2.0, 2)));
        CHECK(std::abs(flow.force().x()) < 1e-6 * ma);
    }
    CHECK(flow.blobs().size() == 0);
    INFO("worst error relative to the force amplitude: " << worst);
    CHECK(worst < 1e-3);  // the central difference of the impulse errs by ~(omega dt)^2 / 24 = 4e-5
}

TEST_CASE("Cases 2 and 3: Kelvin's theorem holds to round-off", "[vortex][flow]") {
    for (const std::string creation : {"faceSheet", "faceSheetAndCorners"}) {
        VortexFlow flow = plateFlow(creation, 30, 0.1, 1.0);
        // a vortex pair of zero net circulation off to one side breaks the heave's mirror symmetry, which would
        // otherwise cancel the sheet's circulation exactly
        flow.blobs().add(Vec2(0.7, 0.2), 0.05, 0.05);
        flow.blobs().add(Vec2(0.8, 0.3), -0.05, 0.05);
        double corrected = 0.0;
        for (int s = 0; s < 25; ++s) {
            flow.step(0.0125);
            double absSum = 0.0;
            for (double g : flow.blobs().circulation) absSum += std::abs(g);
            corrected += std::abs(flow.lastCreation().kelvinCorrection);
            CAPTURE(creation, s, absSum);
            CHECK(std::abs(flow.blobs().totalCirculation()) <= 1e-13 * absSum + 1e-300);
        }
        double absSum = 0.0;
        for (double g : flow.blobs().circulation) absSum += std::abs(g);
        std::printf("%s: %zu blobs, sum |Gamma| = %.3e, Kelvin residual spread = %.2e of it\n", creation.c_str(),
                    flow.blobs().size(), absSum, corrected / absSum);
        CHECK(flow.blobs().size() > 1400);
        CHECK(corrected > 1e-10 * absSum);  // there was a residual to correct: the check above was not trivial
        CHECK(corrected < 0.05 * absSum);   // and it is a small discretisation error
    }
}

TEST_CASE("Case 3: a plate accelerating upward sheds clockwise at the right edge", "[vortex][flow]") {
    VortexFlow flow = plateFlow("faceSheetAndCorners", 30, 0.1, 1.0);
    double right = 0.0, left = 0.0;
    for (int s = 0; s < 10; ++s) {  // the first 1/8 period: accelerating upward through the ramp
        const std::size_t before = flow.blobs().size();
        flow.step(0.0125);
        for (std::size_t k = before; k < flow.blobs().size(); ++k) {
            const Vec2 x = flow.blobs().position[k] - flow.motion().position(flow.time() - 0.0125);
            if (std::abs(x.y()) < 1e-3 && x.x() > 0.5) right += flow.blobs().circulation[k];
            if (std::abs(x.y()) < 1e-3 && x.x() < -0.5) left += flow.blobs().circulation[k];
        }
        // the two edges shed equal and opposite circulation (mirror symmetry)
        CHECK(flow.lastCreation().cornerCirculation == Approx(0.0).margin(1e-12 * std::abs(right)));
    }
    CHECK(right < 0.0);
    CHECK(left == Approx(-right).epsilon(1e-6));
}
