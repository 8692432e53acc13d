#pragma once
// The key references of vortexPlate's dictionaries (VortexCase.cpp assembles them from the descriptions
// beside each reader: FlatPlate.cpp, Circle.cpp, BodyMotion.cpp, and system/vortexSchemes' models): `vortexPlate -doc
// bodyProperties`, `vortexPlate -doc vortexSchemes`.
#include <vector>

#include "core/dictionary/KeyReference.hpp"

namespace op::vortex {

const KeyReference& bodyPropertiesKeys();         // constant/bodyProperties: body { } and motion { }
const KeyReference& vortexFluidPropertiesKeys();  // constant/fluidProperties: rho, nu
const KeyReference& vortexSchemesKeys();          // system/vortexSchemes

std::vector<KeyDescription> flatPlateKeys();   // FlatPlate.cpp
std::vector<KeyDescription> circleKeys();      // Circle.cpp
std::vector<KeyDescription> bodyMotionKeys();  // BodyMotion.cpp
// system/vortexSchemes' sub-dictionaries, each beside its reader
std::vector<KeyDescription> summationKeys();          // VelocitySummation.cpp
std::vector<KeyDescription> vorticityCreationKeys();  // FaceVortexSheet.cpp
std::vector<KeyDescription> diffusionKeys();          // CoreSpreading.cpp and ParticleStrengthExchange.cpp
std::vector<KeyDescription> exchangeKeys();           // ParticleStrengthExchange.cpp
std::vector<KeyDescription> freeSurfaceKeys();        // FreeSurface.cpp
std::vector<KeyDescription> mergingKeys();            // BlobMerging.cpp
std::vector<KeyDescription> vorticityGridKeys();      // VorticityGrid.cpp

}  // namespace op::vortex
