#pragma once
// What one wall (dummy) particle k does to a fluid particle i, written once for the fluid's rates and for the
// floating bodies' reaction (each body feels minus the sum over its particles of m_i times this):
//   pressure:   - (p_i + p_k) grad_i W_ik V_k / rho_i
//   artificial: alpha h c0 rho0 / rho_i  pi_ik grad_i W_ik,  pi_ik V_k = (u~_k - u_i) . r_ik / (r^2 + eta^2)
//   laminar:    nu (1 + rho_k / rho_i) V_k (r_ik . grad_i W_ik) / r^2 (u_i - u~_k)   (Morris et al. 1997; no eta:
//               FluidRates.hpp says why)
// with u~_k the velocity the wall shows the viscous term (Adami's no-slip mirror); free-slip walls add no viscous
// term. grad_i W_ik = F r_ik, F = Kernel::gradFactor(r, h). Optionally a short-range repulsion, the force of the
// potential Phi(r) = D/2 (r0/r - 1)^2 for r < r0:
//   repulsion:  D (r0/r - 1) r0 / r^2  r_ik / r
// With r0 = 0.75 dx it acts only on a particle less than 0.25 dx from the face (the first fluid row rests at r = dx
// from the first wall row), so still water never feels it. D = c0^2 makes its stiffness at r0, D / r0^2, the
// fluid's own (omega dt = 0.35 at maxCo 0.2; nearer, the step's acceleration limit takes over). Its barrier at the
// face is D/8 above a wall particle (it stops a particle of up to c0/2 there) but only 0.004 D midway between two,
// where it reaches D/4 at the first row's depth (0.5 dx in): a fast particle aimed between two wall particles gets
// in by up to half a layer. Being a potential force it creates no energy: what it stores it gives back.
#include <cmath>

#include "fluid/FluidFields.hpp"

namespace op {

// The per-pair constants of the viscous terms and of the wall repulsion, from the parameters once per pass.
struct PairCoefficients {
    ViscosityModel model = ViscosityModel::none;
    double artificial = 0;  // alpha h c0 rho0
    double nu = 0;
    double eta2 = 0;  // (0.1 h)^2, the artificial viscosity's softening
    double r0 = 0, r02 = 0, D = 0;  // the wall repulsion's range and strength (0: none)
    bool wallViscous = false;  // no-slip walls with a viscous model

    // A model whose coefficient is zero is none: its pair term is not assembled.
    explicit PairCoefficients(const FluidParameters& par)
        : artificial(par.viscosity == ViscosityModel::artificial ? par.alpha * par.h * par.c0 * par.rho0 : 0.0),
          nu(par.viscosity == ViscosityModel::laminar ? par.nu : 0.0),
          eta2(0.01 * par.h * par.h),
          r0(par.repulsionRange),
          r02(par.repulsionRange * par.repulsionRange),
          D(par.repulsionStrength) {
        model = artificial > 0 ? ViscosityModel::artificial : nu > 0 ? ViscosityModel::laminar : ViscosityModel::none;
        wallViscous = par.slip == WallSlip::noSlip && model != ViscosityModel::none;
    }
};

// The acceleration of fluid particle i from wall particle k; rik = x_i - x_k, F the kernel's gradient factor.
// viscous, if given, receives the no-slip viscous term's part of it (zero for free slip).
template <int Dim>
inline Vec<Dim> wallPairAcceleration(const FluidFields<Dim>& f, const PairCoefficients& vc, std::size_t i,
                                     std::size_t k, const Vec<Dim>& rik, double r2, double F,
                                     Vec<Dim>* viscous = nullptr) {
    const double FV = F * f.Vc[k], rhoi = f.rho[i];
    Vec<Dim> acc = (-(f.p[i] + f.p[k]) / rhoi * FV) * rik;
    if (r2 < vc.r02 && r2 > 0) {
        const double r = std::sqrt(r2);
        acc += (vc.D * (vc.r0 / r - 1) * vc.r0 / (r2 * r)) * rik;
    }
    if (!vc.wallViscous) {
        if (viscous) viscous->setZero();
        return acc;
    }
    Vec<Dim> v;
    if (vc.model == ViscosityModel::artificial) {
        double uDotR = 0;
        for (int d = 0; d < Dim; ++d) uDotR += (f.wallViscousU[d][k] - f.u[d][i]) * rik[d];
        v = (vc.artificial / rhoi * (-uDotR / (r2 + vc.eta2)) * FV) * rik;
    } else {
        const double c = vc.nu * (1.0 + f.rho[k] / rhoi) * FV;
        for (int d = 0; d < Dim; ++d) v[d] = c * (f.u[d][i] - f.wallViscousU[d][k]);
    }
    if (viscous) *viscous = v;
    return acc + v;
}

}  // namespace op
