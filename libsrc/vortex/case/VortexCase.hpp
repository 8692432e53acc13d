#pragma once
// Reads a vortexPlate case into a VortexFlow: constant/fluidProperties (rho, nu), constant/bodyProperties
// (body { type flatPlate; ... } and motion { type heave; ... }) and system/vortexSchemes (summation,
// vorticityCreation, diffusion, nascentCore, releaseHeight, freeSurface { type none | linear; ... }, see
// freeSurface/FreeSurface.hpp, and the optional output grid vorticityGrid { min (x z); max (x z);
// cells (nx nz); }, see case/VorticityGrid.hpp); every key described beside its reader (vortexPlate -doc NAME).
// Every key is checked, so a misspelt key or an impossible value stops the run before anything is written.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "vortex/case/VorticityGrid.hpp"
#include "vortex/flow/VortexFlow.hpp"

namespace op::vortex {

struct VortexCase {
    std::unique_ptr<VortexFlow> flow;
    std::optional<VorticityGrid> grid;  // absent: no grid output
    std::string summary;                // one line per model, for the log
};

// constant/fluidProperties: rho and nu (vortexFluidPropertiesKeys(), VortexKeys.hpp).
VortexFlowParameters readVortexFluid(const Dictionary& fluid);

// system/vortexSchemes, every model read and checked (vortexSchemesKeys(), VortexKeys.hpp); the checks across
// files (a body that must stay in the tank, merging against the diffusion) are readVortexCase's.
struct VortexSchemes {
    std::unique_ptr<VelocitySummation> summation;
    std::unique_ptr<VorticityCreation> creation;
    std::unique_ptr<Diffusion> diffusion;
    std::unique_ptr<FreeSurface> freeSurface;  // none: unbounded fluid
    std::unique_ptr<BlobMerging> merging;      // none unless given
    std::optional<VorticityGrid> grid;
    double core = 0.0, releaseHeight = 0.0;
    bool excludeInteriorVorticity = true, pressureForce = false;
};
VortexSchemes readVortexSchemes(const Dictionary& schemes);

VortexCase readVortexCase(const std::filesystem::path& caseDir, double startTime);

}  // namespace op::vortex
