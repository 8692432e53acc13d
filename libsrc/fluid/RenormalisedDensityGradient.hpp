#pragma once
// The renormalised density gradient of Antuono et al. (2010, 2012) for the delta-SPH diffusion term:
//   <grad rho>^L_i = L_i sum_j (rho_j - rho_i) grad_i W_ij V_j,   L_i = [ sum_j r_ji (x) grad_i W_ij V_j ]^-1
// over fluid neighbours only, so that D_i vanishes exactly for any linear density field (a hydrostatic state),
// also where the kernel is truncated by the free surface or a wall. Where the matrix is near singular (a few
// isolated particles) L falls back to the identity.
#include <cmath>
#include <vector>

#include "fluid/FluidFields.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

template <int Dim, class Kernel>
void renormalisedDensityGradient(const FluidFields<Dim>& f, const CellList<Dim>& cells, const FluidParameters& par,
                                 std::array<std::vector<double>, Dim>& gradRho) {
    const double h = par.h;
    const double rc2 = cells.searchRadius() * cells.searchRadius();
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.fluidBegin), e = static_cast<std::ptrdiff_t>(f.fluidEnd);
    for (auto& g : gradRho) g.assign(f.fluidEnd, 0.0);
    std::array<const double*, Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = f.x[d];
    const double *rho = f.rho, *Vc = f.Vc;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = b; ii < e; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        std::array<double, Dim> xi;
        for (int d = 0; d < Dim; ++d) xi[d] = x[d][i];
        // L^-1 (row-major, Dim x Dim) and the unrenormalised gradient, summed over the contiguous candidate ranges
        // of the cell-sorted arrays and masked by distance, as in fluidRates, so the loop vectorises.
        double LinvSum[Dim * Dim] = {}, g[Dim] = {};
        cells.forEachCandidateRange(
            i, ParticleKind::fluid, [&](std::size_t jb, std::size_t je, const std::array<double, Dim>& shift) {
                const double* __restrict xj[Dim];
                double xs[Dim];
                for (int d = 0; d < Dim; ++d) xj[d] = x[d], xs[d] = xi[d] - shift[d];
                const double* __restrict rhoj = rho;
                const double* __restrict Vj = Vc;
                const double rhoI = rho[i], cut2 = rc2, hh = h;
                double s00 = 0, s01 = 0, s02 = 0, s10 = 0, s11 = 0, s12 = 0, s20 = 0, s21 = 0, s22 = 0;
                double g0 = 0, g1 = 0, g2 = 0;
#pragma omp simd reduction(+ : s00, s01, s02, s10, s11, s12, s20, s21, s22, g0, g1, g2)
                for (std::size_t j = jb; j < je; ++j) {
                    double rij[Dim] = {}, r2 = 0;
                    for (int d = 0; d < Dim; ++d) {
                        rij[d] = xs[d] - xj[d][j];
                        r2 += rij[d] * rij[d];
                    }
                    const bool inside = (r2 < cut2) & (r2 > 0.0);
                    const double FV = inside ? Kernel::gradFactorSquared(r2, hh) * Vj[j] : 0.0;
                    // grad_i W V_j = FV r_ij; r_ji (x) grad_i W V_j = -FV r_ij (x) r_ij
                    const double c0 = FV * rij[0], c1 = FV * rij[1];
                    s00 -= rij[0] * c0, s01 -= rij[0] * c1, s10 -= rij[1] * c0, s11 -= rij[1] * c1;
                    const double dRho = rhoj[j] - rhoI;
                    g0 += dRho * c0, g1 += dRho * c1;
                    if constexpr (Dim == 3) {
                        const double c2 = FV * rij[2];
                        s02 -= rij[0] * c2, s12 -= rij[1] * c2;
                        s20 -= rij[2] * c0, s21 -= rij[2] * c1, s22 -= rij[2] * c2;
                        g2 += dRho * c2;
                    }
                }
                LinvSum[0] += s00, LinvSum[1] += s01, LinvSum[Dim] += s10, LinvSum[Dim + 1] += s11;
                g[0] += g0, g[1] += g1;
                if constexpr (Dim == 3) {
                    LinvSum[2] += s02, LinvSum[5] += s12, LinvSum[6] += s20, LinvSum[7] += s21, LinvSum[8] += s22;
                    g[2] += g2;
                }
            });
        const Eigen::Map<const Eigen::Matrix<double, Dim, Dim, Eigen::RowMajor>> Linv(LinvSum);
        const Eigen::Map<const Vec<Dim>> gSum(g);
        const double det = Linv.determinant();
        Vec<Dim> grad = gSum;
        if (std::abs(det) > 1e-3) grad = Linv.inverse() * gSum;
        for (int d = 0; d < Dim; ++d) gradRho[d][i] = grad[d];
    }
}

}  // namespace op
