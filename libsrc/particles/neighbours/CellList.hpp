#pragma once
// Cell-linked-list neighbour search for SPH pair loops.
//
// sortParticles() bins the particles into cells of size >= the search radius / cellsPerRadius (k) and reorders the
// whole ParticleSet so that, within each kind range, particles are sorted by cell (x fastest). Then the cells of
// one (y[,z]) row that are adjacent in x are adjacent in memory, and the neighbours of a particle lie in at most
// 2k + 1 contiguous index ranges in 2D and (2k + 1)^2 in 3D (one more per row where a periodic x axis wraps), each
// trimmed to the rows and cells the support circle (sphere) reaches. Per-kind cell offsets let a loop
// visit only the neighbours of one kind, e.g. the wall particles near a fluid particle.
//
// forEachNeighbour() is gather-style and read-only, so `#pragma omp parallel for` over i is race-free.
//
// Particles may move between rebuilds by less than skin/2 each: cells are sized for searchRadius + skin while
// the distance test uses the current positions and searchRadius. Periodic positions are wrapped into [lo, hi)
// only when sorting; between rebuilds they may stray outside, the per-range image shift stays right.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "core/Vector.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/neighbours/PeriodicBox.hpp"

namespace op {

// |r|^2 summed in axis order. The neighbour search decides r2 < rc^2 with exactly this arithmetic, so a brute
// force check (or any code that must agree on the cut-off to the last bit) should use it too.
template <int Dim>
inline double squaredLength(const Vec<Dim>& r) {
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) r2 += r[d] * r[d];
    return r2;
}

template <int Dim>
class CellList {
public:
    // searchRadius: the kernel support radius; cellsPerRadius: cells across one searchRadius + skin (smaller cells
    // fit the stencil closer to the support sphere, so masked pair loops waste fewer lanes; more rows cost more
    // loop overhead: test/benchmarks/README.md). Throws InputError if a periodic axis is shorter than
    // 2 cellsPerRadius + 1 cells.
    explicit CellList(double searchRadius, const PeriodicBox<Dim>& box = {}, double skin = 0.0,
                      int cellsPerRadius = defaultCellsPerRadius);
    static constexpr int defaultCellsPerRadius = 1;

    // Wraps periodic positions, bins, and reorders every field of `set` (stable within kind and cell; kinds end
    // up contiguous even if they were not). The list then refers to `set`, which must outlive its use here.
    // Throws FatalError for a non-finite position.
    void sortParticles(ParticleSet<Dim>& set);

    // Calls f(j, rij, r2) for every j != i with r2 = |rij|^2 < searchRadius^2, rij = x_i - x_j (minimum image),
    // once each; only particles of kind `kind`, or of every kind.
    template <class F>
    void forEachNeighbour(std::size_t i, ParticleKind kind, F&& f) const;
    template <class F>
    void forEachNeighbour(std::size_t i, F&& f) const;
    // The candidate ranges themselves, unfiltered: f(b, e, shift) for the contiguous index ranges [b, e) of the
    // adjacent cells (j = i and j beyond the search radius included), for loops that mask instead of branching.
    template <class F>
    void forEachCandidateRange(std::size_t i, ParticleKind kind, F&& f) const;
    // The same for an arbitrary point (a probe, a ghost node): f(b, e, shift), x_j + shift the image near it.
    template <class F>
    void forEachCandidateRangeNear(const std::array<double, Dim>& point, ParticleKind kind, F&& f) const;

    double searchRadius() const { return rc_; }
    double skin() const { return skin_; }
    int cellsPerRadius() const { return cellsPerRadius_; }
    const PeriodicBox<Dim>& box() const { return box_; }
    int cellCount(int d) const { return n_[d]; }
    double cellSize(int d) const { return size_[d]; }
    double cellOrigin(int d) const { return lo_[d]; }
    std::size_t nCells() const { return nCells_; }
    // Cell of particle i as binned at the last sort (x fastest).
    std::size_t cellOf(std::size_t i) const { return cellOf_[i]; }
    // Particles of `kind` in `cell`: the index range [cellBegin, cellEnd).
    std::size_t cellBegin(ParticleKind kind, std::size_t cell) const { return start_[key(kind, cell)]; }
    std::size_t cellEnd(ParticleKind kind, std::size_t cell) const { return start_[key(kind, cell) + 1]; }

private:
    std::size_t key(ParticleKind kind, std::size_t cell) const {
        return static_cast<std::size_t>(kind) * nCells_ + cell;
    }
    void setUpGrid(const ParticleSet<Dim>& set);

    // Mode 0: f(j, rij, r2) per neighbour; 1: f(b, e, shift) per candidate range.
    template <int Mode = 0, class F>
    void visitKind(std::size_t i, int kind, F& f) const;
    // Mode 0 skips j == i (i past the end for a point that is no particle).
    template <int Mode, class F>
    void visitNear(std::size_t i, const std::array<double, Dim>& point, int kind, F& f) const;
    template <int Mode, class F>
    static void visitRange(std::size_t i, std::size_t b, std::size_t e, const std::array<const double*, Dim>& x,
                           const std::array<double, Dim>& xi, const std::array<double, Dim>& shift, double rc2, F& f);

    double rc_;
    double rc2_;
    int cellsPerRadius_;
    double skin_;
    PeriodicBox<Dim> box_;
    std::array<int, Dim> n_{};
    std::array<double, Dim> lo_{};
    std::array<double, Dim> size_{};
    std::array<double, Dim> inv_{};
    std::array<double, Dim> period_{};  // box length on periodic axes, 0 elsewhere
    std::size_t nCells_ = 0;
    const ParticleSet<Dim>* set_ = nullptr;
    std::vector<std::size_t> cellOf_;
    std::vector<std::size_t> start_;  // nParticleKinds * nCells_ + 1 offsets, key = kind * nCells_ + cell
    // Scratch kept between rebuilds to avoid reallocation.
    std::vector<std::size_t> keys_;
    std::vector<std::size_t> order_;
    std::vector<std::size_t> next_;
};

template <int Dim>
template <class F>
void CellList<Dim>::forEachNeighbour(std::size_t i, ParticleKind kind, F&& f) const {
    visitKind(i, static_cast<int>(kind), f);
}

template <int Dim>
template <class F>
void CellList<Dim>::forEachCandidateRange(std::size_t i, ParticleKind kind, F&& f) const {
    visitKind<1>(i, static_cast<int>(kind), f);
}

template <int Dim>
template <class F>
void CellList<Dim>::forEachCandidateRangeNear(const std::array<double, Dim>& point, ParticleKind kind, F&& f) const {
    visitNear<1>(static_cast<std::size_t>(-1), point, static_cast<int>(kind), f);
}

template <int Dim>
template <class F>
void CellList<Dim>::forEachNeighbour(std::size_t i, F&& f) const {
    for (int k = 0; k < nParticleKinds; ++k)
        if (set_->count(static_cast<ParticleKind>(k)) > 0) visitKind(i, k, f);
}

template <int Dim>
template <int Mode, class F>
void CellList<Dim>::visitRange(std::size_t i, std::size_t b, std::size_t e, const std::array<const double*, Dim>& x,
                               const std::array<double, Dim>& xi, const std::array<double, Dim>& shift, double rc2,
                               F& f) {
    if constexpr (Mode == 1) {
        if (e > b) f(b, e, shift);
    } else {
        // Two passes per chunk keep the distance test free of unpredictable branches: the first (vectorisable)
        // compacts the indices within range, the second calls f for those only.
        constexpr std::size_t chunk = 128;
        std::array<std::size_t, chunk> hit;
        std::array<double, chunk> hitR2;
        for (std::size_t from = b; from < e; from += chunk) {
            const std::size_t to = std::min(e, from + chunk);
            std::size_t n = 0;
            for (std::size_t j = from; j < to; ++j) {
                Vec<Dim> rij;
                for (int d = 0; d < Dim; ++d) rij[d] = (xi[d] - x[d][j]) - shift[d];
                const double r2 = squaredLength<Dim>(rij);
                hit[n] = j;
                hitR2[n] = r2;
                n += static_cast<std::size_t>((r2 < rc2) & (j != i));
            }
            for (std::size_t k = 0; k < n; ++k) {
                const std::size_t j = hit[k];
                Vec<Dim> rij;
                for (int d = 0; d < Dim; ++d) rij[d] = (xi[d] - x[d][j]) - shift[d];
                f(j, static_cast<const Vec<Dim>&>(rij), hitR2[k]);
            }
        }
    }
}

template <int Dim>
template <int Mode, class F>
void CellList<Dim>::visitKind(std::size_t i, int kind, F& f) const {
    std::array<double, Dim> xi;
    for (int d = 0; d < Dim; ++d) xi[d] = set_->x(d)[i];
    visitNear<Mode>(i, xi, kind, f);
}

template <int Dim>
template <int Mode, class F>
void CellList<Dim>::visitNear(std::size_t i, const std::array<double, Dim>& point, int kind, F& f) const {
    std::array<const double*, Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = set_->x(d);
    const int k = cellsPerRadius_;
    // A particle binned at the last sort has since moved by less than skin/2, so a current neighbour of `point` was
    // binned within reach = rc + skin/2 of it: only the cells within that reach are visited, row by row, each row
    // trimmed in x to the chord of the reach circle (sphere) at the row's nearest distance. The cells are at least
    // reach / k wide, so the point's own cell +-k bounds the stencil. The margin (a millionth of a cell) keeps
    // rounding in the trim from dropping a binned particle at a cell face; the +-k bound keeps it from adding a cell.
    const double reach = rc_ + 0.5 * skin_;
    // The point's cell, unwrapped (periodic: -1 or n where it strayed past an end); a particle's is the one it was
    // binned in (it has moved by less than skin/2 since, so its neighbours were binned within rc + skin of it).
    std::array<int, Dim> c;
    if (i < cellOf_.size()) {
        std::size_t rest = cellOf_[i];
        for (int d = 0; d < Dim; ++d) {
            c[d] = static_cast<int>(rest % static_cast<std::size_t>(n_[d]));
            rest /= static_cast<std::size_t>(n_[d]);
        }
    } else {
        for (int d = 0; d < Dim; ++d) {
            const double t = std::clamp((point[d] - lo_[d]) * inv_[d], -2.0 * k - 2.0, n_[d] + 2.0 * k + 2.0);
            c[d] = static_cast<int>(std::floor(t));
        }
    }
    // With one cell per radius the rows are short and the trim saves too little to pay for itself (measured).
    const bool trim = k > 1;
    const std::size_t* S = start_.data() + static_cast<std::size_t>(kind) * nCells_;
    const int nx = n_[0];

    // Cell q (unwrapped) along axis d: the stored cell and the image shift, or false outside a non-periodic grid.
    auto wrap = [&](int d, int q, int& cell, double& shift) {
        cell = q;
        shift = 0.0;
        if (q < 0) {
            if (period_[d] == 0.0) return false;
            cell += n_[d], shift = -period_[d];
        } else if (q >= n_[d]) {
            if (period_[d] == 0.0) return false;
            cell -= n_[d], shift = period_[d];
        }
        return true;
    };
    // Distance from the point to the slab of cells q along axis d.
    auto slabDistance = [&](int d, int q) {
        if (!trim) return 0.0;
        const double a = lo_[d] + q * size_[d], b = a + size_[d];
        return std::max(std::max(a - point[d], point[d] - b), 0.0);
    };
    // One row of cells at (y[, z]) with the image shift of that row, d2 the squared distance to it across the row.
    auto visitRow = [&](std::size_t rowBase, std::array<double, Dim> shift, double d2) {
        int q0 = c[0] - k, q1 = c[0] + k;
        if (trim) {
            const double w = std::sqrt(std::max(reach * reach - d2, 0.0)) + 1e-6 * size_[0];
            q0 = std::max(q0, static_cast<int>(std::floor((point[0] - w - lo_[0]) * inv_[0])));
            q1 = std::min(q1, static_cast<int>(std::floor((point[0] + w - lo_[0]) * inv_[0])));
        }
        if (q1 < q0) return;
        if (period_[0] == 0.0) {
            const int a = std::max(q0, 0), b = std::min(q1, nx - 1);
            if (a <= b)
                visitRange<Mode>(i, S[rowBase + static_cast<std::size_t>(a)],
                                 S[rowBase + static_cast<std::size_t>(b) + 1], x, point, shift, rc2_, f);
            return;
        }
        // Periodic x: at most two pieces (the stencil, 2k + 1 cells, is never longer than the period).
        if (q0 < 0) {
            shift[0] = -period_[0];
            const auto a = static_cast<std::size_t>(q0 + nx), b = static_cast<std::size_t>(std::min(q1, -1) + nx);
            visitRange<Mode>(i, S[rowBase + a], S[rowBase + b + 1], x, point, shift, rc2_, f);
            shift[0] = 0.0;
        }
        const int a = std::max(q0, 0), b = std::min(q1, nx - 1);
        if (a <= b)
            visitRange<Mode>(i, S[rowBase + static_cast<std::size_t>(a)], S[rowBase + static_cast<std::size_t>(b) + 1],
                             x, point, shift, rc2_, f);
        if (q1 >= nx) {
            shift[0] = period_[0];
            const auto a = static_cast<std::size_t>(std::max(q0, nx) - nx), b = static_cast<std::size_t>(q1 - nx);
            visitRange<Mode>(i, S[rowBase + a], S[rowBase + b + 1], x, point, shift, rc2_, f);
        }
    };

    const double reach2 = (reach + 1e-6 * size_[1]) * (reach + 1e-6 * size_[1]);
    if constexpr (Dim == 2) {
        for (int qy = c[1] - k; qy <= c[1] + k; ++qy) {
            const double dy = slabDistance(1, qy);
            if (dy * dy >= reach2) continue;
            int cy;
            std::array<double, 2> shift{0.0, 0.0};
            if (!wrap(1, qy, cy, shift[1])) continue;
            visitRow(static_cast<std::size_t>(cy) * nx, shift, dy * dy);
        }
    } else {
        for (int qz = c[2] - k; qz <= c[2] + k; ++qz) {
            const double dz = slabDistance(2, qz);
            if (dz * dz >= reach2) continue;
            int cz;
            std::array<double, 3> shift{0.0, 0.0, 0.0};
            if (!wrap(2, qz, cz, shift[2])) continue;
            for (int qy = c[1] - k; qy <= c[1] + k; ++qy) {
                const double dy = slabDistance(1, qy), d2 = dy * dy + dz * dz;
                if (d2 >= reach2) continue;
                int cy;
                if (!wrap(1, qy, cy, shift[1])) continue;
                visitRow((static_cast<std::size_t>(cz) * n_[1] + cy) * nx, shift, d2);
            }
        }
    }
}

extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace op
