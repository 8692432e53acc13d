// A lone fluid particle (no fluid neighbours) against Adami walls with the wall repulsion (the dam breaks' setting):
// it stays out of the wall. Walls as genParticles builds them: four layers, faces at y = 0 and x = 0.
#include <catch2/catch.hpp>
#include <cmath>

#include "LoneParticle.hpp"

using namespace loneParticle;

// A lone particle dropped onto a floor: it never gets into the floor and its bounces create no energy (over 3 s; that
// it comes to rest, after some 20 s, is validation/LoneParticleRestValidation.cpp's).
TEST_CASE("a lone particle dropped onto a floor stays out of it and bounces without gaining energy",
          "[deltaSph][walls]") {
    const LoneRun run = dropLoneParticle(op::Vec2(0.1, 0.1), false, 0.75, 3.0);  // lands at 1.4 m/s after 0.14 s
    INFO("deepest " << run.deepest << " dx, lowest y = " << run.lowest / dx << " dx, at the end y = " << run.x[1] / dx
                    << " dx, |u| " << run.u.norm() << " m/s; energy rise " << run.energyRise);
    CHECK(run.deepest <= 0.1);  // the walls issue's check
    CHECK(run.lowest > 0);      // on the floor's fluid side throughout
    CHECK(run.energyRise < 0.01);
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
