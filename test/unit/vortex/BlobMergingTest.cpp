// Blob merging keeps the circulation, the linear impulse and the second moment of the vorticity exactly, merges
// only blobs of one sign that are close and away from the body, and leaves the far velocity nearly unchanged.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/Error.hpp"
#include "vortex/diffusion/BlobMerging.hpp"
#include "vortex/summation/DirectSummation.hpp"

using namespace op::vortex;
using op::Vec2;

namespace {

struct Moments {
    double circulation = 0.0, second = 0.0;
    Vec2 impulse = Vec2::Zero();
};

Moments moments(const VortexBlobs& b) {
    Moments m;
    for (std::size_t k = 0; k < b.size(); ++k) {
        m.circulation += b.circulation[k];
        m.impulse += b.circulation[k] * b.position[k];
        m.second += b.circulation[k] * (b.position[k].squaredNorm() + b.core[k] * b.core[k]);
    }
    return m;
}

}  // namespace

TEST_CASE("merging: two blobs of one sign become one with the same moments", "[vortex][merging]") {
    VortexBlobs b;
    b.add(Vec2(3.0, 0.0), 1.0, 0.1);
    b.add(Vec2(3.03, 0.01), 0.5, 0.08);
    const Moments before = moments(b);
    const BlobMerging merging(0.5, 1.0);
    CHECK(merging.merge(b, Vec2::Zero()) == 1);
    REQUIRE(b.size() == 1);
    const Moments after = moments(b);
    CHECK(after.circulation == Approx(before.circulation).epsilon(1e-15));
    CHECK((after.impulse - before.impulse).norm() < 1e-15 * before.impulse.norm());
    CHECK(after.second == Approx(before.second).epsilon(1e-14));
    CHECK(b.position[0].x() == Approx((3.0 + 0.5 * 3.03) / 1.5));
    CHECK(b.core[0] > 0.08);
}

TEST_CASE("merging: not across signs, not near the body, not beyond the separation", "[vortex][merging]") {
    const BlobMerging merging(0.5, 1.0);
    VortexBlobs opposite;
    opposite.add(Vec2(3.0, 0.0), 1.0, 0.1);
    opposite.add(Vec2(3.01, 0.0), -1.0, 0.1);
    CHECK(merging.merge(opposite, Vec2::Zero()) == 0);
    VortexBlobs nearBody;
    nearBody.add(Vec2(0.9, 0.0), 1.0, 0.1);
    nearBody.add(Vec2(0.91, 0.0), 1.0, 0.1);
    CHECK(merging.merge(nearBody, Vec2::Zero()) == 0);
    CHECK(merging.merge(nearBody, Vec2(-0.5, 0.0)) == 1);  // the body has moved away
    VortexBlobs apart;
    apart.add(Vec2(3.0, 0.0), 1.0, 0.1);
    apart.add(Vec2(3.051, 0.0), 1.0, 0.1);  // 0.51 cores
    CHECK(merging.merge(apart, Vec2::Zero()) == 0);
    CHECK(apart.size() == 2);
}

TEST_CASE("merging a wake: moments kept, elements halved, far velocity nearly unchanged", "[vortex][merging]") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    VortexBlobs wake;
    // two counter-rotating clouds of overlapping blobs (a shed vortex pair) 2 to 3 m from the body
    for (int k = 0; k < 4000; ++k) {
        const double sign = k % 2 ? 1.0 : -1.0;
        wake.add(Vec2(2.5 + 0.3 * u(rng), sign * 0.5 + 0.3 * u(rng)), sign * (1.0 + 0.5 * u(rng)) / 4000.0, 0.02);
    }
    const Moments before = moments(wake);
    const std::vector<Vec2> probes{Vec2(0.0, 0.0), Vec2(6.0, 1.0), Vec2(2.5, 3.0)};
    std::vector<Vec2> u0, u1;
    DirectSummation().velocities(wake, probes, u0);
    const std::size_t n0 = wake.size();
    std::size_t merged = 0;
    const BlobMerging merging(0.5, 1.5);
    for (int pass = 0; pass < 3; ++pass) merged += merging.merge(wake, Vec2::Zero());
    const Moments after = moments(wake);
    CHECK(wake.size() == n0 - merged);
    CHECK(wake.size() < 0.8 * n0);
    CHECK(std::abs(after.circulation - before.circulation) < 1e-15);
    CHECK((after.impulse - before.impulse).norm() < 1e-14);
    CHECK(std::abs(after.second - before.second) < 1e-14);
    DirectSummation().velocities(wake, probes, u1);
    // the monopole and dipole terms are unchanged, so the change is of the relative order (merge distance /
    // probe distance)^2, the merge distance at most half the largest core and the probes 2 m or more away
    const double largestCore = *std::max_element(wake.core.begin(), wake.core.end());
    const double bound = std::pow(0.5 * largestCore / 2.0, 2);
    for (std::size_t i = 0; i < probes.size(); ++i) {
        CAPTURE(i, u0[i].norm(), (u1[i] - u0[i]).norm(), bound);
        CHECK((u1[i] - u0[i]).norm() < bound * u0[i].norm());
    }
}

TEST_CASE("merging: dictionary checked", "[vortex][merging]") {
    auto good = op::Dictionary::fromString("separation 0.3; bodyDistance 2;");
    const BlobMerging merging(good);
    CHECK(merging.separation() == 0.3);
    CHECK(merging.bodyDistance() == 2.0);
    auto missing = op::Dictionary::fromString("separation 0.3;", "system/vortexSchemes");
    CHECK_THROWS_WITH(BlobMerging(missing), Catch::Contains("bodyDistance"));
    auto bad = op::Dictionary::fromString("separation 3;\nbodyDistance 1;", "system/vortexSchemes");
    CHECK_THROWS_WITH(BlobMerging(bad), Catch::Contains("system/vortexSchemes:1") && Catch::Contains("separation"));
}
