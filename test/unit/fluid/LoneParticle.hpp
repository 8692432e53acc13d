#pragma once
// A lone fluid particle (no fluid neighbours) against walls as genParticles builds them (four layers, faces at y = 0
// and, with sideWall, x = 0): shared by WallRepulsionTest.cpp and validation/LoneParticleRestValidation.cpp.
#include <algorithm>
#include <cmath>

#include "TutorialFluidParameters.hpp"
#include "fluid/DeltaSphSolver.hpp"
#include "fluid/functionObjects/WallPenetration.hpp"

namespace loneParticle {

constexpr double dx = 0.01, g = 9.81;

struct LoneRun {
    double deepest = 0;     // largest depth past a face over the run [dx]
    double energyRise = 0;  // largest rise of u^2/2 + g y above its start, over g y at the start
    double lowest = 1e30;   // lowest height reached [m]
    double lateLow = 1e30, lateHigh = -1e30, lateFastest = 0;  // over the last second: height range [m], speed
    op::Vec2 x0, x, u;
};

// A floor (and, with sideWall, a wall at x = 0), one fluid particle at start, falling for duration seconds.
inline LoneRun dropLoneParticle(const op::Vec2& start, bool sideWall, double repulsionRange, double duration,
                                const op::Vec2& velocity = op::Vec2::Zero(),
                                op::WallModel model = op::WallModel::adami) {
    op::FluidScene<2> scene;
    auto& ps = scene.particles;
    std::int64_t id = 0;
    for (int j = -4; j < 30; ++j)
        for (int i = -4; i < 30; ++i)
            if (j < 0 || (sideWall && i < 0))
                ps.append(op::Vec2((i + 0.5) * dx, (j + 0.5) * dx), op::ParticleKind::wall, id++);
    ps.append(start, op::ParticleKind::fluid, id++);
    ps.sortByKind();
    auto& u0 = ps.addField("velocity", op::FieldType::vector);
    for (int d = 0; d < 2; ++d) u0(ps.kindBegin(op::ParticleKind::fluid), d) = velocity[d];
    scene.gravity = op::Vec2(0, -g);
    auto& p = scene.parameters;
    p = tutorialFluidParameters(dx, 10 * std::sqrt(g * 0.3));  // a 0.3 m deep tank's
    p.repulsionRange = repulsionRange * dx;
    p.repulsionStrength = p.c0 * p.c0;
    p.wallModel = model;
    op::DeltaSphSolver<2> solver(std::move(scene), op::FluidNumerics{}, false);
    LoneRun run;
    run.x0 = start;
    double t = 0;
    while (t < duration) {
        const double dt = solver.stableDeltaT(0.2);
        solver.step(dt, t + dt);
        t += dt;
        run.deepest = std::max(run.deepest, op::WallPenetration<2>::measure(solver.scene(), 0.1).maxDepth / dx);
        const auto& ps = solver.scene().particles;
        const std::size_t i = solver.scene().fluidBegin();
        const auto& u = ps.field("velocity");
        const double e = 0.5 * (u(i, 0) * u(i, 0) + u(i, 1) * u(i, 1)) + g * ps.x(1)[i];
        run.energyRise = std::max(run.energyRise, (e - g * start[1]) / (g * start[1]));
        run.lowest = std::min(run.lowest, ps.x(1)[i]);
        if (t > duration - 1.0) {
            run.lateLow = std::min(run.lateLow, ps.x(1)[i]);
            run.lateHigh = std::max(run.lateHigh, ps.x(1)[i]);
            run.lateFastest = std::max(run.lateFastest, std::hypot(u(i, 0), u(i, 1)));
        }
    }
    const auto& s = solver.scene();
    const std::size_t i = s.fluidBegin();
    run.x = s.particles.position(i);
    run.u = op::Vec2(s.particles.field("velocity")(i, 0), s.particles.field("velocity")(i, 1));
    return run;
}

}  // namespace loneParticle
