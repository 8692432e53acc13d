// The fast multipole method against direct summation. For a target node T and a source node S accepted at
// r_T + r_S < theta R, the multipole tail and the local tail are each at most theta^(p+1) / (1 - theta) of
// sum |Gamma| / (R - r_T - r_S), and the blobs' distance r_k < (1 + theta) R, so with the Gaussian cut-off
// (exp(-c^2) = theta^(p+1)) the error at every target stays under
//   K theta^(p+1) (1/2pi) sum |Gamma_k| / r_k,   K = 2 (1 + theta) / (1 - theta)^2 + 1,
// and falls by theta^4 for four more terms.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "SummationTestBlobs.hpp"
#include "core/Error.hpp"
#include "vortex/summation/DirectSummation.hpp"
#include "vortex/summation/FastMultipole.hpp"

using namespace op::vortex;
using op::Vec2;

namespace {

using summationTest::boundScale;

VortexBlobs clusteredBlobs(int n, unsigned seed) {
    return summationTest::clusteredBlobs(n, seed, 0.0, true);
}

void checkAgainstDirect(const VortexBlobs& blobs, const std::vector<Vec2>& targets, bool targetsAreBlobs) {
    std::vector<Vec2> exact, approx;
    DirectSummation().velocities(blobs, targets, exact);
    const std::vector<double> scale = boundScale(blobs, targets);
    for (double theta : {0.3, 0.5, 0.7}) {
        double previous = 1e300;
        for (int order : {2, 6, 10, 14}) {
            FastMultipole fmm(theta, order, 8);
            fmm.velocities(blobs, targetsAreBlobs ? blobs.position : targets, approx);
            const double K = 2.0 * (1.0 + theta) / ((1.0 - theta) * (1.0 - theta)) + 1.0;
            const double bound = K * std::pow(theta, order + 1);
            double worstRatio = 0.0, maxError = 0.0, maxExact = 0.0;
            for (std::size_t i = 0; i < targets.size(); ++i) {
                const double err = (approx[i] - exact[i]).norm();
                maxError = std::max(maxError, err);
                maxExact = std::max(maxExact, exact[i].norm());
                worstRatio = std::max(worstRatio, err / ((bound + 1e-14) * scale[i]));  // 1e-14: round-off floor
            }
            std::printf("fastMultipole theta %.1f order %2d: max error / max |u| = %.2e, worst error / bound %.3f\n",
                        theta, order, maxError / maxExact, worstRatio);
            CAPTURE(theta, order, maxError, worstRatio);
            CHECK(worstRatio <= 1.0);
            // the geometric rate: four more terms gain at least half of theta^-4
            if (order > 2) CHECK(previous / maxError > 0.5 * std::pow(theta, -4.0));
            previous = maxError;
        }
    }
}

}  // namespace

TEST_CASE("fast multipole: the velocity of blobs at their own centres within the error bound", "[vortex][summation]") {
    const VortexBlobs blobs = clusteredBlobs(3000, 11);
    checkAgainstDirect(blobs, blobs.position, true);
}

TEST_CASE("fast multipole: at targets of their own (a grid, far points, points on blobs)", "[vortex][summation]") {
    const VortexBlobs blobs = clusteredBlobs(2000, 5);
    std::vector<Vec2> targets;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 20; ++j) targets.emplace_back(-1.2 + 0.06 * i, -0.6 + 0.06 * j);
    targets.emplace_back(5.0, 5.0);
    targets.emplace_back(-30.0, 2.0);
    targets.push_back(blobs.position[0]);
    checkAgainstDirect(blobs, targets, false);
}

TEST_CASE("fast multipole: no blobs, one blob, no targets", "[vortex][summation]") {
    std::vector<Vec2> u;
    FastMultipole fmm(0.5, 8);
    VortexBlobs none;
    fmm.velocities(none, std::vector<Vec2>{Vec2(0.1, 0.2)}, u);
    REQUIRE(u.size() == 1);
    CHECK(u[0].norm() == 0.0);
    VortexBlobs one;
    one.add(Vec2(0.0, 0.0), 2.0 * std::numbers::pi, 1e-3);
    fmm.velocities(one, std::vector<Vec2>{Vec2(1.0, 0.0), Vec2(0.0, 0.0)}, u);
    CHECK(u[0].x() == Approx(0.0).margin(1e-15));
    CHECK(u[0].y() == Approx(1.0).epsilon(1e-14));  // Gamma / (2 pi r), counter-clockwise
    CHECK(u[1].norm() == 0.0);                      // a blob induces nothing at its own centre
    fmm.velocities(one, std::vector<Vec2>{}, u);
    CHECK(u.empty());
}

TEST_CASE("fast multipole is selected by name with checked parameters", "[vortex][summation]") {
    auto good = op::Dictionary::fromString("type fastMultipole; theta 0.6; order 10; leafSize 24;");
    auto summation = selectVelocitySummation(good);
    const auto* fmm = dynamic_cast<const FastMultipole*>(summation.get());
    REQUIRE(fmm);
    CHECK(fmm->theta() == 0.6);
    CHECK(fmm->order() == 10);
    auto badOrder = op::Dictionary::fromString("type fastMultipole;\norder 99;", "system/vortexSchemes");
    CHECK_THROWS_WITH(selectVelocitySummation(badOrder),
                      Catch::Contains("system/vortexSchemes:2") && Catch::Contains("order"));
}
