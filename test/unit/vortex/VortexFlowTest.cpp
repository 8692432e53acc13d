// The vortex flow around a heaving plate in unbounded fluid: motion, Case 1 force, Kelvin's theorem, corner sign.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/diffusion/ParticleStrengthExchange.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/panels/Circle.hpp"
#include "vortex/panels/FlatPlate.hpp"
#include "vortex/panels/PotentialSolver.hpp"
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

namespace {

std::unique_ptr<BodyMotion> roll(double degrees, double period, double submergence = 0.0) {
    return selectBodyMotion(op::Dictionary::fromString("type roll; submergence " + std::to_string(submergence) +
                                                       "; amplitude " + std::to_string(degrees) + "; period " +
                                                       std::to_string(period) + "; rampPeriods 1;"));
}

VortexFlow rollingFlow(BodyContour contour, const std::string& creation, double degrees, double period,
                       double submergence) {
    VortexFlowParameters p;
    p.core = 0.02;
    p.releaseHeight = 0.01;
    return VortexFlow(std::move(contour), roll(degrees, period, submergence), std::make_unique<Treecode>(0.5, 10),
                      selectVorticityCreation(op::Dictionary::fromString("type " + creation + ";")),
                      std::make_unique<CoreSpreading>(), p);
}

}  // namespace

TEST_CASE("roll: ramped harmonic rotation with consistent derivatives, the centre at rest", "[vortex][motion]") {
    auto m = roll(10.0, 2.0, 1.0);
    CHECK(m->rotates());
    CHECK(m->angle(0.0) == 0.0);
    for (double t : {0.3, 1.1, 2.5, 3.7}) {
        const double h = 1e-5;
        CHECK(std::abs((m->angle(t + h) - m->angle(t - h)) / (2 * h) - m->angularVelocity(t)) < 1e-8);
        CHECK(std::abs((m->angularVelocity(t + h) - m->angularVelocity(t - h)) / (2 * h) - m->angularAcceleration(t)) <
              1e-7);
        CHECK(m->position(t) == Vec2(0.0, -1.0));
        CHECK(m->velocity(t).norm() == 0.0);
    }
    CHECK(m->angle(2.5) == Approx(10.0 * pi / 180.0 * std::sin(pi * 2.5)));
    CHECK_THROWS_WITH(selectBodyMotion(op::Dictionary::fromString("type roll; amplitude 120; period 2;")),
                      Catch::Contains("amplitude"));
}

TEST_CASE("roll, Case 1: the moment is the added-inertia moment -m66 theta'' and the force vanishes",
          "[vortex][flow][roll]") {
    // Potential flow about a plate turning about its centre: M = -m66 d(Omega)/dt with the panel method's m66
    // (the test above takes it to rho pi a^4 / 8); no net force (point symmetry)
    VortexFlow flow = rollingFlow(FlatPlate(1.0, 0.01, 100, 2).contour(), "none", 5.0, 2.0, 1.0);
    const double m66 = flow.potential().addedMomentOfInertia(1000.0);
    const double thin = 1000.0 * pi * std::pow(0.5, 4) / 8;
    std::printf("roll: panel-method m66 = %.4f kg m, rho pi a^4 / 8 = %.4f (%+.2f %%)\n", m66, thin,
                (m66 / thin - 1) * 100);
    const double dt = 0.01, scale = m66 * 5.0 * pi / 180.0 * pi * pi;  // m66 theta_A omega^2
    double worst = 0.0, force = 0.0;
    for (int s = 0; s < 300; ++s) {
        flow.step(dt);
        if (s < 1) continue;
        const double t = flow.forceTime();
        worst = std::max(worst, std::abs(flow.moment() + m66 * flow.motion().angularAcceleration(t)) / scale);
        force = std::max(force, flow.force().norm());
    }
    INFO("worst moment error relative to its amplitude " << worst << ", largest |F| " << force);
    CHECK(worst < 1e-3);  // the central difference of the angular impulse errs by ~(omega dt)^2 / 24 = 4e-5
    CHECK(force < 1e-6 * scale / 0.5);
}

TEST_CASE("roll, Case 1: a turning circle moves no water and feels no moment", "[vortex][flow][roll]") {
    // the sheet -Omega a on the circle, the turning interior and the body's own angular momentum cancel exactly
    VortexFlow flow = rollingFlow(Circle(0.5, 64).contour(), "none", 20.0, 2.0, 1.0);
    const double scale = 1000.0 * pi * std::pow(0.5, 4) / 2 * 20.0 * pi / 180.0 * pi * pi;  // rho J theta_A omega^2
    double worst = 0.0;
    for (int s = 0; s < 100; ++s) {
        flow.step(0.02);
        if (s > 0) worst = std::max(worst, std::abs(flow.moment()) / scale);
    }
    CHECK(worst < 1e-9);
}

TEST_CASE("roll: the panel method's added moment of inertia tends to rho pi a^4 / 8 as the plate thins",
          "[vortex][panels][roll]") {
    // Newman (1977), table 4.2: m66 = rho pi a^4 / 8 for a plate of zero thickness; a plate of thickness e adds a
    // gap that closes as e shrinks (measured: 4.0, 2.4, 1.35 % at e/B = 0.01, 0.005, 0.0025 with 200 panels a face)
    const double thin = 1000.0 * pi * std::pow(0.5, 4) / 8;
    double previous = 1.0;
    for (double e : {0.01, 0.005, 0.0025}) {
        const double gap = PotentialSolver(FlatPlate(1.0, e, 200, 2).contour()).addedMomentOfInertia(1000.0) / thin - 1;
        INFO("e/B = " << e << ": m66 / (rho pi a^4 / 8) - 1 = " << gap);
        CHECK(gap > 0.0);
        CHECK(gap < previous / 1.4);
        previous = gap;
    }
    CHECK(previous < 0.02);
}

TEST_CASE(
    "roll with shedding: Kelvin's theorem for the water's vorticity, the potential carrying the circulation "
    "about the plate",
    "[vortex][flow][roll]") {
    // The body's rigid turning is vorticity 2 Omega A; Kelvin keeps the total zero, so the blobs' part in the water
    // holds -2 Omega A and the flow about the body carries +(the blobs' sum) (CirculationSheet.hpp): a circle far
    // out encloses no circulation. Without the circulation sheet it would enclose the blobs' sum.
    VortexFlow flow = rollingFlow(FlatPlate(1.0, 0.02, 30, 2).contour(), "faceSheetAndCorners", 20.0, 2.0, 1.0);
    double worstKelvin = 0.0, largestBody = 0.0, work = 0.0;
    for (int s = 0; s < 150; ++s) {
        flow.step(0.02);
        double sumAbs = 0.0;
        for (double g : flow.blobs().circulation) sumAbs += std::abs(g);
        worstKelvin = std::max(worstKelvin, std::abs(flow.totalCirculation()) / sumAbs);
        largestBody = std::max(largestBody, std::abs(flow.lastCreation().bodyVorticity));
        // the work the plate does on the water over the second period, M the water's moment on the plate
        if (flow.forceTime() > 1.0) work -= flow.moment() * flow.motion().angularVelocity(flow.forceTime()) * 0.02;
    }
    const BoundaryState b = flow.solveBoundary(flow.time(), flow.blobs());
    const int n = 720;
    const double radius = 3.0;
    std::vector<Vec2> points(n), u;
    for (int k = 0; k < n; ++k)
        points[k] = Vec2(0.0, -1.0) + radius * Vec2(std::cos(2 * pi * k / n), std::sin(2 * pi * k / n));
    flow.velocities(points, flow.time(), b, u);
    double farCirculation = 0.0;
    for (int k = 0; k < n; ++k)
        farCirculation += u[k].dot(Vec2(-std::sin(2 * pi * k / n), std::cos(2 * pi * k / n))) * radius * 2 * pi / n;
    std::printf(
        "roll with shedding: |total| / sum|Gamma| <= %.1e, |2 Omega A| <= %.2e, blobs' sum %.3e, far "
        "circulation %.1e, work on the water over a period %.3f J/m\n",
        worstKelvin, largestBody, flow.blobs().totalCirculation(), farCirculation, work);
    CHECK(worstKelvin < 1e-12);
    CHECK(largestBody > 0.0);
    CHECK(std::abs(farCirculation) < 1e-2 * std::abs(flow.blobs().totalCirculation()));
    CHECK(work > 0.0);  // the shed vortices take energy from the plate: damping, not driving
}

TEST_CASE("a remeshing lattice point on a panel's end is pushed out of the body, not given an infinite velocity",
          "[vortex][flow]") {
    // A circle of radius 0.5 m heaving about z = -1 m is back there at each half period (-1 + 1e-17 rounds to -1),
    // where the lattice of spacing 1/30 m (remeshing, particle strength exchange) has points on its vertices
    // (+-0.5, -1); on the contour, they were not inside it, and the panels' velocity there is infinite.
    VortexFlowParameters p;
    p.core = 0.04;
    p.releaseHeight = 0.02;
    p.nu = 4e-3;
    ExchangeSettings e;
    e.spacing = 0.04 / 1.2;
    VortexFlow flow(
        Circle(0.5, 64).contour(),
        selectBodyMotion(
            op::Dictionary::fromString("type heave; submergence 1; amplitude 0.1; period 2; rampPeriods 1;")),
        std::make_unique<Treecode>(0.5, 10), selectVorticityCreation(op::Dictionary::fromString("type faceSheet;")),
        std::make_unique<ParticleStrengthExchange>(e), p);
    for (int s = 0; s < 25; ++s) flow.step(0.04);  // t = 1 s: a remesh with the circle at (0, -1)
    const Vec2 centre = flow.motion().position(flow.time());
    REQUIRE(centre == Vec2(0.0, -1.0));
    double nearest = 1.0;  // the blobs' least height above the contour's panels (the largest depth in front)
    for (const Vec2& x : flow.blobs().position) {
        double height = -1.0;
        for (const Panel& panel : flow.bodyContour(flow.time()).panels)
            height = std::max(height, (x - centre - panel.midpoint()).dot(panel.normal()));
        nearest = std::min(nearest, height);
    }
    CHECK(nearest > 1e-9);
    CHECK_NOTHROW(flow.step(0.04));
}
