#include "vortex/summation/VelocitySummation.hpp"

namespace op::vortex {

std::unique_ptr<VelocitySummation> selectVelocitySummation(const Dictionary& dict) {
    return VelocitySummationRegistry::select(dict, "type", dict);
}

}  // namespace op::vortex
