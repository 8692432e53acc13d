#include "vortex/panels/BodyContour.hpp"

namespace op::vortex {

std::unique_ptr<BodyShape> selectBodyShape(const Dictionary& bodyDict) {
    return BodyShapeRegistry::select(bodyDict, "type", bodyDict);
}

}  // namespace op::vortex
