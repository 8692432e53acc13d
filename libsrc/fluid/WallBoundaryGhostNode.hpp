#pragma once
// Wall conditions through ghost nodes: each wall particle takes the fluid's state at its ghost node x_g (its mirror
// image across the wall face, WallGhostNodes.hpp), from a first-order consistent (kernel-corrected) interpolation of
// the fluid there, carried back to the wall particle in one of two ways:
//   mdbc     English et al.'s modified dynamic boundary condition (2022, Comp. Part. Mech. 9:1; DualSPHysics 5's
//            mDBC): the density and its gradient at x_g, extrapolated linearly to x_w;
//   marrone  Marrone et al.'s fixed ghost particles (2011, CMAME 200:1526): the pressure at x_g, plus the body force's
//            hydrostatic part over the distance, p_w = p_g + rho_g (g - a_w) . (x_w - x_g).
// The interpolation (for a field phi: the density for mdbc, the pressure for marrone):
//   [ sum V W        sum V W (x_j-x_g)^T      ] [ phi_g      ]   [ sum V phi W      ]
//   [ sum V grad W   sum V grad W (x_j-x_g)^T ] [ grad phi_g ] = [ sum V phi grad W ],   grad = d/dx_g, j: fluid.
// mdbc's extrapolation is exact for a linear density (still water) and amplifies the density's fluctuations by the
// distance 2d (up to 7 dx for the fourth layer); marrone mirrors the fluctuations (the rigid wall's image) and adds
// only the hydrostatic part, exact for still water too. Measured: in hydrostaticTank mdbc lets an acoustic mode grow
// (the README), marrone does not.
// Both hold the wall pressure at the background pressure or above: where a ghost node sees a thinning layer (a dam
// break's front) the wall would otherwise pull; with mdbc, without the floor, the front was sucked into the floor and
// the run diverged (damBreakImpact at H/dx 20, t sqrt(g/H) = 2.4).
// Where the ghost node's support is too thin for the correction (|det| of the matrix, made dimensionless with h,
// below 1e-3, as English et al.: a free surface or a corner), the Shepard mean rho_g = sum m W / sum V W is used
// without the gradient; with no fluid there the wall particle keeps rho0. The no-slip velocity the viscous term
// sees is the mirror of the fluid's Shepard velocity at the ghost node, 2 u_wall - u_g (Adami's formula evaluated at
// the ghost instead of at the wall particle). The rest (the wall particles in the continuity and momentum sums,
// their fixed volumes) is as with Adami's condition: only the wall pressure differs.
#include <algorithm>
#include <array>
#include <cmath>

#include "fluid/FluidFields.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

// Calls fn(j, r, r2) for every fluid particle j within the search radius of point x, r = x - x_j (no periodic
// images: the ghost-node walls are refused on periodic axes).
template <int Dim, class F>
void forEachFluidAround(const CellList<Dim>& cells, const std::array<const double*, Dim>& xs, const Vec<Dim>& x,
                        F&& fn) {
    const double rc2 = cells.searchRadius() * cells.searchRadius();
    std::array<double, Dim> point;
    for (int d = 0; d < Dim; ++d) point[d] = x[d];
    cells.forEachCandidateRangeNear(point, ParticleKind::fluid,
                                    [&](std::size_t b, std::size_t e, const std::array<double, Dim>&) {
                                        for (std::size_t j = b; j < e; ++j) {
                                            Vec<Dim> r;
                                            for (int d = 0; d < Dim; ++d) r[d] = x[d] - xs[d][j];
                                            const double r2 = r.squaredNorm();
                                            if (r2 < rc2) fn(j, r, r2);
                                        }
                                    });
}

template <int Dim, class Kernel, WallModel Model>
void wallBoundaryGhostNode(FluidFields<Dim>& f, const CellList<Dim>& cells, const FluidParameters& par,
                           const Vec<Dim>& gravity, const std::array<const double*, Dim>& ghostOffset) {
    static_assert(Model == WallModel::mdbc || Model == WallModel::marrone);
    constexpr int N = Dim + 1;
    using Matrix = Eigen::Matrix<double, N, N>;
    using Vector = Eigen::Matrix<double, N, 1>;
    const double h = par.h;
    std::array<const double*, Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = f.x[d];
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.wallBegin), e = static_cast<std::ptrdiff_t>(f.wallEnd);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ww = b; ww < e; ++ww) {
        const std::size_t w = static_cast<std::size_t>(ww);
        Vec<Dim> offset, uWall, aWall;
        for (int d = 0; d < Dim; ++d) offset[d] = ghostOffset[d][w], uWall[d] = f.u[d][w], aWall[d] = f.a[d][w];
        Vec<Dim> xg;
        for (int d = 0; d < Dim; ++d) xg[d] = x[d][w] + offset[d];
        // Unknowns (phi_g, h grad phi_g), so that the matrix is dimensionless.
        Matrix A = Matrix::Zero();
        Vector rhs = Vector::Zero();
        Vec<Dim> sumUVW = Vec<Dim>::Zero();
        double sumMW = 0;
        if (offset.squaredNorm() > 0)
            forEachFluidAround<Dim>(cells, x, xg, [&](std::size_t j, const Vec<Dim>& r, double r2) {
                const double rr = std::sqrt(r2);
                const double W = Kernel::W(rr, h), F = Kernel::gradFactor(rr, h);
                const double V = f.m[j] / f.rho[j];
                Vector row;  // (W, h grad W)
                row[0] = W;
                for (int d = 0; d < Dim; ++d) row[1 + d] = h * F * r[d];
                Vector col;  // (1, (x_j - x_g) / h)
                col[0] = 1;
                for (int d = 0; d < Dim; ++d) col[1 + d] = -r[d] / h;
                A.noalias() += V * row * col.transpose();
                rhs += (Model == WallModel::mdbc ? f.m[j] : V * f.p[j]) * row;
                sumMW += f.m[j] * W;
                for (int d = 0; d < Dim; ++d) sumUVW[d] += f.u[d][j] * V * W;
            });
        if (A(0, 0) > 0) {
            // The field at the ghost node, and its change to the wall particle (mdbc: along the gradient).
            double phi, change = 0;
            if (std::abs(A.determinant()) >= 1e-3) {
                const Vector s = A.partialPivLu().solve(rhs);
                phi = s[0];
                if constexpr (Model == WallModel::mdbc)
                    for (int d = 0; d < Dim; ++d) change -= offset[d] / h * s[1 + d];  // (x_w - x_g) . grad rho
            } else {
                phi = rhs[0] / A(0, 0);  // Shepard
            }
            if constexpr (Model == WallModel::mdbc) {
                f.rho[w] = std::max(phi + change, par.rho0);
                f.p[w] = par.eos.pressure(f.rho[w]);
            } else {
                const double rhoG = sumMW / A(0, 0);
                f.p[w] = std::max(phi - rhoG * (gravity - aWall).dot(offset), par.eos.backgroundPressure);
                f.rho[w] = par.eos.density(f.p[w]);
            }
            for (int d = 0; d < Dim; ++d)
                f.wallViscousU[d][w] = par.slip == WallSlip::noSlip ? 2 * uWall[d] - sumUVW[d] / A(0, 0) : uWall[d];
        } else {
            f.p[w] = par.eos.backgroundPressure;
            f.rho[w] = par.rho0;
            for (int d = 0; d < Dim; ++d) f.wallViscousU[d][w] = uWall[d];
        }
    }
}

}  // namespace op
