#pragma once
// The key reference of constant/solidProperties (sphSolidFoam -doc solidProperties): each part described beside the
// code that reads it (SolidSetup.cpp: density, constraints, bodies, contact, symmetry planes; ElasticConstants.cpp;
// ConstitutiveModel.cpp and VonMisesPlasticity.cpp; SolidMooring.cpp with fluid/rigid/MooringLine.hpp's line keys;
// PanelPressureLoad.cpp), assembled in SolidSetup.cpp.
#include <string>
#include <vector>

#include "core/dictionary/KeyReference.hpp"

namespace op {

const KeyReference& solidPropertiesKeys();
// Reads every key of a constant/solidProperties as the solvers do, without the particles (the reference's reader).
void readSolidPropertiesKeys(const Dictionary& solidProperties);

// The parts, each with its keys' paths under `prefix` ("materials/<material>/" ...).
std::vector<KeyDescription> elasticConstantsKeys(const std::string& prefix);   // ElasticConstants.cpp
std::vector<KeyDescription> constitutiveModelKeys(const std::string& prefix);  // ConstitutiveModel.cpp
std::vector<KeyDescription> vonMisesKeys(const std::string& prefix);           // VonMisesPlasticity.cpp
std::vector<KeyDescription> solidMooringKeys();                                // SolidMooring.cpp
std::vector<KeyDescription> panelPressureLoadKeys();                           // PanelPressureLoad.cpp

}  // namespace op
