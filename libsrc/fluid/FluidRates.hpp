#pragma once
// The delta-SPH rates of the seed study (SPHysics extended to delta-SPH), for every fluid particle i:
//   D rho_i/Dt = - rho_i sum_j (u_j - u_i) . grad_i W_ij V_j  +  delta h c0 D_i
//   D u_i/Dt   = - 1/rho_i sum_j (p_i + p_j) grad_i W_ij V_j  +  g  +  viscous_i
// with the viscous term chosen at compile time:
//   artificial  alpha h c0 rho0 / rho_i sum_j pi_ij grad_i W_ij,   V_j pi_ij = (u_j - u_i) . r_ji / (|r_ji|^2 + eta^2)
//   laminar     nu sum_j (1 + rho_j / rho_i) V_j (r_ij . grad_i W_ij) / |r_ij|^2 (u_i - u_j)
//               (Morris, Fox & Zhu 1997, mu = rho nu), without Morris' softening eta^2 in the denominator: our
//               kernels' grad W / r is finite at r = 0, and eta = 0.1 h took 1.7 % off the nearest pairs' term, a
//               viscosity deficit that does not fall with dx (Poiseuille's steady error stalled at 0.85-0.89 % from
//               40 particles across; 0.18 % at 40 without it)
//   eta = 0.1 h in the artificial term (part of its definition). The wall pairs' terms are WallPairAcceleration's.
// with V_j = m_j / rho_j for fluid and the wall particle's volume for walls (Adami's dummy particles; the wall
// velocity is the prescribed one in the continuity sum and the no-slip mirror in the viscous sum). The diffusion D_i
// runs over fluid pairs only and is chosen at compile time, so delta = 0 or alpha = 0 costs nothing:
//   molteniColagrossi  psi = rho_j - rho_i
//   antuono            psi = rho_j - rho_i - 1/2 (<grad rho>^L_i + <grad rho>^L_j) . r_ji
//   fourtakas          psi = rho_j - rho_i - rho^H_ji   (the hydrostatic part subtracted)
//   D_i = 2 sum_j psi (r_ji . grad_i W_ij) / |r_ji|^2 V_j
#include <array>
#include <cmath>
#include <vector>

#include "fluid/FluidFields.hpp"
#include "fluid/WallPairAcceleration.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

template <int Dim, class Kernel, DensityDiffusion Diffusion, ViscosityModel Viscosity>
void fluidRates(FluidFields<Dim>& f, const CellList<Dim>& cells, const FluidParameters& par, const Vec<Dim>& gravity,
                const std::array<std::vector<double>, Dim>& gradRho) {
    const double h = par.h;
    const double rc2 = cells.searchRadius() * cells.searchRadius();
    const PairCoefficients vc(par);
    const double eta2 = vc.eta2;
    // The factor of the summed viscous term: nu (laminar) or alpha h c0 rho0 / rho_i (artificial, per particle).
    const double viscCoeff = Viscosity == ViscosityModel::laminar ? vc.nu : vc.artificial;
    const double diffCoeff = 2 * par.delta * h * par.c0;
    // rho^H_ji = rho0 g . r_ji / c0^2 (Fourtakas): the first-order form is exact for the linear equation of state
    // and within (g dx / c0^2)^2 ~ 1e-10 of Tait's, without a pow per pair.
    const double hydrostaticFactor = -par.rho0 / (par.c0 * par.c0);
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.fluidBegin), e = static_cast<std::ptrdiff_t>(f.fluidEnd);
    // Plain pointers, so that the pair loop reads the arrays without reloading them through f.
    std::array<const double*, Dim> x, u;
    for (int d = 0; d < Dim; ++d) x[d] = f.x[d], u[d] = f.u[d];
    const double *p = f.p, *rho = f.rho, *Vc = f.Vc;
    std::array<double, Dim> g;
    for (int d = 0; d < Dim; ++d) g[d] = gravity[d];
    // the energy exchanges (FluidScene.hpp's FluidPower): a few operations per particle and wall pair
    const bool tracked = f.power != nullptr;
    const std::int64_t* partner = f.structurePartner;
    double powerWall = 0, powerStructure = 0, powerViscous = 0, powerDiffusion = 0;
#pragma omp parallel for schedule(static) reduction(+ : powerWall, powerStructure, powerViscous, powerDiffusion)
    for (std::ptrdiff_t ii = b; ii < e; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        const double rhoi = f.rho[i], pi = f.p[i];
        std::array<double, Dim> xi, ui, gi{};
        for (int d = 0; d < Dim; ++d) xi[d] = x[d][i], ui[d] = u[d][i];
        if constexpr (Diffusion == DensityDiffusion::antuono)
            for (int d = 0; d < Dim; ++d) gi[d] = gradRho[d][i];
        double divTerm = 0, diffusion = 0;
        Vec<Dim> pressureTerm = Vec<Dim>::Zero(), viscousTerm = Vec<Dim>::Zero();

        // Fluid neighbours: the contiguous candidate ranges of the cell-sorted arrays, masked by distance instead of
        // branching, so the compiler vectorises the loop with contiguous loads (no gathers).
        cells.forEachCandidateRange(
            i, ParticleKind::fluid, [&](std::size_t jb, std::size_t je, const std::array<double, Dim>& shift) {
                // Local copies: the loop must not read anything through the closure, or g++ will not vectorise it.
                const double* __restrict xj[Dim];
                const double* __restrict uj[Dim];
                const double* __restrict gj[Dim];
                double xs[Dim], us[Dim], gs[Dim];
                for (int d = 0; d < Dim; ++d) {
                    xj[d] = x[d], uj[d] = u[d], gj[d] = gradRho[d].data();
                    xs[d] = xi[d] - shift[d], us[d] = ui[d], gs[d] = gi[d];
                }
                const double* __restrict pj = p;
                const double* __restrict rhoj = rho;
                const double* __restrict Vj = Vc;
                const double pI = pi, rhoI = rhoi, invRhoI = 1.0 / rhoi, cut2 = rc2, hh = h, softening = eta2, rhoH = hydrostaticFactor;
                double gl[Dim];
                for (int d = 0; d < Dim; ++d) gl[d] = g[d];
                double sDiv = 0, sDiff = 0, sP0 = 0, sP1 = 0, sP2 = 0, sV0 = 0, sV1 = 0, sV2 = 0;
#pragma omp simd reduction(+ : sDiv, sDiff, sP0, sP1, sP2, sV0, sV1, sV2)
                for (std::size_t j = jb; j < je; ++j) {
                    double rij[Dim], r2 = 0, uDotR = 0;  // (u_j - u_i) . r_ij
                    for (int d = 0; d < Dim; ++d) {
                        rij[d] = xs[d] - xj[d][j];
                        r2 += rij[d] * rij[d];
                        uDotR += (uj[d][j] - us[d]) * rij[d];
                    }
                    const bool inside = (r2 < cut2) & (r2 > 0.0);
                    const double F = inside ? Kernel::gradFactorSquared(r2, hh) : 0.0;
                    const double FV = F * Vj[j];
                    sDiv += uDotR * FV;  // (u_j - u_i) . grad_i W V_j
                    const double pressure = (pI + pj[j]) * FV;
                    sP0 += pressure * rij[0], sP1 += pressure * rij[1];
                    if constexpr (Dim == 3) sP2 += pressure * rij[2];
                    if constexpr (Viscosity == ViscosityModel::artificial) {
                        const double viscous = -uDotR / (r2 + softening) * FV;
                        sV0 += viscous * rij[0], sV1 += viscous * rij[1];
                        if constexpr (Dim == 3) sV2 += viscous * rij[2];
                    } else if constexpr (Viscosity == ViscosityModel::laminar) {
                        const double c = FV * (1.0 + rhoj[j] * invRhoI);
                        sV0 += c * (us[0] - uj[0][j]), sV1 += c * (us[1] - uj[1][j]);
                        if constexpr (Dim == 3) sV2 += c * (us[2] - uj[2][j]);
                    }
                    if constexpr (Diffusion != DensityDiffusion::none) {
                        double psi = rhoj[j] - rhoI;
                        if constexpr (Diffusion == DensityDiffusion::antuono) {
                            double gsum = 0;  // (g_i + g_j) . r_ji
                            for (int d = 0; d < Dim; ++d) gsum -= (gs[d] + gj[d][j]) * rij[d];
                            psi -= 0.5 * gsum;
                        } else if constexpr (Diffusion == DensityDiffusion::fourtakas) {
                            double gDotR = 0;
                            for (int d = 0; d < Dim; ++d) gDotR += gl[d] * rij[d];
                            psi -= rhoH * gDotR;
                        }
                        sDiff -= psi * FV;  // (r_ji . grad_i W) / r^2 = -F
                    }
                }
                divTerm += sDiv, diffusion += sDiff;
                pressureTerm[0] += sP0, pressureTerm[1] += sP1;
                viscousTerm[0] += sV0, viscousTerm[1] += sV1;
                if constexpr (Dim == 3) pressureTerm[2] += sP2, viscousTerm[2] += sV2;
            });
        // Wall neighbours: dummy particles with the extrapolated pressure.
        Vec<Dim> wallTerm = Vec<Dim>::Zero();
        const double mi = f.m[i], Vi = f.Vc[i];
        cells.forEachNeighbour(i, ParticleKind::wall, [&](std::size_t j, const Vec<Dim>& rij, double r2) {
            const double F = Kernel::gradFactor(std::sqrt(r2), h);
            double uDotR = 0;
            for (int d = 0; d < Dim; ++d) uDotR += (f.u[d][j] - ui[d]) * rij[d];
            divTerm += uDotR * F * f.Vc[j];
            Vec<Dim> viscousPart;
            const Vec<Dim> aij = wallPairAcceleration(f, vc, i, j, rij, r2, F, tracked ? &viscousPart : nullptr);
            wallTerm += aij;
            if (tracked) {
                // a structure's image: all of it is the interface's; a wall's no-slip shear is viscous
                const bool image = partner && partner[j] >= 0;
                double work = -Vi * pi * uDotR * F * f.Vc[j], shear = 0;
                for (int d = 0; d < Dim; ++d) work += mi * ui[d] * aij[d], shear += mi * ui[d] * viscousPart[d];
                if (image) {
                    powerStructure += work;
                } else {
                    powerWall += work - shear;
                    powerViscous += shear;
                }
            }
        });

        f.drho[i] = -rhoi * divTerm + diffCoeff * diffusion;
        const double viscFactor = Viscosity == ViscosityModel::laminar ? viscCoeff : viscCoeff / rhoi;
        const Vec<Dim> acc = gravity - pressureTerm / rhoi + viscFactor * viscousTerm + wallTerm;
        for (int d = 0; d < Dim; ++d) f.a[d][i] = acc[d];
        if (tracked) {
            double uv = 0;
            for (int d = 0; d < Dim; ++d) uv += ui[d] * viscousTerm[d];
            powerViscous += mi * viscFactor * uv;
            powerDiffusion += Vi * pi / rhoi * diffCoeff * diffusion;
        }
    }
    if (tracked) *f.power = {powerWall, powerStructure, powerViscous, powerDiffusion};
}

}  // namespace op
