// Particle strength exchange with remeshing, refined: the Lamb-Oseen vortex over three levels, and two co-rotating
// vortices with large cores, where core spreading without splitting converges to the wrong flow.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "../LambOseenByExchange.hpp"
#include "vortex/diffusion/CoreSpreading.hpp"

using namespace op::vortex;
using namespace op::vortex::lambOseen;
using op::Vec2;

namespace {

// Two Lamb-Oseen vortices of circulation 1 at (+-b/2, 0), of core radius^2 a0, carried by lattice blobs of core
// sigma (their particle vorticity of core radius^2 a0 - sigma^2, so that the blobs' smoothing gives a0).
VortexBlobs vortexPair(double b, double a0, double h, double sigma, double extent) {
    const double s2 = a0 - sigma * sigma;
    const int n = static_cast<int>(std::ceil(extent / h));
    VortexBlobs blobs;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            const Vec2 x(i * h, j * h);
            const double w = std::exp(-(x - Vec2(0.5 * b, 0)).squaredNorm() / s2) +
                             std::exp(-(x - Vec2(-0.5 * b, 0)).squaredNorm() / s2);
            if (w > 1e-10) blobs.add(x, w / (pi * s2) * h * h, sigma);  // below, zero to the results' digits
        }
    return blobs;
}

std::vector<Vec2> pairProbes() {
    std::vector<Vec2> p;
    for (int i = -10; i <= 10; ++i)
        for (int j = -10; j <= 10; ++j) p.push_back(0.05 * Vec2(i, j));
    return p;
}

std::vector<Vec2> velocitiesAtProbes(const VortexBlobs& blobs) {
    std::vector<Vec2> u;
    Treecode(0.4, 14).velocities(blobs, pairProbes(), u);
    return u;
}

// Largest difference of two velocity fields at the probes, relative to the largest speed of the second.
double difference(const std::vector<Vec2>& u, const std::vector<Vec2>& reference) {
    double d = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k) {
        d = std::max(d, (u[k] - reference[k]).norm());
        peak = std::max(peak, reference[k].norm());
    }
    return d / peak;
}

}  // namespace

TEST_CASE("PSE: the Lamb-Oseen error falls as eps^2 over three levels", "[vortex][diffusion][pse]") {
    // The step halves with eps, so that Heun's time error falls as eps^2 too and the rate is the exchange's own.
    // The swirl error against its predicted 13.5 eps^2 (predictedSwirlError), the vorticity's against 23.5 eps^2
    // (predictedVorticityError): within 15 % at eps = 0.04 (the unit test's argument: remeshing 12 %, the next term
    // of the symbol 4 %); at 0.01 within 5 %: the remeshing's share goes as h^2 times the number of remeshes,
    // 12 % x 4 / 16 = 3 %, the time error stays 1.3 % of the exchange's (from 20 to 40 steps at eps = 0.02 the
    // error moved by 2e-4), the symbol's next term is 0.25 %.
    const LambOseenRun runs[3] = {lambOseenByExchange(0.04, 20), lambOseenByExchange(0.02, 40),
                                  lambOseenByExchange(0.01, 80)};
    const double rate01 = std::log2(runs[0].error / runs[1].error), rate12 = std::log2(runs[1].error / runs[2].error);
    for (const LambOseenRun& r : runs) {
        CAPTURE(r.blobs, r.error, r.predicted, r.error / r.predicted, r.seconds);
        CAPTURE(r.vorticityError, r.vorticityPredicted, r.vorticityError / r.vorticityPredicted);
        CHECK(r.error == Approx(r.predicted).epsilon(0.15));
        CHECK(r.vorticityError == Approx(r.vorticityPredicted).epsilon(0.15));
        CHECK(r.circulation == Approx(1.0).epsilon(1e-14));
    }
    CAPTURE(rate01, rate12);
    CHECK(runs[2].error == Approx(runs[2].predicted).epsilon(0.05));
    CHECK(runs[2].vorticityError == Approx(runs[2].vorticityPredicted).epsilon(0.05));
    CHECK(rate01 == Approx(2.0).margin(std::log2(1.15 / 0.85)));
    CHECK(rate12 == Approx(2.0).margin(std::log2(1.15 / 0.95)));
}

TEST_CASE("two co-rotating vortices with large cores: PSE converges, core spreading settles on another flow",
          "[vortex][diffusion][pse]") {
    // Two vortices of circulation 1, 0.3 apart, of core radius 0.1 (a0 = 0.01), nu 0.01, over 0.5 s (a third of
    // a turn): their cores grow to 0.17 and the pair deforms. Core spreading convects each blob with the velocity
    // at its centre while its core grows to sqrt(sigma0^2 + 4 nu T) >= 0.14 whatever sigma0, an error of order
    // sigma^2 / b^2 ~ 0.2 in the convection that refining the initial lattice cannot remove (Greengard 1985). PSE
    // keeps eps fixed: refined by 2 (eps 0.04 -> 0.02, steps 20 -> 40) its velocity changes by d, and with its
    // rate of 2 (the Lamb-Oseen case) its error at eps = 0.02 is d / 3. Core spreading on the same lattices must
    // be more than 10 such errors from PSE's flow, and move under the same refinement by under a quarter of that
    // distance: it converges, if at all, to a flow far from PSE's. (Measured: d = 0.024, core spreading 0.15 and
    // 0.13 from PSE, moved by 0.021; a few seconds of run time.)
    const double b = 0.3, nu = 0.01, a0 = 0.01, T = 0.5, extent = 1.0;
    std::vector<Vec2> exchangeVelocity[2], spreadingVelocity[2];
    const double eps[2] = {0.04, 0.02};
    const int steps[2] = {20, 40};
    for (int l = 0; l < 2; ++l) {
        const double h = eps[l] / 1.2;
        ExchangeSettings s;
        s.spacing = h;
        ParticleStrengthExchange exchange(s);
        VortexBlobs blobs = vortexPair(b, a0, h, eps[l], extent);
        const double circulation = blobs.totalCirculation();
        advance(blobs, exchange, nu, T / steps[l], steps[l]);
        CHECK(blobs.totalCirculation() == Approx(circulation).epsilon(1e-14));
        exchangeVelocity[l] = velocitiesAtProbes(blobs);
        CoreSpreading spreading;
        VortexBlobs spread = vortexPair(b, a0, h, eps[l], extent);
        advance(spread, spreading, nu, T / steps[l], steps[l]);
        spreadingVelocity[l] = velocitiesAtProbes(spread);
    }
    const double refinement = difference(exchangeVelocity[0], exchangeVelocity[1]);
    const double exchangeError = refinement / 3.0;
    const double spreadingCoarse = difference(spreadingVelocity[0], exchangeVelocity[1]);
    const double spreadingFine = difference(spreadingVelocity[1], exchangeVelocity[1]);
    const double spreadingMoved = difference(spreadingVelocity[0], spreadingVelocity[1]);
    CAPTURE(refinement, exchangeError, spreadingCoarse, spreadingFine, spreadingMoved);
    CHECK(refinement < 0.05);
    CHECK(spreadingCoarse > 10 * exchangeError);
    CHECK(spreadingFine > 10 * exchangeError);
    CHECK(spreadingMoved < 0.25 * spreadingFine);
}
