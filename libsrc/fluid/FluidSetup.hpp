#pragma once
// Reads a deltaSphFluid case's physics and numerics into a FluidScene: constant/g, constant/fluidProperties and
// system/sphSchemes, each key described in gravityKeys(), fluidPropertiesKeys() and sphSchemesKeys() (FluidSetup.cpp,
// the damping zones' in DampingZone.hpp), which `deltaSphFluid -doc NAME` prints.
#include <array>
#include <filesystem>
#include <string>

#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"
#include "fluid/DampingZone.hpp"
#include "fluid/FluidScene.hpp"
#include "fluid/ParticleShifting.hpp"

namespace op {

struct FluidNumerics {
    std::string integrator = "symplectic";
    // The rates record the energy exchanges (FluidScene.hpp's FluidPower) only for a case that asks for them: an
    // energyBudget function object in controlDict's functions (energyBudgetRequested below).
    bool energyBudget = false;
    int eulerEvery = 40;  // Verlet: every n-th step is an Euler step
    double skinFraction = 0.1;
    int cellsPerRadius = 1;  // sphSchemes' neighbourSearch/cellsPerRadius
    bool hydrostaticInit = false;
    double freeSurfaceLevel = 0;  // NaN-free: 0 means "the top of the fluid"
    bool hasDomain = false;
    std::array<double, 3> domainMin{}, domainMax{};
    std::array<bool, 3> periodic{};  // axes of the domain that wrap round
    ShiftingSettings shifting;
    std::vector<DampingZone> damping;  // constant/fluidProperties damping { } (DampingZone.hpp)
};

struct FluidCaseDictionaries {
    Dictionary g, fluidProperties, sphSchemes;
    static FluidCaseDictionaries read(const std::filesystem::path& caseDir);
    void checkUnused() const;
};

const KeyReference& gravityKeys();
const KeyReference& fluidPropertiesKeys();
const KeyReference& sphSchemesKeys();

template <int Dim>
Vec<Dim> readGravity(const Dictionary& g);
template <int Dim>
void readFluidProperties(const Dictionary& fp, double gMag, FluidParameters& p, FluidNumerics& num);
void readSphSchemes(const Dictionary& sc, double dx, int dimension, FluidParameters& p, FluidNumerics& num);

// Fills scene.parameters and scene.gravity from the dictionaries; dx is the particle spacing of the case
// (constant/particles/particleInfo). Returns the numerical choices that are not per-pair parameters.
template <int Dim>
FluidNumerics readFluidSettings(const FluidCaseDictionaries& dicts, double dx, FluidScene<Dim>& scene);

// Whether controlDict's functions { } hold a function object of this type (an enabled one).
bool functionObjectRequested(const Dictionary& functions, const std::string& type);

}  // namespace op
