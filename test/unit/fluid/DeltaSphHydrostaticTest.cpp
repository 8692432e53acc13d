// A hydrostatic tank at rest is an equilibrium of the discrete delta-SPH equations: at the first evaluation the
// accelerations are small against g and the density rates vanish, for every diffusion variant.
#include <catch2/catch.hpp>
#include <cmath>

#include "fluid/DeltaSphSolver.hpp"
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
    for (auto diffusion : {op::DensityDiffusion::antuono, op::DensityDiffusion::fourtakas, op::DensityDiffusion::none}) {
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
            if (y < 0.5 - 4 * dx) aInterior = std::max(aInterior, am);
            else aSurface = std::max(aSurface, am);
            drhoMax = std::max(drhoMax, std::abs(drho(i)));
        }
        INFO("diffusion " << static_cast<int>(diffusion) << ": max |a| interior " << aInterior << ", near surface "
                          << aSurface << ", max |drho/dt| " << drhoMax);
        CHECK(aInterior < 0.05 * 9.81);
        CHECK(drhoMax < 1e-6 * 1000 * 1000);
    }
}
