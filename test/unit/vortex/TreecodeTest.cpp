// The treecode against direct summation: the error at every target stays under the bound
// 2 theta^(order+1) (1/2pi) sum |Gamma_k| / |x - x_k|, and falls geometrically with the expansion order.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/Error.hpp"
#include "vortex/summation/DirectSummation.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
using op::Vec2;

namespace {

VortexBlobs randomBlobs(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> box(-1.0, 1.0), gamma(-1.0, 1.0);
    std::normal_distribution<double> cluster(0.0, 0.05);
    VortexBlobs blobs;
    for (int k = 0; k < n; ++k) {
        // half uniform, half in a tight cluster (a shed vortex), to exercise deep trees and overlapping cores
        const Vec2 x = k % 2 ? Vec2(box(rng), 0.5 * box(rng)) : Vec2(0.3 + cluster(rng), -0.2 + cluster(rng));
        blobs.add(x, gamma(rng) / n, 0.01);
    }
    return blobs;
}

}  // namespace

TEST_CASE("treecode: error within the truncation bound and falling with the order", "[vortex][summation]") {
    const VortexBlobs blobs = randomBlobs(1500, 7);
    std::vector<Vec2> targets = blobs.position;
    targets.push_back(Vec2(5.0, 5.0));  // a far target and one on top of a blob's centre are both covered
    std::vector<Vec2> exact, approx;
    DirectSummation().velocities(blobs, targets, exact);
    // the per-target bound's scale, (1/2pi) sum |Gamma_k| / r_k
    std::vector<double> scale(targets.size(), 0.0);
    for (std::size_t i = 0; i < targets.size(); ++i)
        for (std::size_t k = 0; k < blobs.size(); ++k) {
            const double r = (targets[i] - blobs.position[k]).norm();
            if (r > 0.0) scale[i] += std::abs(blobs.circulation[k]) / (2.0 * std::numbers::pi * r);
        }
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
