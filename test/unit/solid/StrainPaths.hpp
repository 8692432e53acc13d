#pragma once
// Strain-path drivers for constitutive tests and the analytic multi-linear curves they are compared with.
#include <algorithm>
#include <cmath>
#include <vector>

#include "solid/constitutive/ConstitutiveModel.hpp"
#include "solid/constitutive/HardeningCurve.hpp"

namespace op::test {

// Table 2 of the seed (Al-alloy): stress [Pa] -> hardening rate [Pa]; Table 1 elastic constants.
inline HardeningCurve table2() {
    return HardeningCurve({{49e6, 50.0e9}, {70e6, 20.0e9}, {90e6, 5.0e9}, {110e6, 0.68e9}});
}
inline ElasticConstants aluminium() {
    return ElasticConstants::fromYoungAndShear(68.0e9, 26.2e9);
}

// Plastic strain on the monotonic curve at equivalent stress q, straight from the table (independent of the class).
inline double plasticStrainAt(const std::vector<HardeningCurve::Row>& rows, double q) {
    double ep = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const double top = k + 1 < rows.size() ? rows[k + 1].stress : q;
        if (q <= rows[k].stress) break;
        ep += (std::min(q, top) - rows[k].stress) / rows[k].rate;
    }
    return ep;
}

// Inverts a monotonic strain(stress) by bisection.
template <class StrainOf>
double invert(StrainOf strainOf, double strain, double hi) {
    double lo = 0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (strainOf(mid) < strain ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Uniaxial stress: eps = sigma / E + epsbar_p(sigma). With unloading from the largest strain reached, the stress is
// the lower of the elastic line through that point and the monotonic curve (reloading re-yields on the curve).
inline double uniaxialStressAnalytic(const std::vector<HardeningCurve::Row>& rows, double E, double strain,
                                     double maxStrain) {
    auto curve = [&](double eps) {
        return invert([&](double s) { return s / E + plasticStrainAt(rows, s); }, eps, 1e10);
    };
    return std::min(curve(strain), curve(maxStrain) + E * (strain - maxStrain));
}

// Uniaxial strain (plane strain, eps_yy = eps_zz = 0): q = sigma_xx - sigma_yy follows eps = q/2G + 3/2 epsbar_p(q),
// the mean stress K eps, so sigma_xx = K eps + 2/3 q.
inline double uniaxialStrainAnalytic(const std::vector<HardeningCurve::Row>& rows, const ElasticConstants& c,
                                     double strain, double maxStrain) {
    auto curve = [&](double eps) {
        return invert([&](double q) { return q / (2 * c.G) + 1.5 * plasticStrainAt(rows, q); }, eps, 1e10);
    };
    const double q = std::min(curve(strain), curve(maxStrain) + 2 * c.G * (strain - maxStrain));
    return c.K * strain + 2.0 / 3.0 * q;
}

struct PathPoint {
    double strain, stress, plasticFraction, plasticStrain;
    double lateral;  // the lateral strain (eps_yy = eps_zz) of uniaxial stress; 0 in uniaxial strain
};

// Load to a, unload to b, reload to c (axial strain), in steps of size `step`.
inline std::vector<double> loadUnloadReload(double a, double b, double c, double step) {
    std::vector<double> eps{0};
    auto leg = [&](double to) {
        const double from = eps.back();
        const int n = static_cast<int>(std::ceil(std::abs(to - from) / step));
        for (int i = 1; i <= n; ++i) eps.push_back(from + (to - from) * i / n);
    };
    leg(a);
    leg(b);
    leg(c);
    return eps;
}

// Uniaxial stress along x: the lateral strains (equal by symmetry) are found by a secant iteration per step so that
// sigma_yy = sigma_zz = 0. dt is the time per step (only a rate-dependent model uses it).
inline std::vector<PathPoint> driveUniaxialStress(const ConstitutiveModel& model, const std::vector<double>& axial,
                                                  double dt = 1.0) {
    MaterialState state;
    std::vector<PathPoint> out{{0, 0, 0, 0, 0}};
    double lateral = 0;
    const double scale = model.elastic().E;
    for (std::size_t n = 1; n < axial.size(); ++n) {
        const double dAxial = axial[n] - axial[n - 1];
        auto trialState = [&](double dLat) {
            MaterialState s = state;
            Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
            de(0, 0) = dAxial;
            de(1, 1) = de(2, 2) = dLat;
            model.update(de, dt, s);
            return s;
        };
        double x0 = -model.elastic().nu * dAxial, x1 = -0.5 * dAxial;
        double f0 = trialState(x0).stress(1, 1), f1 = trialState(x1).stress(1, 1);
        for (int it = 0; it < 50 && std::abs(f1) > 1e-9 * scale * std::abs(dAxial) && f1 != f0; ++it) {
            const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
            x0 = x1;
            f0 = f1;
            x1 = x2;
            f1 = trialState(x1).stress(1, 1);
        }
        state = trialState(x1);
        lateral += x1;
        out.push_back({axial[n], state.stress(0, 0), state.plasticFraction, state.plasticStrain, lateral});
    }
    return out;
}

// Uniaxial strain along x in plane strain (eps_zz = 0) with eps_yy = 0 as well.
inline std::vector<PathPoint> driveUniaxialStrain(const ConstitutiveModel& model, const std::vector<double>& axial,
                                                  double dt = 1.0) {
    MaterialState state;
    std::vector<PathPoint> out{{0, 0, 0, 0, 0}};
    for (std::size_t n = 1; n < axial.size(); ++n) {
        Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
        de(0, 0) = axial[n] - axial[n - 1];
        model.update(de, dt, state);
        out.push_back({axial[n], state.stress(0, 0), state.plasticFraction, state.plasticStrain, 0});
    }
    return out;
}

}  // namespace op::test
