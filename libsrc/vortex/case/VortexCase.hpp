#pragma once
// Reads a vortexPlate case into a VortexFlow: constant/fluidProperties (rho, nu), constant/bodyProperties
// (body { type flatPlate; ... } and motion { type heave; ... }) and system/vortexSchemes (summation,
// vorticityCreation, diffusion, nascentCore, releaseHeight, freeSurface { type none | linear; ... }, see
// freeSurface/FreeSurface.hpp, and the optional output grid vorticityGrid { min (x z); max (x z);
// cells (nx nz); }, see case/VorticityGrid.hpp). Every key is checked, so a misspelt key
// or an impossible value stops the run before anything is written.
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

VortexCase readVortexCase(const std::filesystem::path& caseDir, double startTime);

}  // namespace op::vortex
