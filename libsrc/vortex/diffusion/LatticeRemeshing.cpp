#include "vortex/diffusion/LatticeRemeshing.hpp"

#include <algorithm>
#include <vector>

namespace op::vortex {

namespace {

struct Contribution {
    long i, j;
    double gamma;
};

}  // namespace

RemeshReport remeshOntoLattice(VortexBlobs& blobs, double spacing, double core, double dropThreshold) {
    RemeshReport report;
    report.before = blobs.size();
    // every blob gives to the 4 x 4 lattice points around it
    std::vector<Contribution> parts;
    parts.reserve(16 * blobs.size());
    for (std::size_t k = 0; k < blobs.size(); ++k) {
        const double u = blobs.position[k].x() / spacing, v = blobs.position[k].y() / spacing;
        const long i0 = static_cast<long>(std::floor(u)), j0 = static_cast<long>(std::floor(v));
        double wx[4], wz[4];
        for (int a = 0; a < 4; ++a) {
            wx[a] = m4Prime(u - static_cast<double>(i0 - 1 + a));
            wz[a] = m4Prime(v - static_cast<double>(j0 - 1 + a));
        }
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) parts.push_back({i0 - 1 + a, j0 - 1 + b, blobs.circulation[k] * wx[a] * wz[b]});
    }
    // stable: each lattice point sums its contributions in blob order, so a run repeats bit for bit
    std::stable_sort(parts.begin(), parts.end(), [](const Contribution& p, const Contribution& q) {
        return p.i < q.i || (p.i == q.i && p.j < q.j);
    });
    std::vector<Contribution> lattice;
    for (const Contribution& p : parts) {
        if (!lattice.empty() && lattice.back().i == p.i && lattice.back().j == p.j)
            lattice.back().gamma += p.gamma;
        else
            lattice.push_back(p);
    }

    double largest = 0.0;
    for (const Contribution& p : lattice) largest = std::max(largest, std::abs(p.gamma));
    const double threshold = dropThreshold * largest;
    VortexBlobs kept;
    double keptMagnitude = 0.0;
    for (const Contribution& p : lattice) {
        if (std::abs(p.gamma) < threshold || p.gamma == 0.0) {
            ++report.dropped;
            report.discarded += p.gamma;
            report.discardedMagnitude += std::abs(p.gamma);
            continue;
        }
        kept.add(Vec2(static_cast<double>(p.i) * spacing, static_cast<double>(p.j) * spacing), p.gamma, core);
        keptMagnitude += std::abs(p.gamma);
    }
    if (keptMagnitude > 0.0 && report.discarded != 0.0) {
        const double share = report.discarded / keptMagnitude;
        for (double& g : kept.circulation) g += share * std::abs(g);
    }
    report.after = kept.size();
    blobs = std::move(kept);
    return report;
}

}  // namespace op::vortex
