// The treecode against direct summation: the error at every target stays under the bound
// 2 theta^(order+1) (1/2pi) sum |Gamma_k| / |x - x_k|, and falls geometrically with the expansion order.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "SummationTestBlobs.hpp"
#include "core/Error.hpp"
#include "vortex/summation/DirectSummation.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
using op::Vec2;

TEST_CASE("treecode: error within the truncation bound and falling with the order", "[vortex][summation]") {
    const VortexBlobs blobs = summationTest::clusteredBlobs(1500, 7, 0.01);
    std::vector<Vec2> targets = blobs.position;
    targets.push_back(Vec2(5.0, 5.0));  // a far target and one on top of a blob's centre are both covered
    std::vector<Vec2> exact, approx;
    DirectSummation().velocities(blobs, targets, exact);
    const std::vector<double> scale = summationTest::boundScale(blobs, targets);  // the per-target bound's scale
    double maxExact = 0.0;
    for (const Vec2& u : exact) maxExact = std::max(maxExact, u.norm());
    for (double theta : {0.3, 0.6}) {
        double previous = 1e300;
        for (int order : {2, 6, 10, 14}) {
            Treecode(theta, order, 16).velocities(blobs, targets, approx);
            const double bound = 2.0 * std::pow(theta, order + 1);
            double worstRatio = 0.0, maxError = 0.0;
            for (std::size_t i = 0; i < targets.size(); ++i) {
                const double err = (approx[i] - exact[i]).norm();
                maxError = std::max(maxError, err);
                // round-off floor of the direct sum ~ 1e-15 of the scale
                worstRatio = std::max(worstRatio, err / (bound * scale[i] + 1e-14 * scale[i]));
            }
            std::printf("treecode theta %.1f order %2d: max error / max |u| = %.2e (bound 2 theta^(p+1) = %.1e)\n",
                        theta, order, maxError / maxExact, bound);
            CAPTURE(theta, order, maxError, worstRatio);
            CHECK(worstRatio <= 1.0);
            CHECK(maxError < previous);
            previous = maxError;
        }
    }
}

TEST_CASE("summation is selected by name with checked parameters", "[vortex][summation]") {
    auto good = op::Dictionary::fromString("type treecode; theta 0.4; order 8;");
    auto summation = selectVelocitySummation(good);
    const auto* tree = dynamic_cast<const Treecode*>(summation.get());
    REQUIRE(tree);
    CHECK(tree->theta() == 0.4);
    CHECK(tree->order() == 8);
    auto badTheta = op::Dictionary::fromString("type treecode;\ntheta 1.5;", "system/vortexDict");
    CHECK_THROWS_WITH(selectVelocitySummation(badTheta),
                      Catch::Contains("system/vortexDict:2") && Catch::Contains("theta"));
    auto unknown = op::Dictionary::fromString("type fmm;", "system/vortexDict");
    CHECK_THROWS_WITH(selectVelocitySummation(unknown),
                      Catch::Contains("direct") && Catch::Contains("fastMultipole") && Catch::Contains("treecode"));
}
