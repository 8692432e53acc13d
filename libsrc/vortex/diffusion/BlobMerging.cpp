#include "vortex/diffusion/BlobMerging.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "vortex/case/VortexKeys.hpp"

namespace op::vortex {

std::vector<KeyDescription> mergingKeys() {
    return {
        {.name = "merging",
         .type = "dictionary",
         .meaning = "merge blobs of one sign far from the body (not with particleStrengthExchange)",
         .optional = true},
        {.name = "merging/separation",
         .type = "scalar",
         .fallback = "0.5",
         .range = Range{0.0, 2.0, false, true},
         .units = "-",
         .meaning = "blobs closer than this times their mean core merge"},
        {.name = "merging/bodyDistance",
         .type = "scalar",
         .example = "1.5",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "only blobs farther than this from the body's centre merge"},
    };
}

BlobMerging::BlobMerging(const Dictionary& dict)
    : BlobMerging(vortexSchemesKeys().get<double>(dict, "merging/separation"),
                  vortexSchemesKeys().get<double>(dict, "merging/bodyDistance")) {}

BlobMerging::BlobMerging(double separation, double bodyDistance)
    : separation_(separation), bodyDistance_(bodyDistance) {}

std::size_t BlobMerging::merge(VortexBlobs& blobs, const Vec2& bodyPoint) const {
    // the candidates, binned in square cells of the largest merging distance, sorted by cell
    std::vector<int> candidates;
    double sigmaMax = 0.0;
    const double minDistance2 = bodyDistance_ * bodyDistance_;
    for (std::size_t k = 0; k < blobs.size(); ++k)
        if ((blobs.position[k] - bodyPoint).squaredNorm() > minDistance2 && blobs.circulation[k] != 0.0) {
            candidates.push_back(static_cast<int>(k));
            sigmaMax = std::max(sigmaMax, blobs.core[k]);
        }
    if (candidates.size() < 2) return 0;
    const double cell = separation_ * sigmaMax;
    auto cellOf = [&](const Vec2& x) {
        return std::array<std::int64_t, 2>{static_cast<std::int64_t>(std::floor((x.x() - bodyPoint.x()) / cell)),
                                           static_cast<std::int64_t>(std::floor((x.y() - bodyPoint.y()) / cell))};
    };
    auto key = [](std::int64_t i, std::int64_t j) {  // unsigned: no shifts of negative numbers
        return (static_cast<std::uint64_t>(i) << 32) ^ (static_cast<std::uint64_t>(j) & 0xffffffffULL);
    };
    std::vector<std::pair<std::uint64_t, int>> binned;
    binned.reserve(candidates.size());
    for (int k : candidates) {
        const auto c = cellOf(blobs.position[k]);
        binned.emplace_back(key(c[0], c[1]), k);
    }
    std::sort(binned.begin(), binned.end());

    std::vector<char> used(blobs.size(), 0), removed(blobs.size(), 0);
    std::size_t merged = 0;
    for (const auto& [ignored, i] : binned) {
        if (used[i]) continue;
        const Vec2 xi = blobs.position[i];
        const auto c = cellOf(xi);
        int best = -1;
        double bestDistance2 = 0.0;
        for (std::int64_t di = -1; di <= 1; ++di)
            for (std::int64_t dj = -1; dj <= 1; ++dj) {
                const std::uint64_t k = key(c[0] + di, c[1] + dj);
                auto it = std::lower_bound(binned.begin(), binned.end(), std::make_pair(k, -1));
                for (; it != binned.end() && it->first == k; ++it) {
                    const int j = it->second;
                    if (j == i || used[j] || blobs.circulation[i] * blobs.circulation[j] <= 0.0) continue;
                    const double d2 = (blobs.position[j] - xi).squaredNorm();
                    const double limit = separation_ * 0.5 * (blobs.core[i] + blobs.core[j]);
                    if (d2 < limit * limit && (best < 0 || d2 < bestDistance2)) {
                        best = j;
                        bestDistance2 = d2;
                    }
                }
            }
        if (best < 0) continue;
        const double g1 = blobs.circulation[i], g2 = blobs.circulation[best], gamma = g1 + g2;
        const Vec2 x1 = xi, x2 = blobs.position[best];
        const Vec2 x = (g1 * x1 + g2 * x2) / gamma;
        const double s1 = blobs.core[i], s2 = blobs.core[best];
        const double secondMoment = g1 * (s1 * s1 + (x1 - x).squaredNorm()) + g2 * (s2 * s2 + (x2 - x).squaredNorm());
        blobs.position[i] = x;
        blobs.circulation[i] = gamma;
        blobs.core[i] = std::sqrt(secondMoment / gamma);
        used[i] = used[best] = 1;
        removed[best] = 1;
        ++merged;
    }
    if (merged == 0) return 0;
    // compact, keeping the order of the survivors
    std::size_t out = 0;
    for (std::size_t k = 0; k < blobs.size(); ++k) {
        if (removed[k]) continue;
        blobs.position[out] = blobs.position[k];
        blobs.circulation[out] = blobs.circulation[k];
        blobs.core[out] = blobs.core[k];
        ++out;
    }
    blobs.position.resize(out);
    blobs.circulation.resize(out);
    blobs.core.resize(out);
    return merged;
}

}  // namespace op::vortex
