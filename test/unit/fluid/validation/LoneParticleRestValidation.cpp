// A lone particle dropped onto a floor comes to rest above it (the walls issue's check): 20 s of a particle alone, a
// validation (seconds in Release, minutes under the sanitizers), beside WallRepulsionTest.cpp's 3 s check.
#include <catch2/catch.hpp>
#include <cmath>

#include "../LoneParticle.hpp"

using namespace loneParticle;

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
