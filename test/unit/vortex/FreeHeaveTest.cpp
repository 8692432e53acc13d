// A plate on a heave spring moved by the vortex method's force (motion { type free; }): without vorticity it swings
// at 2 pi sqrt((M + m_a) / k) with the panel method's added mass and keeps its energy, a damper decays it at the
// damped oscillator's rate, a body ten times lighter than its added mass stays stable, and a restart continues
// the motion exactly.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/Error.hpp"
#include "vortex/creation/VorticityCreation.hpp"
#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/motion/FreeHeave.hpp"
#include "vortex/panels/FlatPlate.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
constexpr double pi = std::numbers::pi;

namespace {

constexpr double rho = 1000.0, width = 1.0;

// A 1 m plate, 1 % thick; the spring set for a 2 s period with mass = massRatio * rho pi B^2 / 4.
std::unique_ptr<VortexFlow> freePlate(const std::string& creation, double massRatio, double dampingRatio,
                                      double start) {
    const double maApprox = rho * pi * width * width / 4.0, mass = massRatio * maApprox;
    // the stiffness from the panel method's own added mass, so that the period is 2 s
    const double ma = PotentialSolver(FlatPlate(width, 0.01, 100, 2).contour()).addedMass(rho)(1, 1);
    const double omega = pi, k = (mass + ma) * omega * omega;
    const double c = 2.0 * dampingRatio * std::sqrt(k * (mass + ma));
    auto motion = selectBodyMotion(op::Dictionary::fromString(
        "type free; submergence 1; mass " + std::to_string(mass) + "; stiffness " + std::to_string(k) + "; damping " +
        std::to_string(c) + "; initialDisplacement " + std::to_string(start) + ";"));
    VortexFlowParameters p;
    p.rho = rho;
    p.core = 0.02;
    p.releaseHeight = 0.02;
    return std::make_unique<VortexFlow>(FlatPlate(width, 0.01, 100, 2).contour(), std::move(motion),
                                        std::make_unique<Treecode>(0.5, 10),
                                        selectVorticityCreation(op::Dictionary::fromString("type " + creation + ";")),
                                        std::make_unique<CoreSpreading>(), p);
}

// Times of the upward crossings of the rest position, by linear interpolation between steps.
std::vector<double> upCrossings(const std::vector<double>& t, const std::vector<double>& z) {
    std::vector<double> out;
    for (std::size_t i = 1; i < z.size(); ++i)
        if (z[i - 1] < 0.0 && z[i] >= 0.0)
            out.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-z[i - 1]) / (z[i] - z[i - 1]));
    return out;
}

}  // namespace

TEST_CASE(
    "free heave without vorticity: the period is 2 pi sqrt((M + m_a)/k) and the energy is kept, also for a "
    "body ten times lighter than its added mass",
    "[vortex][motion][free]") {
    for (double massRatio : {1.0, 0.1}) {
        INFO("M / (rho pi B^2 / 4) = " << massRatio);
        auto flow = freePlate("none", massRatio, 0.0, 0.05);
        const auto& body = dynamic_cast<const FreeHeave&>(flow->motion());
        const double M = body.properties().mass, k = body.properties().stiffness, ma = body.addedMass();
        CHECK(body.period() == Approx(2.0).epsilon(1e-6));  // the dictionary holds six digits
        const double dt = 0.01, zEq = -1.0;
        std::vector<double> t, z;
        double worstEnergy = 0.0;
        const double E0 = 0.5 * k * 0.05 * 0.05;
        for (int s = 0; s < 700; ++s) {
            flow->step(dt);
            const double zs = flow->bodyPosition().y() - zEq, w = flow->motion().velocity(flow->time()).y();
            t.push_back(flow->time());
            z.push_back(zs);
            worstEnergy = std::max(worstEnergy, std::abs(0.5 * k * zs * zs + 0.5 * (M + ma) * w * w - E0) / E0);
            REQUIRE(std::abs(zs) < 0.1);  // an explicit added-mass feedback grows without bound here
        }
        const std::vector<double> up = upCrossings(t, z);
        REQUIRE(up.size() >= 3);
        const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
        INFO("period " << period << " s, worst energy change " << worstEnergy);
        // the step map errs in phase by (omega dt)^2 / 24 = 4e-5; the impulse's central difference by as much
        CHECK(period == Approx(2.0).epsilon(2e-4));
        CHECK(worstEnergy < 2e-3);
        CHECK(flow->blobs().size() == 0);
    }
}

TEST_CASE("free heave with a damper decays at the damped oscillator's rate", "[vortex][motion][free]") {
    const double zeta = 0.05;
    auto flow = freePlate("none", 0.5, zeta, 0.05);
    const double dt = 0.005;
    std::vector<double> t, z;
    for (int s = 0; s < 1000; ++s) {
        flow->step(dt);
        t.push_back(flow->time());
        z.push_back(flow->bodyPosition().y() + 1.0);
    }
    // successive maxima one damped period apart shrink by exp(-2 pi zeta / sqrt(1 - zeta^2))
    std::vector<double> peaks;
    for (std::size_t i = 1; i + 1 < z.size(); ++i)
        if (z[i] > z[i - 1] && z[i] >= z[i + 1] && z[i] > 0.0) peaks.push_back(z[i]);
    REQUIRE(peaks.size() >= 2);
    const double expected = std::exp(-2.0 * pi * zeta / std::sqrt(1.0 - zeta * zeta));
    INFO("peak ratio " << peaks[1] / peaks[0] << " expected " << expected);
    CHECK(peaks[1] / peaks[0] == Approx(expected).epsilon(2e-3));
}

TEST_CASE("a free body's flow restored from another's state continues it exactly", "[vortex][motion][free][restart]") {
    const double dt = 0.02;
    auto straight = freePlate("faceSheetAndCorners", 0.5, 0.0, 0.1);
    auto first = freePlate("faceSheetAndCorners", 0.5, 0.0, 0.1);
    for (int i = 0; i < 12; ++i) straight->step(dt);
    for (int i = 0; i < 6; ++i) first->step(dt);
    auto continued = freePlate("faceSheetAndCorners", 0.5, 0.0, 0.1);
    continued->restoreState(first->state());
    for (int i = 0; i < 6; ++i) continued->step(dt);
    REQUIRE(straight->blobs().size() > 100);
    CHECK(continued->bodyPosition() == straight->bodyPosition());
    CHECK(continued->motion().velocity(continued->time()) == straight->motion().velocity(straight->time()));
    CHECK(continued->force() == straight->force());
    CHECK(continued->blobs().position == straight->blobs().position);
    // it moved: the body is not where it started
    CHECK(std::abs(straight->bodyPosition().y() + 1.0 - 0.1) > 1e-3);
}

TEST_CASE("a free body under a free surface takes the tank's added mass and loses its energy to the waves it makes",
          "[vortex][motion][free][surface]") {
    auto flow = freePlate("none", 0.5, 0.0, 0.05);
    const double unbounded = dynamic_cast<const FreeHeave&>(flow->motion()).addedMass();
    flow->setFreeSurface(selectFreeSurface(op::Dictionary::fromString(
        "type linear; g 9.81; length 16; depth 3; spacing 0.2; stretchStart 2; growth 1.1; farSpacing 0.4; "
        "wallSpacing 1; dampingLength 4; dampingStrength 3; bodyPosition mean;")));
    const auto& body = dynamic_cast<const FreeHeave&>(flow->motion());
    // the surface at Phi = 0 is a mirror of opposite sign: less water moves with the plate 1 m (2a) under it
    INFO("added mass unbounded " << unbounded << ", in the tank " << body.addedMass());
    CHECK(body.addedMass() < unbounded);
    CHECK(body.addedMass() > 0.8 * unbounded);
    const double k = body.properties().stiffness, M = body.properties().mass, dt = 0.02;
    std::vector<double> t, z;
    double worstSplit = 0.0;
    for (int s = 0; s < 300; ++s) {
        flow->step(dt);
        t.push_back(flow->time());
        z.push_back(flow->bodyPosition().y() + 1.0);
        // the force reported is the pressure force with the acceleration reported: F + m_a a = F', the split's
        const double a = flow->motion().acceleration(flow->forceTime()).y();
        worstSplit =
            std::max(worstSplit, std::abs(flow->force().y() + body.addedMass() * a - body.forceWithoutAddedMass()));
    }
    CHECK(worstSplit < 1e-9 * body.addedMass() * 9.81);
    std::vector<double> peaks;
    for (std::size_t i = 1; i + 1 < z.size(); ++i)
        if (z[i] > 0.0 && z[i] > z[i - 1] && z[i] >= z[i + 1]) peaks.push_back(z[i]);
    REQUIRE(peaks.size() >= 2);
    INFO("tops " << peaks[0] << ", " << peaks[1] << " (M " << M << ", k " << k << ")");
    CHECK(peaks[0] < 0.05);  // radiated waves take energy: each top lower than the last
    CHECK(peaks[1] < peaks[0]);
    CHECK(peaks[1] > 0.5 * peaks[0]);  // but a plate 2a deep radiates weakly at K a = 0.5
}

TEST_CASE("a free body's keys are checked", "[vortex][motion][free]") {
    const auto noSpring =
        op::Dictionary::fromString("type free;\nsubmergence 1;\nmass 10;\nstiffness 0;\n", "constant/bodyProperties");
    CHECK_THROWS_WITH(selectBodyMotion(noSpring),
                      Catch::Contains("constant/bodyProperties:4") && Catch::Contains("stiffness"));
    const auto forcedKey =
        op::Dictionary::fromString("type free;\nmass 10;\nstiffness 100;\namplitude 0.1;\n", "constant/bodyProperties");
    auto motion = selectBodyMotion(forcedKey);
    CHECK_THROWS_WITH(forcedKey.checkUnused(), Catch::Contains("amplitude"));
}
