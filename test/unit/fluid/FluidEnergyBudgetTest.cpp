// The fluid's energy budget (FluidScene.hpp's FluidPower, functionObjects/FluidEnergyBudget.hpp): the kinetic,
// potential and compressible energies change by exactly what the walls, the viscosity and the density diffusion
// exchange with the fluid, up to the time integration's error. Without walls (a free patch of water spinning in
// zero gravity) no wall term arises and the budget closes alone on viscosity and diffusion; in a small dam break the
// walls and the viscosity take energy, the budget closing within 0.5 % of the potential energy released.
#include <catch2/catch.hpp>
#include <cmath>

#include "TutorialFluidParameters.hpp"
#include "fluid/DeltaSphSolver.hpp"
#include "fluid/functionObjects/Energies.hpp"
#include "particles/generation/ParticleGenerator.hpp"

namespace {

struct Budget {
    double change = 0, works = 0, released = 0;
    op::FluidEnergyTotals totals;
};

Budget run(op::FluidScene<2> scene, double duration) {
    op::FluidNumerics numerics;
    numerics.energyBudget = true;
    numerics.hasDomain = true;  // room for the spinning patch's corners
    for (int d = 0; d < 2; ++d) numerics.domainMin[d] = -1, numerics.domainMax[d] = 2;
    op::DeltaSphSolver<2> solver(std::move(scene), numerics, false);
    const op::FluidEnergies e0 = op::fluidEnergies<2>(solver.scene(), op::Vec2::Zero(), "test");
    double t = 0;
    while (t < duration) {
        const double dt = solver.stableDeltaT(0.2);
        solver.step(dt, t + dt);
        t += dt;
    }
    const op::FluidEnergies e = op::fluidEnergies<2>(solver.scene(), op::Vec2::Zero(), "test");
    Budget b;
    b.totals = solver.scene().energy;
    const auto& w = b.totals;
    b.change = e.total() - e0.total();
    b.works = w.wall + w.structure + w.viscous + w.diffusion + w.damping + w.shifting;
    b.released = e0.potential - e.potential;
    return b;
}

}  // namespace

TEST_CASE("energy budget: a free spinning patch exchanges nothing with walls and closes on viscosity and diffusion",
          "[deltaSph][energy]") {
    const double dx = 0.02;
    const auto g = op::generateParticles<2>(
        op::Dictionary::fromString("dimension 2; spacing 0.02; regions { water { type box; kind fluid; "
                                   "min (-0.2 -0.2); max (0.2 0.2); } }",
                                   "genParticlesDict"),
        ".");
    op::FluidScene<2> scene;
    scene.particles = g.particles;
    auto& u = scene.particles.addField("velocity", op::FieldType::vector);
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {  // a rigid spin, 1 rad/s
        u(i, 0) = -scene.particles.x(1)[i];
        u(i, 1) = scene.particles.x(0)[i];
    }
    scene.parameters = tutorialFluidParameters(dx, 10.0);
    const Budget b = run(std::move(scene), 0.5);
    INFO("change " << b.change << " J/m, viscous " << b.totals.viscous << ", diffusion " << b.totals.diffusion);
    CHECK(b.totals.wall == 0.0);
    CHECK(b.totals.viscous < 0.0);  // the artificial viscosity only takes energy
    const double kinetic0 = 0.5 * 1000 * (0.4 * 0.4) * (2 * 0.2 * 0.2 / 3);  // 1/2 I omega^2 of the square
    CHECK(std::abs(b.change - b.works) < 2e-3 * kinetic0);
}

TEST_CASE("energy budget: in a dam break the walls and the viscosity take energy and the budget closes",
          "[deltaSph][energy]") {
    const double dx = 0.02;
    const auto g = op::generateParticles<2>(
        op::Dictionary::fromString("dimension 2; spacing 0.02; wallLayers 4; regions { walls { type tank; "
                                   "kind wall; min (0 0); max (0.8 0.5); openTop yes; } water { type box; "
                                   "kind fluid; min (0 0); max (0.2 0.3); } }",
                                   "genParticlesDict"),
        ".");
    op::FluidScene<2> scene;
    scene.particles = g.particles;
    scene.gravity = op::Vec2(0, -9.81);
    scene.parameters = tutorialFluidParameters(dx, 10 * std::sqrt(9.81 * 0.3));
    const Budget b = run(std::move(scene), 0.4);
    INFO("released " << b.released << " J/m; change " << b.change << ", wall " << b.totals.wall << ", viscous "
                     << b.totals.viscous << ", diffusion " << b.totals.diffusion);
    REQUIRE(b.released > 0);
    CHECK(b.totals.wall < 0.0);
    CHECK(b.totals.viscous < 0.0);
    CHECK(std::abs(b.change - b.works) < 5e-3 * b.released);
}
