#pragma once
// The key references of vortexPlate's constant dictionaries (VortexCase.cpp assembles them from the descriptions
// beside each reader: FlatPlate.cpp, Circle.cpp, BodyMotion.cpp): `vortexPlate -doc bodyProperties`.
#include <vector>

#include "core/dictionary/KeyReference.hpp"

namespace op::vortex {

const KeyReference& bodyPropertiesKeys();         // constant/bodyProperties: body { } and motion { }
const KeyReference& vortexFluidPropertiesKeys();  // constant/fluidProperties: rho, nu

std::vector<KeyDescription> flatPlateKeys();   // FlatPlate.cpp
std::vector<KeyDescription> circleKeys();      // Circle.cpp
std::vector<KeyDescription> bodyMotionKeys();  // BodyMotion.cpp

}  // namespace op::vortex
