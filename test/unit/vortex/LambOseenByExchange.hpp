#pragma once
// A Lamb-Oseen vortex carried by lattice blobs and diffused by particle strength exchange with remeshing, for the
// unit test and the validation of its convergence: the case, its exact swirl and the exchange's predicted error.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "vortex/blobs/BlobKernel.hpp"
#include "vortex/diffusion/ParticleStrengthExchange.hpp"
#include "vortex/summation/Treecode.hpp"

namespace op::vortex::lambOseen {

inline constexpr double pi = std::numbers::pi;

inline double exactSwirl(double gamma, double nu, double t, double r) {
    return gamma / (2 * pi * r) * (1.0 - std::exp(-r * r / (4 * nu * t)));
}

// Lattice blobs of core sigma carrying the Lamb-Oseen vorticity of time t0 - sigma^2 / (4 nu): convolved with their
// cores they give the vortex at t0. They cover 6 core radii of the vortex at tEnd, so it does not diffuse past them.
inline VortexBlobs lambOseenBlobs(double gamma, double nu, double t0, double tEnd, double h, double sigma) {
    const double s2 = 4 * nu * t0 - sigma * sigma;
    const int n = static_cast<int>(std::ceil(6.0 * std::sqrt(4 * nu * tEnd) / h));
    VortexBlobs blobs;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j) {
            const Vec2 x(i * h, j * h);
            blobs.add(x, gamma / (pi * s2) * std::exp(-x.squaredNorm() / s2) * h * h, sigma);
        }
    return blobs;
}

// Probes out to 0.5 (5 vortex core radii) on a spiral.
inline std::vector<Vec2> swirlProbes() {
    std::vector<Vec2> probes;
    for (double r = 0.02; r < 0.5; r += 0.02) probes.push_back(r * Vec2(std::cos(0.3 + 7 * r), std::sin(0.3 + 7 * r)));
    return probes;
}

// Largest error of the swirl velocity at the probes, relative to its peak.
inline double maxSwirlError(const VortexBlobs& blobs, double gamma, double nu, double t) {
    const std::vector<Vec2> probes = swirlProbes();
    std::vector<Vec2> u;
    Treecode(0.4, 14).velocities(blobs, probes, u);
    double err = 0.0, peak = 0.0;
    for (std::size_t i = 0; i < probes.size(); ++i) {
        const double r = probes[i].norm();
        const Vec2 exact = exactSwirl(gamma, nu, t, r) * Vec2(-probes[i].y(), probes[i].x()) / r;
        err = std::max(err, (u[i] - exact).norm());
        peak = std::max(peak, exact.norm());
    }
    return err / peak;
}

// The exchange's leading error. Its operator's symbol is (4 / eps^2)(exp(-k^2 eps^2 / 4) - 1) = -k^2 + k^4 eps^2 / 8
// + O(k^6 eps^4), so over t1 - t0 every mode gains the factor 1 + nu (t1 - t0) k^4 eps^2 / 8: the vorticity errs by
// (eps^2 / 8) nu (t1 - t0) Lap^2 omega(t1), and the swirl velocity, (1/r) int_0^r (.) r dr, by
// (eps^2 / 8) (t1 - t0) d/dr d/dt omega(r, t1) (nu Lap omega = d omega/dt). With a = 4 nu t1:
//   d/dr d/dt omega = (8 nu Gamma / pi) r / a^3 (2 - r^2 / a) exp(-r^2 / a).
// The blobs' smoothing commutes with all of it. Returned relative to the peak swirl, like maxSwirlError.
inline double predictedSwirlError(double eps, double gamma, double nu, double t0, double t1) {
    const double a = 4 * nu * t1;
    double err = 0.0, peak = 0.0;
    for (const Vec2& x : swirlProbes()) {
        const double r = x.norm();
        const double rate = 8 * nu * gamma / pi * r / (a * a * a) * (2 - r * r / a) * std::exp(-r * r / a);
        err = std::max(err, std::abs(eps * eps / 8 * (t1 - t0) * rate));
        peak = std::max(peak, exactSwirl(gamma, nu, t1, r));
    }
    return err / peak;
}

// Largest error of the blobs' vorticity at the probes, relative to the exact peak Gamma / (pi a).
inline double maxVorticityError(const VortexBlobs& blobs, double gamma, double nu, double t) {
    const double a = 4 * nu * t;
    double err = 0.0;
    for (const Vec2& x : swirlProbes()) {
        double omega = 0.0;
        for (std::size_t k = 0; k < blobs.size(); ++k)
            omega += blobVorticity((x - blobs.position[k]).squaredNorm(), blobs.circulation[k], blobs.core[k]);
        err = std::max(err, std::abs(omega - gamma / (pi * a) * std::exp(-x.squaredNorm() / a)));
    }
    return err / (gamma / (pi * a));
}

// The vorticity's leading error (see predictedSwirlError), (eps^2 / 8) nu (t1 - t0) Lap^2 omega(t1), with
//   Lap^2 exp(-r^2 / a) = (16 / a^2) (xi^2 - 4 xi + 2) exp(-xi),  xi = r^2 / a,
// at the probes, relative to the peak Gamma / (pi a): 4 eps^2 nu (t1 - t0) / a^2 at the centre.
inline double predictedVorticityError(double eps, double nu, double t0, double t1) {
    const double a = 4 * nu * t1;
    double err = 0.0;
    for (const Vec2& x : swirlProbes()) {
        const double xi = x.squaredNorm() / a;
        err = std::max(
            err, std::abs(eps * eps / 8 * nu * (t1 - t0) * 16 / (a * a) * (xi * xi - 4 * xi + 2) * std::exp(-xi)));
    }
    return err;
}

// Midpoint convection by the blobs' own velocity, then diffusion over the step (the vortex is axisymmetric, so the
// two commute and the splitting adds no error).
inline void advance(VortexBlobs& blobs, Diffusion& diffusion, double nu, double dt, int steps) {
    const Treecode tree(0.4, 12);
    std::vector<Vec2> u;
    for (int s = 0; s < steps; ++s) {
        tree.velocities(blobs, blobs.position, u);
        VortexBlobs mid = blobs;
        for (std::size_t k = 0; k < blobs.size(); ++k) mid.position[k] += 0.5 * dt * u[k];
        tree.velocities(mid, mid.position, u);
        for (std::size_t k = 0; k < blobs.size(); ++k) blobs.position[k] += dt * u[k];
        diffusion.diffuse(blobs, nu, dt);
    }
}

struct LambOseenRun {
    double error = 0.0, predicted = 0.0, seconds = 0.0, circulation = 0.0;
    double vorticityError = 0.0, vorticityPredicted = 0.0;
    std::size_t blobs = 0;
};

// The vortex of Gamma 1, nu 0.01 from t 0.25 to 0.5 (core radius sqrt(4 nu t) from 0.1 to 0.14) in 20 steps,
// blobs of core eps on a lattice of spacing eps / 1.2, remeshed every 5 steps.
inline LambOseenRun lambOseenByExchange(double eps, int steps = 20, int interval = 5, bool convect = true) {
    const double gamma = 1.0, nu = 0.01, t0 = 0.25, t1 = 0.5;
    ExchangeSettings s;
    s.spacing = eps / s.coreRatio;
    s.remeshInterval = interval;
    ParticleStrengthExchange pse(s);
    VortexBlobs blobs = lambOseenBlobs(gamma, nu, t0, t1, s.spacing, eps);
    const auto start = std::chrono::steady_clock::now();
    if (convect)
        advance(blobs, pse, nu, (t1 - t0) / steps, steps);
    else
        for (int k = 0; k < steps; ++k) pse.diffuse(blobs, nu, (t1 - t0) / steps);
    LambOseenRun run;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.error = maxSwirlError(blobs, gamma, nu, t1);
    run.predicted = predictedSwirlError(eps, gamma, nu, t0, t1);
    run.vorticityError = maxVorticityError(blobs, gamma, nu, t1);
    run.vorticityPredicted = predictedVorticityError(eps, nu, t0, t1);
    run.circulation = blobs.totalCirculation();
    run.blobs = blobs.size();
    return run;
}

}  // namespace op::vortex::lambOseen
