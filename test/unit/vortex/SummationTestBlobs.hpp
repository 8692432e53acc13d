#pragma once
// Blobs for the fast-summation tests (treecode, fast multipole) and the scale of their error bounds.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "vortex/blobs/VortexBlobs.hpp"

namespace op::vortex::summationTest {

// Half uniform in a band, half in a tight cluster (a shed vortex), to exercise deep trees and overlapping cores.
// Cores are `core`, or with `spreadCores` drawn from 0.005 to 0.05 (older blobs have spread), which exercises the
// Gaussian cut-off.
inline VortexBlobs clusteredBlobs(int n, unsigned seed, double core, bool spreadCores = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> box(-1.0, 1.0), gamma(-1.0, 1.0);
    std::normal_distribution<double> cluster(0.0, 0.05);
    VortexBlobs blobs;
    for (int k = 0; k < n; ++k) {
        const Vec2 x = k % 2 ? Vec2(box(rng), 0.5 * box(rng)) : Vec2(0.3 + cluster(rng), -0.2 + cluster(rng));
        const double g = gamma(rng) / n;
        blobs.add(x, g, spreadCores ? 0.005 + 0.045 * std::abs(box(rng)) : core);
    }
    return blobs;
}

// (1/2pi) sum |Gamma_k| / r_k at each target: the scale of the error bounds
inline std::vector<double> boundScale(const VortexBlobs& blobs, const std::vector<Vec2>& targets) {
    std::vector<double> scale(targets.size(), 0.0);
    for (std::size_t i = 0; i < targets.size(); ++i)
        for (std::size_t k = 0; k < blobs.size(); ++k) {
            const double r = (targets[i] - blobs.position[k]).norm();
            if (r > 0.0) scale[i] += std::abs(blobs.circulation[k]) / (2.0 * std::numbers::pi * r);
        }
    return scale;
}

}  // namespace op::vortex::summationTest
