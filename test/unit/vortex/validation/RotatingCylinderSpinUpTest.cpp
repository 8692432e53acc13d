// A circular cylinder set turning in still water (roll with shedding): the only vorticity is the wall layer the
// turning wall diffuses out, the flow stays axisymmetric, so the torque is that of the radial diffusion problem
//   du/dt = nu (u'' + u'/r - u/r^2),  u(R, t) = Omega(t) R,  u(inf) = 0,   M = 2 pi R^2 rho nu (u' - u/r) at R,
// solved here by Crank-Nicolson on a fine grid as the reference. What it tests: a turning body that sheds needs the
// circulation about it carried by the potential (CirculationSheet.hpp; without it Kelvin's correction cancels
// every release and nothing is shed), and Kelvin's theorem taken for the vorticity in the water: counting the
// blobs' tails behind the wall, which all have the layer's sign here, takes their circulation from each release.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/panels/Circle.hpp"
#include "vortex/summation/FastMultipole.hpp"

using namespace op::vortex;
constexpr double pi = std::numbers::pi;

namespace {

// u_theta(r, t) on r = R .. R + L, Crank-Nicolson with the Thomas algorithm
class RadialSpinUp {
public:
    RadialSpinUp(double R, double nu, double L, int cells) : R_(R), nu_(nu), dr_(L / cells), u_(cells + 1, 0.0) {}

    void step(double dt, double wallVelocity) {
        const int n = static_cast<int>(u_.size()) - 1;
        std::vector<double> a(n), b(n), c(n), d(n), x(n + 1, 0.0);
        for (int i = 1; i < n; ++i) {
            const double r = R_ + i * dr_, lo = nu_ * (1 / (dr_ * dr_) - 1 / (2 * r * dr_)),
                         hi = nu_ * (1 / (dr_ * dr_) + 1 / (2 * r * dr_)), mid = -nu_ * (2 / (dr_ * dr_) + 1 / (r * r));
            a[i] = -0.5 * dt * lo;
            b[i] = 1 - 0.5 * dt * mid;
            c[i] = -0.5 * dt * hi;
            d[i] = u_[i] + 0.5 * dt * (lo * u_[i - 1] + mid * u_[i] + hi * u_[i + 1]);
        }
        d[1] -= a[1] * wallVelocity;
        for (int i = 2; i < n; ++i) {
            const double m = a[i] / b[i - 1];
            b[i] -= m * c[i - 1];
            d[i] -= m * d[i - 1];
        }
        x[0] = wallVelocity;
        x[n - 1] = d[n - 1] / b[n - 1];
        for (int i = n - 2; i >= 1; --i) x[i] = (d[i] - c[i] * x[i + 1]) / b[i];
        u_ = x;
    }
    double moment(double rho) const {
        const double slope = (-3 * u_[0] + 4 * u_[1] - u_[2]) / (2 * dr_);
        return 2 * pi * R_ * R_ * rho * nu_ * (slope - u_[0] / R_);
    }

private:
    double R_, nu_, dr_;
    std::vector<double> u_;
};

struct SpinUpError {
    double rms, peak, largestForce;
};

// The vortex method's moment against the reference over the run's last period (rms of the difference over rms of
// the reference), and the reference's peak.
SpinUpError spinUp(bool excludeInteriorVorticity) {
    const double R = 0.5, T = 2.0, nu = 4e-3, dt = T / 50;
    VortexFlowParameters p;
    p.nu = nu;
    p.core = 0.04;
    p.releaseHeight = 0.02;
    p.excludeInteriorVorticity = excludeInteriorVorticity;
    auto motion = selectBodyMotion(
        op::Dictionary::fromString("type roll; submergence 1; amplitude 20; period 2; rampPeriods 1;"));
    const BodyMotion& m = *motion;
    VortexFlow flow(Circle(R, 64).contour(), std::move(motion), std::make_unique<FastMultipole>(0.7, 12, 32),
                    selectVorticityCreation(op::Dictionary::fromString("type faceSheet;")),
                    std::make_unique<CoreSpreading>(), p);
    RadialSpinUp reference(R, nu, 30 * std::sqrt(nu * 1.5 * T), 6000);
    const int sub = 40;  // reference steps per vortex step
    double t = 0.0, previousMidpoint = 0.0, difference2 = 0.0, reference2 = 0.0, peak = 0.0, largestForce = 0.0;
    for (int s = 0; s < 75; ++s) {
        flow.step(dt);
        double midpoint = 0.0;
        for (int k = 0; k < sub; ++k) {
            t += dt / sub;
            reference.step(dt / sub, m.angularVelocity(t) * R);
            if (k == sub / 2 - 1) midpoint = reference.moment(p.rho);
        }
        // the moment from the impulses at the last two step starts belongs to the previous step's midpoint
        if (s >= 1) {
            REQUIRE(flow.forceTime() == Approx(t - 1.5 * dt));
            largestForce = std::max(largestForce, flow.force().norm());
            if (flow.forceTime() > 0.5 * T) {
                difference2 += std::pow(flow.moment() - previousMidpoint, 2);
                reference2 += previousMidpoint * previousMidpoint;
                peak = std::max(peak, std::abs(previousMidpoint));
            }
        }
        previousMidpoint = midpoint;
    }
    return {std::sqrt(difference2 / reference2), peak, largestForce};
}

}  // namespace

TEST_CASE(
    "spin-up of a cylinder set turning (roll with shedding): no force, and the torque nearer radial "
    "diffusion with Kelvin for the water's vorticity",
    "[vortex][validation][roll]") {
    const SpinUpError water = spinUp(true), all = spinUp(false);
    std::printf(
        "cylinder spin-up (R = 0.5 m, nu = 4e-3, Stokes layer 0.05 m, core 0.04 m): torque rms error %.3f "
        "(Kelvin for the water's vorticity), %.3f (the blobs' tails behind the wall counted); peak %.1f N m/m\n",
        water.rms, all.rms, water.peak);
    CHECK(water.peak > 50.0);  // the reference turns: 2 pi R^2 mu Omega R / delta ~ 70 N m/m
    // a turning circle feels no force (symmetry), wherever it is: the impulse's integrals count no net vorticity
    CHECK(water.largestForce < 1e-6 * water.peak);
    CHECK(water.rms < 0.75 * all.rms);
    // Not converged, and not asserted: the torque leads the reference by about 0.1 s (18 degrees; the reference
    // agrees with the periodic Bessel solution 2 pi R^2 tau, tau = -mu Omega R (k K0(kR)/K1(kR) + 2/R),
    // k^2 = i omega/nu, to 1 % after the ramp). Measured 0.38 here, 0.23 with half the core and step, 0.27 with
    // twice the step; releasing the sheet nearer the wall lowers it (0.30 at a quarter core), farther raises it.
}
