// A hydrostatic tank at rest is an equilibrium of the discrete delta-SPH equations: at the first evaluation the
// accelerations are small against g and the density rates vanish, for every diffusion variant.
#include <catch2/catch.hpp>
#include <cmath>

#include <limits>
#include "fluid/DeltaSphSolver.hpp"
#include "fluid/functionObjects/Energies.hpp"
#include "particles/generation/ParticleGenerator.hpp"

namespace {

op::FluidScene<2> tank(double dx, op::DensityDiffusion diffusion, const std::string& kernel, double hdx) {
    const std::string dict = "dimension 2; spacing " + std::to_string(dx) +
                             "; wallLayers 4; regions { walls { type tank; kind wall; min (0 0); max (1 0.8); }"
                             " water { type box; kind fluid; min (0 0); max (1 0.5); } }";
    auto g = op::generateParticles<2>(op::Dictionary::fromString(dict, "genParticlesDict"), ".");
    op::FluidScene<2> scene;
    scene.particles = std::move(g.particles);
    scene.gravity = op::Vec2(0, -9.81);
    auto& p = scene.parameters;
    p.rho0 = 1000;
    p.c0 = 10 * std::sqrt(9.81 * 0.5);
    p.dx = dx;
    p.kernel = kernel;
    p.h = hdx * dx;
    p.supportRadius = (kernel == "renormalisedGaussian" ? 3 : 2) * p.h;
    p.alpha = 0.02;
    p.delta = 0.1;
    p.diffusion = diffusion;
    p.eos.rho0 = p.rho0;
    p.eos.c0 = p.c0;
    return scene;
}

}  // namespace

TEST_CASE("still water is an equilibrium of the discrete equations", "[deltaSph]") {
    const double dx = 0.025;
    for (auto diffusion :
         {op::DensityDiffusion::antuono, op::DensityDiffusion::fourtakas, op::DensityDiffusion::none}) {
        op::FluidNumerics num;
        num.hydrostaticInit = true;
        num.freeSurfaceLevel = 0.5;
        op::DeltaSphSolver<2> solver(tank(dx, diffusion, "renormalisedGaussian", 1.33), num, false);
        const auto& ps = solver.scene().particles;
        const auto& a = ps.field("acceleration");
        const auto& drho = ps.field("densityRate");
        double aInterior = 0, aSurface = 0, drhoMax = 0;
        for (std::size_t i = ps.kindBegin(op::ParticleKind::fluid); i < ps.kindEnd(op::ParticleKind::fluid); ++i) {
            const double am = std::hypot(a(i, 0), a(i, 1));
            const double y = ps.x(1)[i];
            if (y < 0.5 - 4 * dx)
                aInterior = std::max(aInterior, am);
            else
                aSurface = std::max(aSurface, am);
            drhoMax = std::max(drhoMax, std::abs(drho(i)));
        }
        INFO("diffusion " << static_cast<int>(diffusion) << ": max |a| interior " << aInterior << ", near surface "
                          << aSurface << ", max |drho/dt| " << drhoMax);
        CHECK(aInterior < 0.05 * 9.81);
        CHECK(drhoMax < 1e-6 * 1000 * 1000);
    }
}

namespace {

// Mechanical energy of the fluid: kinetic, potential and the elastic energy of its compression.
double totalEnergy(const op::FluidScene<2>& s) {
    const auto& ps = s.particles;
    const auto& u = ps.field("velocity");
    const auto& m = ps.field("mass");
    const auto& rho = ps.field("density");
    double e = 0;
    for (std::size_t i = s.fluidBegin(); i < s.fluidEnd(); ++i)
        e += m(i) * (0.5 * (u(i, 0) * u(i, 0) + u(i, 1) * u(i, 1)) - s.gravity.dot(ps.position(i)) +
                     op::compressibleEnergyPerMass(s.parameters.eos, rho(i)));
    return e;
}

// Runs the undamped (alpha = 0, delta = 0) collapse of a column released from uniform density, whose acoustic
// modes nothing damps; returns the largest energy change over the run, relative to the column's potential energy
// above the floor, or infinity when the run diverged.
double energyDrift(const std::string& integrator, int steps, double courant = 0.2) {
    auto scene = tank(0.05, op::DensityDiffusion::none, "wendlandC2", 1.3);
    scene.parameters.alpha = 0;
    scene.parameters.delta = 0;
    scene.parameters.supportRadius = 2 * scene.parameters.h;
    op::FluidNumerics num;
    num.integrator = integrator;
    op::DeltaSphSolver<2> solver(std::move(scene), num, false);
    const double e0 = totalEnergy(solver.scene());
    const double scale = 1000 * 9.81 * 0.5 * 0.5 * 1.0 / 2;  // rho g H^2 L / 2
    double worst = 0;
    try {
        for (int k = 0; k < steps; ++k) {
            solver.step(courant * solver.scene().parameters.h / solver.scene().parameters.c0, 0);
            worst = std::max(worst, std::abs(totalEnergy(solver.scene()) - e0) / scale);
        }
    } catch (const op::FatalError&) {
        return std::numeric_limits<double>::infinity();
    }
    return worst;
}

}  // namespace

TEST_CASE("the symplectic default integrates an undamped flow stably; the seed's forward Euler diverges",
          "[deltaSph]") {
    const double symplectic = energyDrift("symplectic", 3000);
    const double euler = energyDrift("forwardEuler", 3000);
    const double half = energyDrift("symplectic", 6000, 0.1);
    INFO("half step: " << half);
    INFO("largest energy change / (rho g H^2 L / 2): symplectic " << symplectic << ", forward Euler " << euler);
    // Bounded, and the same at half the step: what changes is the walls' (non-conservative) exchange, not the
    // time integration. Forward Euler amplifies the undamped acoustic modes until the run diverges.
    CHECK(symplectic < 0.05);
    CHECK(std::abs(half - symplectic) < 0.1 * symplectic);
    CHECK(euler > 5 * symplectic);
}

TEST_CASE("Verlet, one evaluation per step, keeps the undamped flow bounded like the symplectic scheme", "[deltaSph]") {
    const double verlet = energyDrift("verlet", 3000);
    const double symplectic = energyDrift("symplectic", 3000);
    INFO("largest energy change / (rho g H^2 L / 2): verlet " << verlet << ", symplectic " << symplectic);
    CHECK(verlet < 0.05);
    CHECK(verlet < 2 * symplectic);
}

namespace {

// Kinetic energy of a column 0.25 wide and 0.5 high collapsing in the 1 x 0.8 tank, after `steps` steps.
double collapseKineticEnergy(bool shifting, int steps) {
    const std::string dict =
        "dimension 2; spacing 0.025; wallLayers 4; regions { walls { type tank; kind wall; "
        "min (0 0); max (1 0.8); } water { type box; kind fluid; min (0 0); max (0.25 0.5); } }";
    auto g = op::generateParticles<2>(op::Dictionary::fromString(dict, "genParticlesDict"), ".");
    auto scene = tank(0.025, op::DensityDiffusion::antuono, "wendlandC2", 1.3);
    scene.particles = std::move(g.particles);
    op::FluidNumerics num;
    num.shifting.enabled = shifting;
    op::DeltaSphSolver<2> solver(std::move(scene), num, false);
    double t = 0;
    for (int k = 0; k < steps; ++k) {
        const double dt = solver.stableDeltaT(0.2);
        solver.step(dt, t += dt);
    }
    const auto& ps = solver.scene().particles;
    const auto& u = ps.field("velocity");
    const auto& m = ps.field("mass");
    double e = 0;
    for (std::size_t i = ps.kindBegin(op::ParticleKind::fluid); i < ps.kindEnd(op::ParticleKind::fluid); ++i)
        e += 0.5 * m(i) * (u(i, 0) * u(i, 0) + u(i, 1) * u(i, 1));
    return e;
}

}  // namespace

TEST_CASE("particle shifting follows the particles through re-sorts of a collapsing column", "[deltaSph]") {
    // The column's front moves by several cells, so the particles are re-sorted between the rate evaluation and
    // the shift; the shift must use the volumes of the current order (it once read a stale, unset array).
    const double plain = collapseKineticEnergy(false, 400);
    const double shifted = collapseKineticEnergy(true, 400);
    INFO("kinetic energy after 400 steps: without shifting " << plain << ", with " << shifted);
    CHECK(plain > 0);
    CHECK(std::abs(shifted - plain) < 0.05 * plain);  // shifting redistributes particles, not the bulk flow
}

TEST_CASE("a hydrostatic start refuses a density the regions gave, which it would overwrite", "[deltaSph][input]") {
    op::FluidNumerics num;
    num.hydrostaticInit = true;
    num.freeSurfaceLevel = 0.5;
    op::FluidScene<2> scene = tank(0.05, op::DensityDiffusion::fourtakas, "wendlandC2", 2.0);
    scene.particles.addField("density", op::FieldType::scalar, 1000.0);  // genParticlesDict fields { density 1000; }
    CHECK_THROWS_WITH((op::DeltaSphSolver<2>(std::move(scene), num, false)),
                      Catch::Contains("initialisation/type hydrostatic") && Catch::Contains("give one or the other"));
    // without the regions' density the same start runs
    CHECK_NOTHROW(op::DeltaSphSolver<2>(tank(0.05, op::DensityDiffusion::fourtakas, "wendlandC2", 2.0), num, false));
}
