// Particle strength exchange with M4' remeshing: the kernel's normalisation (the Laplacian of a quadratic field),
// the conservation laws of the exchange and the remeshing, the dictionary's errors, and a Lamb-Oseen vortex whose
// error falls as eps^2 when the lattice and the cores are refined together, beside core spreading on the same case.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "LambOseenByExchange.hpp"
#include "core/Error.hpp"
#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/diffusion/ParticleStrengthExchange.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
using namespace op::vortex::lambOseen;
using op::Vec2;

namespace {

struct Moments {
    double circulation = 0.0, second = 0.0, magnitude = 0.0;  // magnitude: sum |Gamma|, for round-off bounds
    Vec2 impulse = Vec2::Zero();
};

Moments moments(const VortexBlobs& b) {
    Moments m;
    for (std::size_t k = 0; k < b.size(); ++k) {
        m.circulation += b.circulation[k];
        m.magnitude += std::abs(b.circulation[k]);
        m.impulse += b.circulation[k] * b.position[k];
        m.second += b.circulation[k] * b.position[k].squaredNorm();
    }
    return m;
}

// Blobs of mixed sign and unequal cores scattered over a square of side 1 around (0.3, -0.2).
VortexBlobs scattered(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-0.2, 0.8), z(-0.7, 0.3), g(-1.0, 1.0), s(0.03, 0.05);
    VortexBlobs b;
    for (int k = 0; k < n; ++k) b.add(Vec2(x(rng), z(rng)), g(rng), s(rng));
    return b;
}

// dGamma/dt / nu at the centre of a lattice of spacing h and core eps carrying omega = x^2 + 2 z^2.
double quadraticRate(double h, double eps) {
    const int n = static_cast<int>(std::ceil(8.0 * eps / h));
    VortexBlobs b;
    const Vec2 centre(0.013, -0.007);  // off the origin, so the field's linear part is exercised
    std::size_t middle = 0;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            if (i == 0 && j == 0) middle = b.size();
            const Vec2 x = centre + h * Vec2(i, j);
            b.add(x, (x.x() * x.x() + 2.0 * x.y() * x.y()) * h * h, eps);
        }
    ExchangeSettings s;
    s.spacing = h;
    std::vector<double> rate;
    ParticleStrengthExchange(s).exchangeRates(b, b.circulation, rate);
    return rate[middle] / (h * h);
}

}  // namespace

TEST_CASE("PSE: the kernel gives the Laplacian of a quadratic field", "[vortex][diffusion][pse]") {
    // Lap(x^2 + 2 z^2) = 6. The Gaussian eta's second moment makes the integral exact for a quadratic, so what is
    // left is the lattice quadrature (Poisson summation): the four nearest aliases, eta's transform at 2 pi / h,
    // 4 exp(-pi^2 r^2) with r = eps / h, twice differentiated by the quadratic's z^2, which brings (pi r)^2:
    // |error| / 6 < 16 (pi r)^2 exp(-pi^2 r^2), 1.5e-4 at r = 1.2 (the default) and 5e-15 at r = 2, where the
    // round-off of the ~800 terms, a few times their sum, is what is left.
    const double atTwo = quadraticRate(0.01, 0.02), atDefault = quadraticRate(0.01, 0.012);
    CAPTURE(atTwo - 6.0, atDefault - 6.0);
    CHECK(std::abs(atTwo - 6.0) < 1e-12);
    const double r = 1.2;
    CHECK(std::abs(atDefault - 6.0) < 6.0 * 16 * pi * pi * r * r * std::exp(-pi * pi * r * r));
    CHECK(std::abs(atDefault - 6.0) > 1e-6);  // the aliasing is there: the bound is not vacuous
}

TEST_CASE("PSE keeps the total circulation to round-off", "[vortex][diffusion][pse]") {
    VortexBlobs blobs = scattered(3000, 7);
    const Moments before = moments(blobs);
    ExchangeSettings s;
    s.spacing = 0.02;
    s.remeshInterval = 0;  // the exchange alone
    ParticleStrengthExchange pse(s);
    const double nu = 1e-3, dt = 0.2;  // nu dt / sigma^2 up to 0.22: the circulations change by tens of percent
    for (int k = 0; k < 10; ++k) pse.diffuse(blobs, nu, dt);
    const Moments after = moments(blobs);
    CAPTURE(before.circulation, after.circulation, after.circulation - before.circulation);
    double moved = 0.0;  // how far the exchange went, so that the test could fail
    for (std::size_t k = 0; k < blobs.size(); ++k) moved += std::abs(blobs.circulation[k]);
    CHECK(std::abs(moved - before.magnitude) > 0.05 * before.magnitude);
    // each of the 2 x 10 stages adds each pair's flux to one blob and takes it from another: round-off of order
    // the sum of |Gamma| times the unit round-off per stage, a few hundred blobs deep
    CHECK(std::abs(after.circulation - before.circulation) < 20 * 1e-13 * before.magnitude);
    CHECK(pse.steps() == 10);
}

TEST_CASE("M4' remeshing keeps circulation, impulse and second moment", "[vortex][diffusion][pse]") {
    // the kernel reproduces 1, m and m^2, but not m^3: the test of the moments can fail
    for (double u : {0.0, 0.17, 0.5, 0.83}) {
        double s[4] = {0, 0, 0, 0};
        for (int m = -3; m <= 3; ++m)
            for (int k = 0; k < 4; ++k) s[k] += m4Prime(u - m) * std::pow(m, k);
        CHECK(s[0] == Approx(1.0).epsilon(1e-15));
        CHECK(s[1] == Approx(u).margin(1e-15));
        CHECK(s[2] == Approx(u * u).margin(1e-15));
        if (u != 0.0 && u != 0.5) CHECK(std::abs(s[3] - u * u * u) > 1e-3);
    }
    VortexBlobs blobs = scattered(2000, 11);
    const Moments before = moments(blobs);
    const RemeshReport r = remeshOntoLattice(blobs, 0.02, 0.025, 0.0);
    const Moments after = moments(blobs);
    CHECK(r.before == 2000);
    CHECK(r.after == blobs.size());
    CHECK(r.dropped == 0);
    CHECK(blobs.size() > 2000);
    for (double c : blobs.core) CHECK(c == 0.025);
    // round-off: 16 contributions per blob, each of the sums below to a few units of the last place of its scale
    CHECK(std::abs(after.circulation - before.circulation) < 1e-13 * before.magnitude);
    CHECK((after.impulse - before.impulse).norm() < 1e-13 * before.magnitude);
    CHECK(std::abs(after.second - before.second) < 1e-13 * before.magnitude);

    // dropping the small lattice points keeps the total circulation, and reports what it moved
    VortexBlobs dropped = scattered(2000, 11);
    const RemeshReport d = remeshOntoLattice(dropped, 0.02, 0.025, 1e-2);
    CHECK(d.dropped > 0);
    CHECK(d.after + d.dropped == r.after);
    CHECK(d.discardedMagnitude > 0.0);
    CHECK(std::abs(moments(dropped).circulation - before.circulation) < 1e-13 * before.magnitude);
}

TEST_CASE("PSE: a Lamb-Oseen vortex converges as eps^2 with remeshing", "[vortex][diffusion][pse]") {
    // The error is the exchange's leading term (predictedSwirlError, 13.5 eps^2) within 15 %: the next terms of the
    // symbol, k^2 eps^2 / 12 ~ 6 eps^2 / (12 a), are 4 % of it at eps = 0.04; M4' remeshing, exact to the second
    // moment, damps each mode by about 0.3 k^4 h^4 / 24 per remesh, 12 % of the exchange's error at eps = 0.04 and
    // 3 % at 0.02 (of the other sign); Heun's time error is 5 % of it at eps = 0.02 (halving the step moves the
    // error by 2e-4); the lattice quadrature's is 4e-5 (the quadratic field above). Refining h and eps together by
    // 2 then quarters the error: a rate of 2 within log2(1.15 / 0.85), what the two 15 % bounds leave.
    const LambOseenRun coarse = lambOseenByExchange(0.04), fine = lambOseenByExchange(0.02);
    const double rate = std::log2(coarse.error / fine.error);
    CAPTURE(coarse.error, coarse.predicted, coarse.seconds, coarse.blobs, fine.error, fine.predicted, fine.seconds,
            fine.blobs, rate);
    CHECK(coarse.error == Approx(coarse.predicted).epsilon(0.15));
    CHECK(fine.error == Approx(fine.predicted).epsilon(0.15));
    // the vorticity profile too, against its own leading error (predictedVorticityError, 23.5 eps^2 at the centre)
    CAPTURE(coarse.vorticityError, coarse.vorticityPredicted, fine.vorticityError, fine.vorticityPredicted);
    CHECK(coarse.vorticityError == Approx(coarse.vorticityPredicted).epsilon(0.15));
    CHECK(fine.vorticityError == Approx(fine.vorticityPredicted).epsilon(0.15));
    CHECK(rate == Approx(2.0).margin(std::log2(1.15 / 0.85)));
    CHECK(coarse.circulation == Approx(1.0).epsilon(1e-14));
    CHECK(fine.circulation == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("PSE beside core spreading on the Lamb-Oseen vortex", "[vortex][diffusion][pse]") {
    // Core spreading diffuses an isolated Gaussian exactly, so on this case it only carries the time error of the
    // convection; the exchange converges to the same answer at its own eps^2 rate. Each is held to the exact vortex
    // within its own bound (core spreading's 2e-3 from LambOseenTest, the exchange's predicted error plus 15 %), so
    // the two agree within the sum; on this case core spreading is the closer, as it must be.
    const double gamma = 1.0, nu = 0.01, t0 = 0.25, t1 = 0.5, eps = 0.04;
    VortexBlobs blobs = lambOseenBlobs(gamma, nu, t0, t1, eps / 1.2, eps);
    CoreSpreading spreading;
    const Treecode tree(0.4, 12);
    const int steps = 20;
    const double dt = (t1 - t0) / steps;
    std::vector<Vec2> u;
    for (int s = 0; s < steps; ++s) {  // midpoint, the cores spread to the midpoint first (LambOseenTest)
        tree.velocities(blobs, blobs.position, u);
        VortexBlobs mid = blobs;
        for (std::size_t k = 0; k < blobs.size(); ++k) mid.position[k] += 0.5 * dt * u[k];
        spreading.diffuse(mid, nu, 0.5 * dt);
        tree.velocities(mid, mid.position, u);
        for (std::size_t k = 0; k < blobs.size(); ++k) blobs.position[k] += dt * u[k];
        spreading.diffuse(blobs, nu, dt);
    }
    const double spreadingError = maxSwirlError(blobs, gamma, nu, t1);
    const LambOseenRun exchange = lambOseenByExchange(eps);
    CAPTURE(spreadingError, exchange.error, exchange.predicted);
    CHECK(spreadingError < 2e-3);
    CHECK(spreadingError < exchange.error);
    CHECK(exchange.error < 1.15 * exchange.predicted);
}

TEST_CASE("PSE: dictionary errors name the key", "[vortex][diffusion][pse]") {
    auto select = [](const std::string& text) {
        const auto dict = op::Dictionary::fromString(text);
        auto model = selectDiffusion(dict);
        dict.checkUnused();
        return model;
    };
    const auto good = select("type particleStrengthExchange; remeshSpacing 0.02;");
    const auto* pse = dynamic_cast<const ParticleStrengthExchange*>(good.get());
    REQUIRE(pse);
    CHECK(pse->settings().spacing == 0.02);
    CHECK(pse->settings().remeshInterval == 5);
    CHECK(pse->settings().coreRatio == 1.2);
    CHECK(pse->settings().dropThreshold == 1e-6);
    const auto set = select(
        "type particleStrengthExchange; remeshSpacing 0.01; remeshInterval 3; coreRatio 1.5; dropThreshold 1e-8;");
    const auto& s = dynamic_cast<const ParticleStrengthExchange&>(*set).settings();
    CHECK((s.spacing == 0.01 && s.remeshInterval == 3 && s.coreRatio == 1.5 && s.dropThreshold == 1e-8));

    using Catch::Contains;
    CHECK_THROWS_WITH(select("type particleStrengthExchange;"), Contains("remeshSpacing") && Contains("missing"));
    CHECK_THROWS_WITH(select("type particleStrengthExchange; remeshSpacing -0.02;"),
                      Contains("remeshSpacing") && Contains("> 0"));
    CHECK_THROWS_WITH(select("type particleStrengthExchange; remeshSpacing 0.02; remeshInterval -1;"),
                      Contains("remeshInterval"));
    CHECK_THROWS_WITH(select("type particleStrengthExchange; remeshSpacing 0.02; remeshInterval 2.5;"),
                      Contains("remeshInterval"));
    CHECK_THROWS_WITH(select("type particleStrengthExchange; remeshSpacing 0.02; coreRatio 0.3;"),
                      Contains("coreRatio") && Contains("[0.5, 4]"));
    CHECK_THROWS_WITH(select("type particleStrengthExchange; remeshSpacing 0.02; dropThreshold -1e-6;"),
                      Contains("dropThreshold"));
    CHECK_THROWS_WITH(select("type particleStrengthExchange; remeshSpacing 0.02; remeshIntervl 5;"),
                      Contains("remeshIntervl") && Contains("remeshInterval"));
    CHECK_THROWS_WITH(select("type particleStrengthExchang; remeshSpacing 0.02;"),
                      Contains("particleStrengthExchang") && Contains("particleStrengthExchange"));

    // the explicit exchange's stability limit, nu dt / sigma^2 <= 1/2, is reported with its remedy
    ExchangeSettings e;
    e.spacing = 0.01;
    ParticleStrengthExchange exchange(e);
    VortexBlobs b;
    b.add(Vec2(0, 0), 1.0, 0.012);
    b.add(Vec2(0.01, 0), 1.0, 0.012);
    CHECK_NOTHROW(exchange.diffuse(b, 1e-3, 0.07));  // 0.49
    CHECK_THROWS_WITH(exchange.diffuse(b, 1e-3, 0.08), Contains("nu deltaT / sigma^2") && Contains("reduce deltaT"));
}
