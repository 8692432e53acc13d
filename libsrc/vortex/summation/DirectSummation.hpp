#pragma once
// Exact Biot-Savart sum over every blob for every target: for small sets and as the reference in tests.
#include "vortex/summation/VelocitySummation.hpp"

namespace op::vortex {

class DirectSummation : public VelocitySummation {
public:
    DirectSummation() = default;
    explicit DirectSummation(const Dictionary&) {}
    void velocities(const VortexBlobs& blobs, const std::vector<Vec2>& targets,
                    std::vector<Vec2>& velocity) const override;
};

}  // namespace op::vortex
