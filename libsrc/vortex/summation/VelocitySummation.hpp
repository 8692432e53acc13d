#pragma once
// The velocity that a set of vortex blobs induces at a set of points (the Biot-Savart sum), selected by name:
// `direct` (exact, O(N M)), `treecode` (multipole expansions, O(N log N)) or `fastMultipole` (multipole and
// local expansions, O(N)), the error of the last two set by their parameters.
#include <memory>
#include <vector>

#include "core/selection/Registry.hpp"
#include "vortex/blobs/VortexBlobs.hpp"

namespace op::vortex {

class VelocitySummation {
public:
    virtual ~VelocitySummation() = default;
    // velocity[i] = sum over blobs of the blob velocity at targets[i]
    virtual void velocities(const VortexBlobs& blobs, const std::vector<Vec2>& targets,
                            std::vector<Vec2>& velocity) const = 0;
};

using VelocitySummationRegistry = Registry<VelocitySummation, const Dictionary&>;

// `summation { type treecode; theta 0.5; order 12; }`
std::unique_ptr<VelocitySummation> selectVelocitySummation(const Dictionary& dict);

}  // namespace op::vortex
