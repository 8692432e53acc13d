// A lone fluid particle (no fluid neighbours) against Adami walls with the wall repulsion (the dam breaks' setting):
// it stays out of the wall. Walls as genParticles builds them: four layers, faces at y = 0 and x = 0.
#include <catch2/catch.hpp>
#include <cmath>

#include "fluid/DeltaSphSolver.hpp"
#include "fluid/functionObjects/WallPenetration.hpp"

namespace {

constexpr double dx = 0.01, g = 9.81;

struct LoneRun {
    double deepest = 0;     // largest depth past a face over the run [dx]
    double energyRise = 0;  // largest rise of u^2/2 + g y above its start, over g y at the start
    double lowest = 1e30;   // lowest height reached [m]
    double lateLow = 1e30, lateHigh = -1e30, lateFastest = 0;  // over the last second: height range [m], speed
    op::Vec2 x0, x, u;
};

// A floor (and, with sideWall, a wall at x = 0), one fluid particle at start, falling for duration seconds.
LoneRun dropLoneParticle(const op::Vec2& start, bool sideWall, double repulsionRange, double duration,
                         const op::Vec2& velocity = op::Vec2::Zero(), op::WallModel model = op::WallModel::adami) {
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
    p.rho0 = 1000;
    p.c0 = 10 * std::sqrt(g * 0.3);  // a 0.3 m deep tank's
    p.dx = dx;
    p.kernel = "renormalisedGaussian";
    p.h = 1.33 * dx;
    p.supportRadius = 3 * p.h;
    p.alpha = 0.02;
    p.delta = 0.1;
    p.eos.rho0 = p.rho0;
    p.eos.c0 = p.c0;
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

}  // namespace

// The walls issue asks that such a particle come to rest on the floor. The Adami pressure it meets is a stiff spring
// (it turns 1.4 dx above the face, before the repulsion's range), and the artificial viscosity with the no-slip
// wall's mirrored velocity takes a part of each bounce: after 3 s it still bounces to about 4 dx of its 10 dx, after
// 20 s it rests, hovering about 2.2 dx above the face (a lone particle's kernel meets the wall from there; a fluid
// row rests at 0.5 dx). It never gets into the floor and the bounces create no energy.
TEST_CASE("a lone particle dropped onto a floor stays out of it, creates no energy and comes to rest above it",
          "[deltaSph][walls]") {
    for (double repulsion : {0.75, 0.0}) {  // the dam breaks' setting, and Adami alone (the default)
        INFO("repulsion range " << repulsion << " dx");
        const LoneRun run = dropLoneParticle(op::Vec2(0.1, 0.1), false, repulsion, 20.0);  // lands at 1.4 m/s at 0.14 s
        INFO("deepest " << run.deepest << " dx, lowest y = " << run.lowest / dx
                        << " dx, at the end y = " << run.x[1] / dx << " dx, |u| " << run.u.norm()
                        << " m/s; energy rise " << run.energyRise << "; over the last "
                        << "second y in " << run.lateLow / dx << ".." << run.lateHigh / dx << " dx, |u| at most "
                        << run.lateFastest << " m/s");
        CHECK(run.deepest <= 0.1);  // the walls issue's check
        CHECK(run.lowest > 0);      // on the floor's fluid side throughout
        CHECK(run.energyRise < 0.01);
        // at rest: over the last second its motion holds less than 1 % of the energy it fell with, g h0 (measured
        // 1e-4), and its height varies by less than 1 % of h0 (0.1 dx; measured 0.04 dx)
        const double h0 = run.x0[1];
        CHECK(0.5 * run.lateFastest * run.lateFastest < 0.01 * g * h0);
        CHECK(run.lateHigh - run.lateLow < 0.01 * h0);
        CHECK(run.x[1] < 3 * dx);  // on the floor: within its kernel's reach of the face (3h = 4 dx)
    }
}

TEST_CASE("a lone particle released beside a vertical wall falls along it", "[deltaSph][walls]") {
    const double duration = 0.1;
    const LoneRun run = dropLoneParticle(op::Vec2(0.5 * dx, 0.25), true, 0.75, duration);
    const double freeFall = 0.5 * g * duration * duration;
    INFO("deepest " << run.deepest << " dx; x = " << run.x[0] / dx << " dx; fell " << (run.x0[1] - run.x[1])
                    << " m of free fall's " << freeFall << " m");
    CHECK(run.deepest <= 0.1);
    CHECK(run.x[0] > 0);
    CHECK(run.x[0] < 2 * dx);                      // along the wall, not pushed off it
    CHECK(run.x0[1] - run.x[1] > 0.5 * freeFall);  // falling (the no-slip wall's viscosity brakes it)
}

// The repulsion is the force of its potential Phi(r) = D/2 (r0/r - 1)^2 (so it can create no energy), zero from r0
// out, and pushes the fluid particle away from the wall particle. Checked on wallPairAcceleration alone (pressure
// zero, no viscosity), against a central difference of Phi.
TEST_CASE("the wall repulsion is the gradient of its potential and ends at its range", "[deltaSph][walls]") {
    op::FluidParameters par;
    par.h = 1.33 * dx;
    par.viscosity = op::ViscosityModel::none;
    par.repulsionRange = 0.75 * dx;
    par.repulsionStrength = 17.0 * 17.0;
    const op::PairCoefficients pc(par);
    double x[2][2] = {{0, 0}, {0, 0}}, zero[2] = {0, 0}, rho[2] = {1000, 1000}, V[2] = {dx * dx, dx * dx};
    op::FluidFields<2> f;
    f.x = {x[0], x[1]};
    f.u = {zero, zero};
    f.wallViscousU = {zero, zero};
    f.p = zero;
    f.rho = rho;
    f.Vc = V;
    const double r0 = par.repulsionRange, D = par.repulsionStrength;
    auto phi = [&](double r) { return r < r0 ? 0.5 * D * (r0 / r - 1) * (r0 / r - 1) : 0.0; };
    const op::Vec2 dir = op::Vec2(0.6, 0.8);
    for (double r : {0.3 * dx, 0.5 * dx, 0.7 * dx, 0.74 * dx}) {
        const op::Vec2 a = op::wallPairAcceleration(f, pc, 0, 1, op::Vec2(r * dir), r * r, 0.0);
        const double e = 1e-6 * dx, expected = -(phi(r + e) - phi(r - e)) / (2 * e);
        INFO("r = " << r / dx << " dx");
        CHECK(a.dot(dir) == Approx(expected).epsilon(1e-6));
        CHECK(a.dot(dir) > 0);                                             // away from the wall particle
        CHECK(std::abs(a[0] * dir[1] - a[1] * dir[0]) < 1e-9 * a.norm());  // central
    }
    for (double r : {0.75 * dx, dx})
        CHECK(op::wallPairAcceleration(f, pc, 0, 1, op::Vec2(r * dir), r * r, 0.0).norm() == 0);
}

// mDBC (boundary { type mdbc; }, no repulsion): the lone particle's own density, raised by the continuity sum as it
// nears the wall particles, turns it at the same height (1.44 dx) as Adami's pressure does; along a side wall the
// ghost nodes give no pull, so it falls.
TEST_CASE("with mDBC walls a lone particle stays out of the floor and falls along a side wall", "[deltaSph][walls]") {
    const LoneRun drop = dropLoneParticle(op::Vec2(0.1, 0.1), false, 0.0, 3.0, op::Vec2::Zero(), op::WallModel::mdbc);
    INFO("floor: deepest " << drop.deepest << " dx, lowest y = " << drop.lowest / dx << " dx, energy rise "
                           << drop.energyRise);
    CHECK(drop.deepest <= 0.1);
    CHECK(drop.lowest > 0);
    CHECK(drop.energyRise < 0.01);
    const double duration = 0.1, freeFall = 0.5 * g * duration * duration;
    const LoneRun side =
        dropLoneParticle(op::Vec2(0.5 * dx, 0.25), true, 0.0, duration, op::Vec2::Zero(), op::WallModel::mdbc);
    INFO("side wall: deepest " << side.deepest << " dx; x = " << side.x[0] / dx << " dx; fell "
                               << (side.x0[1] - side.x[1]) << " m of " << freeFall << " m");
    CHECK(side.deepest <= 0.1);
    CHECK(side.x[0] > 0);
    CHECK(side.x[0] < 2 * dx);
    CHECK(side.x0[1] - side.x[1] > 0.5 * freeFall);
}
