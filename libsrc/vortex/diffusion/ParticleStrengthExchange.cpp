#include "vortex/diffusion/ParticleStrengthExchange.hpp"

#include "vortex/case/VortexKeys.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "core/Error.hpp"
#include "vortex/blobs/BlobKernel.hpp"

namespace op::vortex {

static const bool registered = DiffusionRegistry::add<ParticleStrengthExchange>("particleStrengthExchange");

std::vector<KeyDescription> exchangeKeys() {
    const ExchangeSettings defaults;
    return {
        {.name = "diffusion/remeshSpacing",
         .type = "scalar",
         .example = "0.02",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "the lattice spacing h: each blob's area h^2 in the exchange, and where remeshing puts them",
         .onlyWith = "particleStrengthExchange"},
        {.name = "diffusion/remeshInterval",
         .type = "integer",
         .fallback = std::to_string(defaults.remeshInterval),
         .range = atLeast(0),
         .units = "-",
         .meaning = "steps between remeshes onto the lattice (0: never)",
         .onlyWith = "particleStrengthExchange"},
        {.name = "diffusion/coreRatio",
         .type = "scalar",
         .fallback = "1.2",
         .range = between(0.5, 4.0),
         .units = "-",
         .meaning = "sigma / h of the remeshed blobs (below 0.5 the Gaussians no longer overlap and the quadrature "
                    "fails)",
         .onlyWith = "particleStrengthExchange"},
        {.name = "diffusion/dropThreshold",
         .type = "scalar",
         .fallback = "1e-6",
         .range = between(0.0, 0.1),
         .units = "-",
         .meaning = "lattice points with |Gamma| below this times the largest are dropped at a remesh",
         .onlyWith = "particleStrengthExchange"},
    };
}

namespace {

ExchangeSettings readSettings(const Dictionary& dict) {
    const KeyReference& keys = vortexSchemesKeys();
    ExchangeSettings s;
    s.spacing = keys.get<double>(dict, "diffusion/remeshSpacing");
    s.remeshInterval = keys.get<int>(dict, "diffusion/remeshInterval");
    s.coreRatio = keys.get<double>(dict, "diffusion/coreRatio");
    s.dropThreshold = keys.get<double>(dict, "diffusion/dropThreshold");
    return s;
}

// Blobs sorted into square cells of side `size`: every pair closer than `size` is in the same or adjacent cells.
struct CellList {
    struct Cell {
        long i, j;
        std::size_t begin, end;  // in `order`
    };
    std::vector<std::size_t> order;
    std::vector<Cell> cells;  // sorted by (i, j)

    CellList(const std::vector<Vec2>& x, double size) {
        std::vector<std::pair<std::pair<long, long>, std::size_t>> keyed(x.size());
        for (std::size_t k = 0; k < x.size(); ++k)
            keyed[k] = {
                {static_cast<long>(std::floor(x[k].x() / size)), static_cast<long>(std::floor(x[k].y() / size))}, k};
        std::sort(keyed.begin(), keyed.end());
        order.resize(x.size());
        for (std::size_t k = 0; k < x.size(); ++k) {
            order[k] = keyed[k].second;
            const auto [i, j] = keyed[k].first;
            if (cells.empty() || cells.back().i != i || cells.back().j != j) cells.push_back({i, j, k, k});
            cells.back().end = k + 1;
        }
    }
    const Cell* find(long i, long j) const {
        auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(i, j),
                                   [](const Cell& c, const auto& key) { return std::make_pair(c.i, c.j) < key; });
        return it != cells.end() && it->i == i && it->j == j ? &*it : nullptr;
    }
};

}  // namespace

ParticleStrengthExchange::ParticleStrengthExchange(const Dictionary& dict)
    : ParticleStrengthExchange(readSettings(dict)) {}

ParticleStrengthExchange::ParticleStrengthExchange(ExchangeSettings settings) : settings_(settings) {
    if (!(settings_.spacing > 0.0))
        throw FatalError("internal: particleStrengthExchange needs a remeshing spacing > 0");
}

void ParticleStrengthExchange::exchangeRates(const VortexBlobs& blobs, const std::vector<double>& gamma,
                                             std::vector<double>& rate) const {
    rate.assign(blobs.size(), 0.0);
    if (blobs.size() == 0) return;
    const double widest = *std::max_element(blobs.core.begin(), blobs.core.end());
    const double reach = blobVorticityCutoff * widest;
    const CellList list(blobs.position, reach);
    const double area = settings_.spacing * settings_.spacing;
    const double cut2 = blobVorticityCutoff * blobVorticityCutoff;
    // each pair once: a cell with itself (j after i) and with those of its 8 neighbours that sort after it
    auto exchange = [&](std::size_t a, std::size_t b) {
        const double e2 = 0.5 * (blobs.core[a] * blobs.core[a] + blobs.core[b] * blobs.core[b]);
        const double r2 = (blobs.position[a] - blobs.position[b]).squaredNorm();
        if (r2 > cut2 * e2) return;
        const double flux = 4.0 * area / (std::numbers::pi * e2 * e2) * std::exp(-r2 / e2) * (gamma[b] - gamma[a]);
        rate[a] += flux;
        rate[b] -= flux;
    };
    for (const CellList::Cell& c : list.cells) {
        for (std::size_t p = c.begin; p < c.end; ++p)
            for (std::size_t q = p + 1; q < c.end; ++q) exchange(list.order[p], list.order[q]);
        for (long di = -1; di <= 1; ++di)
            for (long dj = -1; dj <= 1; ++dj) {
                if (di < 0 || (di == 0 && dj <= 0)) continue;
                const CellList::Cell* n = list.find(c.i + di, c.j + dj);
                if (!n) continue;
                for (std::size_t p = c.begin; p < c.end; ++p)
                    for (std::size_t q = n->begin; q < n->end; ++q) exchange(list.order[p], list.order[q]);
            }
    }
}

void ParticleStrengthExchange::diffuse(VortexBlobs& blobs, double nu, double dt) {
    ++steps_;
    remeshedLastStep_ = false;
    if (nu > 0.0 && blobs.size() > 0) {
        const double narrowest = *std::min_element(blobs.core.begin(), blobs.core.end());
        const double number = nu * dt / (narrowest * narrowest);
        if (number > 0.5)
            throw FatalError("particleStrengthExchange: nu deltaT / sigma^2 = " + std::to_string(number) +
                             " exceeds 1/2, the stability limit of the explicit exchange (smallest core " +
                             std::to_string(narrowest) + " m); reduce deltaT or enlarge remeshSpacing or coreRatio");
        // Heun: both stages' rates sum to zero, so the circulation is kept
        std::vector<double> r1, r2;
        exchangeRates(blobs, blobs.circulation, r1);
        std::vector<double> predicted = blobs.circulation;
        for (std::size_t k = 0; k < blobs.size(); ++k) predicted[k] += nu * dt * r1[k];
        exchangeRates(blobs, predicted, r2);
        for (std::size_t k = 0; k < blobs.size(); ++k) blobs.circulation[k] += 0.5 * nu * dt * (r1[k] + r2[k]);
    }
    // Lattice points inside the body are left there: VortexFlow::step pushes every blob out after diffusion.
    if (settings_.remeshInterval > 0 && steps_ % settings_.remeshInterval == 0 && blobs.size() > 0) {
        lastRemesh_ = remeshOntoLattice(blobs, settings_.spacing, settings_.coreRatio * settings_.spacing,
                                        settings_.dropThreshold);
        remeshedLastStep_ = true;
    }
}

std::string ParticleStrengthExchange::lastStepReport() const {
    if (!remeshedLastStep_) return {};
    std::ostringstream s;
    s << "Remeshed " << lastRemesh_.before << " vortex elements onto " << lastRemesh_.after << " lattice points ("
      << lastRemesh_.dropped << " dropped below " << settings_.dropThreshold
      << " of the largest |Gamma|: " << lastRemesh_.discardedMagnitude << " m^2/s of |Gamma|, net "
      << lastRemesh_.discarded << " m^2/s given to the kept points)";
    return s.str();
}

}  // namespace op::vortex
