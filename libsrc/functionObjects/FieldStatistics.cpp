// Registers fieldStatistics for the particle sets of both dimensions.
#include "functionObjects/FieldStatistics.hpp"

namespace op {

namespace {
const bool registered = FunctionObjectRegistry<ParticleSet<2>>::add<FieldStatistics<2>>("fieldStatistics") &&
                        FunctionObjectRegistry<ParticleSet<3>>::add<FieldStatistics<3>>("fieldStatistics");
}

}  // namespace op
