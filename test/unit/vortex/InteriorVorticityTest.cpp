// The part of a Gaussian blob inside the body (InteriorVorticity.hpp) against the half-plane values: a blob at
// height h above a flat wall has m0 = erfc(h / sigma) / 2 of its circulation behind it, with the first moment
// m1_n = -(sigma / (2 sqrt(pi))) exp(-h^2 / sigma^2) along the normal and none along the wall.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "vortex/forces/InteriorVorticity.hpp"
#include "vortex/panels/Circle.hpp"
#include "vortex/panels/FlatPlate.hpp"

using namespace op::vortex;
using op::Vec2;

TEST_CASE("interior vorticity: a blob above a flat wall has the half-plane's fraction and moment behind it",
          "[vortex][interior]") {
    const double sigma = 0.05;
    // a 4 m x 2 m block: its top face at z = 0 is a half plane for the blob near its middle
    const BodyContour block = FlatPlate(4.0, 2.0, 20, 10).contour();
    const Vec2 centre(0.0, -1.0);
    for (double h : {0.0, 0.25 * sigma, 0.5 * sigma, sigma, 2 * sigma}) {
        const InteriorMoments m = interiorMoments(block, centre, Vec2(0.3, h), sigma);
        CAPTURE(h);
        CHECK(m.m0 == Approx(0.5 * std::erfc(h / sigma)).margin(1e-12));
        CHECK(m.m1.y() ==
              Approx(-sigma / (2 * std::sqrt(std::numbers::pi)) * std::exp(-h * h / (sigma * sigma))).margin(1e-12));
        CHECK(std::abs(m.m1.x()) < 1e-12);
        // second moment of the part behind the wall: along the wall sigma^2 / 2 per unit fraction, across it
        // int_{-inf}^{-h} u^2 g(u) du = sigma^2 / 2 (erfc(h / sigma) / 2 + (h / sigma) exp(-h^2 / sigma^2) / sqrt(pi))
        const double across =
            0.5 * sigma * sigma *
            (0.5 * std::erfc(h / sigma) + h / sigma * std::exp(-h * h / (sigma * sigma)) / std::sqrt(std::numbers::pi));
        CHECK(m.m2 == Approx(0.5 * sigma * sigma * m.m0 + across).margin(1e-14));
    }
    // inside, deep: all of it, centred; far outside: none
    const InteriorMoments inside = interiorMoments(block, centre, Vec2(0.1, -1.0), sigma);
    CHECK(inside.m0 == Approx(1.0).margin(1e-12));
    CHECK(inside.m1.norm() < 1e-9 * sigma);
    CHECK(inside.m2 == Approx(sigma * sigma).epsilon(1e-5));  // int zeta |s|^2 = sigma^2 for the whole blob
    CHECK(interiorMoments(block, centre, Vec2(0.0, 1.0), sigma).m0 == 0.0);
}

TEST_CASE("interior vorticity: on a curved contour, equal to the area integral; the impulse sums it",
          "[vortex][interior]") {
    const BodyContour circle = Circle(0.5, 400).contour();
    const double sigma = 0.01;
    const Vec2 x(0.0, 0.503);  // 0.3 cores outside the top of the circle
    // the area integral by the midpoint rule on a grid over the blob's reach, inside the polygon (convex: inside =
    // behind every panel); the cells cut by the contour err to first order in the cell, so two grids are
    // extrapolated (Richardson)
    const auto areaIntegral = [&](double h) {
        InteriorMoments sum;
        for (double u = -0.06; u < 0.06; u += h)
            for (double v = -0.06; v < 0.06; v += h) {
                const Vec2 y = x + Vec2(u + h / 2, v + h / 2);
                bool in = true;
                for (std::size_t j = 0; in && j < circle.panels.size(); ++j)
                    in = (y - circle.panels[j].midpoint()).dot(circle.panels[j].normal()) < 0.0;
                if (!in) continue;
                const double zeta =
                    std::exp(-(y - x).squaredNorm() / (sigma * sigma)) / (std::numbers::pi * sigma * sigma);
                sum.m0 += zeta * h * h;
                sum.m1 += zeta * (y - x) * h * h;
            }
        return sum;
    };
    const InteriorMoments coarse = areaIntegral(0.0005), fine = areaIntegral(0.00025);
    const double m0 = 2 * fine.m0 - coarse.m0;
    const Vec2 m1 = 2 * fine.m1 - coarse.m1;
    const InteriorMoments m = interiorMoments(circle, Vec2::Zero(), x, sigma);
    CHECK(m.m0 == Approx(m0).margin(2e-4));  // the grid's error: 1e-3 at 0.0005, 3e-4 at 0.00025
    CHECK(m.m1.y() == Approx(m1.y()).margin(1e-4 * sigma));
    CHECK(m.m0 < 0.5 * std::erfc(0.3));  // the contour curving away from the blob leaves less inside than a plane
    CHECK(std::abs(m.m1.x()) < 1e-12);

    VortexBlobs blobs;
    blobs.add(Vec2(0.0, 0.2), 0.3, 0.02);  // well inside: all of its impulse, 0.3 (0.2, -0)
    blobs.add(x, -0.1, sigma);             // partly inside
    blobs.add(Vec2(2.0, 0.0), 1.0, 0.05);  // far off: nothing
    const InteriorImpulse P = interiorImpulse(circle, Vec2::Zero(), blobs);
    CHECK(P.linear.x() == Approx(0.3 * 0.2 - 0.1 * (m.m0 * x.y() + m.m1.y())).epsilon(1e-12));
    CHECK(std::abs(P.linear.y()) < 1e-12);
    // angular: the inside blob's (|x|^2 + sigma^2) / 2, the partial one's by its moments
    CHECK(
        P.angular ==
        Approx(0.5 * 0.3 * (0.04 + 0.0004) - 0.05 * (m.m0 * x.squaredNorm() + 2.0 * x.dot(m.m1) + m.m2)).epsilon(1e-9));
}
