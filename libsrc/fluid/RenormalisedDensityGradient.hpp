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
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.fluidBegin), e = static_cast<std::ptrdiff_t>(f.fluidEnd);
    for (auto& g : gradRho) g.assign(f.fluidEnd, 0.0);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        Eigen::Matrix<double, Dim, Dim> Linv = Eigen::Matrix<double, Dim, Dim>::Zero();
        Vec<Dim> g = Vec<Dim>::Zero();
        const double rhoi = f.rho[i];
        cells.forEachNeighbour(static_cast<std::size_t>(i), ParticleKind::fluid,
                               [&](std::size_t j, const Vec<Dim>& rij, double r2) {
                                   const double Vj = f.Vc[j];
                                   const Vec<Dim> gradW = (Kernel::gradFactor(std::sqrt(r2), h) * Vj) * rij;
                                   Linv.noalias() -= rij * gradW.transpose();  // r_ji (x) grad_i W V_j
                                   g += (f.rho[j] - rhoi) * gradW;
                               });
        const double det = Linv.determinant();
        Vec<Dim> grad = g;
        if (std::abs(det) > 1e-3) grad = Linv.inverse() * g;
        for (int d = 0; d < Dim; ++d) gradRho[d][i] = grad[d];
    }
}

}  // namespace op
