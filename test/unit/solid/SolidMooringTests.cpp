// Mooring lines on a solid (SolidMooring.hpp): a stiff elastic block on a linear spring is a mass on a spring.
// Pulled by the spring's initial stretch, its mass centre swings with the period 2 pi sqrt(M / k) and the
// amplitude of the stretch (its own elastic modes are a thousand times faster), and the spring's work on it is what
// the spring's energy lost. The attachment is checked: a radius takes the particles within it, none the nearest
// one, two lines may not share a particle.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "solid/SolidSolver.hpp"
#include "solid/functionObjects/SolidBodyMotion.hpp"
#include "solid/constitutive/LinearElastic.hpp"

using namespace op;

namespace {

constexpr double dx = 0.01, rho0 = 1000.0;
constexpr int n = 10;  // particles along each side of the 0.1 m block

SolidScene<2> blockOnSpring(const std::string& moorings) {
    SolidScene<2> scene;
    scene.numerics = {"cubicSpline", dx, 1.3 * dx, 1.0, 0.0, SolidIntegrator::symplectic, true};
    scene.materials.push_back(
        {"block", rho0, std::make_shared<LinearElastic>(ElasticConstants::fromYoungAndShear(1e8, 1e8 / 2.6))});
    auto& p = scene.particles;
    std::int64_t id = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) p.append(Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), ParticleKind::solid, id++);
    p.addField("volume", FieldType::scalar, dx * dx);
    p.addIntField("material", 0);
    const Dictionary sp = Dictionary::fromString("moorings { " + moorings + " }", "constant/solidProperties");
    scene.moorings = readSolidMoorings<2>(sp, Vec<2>(0, -9.81));
    return scene;
}

double centreX(const SolidScene<2>& s) {
    const auto& p = s.particles;
    double sum = 0, mass = 0;
    for (std::size_t i = 0; i < p.size(); ++i) sum += p.field("mass")(i) * p.x(0)[i], mass += p.field("mass")(i);
    return sum / mass;
}

}  // namespace

TEST_CASE("a block on a linear spring swings with 2 pi sqrt(M/k) and the spring's energy") {
    const double M = rho0 * (n * dx) * (n * dx), T = 0.1;
    const double k = M * std::pow(2 * std::numbers::pi / T, 2), stretch = 0.005;
    // The fairlead at the mass centre of the four particles nearest the right face's middle (within 1.2 dx of it),
    // the anchor 0.2 m to its right; rest length 0.2 - stretch: pulled to the right by k stretch at the start.
    const double fairlead = (n - 1) * dx;
    std::ostringstream line;
    line << "pull { type linearSpring; anchor (" << fairlead + 0.2 << " 0.05); fairlead (" << fairlead
         << " 0.05); stiffness " << k << "; restLength " << 0.2 - stretch << "; tensionOnly no; radius " << 1.2 * dx
         << "; }";
    SolidSolver<2> solver(blockOnSpring(line.str()));
    const auto& held = solver.scene().particles.intField("mooringLine").values;
    CHECK(std::count(held.begin(), held.end(), 0) == 4);
    const double x0 = centreX(solver.scene());
    const double dt = solver.stableDeltaT(0.3);
    double t = 0, most = 0, workAtQuarter = 0;
    const long steps = std::lround(T / dt);
    for (long s = 0; s < steps; ++s) {
        solver.step(T / steps, t);
        t += T / steps;
        most = std::max(most, centreX(solver.scene()) - x0);
        if (s + 1 == steps / 4) workAtQuarter = solver.scene().energy.external;
    }
    // The centre swings out by twice the stretch and back (the block's slowest elastic mode has a period of about
    // 2 (n dx) / c_p = 6e-4 s: it stays rigid on this time scale).
    CHECK(most == Approx(2 * stretch).epsilon(0.01));
    CHECK(std::abs(centreX(solver.scene()) - x0) < 0.01 * stretch);
    // A quarter period: all of the spring's energy k stretch^2 / 2 is the block's (within the discrete quarter).
    CHECK(workAtQuarter == Approx(0.5 * k * stretch * stretch).epsilon(0.01));
}

TEST_CASE("solid mooring lines hold the particles they are given, and no two lines share one") {
    SECTION("no radius: the nearest particle") {
        SolidSolver<2> solver(blockOnSpring("a { anchor (0.5 0.05); fairlead (0.1 0.052); stiffness 10; }"));
        const auto& p = solver.scene().particles;
        const auto& held = p.intField("mooringLine").values;
        REQUIRE(std::count(held.begin(), held.end(), 0) == 1);
        const auto i = static_cast<std::size_t>(std::find(held.begin(), held.end(), 0) - held.begin());
        CHECK(p.x(0)[i] == Approx(0.095));
        CHECK(p.x(1)[i] == Approx(0.055));
    }
    SECTION("overlapping radii") {
        auto scene = blockOnSpring("a { anchor (0.5 0.05); fairlead (0.1 0.05); stiffness 10; radius 0.02; } "
                                   "b { anchor (0.5 0.05); fairlead (0.1 0.07); stiffness 10; radius 0.02; }");
        CHECK_THROWS_WITH(SolidSolver<2>(std::move(scene)), Catch::Contains("lines 'a' and 'b' both hold particle"));
    }
    SECTION("a misspelt key is named") {
        CHECK_THROWS_WITH(blockOnSpring("a { anchor (0.5 0.05); fairlead (0.1 0.05); stiffness 10; raduis 0.02; }"),
                          Catch::Contains("raduis"));
    }
    SECTION("a catenary line without gravity") {
        const Dictionary sp = Dictionary::fromString(
            "moorings { a { type catenary; anchor (1 0); fairlead (0.1 0.05); length 1; weight 1; EA 1e5; } }",
            "constant/solidProperties");
        CHECK_THROWS_WITH(readSolidMoorings<2>(sp, Vec<2>::Zero()), Catch::Contains("gravity"));
    }
}

TEST_CASE("solidBodyMotion's fit recovers a rigid motion exactly") {
    SolidScene<2> scene = blockOnSpring("a { anchor (0.5 0.05); fairlead (0.1 0.05); stiffness 10; }");
    SolidSolver<2> solver(std::move(scene));
    auto& p = solver.scene().particles;
    const double angle = 0.3;
    const Vec<2> centre(0.05, 0.05), shift(0.2, -0.1);
    const Eigen::Rotation2Dd R(angle);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec<2> X = p.position(i), x = centre + shift + R * (X - centre);
        for (int d = 0; d < 2; ++d) p.x(d)[i] = x[d], p.field("displacement")(i, d) = x[d] - X[d];
    }
    const auto fit = fitRigidMotion(p, 0);
    CHECK(fit.rotation[0] == Approx(angle).epsilon(1e-12));
    CHECK((fit.centre - centre - shift).norm() < 1e-14);
}
