#pragma once
// Writes the state of a VortexFlow into time folders, each written whole or not at all:
//   <time>/vortexElements.vtp  blob centres with circulation, core and peak vorticity Gamma / (pi sigma^2)
//   <time>/panels.vtp          panel midpoints with the slip (the bound sheet), phi and the normal
//   <time>/freeSurface.vtp     under a free surface: the surface panels' midpoints at (x, eta), with eta and Phi
//   <time>/vorticityGrid.vti   with a vorticityGrid: vorticity and velocity on the grid (VorticityGrid.hpp)
//   <time>/uniform/time        the time state
//   <time>/uniform/vortexFlow  the rest of the flow's state, for a restart (VortexRestart.hpp)
// and vortexElements.vtp.series, panels.vtp.series (freeSurface.vtp.series, vorticityGrid.vti.series) for ParaView.
// The series are loaded and their entries after the run's start time dropped (a restart continues them).
#include <filesystem>
#include <optional>

#include "core/time/Time.hpp"
#include "io/series/SeriesFile.hpp"
#include "io/vtk/VtpWriter.hpp"
#include "vortex/case/VorticityGrid.hpp"
#include "vortex/flow/VortexFlow.hpp"

namespace op::vortex {

class VortexOutput {
public:
    // Loads the case's series files and drops their entries after time.startTime().
    explicit VortexOutput(const Time& time, std::optional<VorticityGrid> grid = std::nullopt);
    void write(const Time& time, const VortexFlow& flow);

private:
    std::filesystem::path caseDir_;
    VtpFormat format_;
    std::optional<VorticityGrid> grid_;
    SeriesFile elements_, panels_, surface_, gridSeries_;
};

}  // namespace op::vortex
