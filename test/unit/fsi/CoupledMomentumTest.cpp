// The fluid-structure coupling on its own: a block of water thrown at a free elastic block (2D plane strain), no
// walls. What the fluid loses the structure gains: the total linear momentum stays to round-off (with gravity it
// grows by exactly (M_fluid + M_solid) g t), and the structure does get pushed. The solid's sub-steps converge to
// the run in which both take the solid's step.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "../fluid/TutorialFluidParameters.hpp"
#include "fsi/FsiSolver.hpp"
#include "solid/constitutive/LinearElastic.hpp"

using namespace op;

namespace {

constexpr double dx = 0.01, speed = 1.0, rhoSolid = 2000.0;

template <int Dim>
struct Totals {
    Vec<Dim> fluid = Vec<Dim>::Zero(), solid = Vec<Dim>::Zero();
    double fluidMass = 0, solidMass = 0;
};

template <int Dim>
void addMomentum(const ParticleSet<Dim>& p, std::size_t b, std::size_t e, Vec<Dim>& P, double& M) {
    const Field& m = p.field("mass");
    const Field& u = p.field("velocity");
    for (std::size_t i = b; i < e; ++i) {
        M += m(i);
        for (int d = 0; d < Dim; ++d) P[d] += m(i) * u(i, d);
    }
}

template <int Dim>
Totals<Dim> totals(const FsiSolver<Dim>& s) {
    Totals<Dim> t;
    const auto& fs = s.fluid().scene();
    addMomentum(fs.particles, fs.fluidBegin(), fs.fluidEnd(), t.fluid, t.fluidMass);
    const auto& sp = s.solid().scene().particles;
    addMomentum(sp, 0, sp.size(), t.solid, t.solidMass);
    return t;
}

// 2D: a 20 x 20 block of water two spacings from a 6 x 20 solid block; 3D: 8 x 8 x 8 and 3 x 8 x 8.
template <int Dim>
FsiSolver<Dim> waterOnBlock(const Vec<Dim>& gravity, int maxSubSteps = 10000) {
    const int n = Dim == 2 ? 20 : 8, thick = Dim == 2 ? 6 : 3;
    auto at = [](double x, int j, int k) {
        Vec<Dim> r;
        r[0] = x, r[1] = (j + 0.5) * dx;
        if constexpr (Dim == 3) r[2] = (k + 0.5) * dx;
        return r;
    };
    // The solid: a block of a soft elastic material (P-wave speed 260 m/s: a few sub-steps per fluid step).
    SolidScene<Dim> solid;
    solid.numerics = {"cubicSpline", dx, 1.2 * dx, 1.0, 0.0, SolidIntegrator::symplectic, false};
    solid.materials.push_back(
        {"block", rhoSolid, std::make_shared<LinearElastic>(ElasticConstants::fromYoungAndShear(1e8, 1e8 / 2.6))});
    solid.gravity = gravity;
    std::int64_t id = 0;
    const double x0 = (n + 1) * dx;
    for (int i = 0; i < thick; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < (Dim == 3 ? n : 1); ++k)
                solid.particles.append(at(x0 + (i + 0.5) * dx, j, k), ParticleKind::solid, id++);
    solid.particles.addField("volume", FieldType::scalar, std::pow(dx, Dim));
    solid.particles.addField("velocity", FieldType::vector);
    solid.particles.addIntField("material", 0);
    solid.particles.addIntField("region", 0);
    auto solidSolver = std::make_unique<SolidSolver<Dim>>(std::move(solid));

    // The fluid: a block moving at 1 m/s towards it, two spacings away.
    FluidScene<Dim> fluid;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < (Dim == 3 ? n : 1); ++k)
                fluid.particles.append(at((i + 0.5) * dx, j, k), ParticleKind::fluid, id++);
    fluid.particles.addField("velocity", FieldType::vector);
    for (std::size_t i = 0; i < fluid.particles.size(); ++i) fluid.particles.field("velocity")(i, 0) = speed;
    fluid.gravity = gravity;
    fluid.parameters = tutorialFluidParameters(dx, 20);
    CouplingSettings coupling;
    coupling.wettedBodies = {"solid"};
    coupling.maxSubSteps = maxSubSteps;
    StructureWalls<Dim>::addImages(fluid.particles, solidSolver->scene().particles,
                                   FsiSolver<Dim>::wettedParticles(solidSolver->scene(), coupling));
    StructureWalls<Dim> images(fluid.particles, solidSolver->scene().particles, 0.0);
    FluidNumerics numerics;
    numerics.hasDomain = true;
    numerics.domainMin = {-0.5, -0.5, -0.5};
    numerics.domainMax = {1.0, 0.7, 0.7};
    auto fluidSolver = std::make_unique<DeltaSphSolver<Dim>>(std::move(fluid), numerics, false, 0.0,
                                                             WallMotion<Dim>{}, FloatingBodies<Dim>{}, std::move(images));
    return FsiSolver<Dim>(std::move(fluidSolver), std::move(solidSolver), coupling);
}

// Runs to tEnd with fluid steps of dt (0: the fluid's stable step at maxCo 0.2); the solid's x momentum at the end.
double solidMomentumAt(double tEnd, double dt) {
    FsiSolver<2> s = waterOnBlock<2>(Vec<2>::Zero());
    double t = 0;
    while (t < tEnd - 1e-12) {
        const double step = std::min(dt > 0 ? dt : s.stableDeltaT(0.2), tEnd - t);
        s.advance(step, t, t + step);
        t += step;
    }
    return totals(s).solid[0];
}

}  // namespace

template <int Dim>
void checkMomentum(const Vec<Dim>& g) {
    FsiSolver<Dim> s = waterOnBlock<Dim>(g);
    const Totals<Dim> t0 = totals(s);
    const double P0 = t0.fluid.norm();
    double t = 0;
    int steps = 0;
    while (t < 0.02) {
        const double dt = s.stableDeltaT(0.2);
        s.advance(dt, t, t + dt);
        t += dt;
        ++steps;
    }
    const Totals<Dim> t1 = totals(s);
    const Vec<Dim> change = (t1.fluid + t1.solid) - (t0.fluid + t0.solid);
    const Vec<Dim> expected = (t0.fluidMass + t0.solidMass) * g * t;
    INFO(Dim << "D, g = " << g.transpose() << ", " << steps << " steps to t = " << t << " s, solid steps per fluid "
              << "step " << s.subStepsFor(s.stableDeltaT(0.2)) << "; fluid P " << t1.fluid.transpose() << ", solid P "
              << t1.solid.transpose() << "; change " << change.transpose() << " against " << expected.transpose());
    CHECK(s.subStepsFor(s.stableDeltaT(0.2)) > 1);
    CHECK((change - expected).norm() < 1e-12 * P0);
    CHECK(t1.solid[0] > 0.02 * P0);  // the water did push the block
}

TEST_CASE("water thrown at a free elastic block keeps the total momentum to round-off", "[fsi]") {
    checkMomentum<2>(Vec<2>(0, 0));
    checkMomentum<2>(Vec<2>(0, -9.81));
}

TEST_CASE("water thrown at a free elastic block keeps the total momentum to round-off in 3D", "[fsi]") {
    checkMomentum<3>(Vec<3>(0, 0, 0));
    checkMomentum<3>(Vec<3>(0, -9.81, 0));
}

// The sub-stepped coupling (fluid step dt, solid steps dt/n) against the common-step run (both at the solid's step),
// at two fluid steps: the difference falls with the fluid step, at least as fast as first order.
TEST_CASE("the solid's sub-steps converge to the common-step run", "[fsi]") {
    const double tEnd = 0.015;
    FsiSolver<2> probe = waterOnBlock<2>(Vec<2>::Zero());
    const double dtFluid = probe.stableDeltaT(0.2);
    const int n = probe.subStepsFor(dtFluid);
    const double dtCommon = dtFluid / n;
    const double common = solidMomentumAt(tEnd, dtCommon);
    const double coarse = solidMomentumAt(tEnd, dtFluid);
    const double fine = solidMomentumAt(tEnd, 0.5 * dtFluid);
    const double eCoarse = std::abs(coarse - common) / std::abs(common), eFine = std::abs(fine - common) / std::abs(common);
    INFO("solid momentum at " << tEnd << " s: common step " << common << " (dt " << dtCommon << "), fluid dt "
                              << dtFluid << " with " << n << " sub-steps " << coarse << " (" << eCoarse
                              << "), half that " << fine << " (" << eFine << ")");
    CHECK(n > 2);
    CHECK(eCoarse < 0.05);
    CHECK(eFine < eCoarse / 1.8);
}

TEST_CASE("a fluid step that needs more solid steps than maxSubSteps stops the run, naming the key", "[fsi]") {
    FsiSolver<2> s = waterOnBlock<2>(Vec<2>::Zero(), 4);
    const double dt = s.stableDeltaT(0.2);
    REQUIRE(s.subStepsFor(0.5 * dt) <= 4);  // a shorter step is allowed (3 solid steps)
    CHECK_THROWS_WITH(s.advance(dt, 0.0, dt), Catch::Contains("maxSubSteps 4") && Catch::Contains("stiffer"));
}
