#pragma once
// Lagrangian vortex elements: Gaussian blobs with position, circulation and core radius, stored as arrays.
// Circulation is positive counter-clockwise in the (x, z) plane (x to the right, z up). A blob of core sigma
// carries the vorticity Gamma / (pi sigma^2) exp(-r^2 / sigma^2) and induces the velocity
//   u = Gamma / (2 pi r^2) (-r_z, r_x) (1 - exp(-r^2 / sigma^2)),
// which is the Lamb-Oseen vortex at the time t with sigma^2 = 4 nu t.
#include <vector>

#include "core/Vector.hpp"

namespace op::vortex {

struct VortexBlobs {
    std::vector<Vec2> position;
    std::vector<double> circulation;
    std::vector<double> core;  // sigma

    std::size_t size() const { return position.size(); }
    void add(const Vec2& x, double gamma, double sigma) {
        position.push_back(x);
        circulation.push_back(gamma);
        core.push_back(sigma);
    }
    void erase(std::size_t i) {  // swap with the last: order is not meaningful
        position[i] = position.back();
        circulation[i] = circulation.back();
        core[i] = core.back();
        position.pop_back();
        circulation.pop_back();
        core.pop_back();
    }
    double totalCirculation() const {
        double sum = 0.0;
        for (double g : circulation) sum += g;
        return sum;
    }
};

}  // namespace op::vortex
