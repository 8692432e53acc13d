#include "vortex/case/VorticityGrid.hpp"

#include "vortex/case/VortexKeys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "core/Error.hpp"
#include "vortex/blobs/BlobKernel.hpp"

namespace op::vortex {

VorticityGrid::VorticityGrid(const Vec2& min, const Vec2& max, int nx, int nz)
    : min_(min),
      max_(max),
      spacing_((max.x() - min.x()) / nx, (max.y() - min.y()) / nz),
      nx_(static_cast<std::size_t>(nx)),
      nz_(static_cast<std::size_t>(nz)) {
    if (nx < 1 || nz < 1) throw InputError("the vorticity grid needs at least one cell per direction");
    if (!(max.x() > min.x() && max.y() > min.y())) throw InputError("the vorticity grid needs max > min");
}

std::vector<KeyDescription> vorticityGridKeys() {
    return {
        {.name = "vorticityGrid",
         .type = "dictionary",
         .meaning = "output: the vorticity and velocity on a grid, <time>/vorticityGrid.vti",
         .optional = true},
        {.name = "vorticityGrid/min",
         .type = "vector",
         .example = "(-1.01 -1.76)",
         .units = "m",
         .meaning = "the grid's lower corner (x z)"},
        {.name = "vorticityGrid/max",
         .type = "vector",
         .example = "(1.01 -0.24)",
         .units = "m",
         .meaning = "the grid's upper corner (x z), above min in both"},
        {.name = "vorticityGrid/cells",
         .type = "list",
         .example = "(101 76)",
         .units = "-",
         .meaning = "the cell counts (nx nz), each >= 1"},
    };
}

VorticityGrid VorticityGrid::fromDictionary(const Dictionary& dict) {
    const KeyReference& keys = vortexSchemesKeys();
    const Vec2 min = keys.get<Vec2>(dict, "vorticityGrid/min"), max = keys.get<Vec2>(dict, "vorticityGrid/max");
    const std::vector<int> cells = keys.get<std::vector<int>>(dict, "vorticityGrid/cells");
    if (!(max.x() > min.x() && max.y() > min.y())) dict.failAt("max", "must exceed min in x and in z");
    if (cells.size() != 2 || cells[0] < 1 || cells[1] < 1)
        dict.failAt("cells", "must be two cell counts (nx nz), each >= 1");
    return VorticityGrid(min, max, cells[0], cells[1]);
}

Vec2 VorticityGrid::point(std::size_t i, std::size_t k) const {
    // the last point is max itself, not min + n * spacing (which may miss it by round-off)
    const double x = i == nx_ ? max_.x() : min_.x() + static_cast<double>(i) * spacing_.x();
    const double z = k == nz_ ? max_.y() : min_.y() + static_cast<double>(k) * spacing_.y();
    return {x, z};
}

std::vector<Vec2> VorticityGrid::points() const {
    std::vector<Vec2> p;
    p.reserve(size());
    for (std::size_t k = 0; k <= nz_; ++k)
        for (std::size_t i = 0; i <= nx_; ++i) p.push_back(point(i, k));
    return p;
}

ImageGrid VorticityGrid::image() const {
    ImageGrid g;
    g.origin = {min_.x(), min_.y(), 0.0};
    // the z spacing is never used (one point thick); the x spacing keeps the cells' aspect if a reader shows it
    g.spacing = {spacing_.x(), spacing_.y(), spacing_.x()};
    g.points = {nx_ + 1, nz_ + 1, 1};
    return g;
}

std::string VorticityGrid::description() const {
    std::ostringstream s;
    s << "Vorticity grid: x " << min_.x() << " .. " << max_.x() << " m, z " << min_.y() << " .. " << max_.y() << " m, "
      << nx_ << " x " << nz_ << " cells of " << spacing_.x() << " x " << spacing_.y() << " m, " << size()
      << " points (<time>/vorticityGrid.vti at each write)";
    return s.str();
}

std::vector<double> VorticityGrid::vorticity(const VortexBlobs& blobs) const {
    // Each row of points gathers the blobs whose cutoff disc reaches it, in blob order, so the rows are summed in
    // parallel and the result does not depend on the number of threads.
    const std::size_t nxp = nx_ + 1, nzp = nz_ + 1;
    std::vector<std::vector<std::uint32_t>> rows(nzp);
    auto range = [](double centre, double radius, double lo, double h, std::size_t n, long& first, long& last) {
        first = std::max(0L, static_cast<long>(std::ceil((centre - radius - lo) / h)));
        last = std::min(static_cast<long>(n) - 1, static_cast<long>(std::floor((centre + radius - lo) / h)));
    };
    for (std::size_t b = 0; b < blobs.size(); ++b) {
        long k0, k1;
        range(blobs.position[b].y(), blobVorticityCutoff * blobs.core[b], min_.y(), spacing_.y(), nzp, k0, k1);
        for (long k = k0; k <= k1; ++k) rows[k].push_back(static_cast<std::uint32_t>(b));
    }
    std::vector<double> w(size(), 0.0);
    const long n = static_cast<long>(nzp);
#pragma omp parallel for schedule(dynamic, 4)
    for (long k = 0; k < n; ++k) {
        const double z = point(0, static_cast<std::size_t>(k)).y();
        for (std::uint32_t b : rows[k]) {
            const Vec2& c = blobs.position[b];
            const double sigma = blobs.core[b], radius = blobVorticityCutoff * sigma;
            const double dz2 = (z - c.y()) * (z - c.y());
            long i0, i1;
            range(c.x(), radius, min_.x(), spacing_.x(), nxp, i0, i1);
            for (long i = i0; i <= i1; ++i) {
                const double dx = point(static_cast<std::size_t>(i), 0).x() - c.x();
                w[static_cast<std::size_t>(k) * nxp + static_cast<std::size_t>(i)] +=
                    blobVorticity(dx * dx + dz2, blobs.circulation[b], sigma);
            }
        }
    }
    return w;
}

std::vector<Vec2> VorticityGrid::velocity(const VortexFlow& flow) const {
    const double t = flow.time();
    const BoundaryState b = flow.solveBoundary(t, flow.blobs());
    std::vector<Vec2> u;
    flow.velocities(points(), t, b, u);
    return u;
}

std::vector<ImageArray> VorticityGrid::arrays(const VortexFlow& flow) const {
    ImageArray w{"vorticity", 1, vorticity(flow.blobs())};
    const std::vector<Vec2> u = velocity(flow);
    ImageArray v{"velocity", 3, std::vector<double>(3 * u.size(), 0.0)};
    for (std::size_t p = 0; p < u.size(); ++p) {
        v.values[3 * p] = u[p].x();
        v.values[3 * p + 1] = u[p].y();
    }
    return {std::move(w), std::move(v)};
}

}  // namespace op::vortex
