#pragma once
// A uniform bucket grid over one kind of particle, for the few point queries a function object makes (probes,
// gauge columns, wall neighbours). Unlike CellList it does not reorder the particle set, which function objects
// see read-only; it is rebuilt at each execution in O(N).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/Vector.hpp"
#include "particles/ParticleSet.hpp"

namespace op {

template <int Dim>
class PointGrid {
public:
    // Bins particles [begin, end) of `ps` in cells of at least `cellSize`; the cells are enlarged when the
    // particles are so spread out that the grid would hold many more cells than particles.
    PointGrid(const ParticleSet<Dim>& ps, std::size_t begin, std::size_t end, double cellSize) {
        for (int d = 0; d < Dim; ++d) x_[d] = ps.x(d);
        if (end <= begin) return;
        lo_.setConstant(1e300);
        hi_.setConstant(-1e300);
        for (std::size_t i = begin; i < end; ++i)
            for (int d = 0; d < Dim; ++d) lo_[d] = std::min(lo_[d], x_[d][i]), hi_[d] = std::max(hi_[d], x_[d][i]);
        const double maxCells = 4.0 * static_cast<double>(end - begin) + 64.0;
        double size = cellSize;
        for (;;) {
            double cells = 1;
            for (int d = 0; d < Dim; ++d) cells *= std::floor((hi_[d] - lo_[d]) / size) + 1;
            if (cells <= maxCells) break;
            size *= 1.5;
        }
        size_ = size;
        nCells_ = 1;
        for (int d = 0; d < Dim; ++d) {
            n_[d] = static_cast<long>(std::floor((hi_[d] - lo_[d]) / size_)) + 1;
            nCells_ *= static_cast<std::size_t>(n_[d]);
        }
        // Counting sort of the particle indices by cell.
        std::vector<std::size_t> cellOf(end - begin);
        start_.assign(nCells_ + 1, 0);
        for (std::size_t i = begin; i < end; ++i) {
            std::size_t c = 0;
            for (int d = Dim - 1; d >= 0; --d) c = c * static_cast<std::size_t>(n_[d]) + cellIndex(d, x_[d][i]);
            cellOf[i - begin] = c;
            ++start_[c + 1];
        }
        for (std::size_t c = 0; c < nCells_; ++c) start_[c + 1] += start_[c];
        index_.resize(end - begin);
        std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = begin; i < end; ++i) index_[fill[cellOf[i - begin]]++] = i;
    }

    bool empty() const { return index_.empty(); }
    // Bounding box of the binned particle positions.
    const Vec<Dim>& lower() const { return lo_; }
    const Vec<Dim>& upper() const { return hi_; }

    // Calls f(j, r, r2) for every binned particle j with r2 = |r|^2 < radius^2, r = x - x_j.
    template <class F>
    void forEachWithin(const Vec<Dim>& x, double radius, F&& f) const {
        if (empty()) return;
        std::array<long, Dim> from{}, to{};
        for (int d = 0; d < Dim; ++d) {
            from[d] = std::max(0L, static_cast<long>(std::floor((x[d] - radius - lo_[d]) / size_)));
            to[d] = std::min(n_[d] - 1, static_cast<long>(std::floor((x[d] + radius - lo_[d]) / size_)));
            if (from[d] > to[d]) return;
        }
        const double r2max = radius * radius;
        std::array<long, Dim> c = from;
        for (;;) {
            std::size_t cell = 0;
            for (int d = Dim - 1; d >= 0; --d)
                cell = cell * static_cast<std::size_t>(n_[d]) + static_cast<std::size_t>(c[d]);
            for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k) {
                const std::size_t j = index_[k];
                Vec<Dim> r;
                double r2 = 0;
                for (int d = 0; d < Dim; ++d) r[d] = x[d] - x_[d][j], r2 += r[d] * r[d];
                if (r2 < r2max) f(j, r, r2);
            }
            int d = 0;
            while (d < Dim && ++c[d] > to[d]) c[d] = from[d], ++d;
            if (d == Dim) break;
        }
    }

private:
    std::size_t cellIndex(int d, double x) const {
        const long c = static_cast<long>(std::floor((x - lo_[d]) / size_));
        return static_cast<std::size_t>(std::clamp(c, 0L, n_[d] - 1));
    }

    std::array<const double*, Dim> x_{};
    Vec<Dim> lo_ = Vec<Dim>::Zero(), hi_ = Vec<Dim>::Zero();
    double size_ = 1;
    std::array<long, Dim> n_{};
    std::size_t nCells_ = 0;
    std::vector<std::size_t> start_;
    std::vector<std::size_t> index_;
};

}  // namespace op
