#pragma once
// Generalised wall boundary condition of Adami, Hu & Adams (2012, JCP 231:7057) for dummy wall particles:
//   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf,   r_wf = x_w - x_f
//   rho_w from the inverse equation of state;
//   no-slip: the velocity the fluid's viscous term sees is u~_w = 2 u_wall - sum_f u_f W_wf / sum_f W_wf.
// The (g - a_w) term carries the hydrostatic (and inertial) pressure across the wall thickness, so still water
// stays still and does not sink into the wall. A wall particle with no fluid in reach keeps p = p0, rho = rho0.
#include <cmath>

#include "fluid/FluidFields.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

template <int Dim, class Kernel>
void wallBoundaryAdami(FluidFields<Dim>& f, const CellList<Dim>& cells, const FluidParameters& par,
                       const Vec<Dim>& gravity) {
    const double h = par.h;
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.wallBegin), e = static_cast<std::ptrdiff_t>(f.wallEnd);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = b; w < e; ++w) {
        double sumW = 0, sumPW = 0;
        Vec<Dim> sumRhoRW = Vec<Dim>::Zero(), sumUW = Vec<Dim>::Zero();
        cells.forEachNeighbour(static_cast<std::size_t>(w), ParticleKind::fluid,
                               [&](std::size_t j, const Vec<Dim>& rwj, double r2) {
                                   const double W = Kernel::W(std::sqrt(r2), h);
                                   sumW += W;
                                   sumPW += f.p[j] * W;
                                   sumRhoRW += (f.rho[j] * W) * rwj;
                                   for (int d = 0; d < Dim; ++d) sumUW[d] += f.u[d][j] * W;
                               });
        Vec<Dim> aWall, uWall;
        for (int d = 0; d < Dim; ++d) aWall[d] = f.a[d][w], uWall[d] = f.u[d][w];
        if (sumW > 0) {
            f.p[w] = (sumPW + (gravity - aWall).dot(sumRhoRW)) / sumW;
            f.rho[w] = par.eos.density(f.p[w]);
            for (int d = 0; d < Dim; ++d)
                f.wallViscousU[d][w] = par.slip == WallSlip::noSlip ? 2 * uWall[d] - sumUW[d] / sumW : uWall[d];
        } else {
            f.p[w] = par.eos.backgroundPressure;
            f.rho[w] = par.rho0;
            for (int d = 0; d < Dim; ++d) f.wallViscousU[d][w] = uWall[d];
        }
    }
}

}  // namespace op
