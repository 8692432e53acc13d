#pragma once
// Particle shifting of delta+-SPH (Sun, Colagrossi, Marrone, Zhang 2017, CMAME 315:25, eq. 7), with the free-surface
// treatment of Marrone et al. (2010):
//   dr_i = -4 h dt Umax sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j        (CFL Ma (2h)^2 = 4 h dt Umax)
//   lambda_i = smallest eigenvalue of sum_j r_ji (x) grad_i W_ij V_j (fluid and wall neighbours; 1 inside the fluid)
//   lambda_i < 0.4: a free-surface particle, not shifted; 0.4 <= lambda_i <= 0.75: shifted along the surface only,
//   dr - (dr . n) n with n the normalised -L_i sum_j grad_i W_ij V_j; lambda_i > 0.75: shifted fully.
// Shifts are capped at 0.1 dx per step. Applied once per step after the integrator, as in the original method.
#include <algorithm>
#include <cmath>
#include <vector>

#include "fluid/FluidFields.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

// Smallest eigenvalue of a symmetric 2x2 or 3x3 matrix, in closed form (3x3: Smith 1961, trigonometric).
template <int Dim>
double smallestEigenvalue(const Eigen::Matrix<double, Dim, Dim>& m) {
    if constexpr (Dim == 2) {
        const double mean = 0.5 * (m(0, 0) + m(1, 1)), half = 0.5 * (m(0, 0) - m(1, 1));
        return mean - std::sqrt(half * half + m(0, 1) * m(0, 1));
    } else {
        const double p1 = m(0, 1) * m(0, 1) + m(0, 2) * m(0, 2) + m(1, 2) * m(1, 2);
        const double q = m.trace() / 3;
        if (p1 < 1e-30) return std::min({m(0, 0), m(1, 1), m(2, 2)});
        const double p2 = (m(0, 0) - q) * (m(0, 0) - q) + (m(1, 1) - q) * (m(1, 1) - q) + (m(2, 2) - q) * (m(2, 2) - q) + 2 * p1;
        const double p = std::sqrt(p2 / 6);
        const Eigen::Matrix3d b = (m - q * Eigen::Matrix3d::Identity()) / p;
        const double r = std::clamp(0.5 * b.determinant(), -1.0, 1.0);
        const double phi = std::acos(r) / 3;
        return q + 2 * p * std::cos(phi + 2 * M_PI / 3);
    }
}

struct ShiftingSettings {
    bool enabled = false;
    double R = 0.2;
    int n = 4;
    double maxShiftFraction = 0.1;  // of dx, per step
};

// Computes the shifts into dr (fluid range) and returns the largest shift length.
template <int Dim, class Kernel>
double particleShifts(const FluidFields<Dim>& f, const CellList<Dim>& cells, const FluidParameters& par,
                      const ShiftingSettings& s, double dt, double umax, std::array<std::vector<double>, Dim>& dr) {
    const double h = par.h, Wdx = Kernel::W(par.dx, h);
    const double coefficient = -4 * h * dt * std::max(umax, 1e-12);
    const double cap = s.maxShiftFraction * par.dx;
    for (auto& c : dr) c.assign(f.fluidEnd, 0.0);
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.fluidBegin), e = static_cast<std::ptrdiff_t>(f.fluidEnd);
    double largest = 0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (std::ptrdiff_t ii = b; ii < e; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        Eigen::Matrix<double, Dim, Dim> B = Eigen::Matrix<double, Dim, Dim>::Zero();
        Vec<Dim> sumGrad = Vec<Dim>::Zero(), shift = Vec<Dim>::Zero();
        cells.forEachNeighbour(i, [&](std::size_t j, const Vec<Dim>& rij, double r2) {
            const double r = std::sqrt(r2);
            const Vec<Dim> gradW = (Kernel::gradFactor(r, h) * f.Vc[j]) * rij;
            B.noalias() -= rij * gradW.transpose();
            sumGrad += gradW;
            const double q = Kernel::W(r, h) / Wdx;
            double qn = 1;
            for (int k = 0; k < s.n; ++k) qn *= q;
            shift += (1 + s.R * qn) * gradW;
        });
        Vec<Dim> d = coefficient * shift;
        const double lambda = smallestEigenvalue<Dim>(0.5 * (B + B.transpose()));
        if (lambda < 0.4) {
            d.setZero();
        } else if (lambda <= 0.75) {
            Vec<Dim> normal = -sumGrad;
            if (std::abs(B.determinant()) > 1e-6) normal = -(B.inverse() * sumGrad);
            const double nn = normal.norm();
            if (nn > 0) {
                normal /= nn;
                d -= d.dot(normal) * normal;
            }
        }
        const double len = d.norm();
        if (len > cap) d *= cap / len;
        for (int k = 0; k < Dim; ++k) dr[k][i] = d[k];
        largest = std::max(largest, std::min(len, cap));
    }
    return largest;
}

}  // namespace op
