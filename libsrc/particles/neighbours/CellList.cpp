#include "particles/neighbours/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "core/Error.hpp"

namespace op {

namespace {

// Cells are made this much (relatively) wider than required, so that rounding in the cell index of two
// particles just under one search radius apart can never place them two cells apart.
constexpr double cellMargin = 1e-10;

const char* axisName(int d) {
    return d == 0 ? "x" : d == 1 ? "y" : "z";
}

}  // namespace

template <int Dim>
CellList<Dim>::CellList(double searchRadius, const PeriodicBox<Dim>& box, double skin, int cellsPerRadius)
    : rc_(searchRadius), rc2_(searchRadius * searchRadius), cellsPerRadius_(cellsPerRadius), skin_(skin), box_(box) {
    if (!(searchRadius > 0.0) || !std::isfinite(searchRadius))
        throw InputError("the neighbour search radius must be positive, got " + std::to_string(searchRadius));
    if (!(skin >= 0.0) || !std::isfinite(skin))
        throw InputError("the neighbour list skin must not be negative, got " + std::to_string(skin));
    if (cellsPerRadius < 1 || cellsPerRadius > 8)
        throw InputError("the cells per neighbour search radius must be 1 to 8, got " + std::to_string(cellsPerRadius));
    const double minCell = (rc_ + skin_) * (1.0 + cellMargin) / cellsPerRadius_;
    const int minCells = 2 * cellsPerRadius_ + 1;
    for (int d = 0; d < Dim; ++d) {
        const PeriodicAxis& a = box_.axes[d];
        if (!a.periodic) continue;
        const double L = a.length();
        if (!(L > 0.0) || !std::isfinite(L)) {
            std::ostringstream msg;
            msg << "the periodic " << axisName(d) << " axis needs hi > lo, got [" << a.lo << ", " << a.hi << ")";
            throw InputError(msg.str());
        }
        const double n = std::floor(L / minCell);
        if (n < minCells) {
            const double radii = static_cast<double>(minCells) / cellsPerRadius_;
            std::ostringstream msg;
            msg << "the periodic box is too small for the kernel support: along " << axisName(d) << " its length " << L
                << " must be at least " << radii << " support radii (" << radii << " x " << rc_ + skin_ << " = "
                << radii * (rc_ + skin_) << ")";
            throw InputError(msg.str());
        }
        if (n > static_cast<double>(std::numeric_limits<int>::max() / 4)) {
            std::ostringstream msg;
            msg << "the periodic " << axisName(d) << " axis is too long for the neighbour search radius " << rc_;
            throw InputError(msg.str());
        }
        n_[d] = static_cast<int>(n);
        lo_[d] = a.lo;
        size_[d] = L / n;
        inv_[d] = n / L;
        period_[d] = L;
    }
}

template <int Dim>
void CellList<Dim>::setUpGrid(const ParticleSet<Dim>& set) {
    const std::size_t N = set.size();
    std::array<double, Dim> lo, hi;
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(-std::numeric_limits<double>::max());
    for (int d = 0; d < Dim; ++d) {
        const double* x = set.x(d);
        double l = lo[d], h = hi[d];
        bool finite = true;
#pragma omp parallel for schedule(static) reduction(min : l) reduction(max : h) reduction(&& : finite)
        for (std::size_t i = 0; i < N; ++i) {
            finite = finite && std::isfinite(x[i]);
            l = std::min(l, x[i]);
            h = std::max(h, x[i]);
        }
        if (!finite)
            throw FatalError(std::string("a particle position is not finite (") + axisName(d) +
                             " component); the run has probably diverged");
        lo[d] = l;
        hi[d] = h;
    }
    if (N == 0) {
        lo.fill(0.0);
        hi.fill(0.0);
    }

    // Non-periodic axes span the particles; the total cell count is capped at a few per particle so that one
    // stray particle far away cannot exhaust memory (coarser cells stay correct, only slower).
    const double minCell = (rc_ + skin_) * (1.0 + cellMargin) / cellsPerRadius_;
    std::array<double, Dim> count;
    for (int d = 0; d < Dim; ++d) {
        if (period_[d] > 0.0) {
            count[d] = n_[d];
            continue;
        }
        const double extent = hi[d] - lo[d];
        count[d] = std::clamp(std::floor(extent / minCell), 1.0, 1e9);
    }
    const double maxCells = 4.0 * static_cast<double>(N) + 4096.0;
    auto total = [&] {
        double t = 1.0;
        for (int d = 0; d < Dim; ++d) t *= count[d];
        return t;
    };
    while (total() > maxCells) {
        bool shrunk = false;
        for (int d = 0; d < Dim; ++d)
            if (period_[d] == 0.0 && count[d] > 1.0) {
                count[d] = std::max(1.0, std::floor(count[d] / 2.0));
                shrunk = true;
            }
        if (!shrunk) break;  // only periodic axes left: their size is the user's choice
    }
    for (int d = 0; d < Dim; ++d) {
        if (period_[d] > 0.0) continue;
        const double extent = hi[d] - lo[d];
        n_[d] = static_cast<int>(count[d]);
        lo_[d] = lo[d];
        size_[d] = std::max(extent / count[d], minCell);
        inv_[d] = 1.0 / size_[d];
    }
    nCells_ = 1;
    for (int d = 0; d < Dim; ++d) nCells_ *= static_cast<std::size_t>(n_[d]);
}

template <int Dim>
void CellList<Dim>::sortParticles(ParticleSet<Dim>& set) {
    const std::size_t N = set.size();
    set_ = &set;

    setUpGrid(set);  // also rejects non-finite positions before they are wrapped or binned

    // Wrap periodic coordinates into [lo, hi).
    for (int d = 0; d < Dim; ++d) {
        if (period_[d] == 0.0) continue;
        double* x = set.x(d);
        const double lo = box_.axes[d].lo, hi = box_.axes[d].hi, L = period_[d];
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < N; ++i) {
            if (x[i] >= lo && x[i] < hi) continue;
            double t = x[i] - L * std::floor((x[i] - lo) / L);
            if (t >= hi || t < lo) t = lo;  // rounding at the ends of the period
            x[i] = t;
        }
    }

    // Key = kind * nCells + cell, so one counting sort orders by kind, then cell, stably.
    keys_.resize(N);
    {
        std::array<const double*, Dim> x;
        for (int d = 0; d < Dim; ++d) x[d] = set.x(d);
        const std::uint8_t* kind = set.kinds().data();
        const auto n = n_;
        const auto lo = lo_;
        const auto inv = inv_;
        const std::size_t nCells = nCells_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < N; ++i) {
            std::size_t cell = 0, stride = 1;
            for (int d = 0; d < Dim; ++d) {
                const double t = (x[d][i] - lo[d]) * inv[d];
                const int c = std::clamp(static_cast<int>(std::max(t, 0.0)), 0, n[d] - 1);
                cell += static_cast<std::size_t>(c) * stride;
                stride *= static_cast<std::size_t>(n[d]);
            }
            keys_[i] = static_cast<std::size_t>(kind[i]) * nCells + cell;
        }
    }

    const std::size_t nKeys = static_cast<std::size_t>(nParticleKinds) * nCells_;
    start_.assign(nKeys + 1, 0);
    for (std::size_t i = 0; i < N; ++i) ++start_[keys_[i] + 1];
    for (std::size_t k = 0; k < nKeys; ++k) start_[k + 1] += start_[k];
    next_.assign(start_.begin(), start_.end() - 1);
    order_.resize(N);
    bool identity = true;
    for (std::size_t i = 0; i < N; ++i) {
        const std::size_t to = next_[keys_[i]]++;
        order_[to] = i;
        identity = identity && to == i;
    }

    cellOf_.resize(N);
    if (!identity) set.reorder(order_);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < N; ++i) cellOf_[i] = keys_[order_[i]] % nCells_;
    if (identity) set.updateKindOffsets();
}

template class CellList<2>;
template class CellList<3>;

}  // namespace op
