// wallPenetration measures a fluid particle's depth past a wall face: the Chebyshev distance to the outside of the
// union of the wall particles' boxes, on a tank corner built as genParticles builds one.
#include <catch2/catch.hpp>
#include <cmath>

#include "fluid/functionObjects/WallPenetration.hpp"

namespace {

// Four wall layers under y = 0 and left of x = 0 (x in [-4dx, 2], y in [-4dx, 1]), one fluid particle at p.
op::FluidScene<2> corner(double dx, const op::Vec2& p) {
    op::FluidScene<2> scene;
    auto& ps = scene.particles;
    std::int64_t id = 0;
    const int nx = static_cast<int>(std::lround(2 / dx)), ny = static_cast<int>(std::lround(1 / dx));
    for (int j = -4; j < ny; ++j)
        for (int i = -4; i < nx; ++i)
            if (i < 0 || j < 0) ps.append(op::Vec2((i + 0.5) * dx, (j + 0.5) * dx), op::ParticleKind::wall, id++);
    ps.append(p, op::ParticleKind::fluid, 7777);
    ps.sortByKind();
    ps.addField("volume", op::FieldType::scalar, dx * dx);
    scene.parameters.dx = dx;
    return scene;
}

double depth(double dx, const op::Vec2& p) {
    return op::WallPenetration<2>::measure(corner(dx, p), 0.1).maxDepth / dx;
}

}  // namespace

TEST_CASE("wallPenetration: the depth past a wall face, on a floor, a side wall and in a corner", "[deltaSph]") {
    const double dx = 0.05;
    // Above the floor: outside. Into it by 0.05, 0.3 and 1.7 dx (deeper than a layer, between particle rows).
    CHECK(depth(dx, op::Vec2(1.0, 0.01 * dx)) == 0);
    CHECK(depth(dx, op::Vec2(1.013, -0.05 * dx)) == Approx(0.05).margin(2e-3));
    CHECK(depth(dx, op::Vec2(1.0, -0.3 * dx)) == Approx(0.3).margin(2e-3));
    CHECK(depth(dx, op::Vec2(0.51, -1.7 * dx)) == Approx(1.7).margin(2e-3));
    // Into the side wall; under the corner, the distance to the fluid quadrant (both faces must be crossed).
    CHECK(depth(dx, op::Vec2(-0.4 * dx, 0.5)) == Approx(0.4).margin(2e-3));
    CHECK(depth(dx, op::Vec2(-0.2 * dx, -0.6 * dx)) == Approx(0.6).margin(2e-3));
    // Half way through the four layers: 2 dx from both sides (the wall's back is an outside too).
    CHECK(depth(dx, op::Vec2(-2 * dx, -2 * dx)) == Approx(2.0).margin(2e-3));
    CHECK(depth(dx, op::Vec2(-3 * dx, -3 * dx)) == Approx(1.0).margin(2e-3));
    const auto s = op::WallPenetration<2>::measure(corner(dx, op::Vec2(1.0, -0.3 * dx)), 0.1);
    CHECK(s.inside == 1);
    CHECK(s.beyond == 1);
    CHECK(s.deepestId == 7777);
}
