#pragma once
// What one wall (dummy) particle k does to a fluid particle i, written once for the fluid's rates and for the
// floating bodies' reaction (each body feels minus the sum over its particles of m_i times this):
//   pressure:   - (p_i + p_k) grad_i W_ik V_k / rho_i
//   artificial: alpha h c0 rho0 / rho_i  pi_ik grad_i W_ik,  pi_ik V_k = (u~_k - u_i) . r_ik / (r^2 + eta^2)
//   laminar:    nu (1 + rho_k / rho_i) V_k (r_ik . grad_i W_ik) / (r^2 + eta^2) (u_i - u~_k)       (Morris et al. 1997)
// with u~_k the velocity the wall shows the viscous term (Adami's no-slip mirror); free-slip walls add no viscous
// term. grad_i W_ik = F r_ik, F = Kernel::gradFactor(r, h).
#include "fluid/FluidFields.hpp"

namespace op {

// The per-pair constants of the viscous terms, from the parameters once per pass.
struct ViscousCoefficients {
    ViscosityModel model = ViscosityModel::none;
    double artificial = 0;  // alpha h c0 rho0
    double nu = 0;
    double eta2 = 0;  // (0.1 h)^2
    bool wallViscous = false;  // no-slip walls with a viscous model

    // A model whose coefficient is zero is none: its pair term is not assembled.
    explicit ViscousCoefficients(const FluidParameters& par)
        : artificial(par.viscosity == ViscosityModel::artificial ? par.alpha * par.h * par.c0 * par.rho0 : 0.0),
          nu(par.viscosity == ViscosityModel::laminar ? par.nu : 0.0),
          eta2(0.01 * par.h * par.h) {
        model = artificial > 0 ? ViscosityModel::artificial : nu > 0 ? ViscosityModel::laminar : ViscosityModel::none;
        wallViscous = par.slip == WallSlip::noSlip && model != ViscosityModel::none;
    }
};

// The acceleration of fluid particle i from wall particle k; rik = x_i - x_k, F the kernel's gradient factor.
template <int Dim>
inline Vec<Dim> wallPairAcceleration(const FluidFields<Dim>& f, const ViscousCoefficients& vc, std::size_t i,
                                     std::size_t k, const Vec<Dim>& rik, double r2, double F) {
    const double FV = F * f.Vc[k], rhoi = f.rho[i];
    Vec<Dim> acc = (-(f.p[i] + f.p[k]) / rhoi * FV) * rik;
    if (!vc.wallViscous) return acc;
    if (vc.model == ViscosityModel::artificial) {
        double uDotR = 0;
        for (int d = 0; d < Dim; ++d) uDotR += (f.wallViscousU[d][k] - f.u[d][i]) * rik[d];
        acc += (vc.artificial / rhoi * (-uDotR / (r2 + vc.eta2)) * FV) * rik;
    } else {
        const double c = vc.nu * (1.0 + f.rho[k] / rhoi) * FV * r2 / (r2 + vc.eta2);
        for (int d = 0; d < Dim; ++d) acc[d] += c * (f.u[d][i] - f.wallViscousU[d][k]);
    }
    return acc;
}

}  // namespace op
