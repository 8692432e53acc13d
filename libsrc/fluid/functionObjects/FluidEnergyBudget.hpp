#pragma once
// type energyBudget;   (deltaSphFluid, and fsiCoupled's fluid)
// Where the fluid's energy went: postProcessing/<name>/<startTime>/energy.dat with columns
//   Time kinetic potential compressible wall structure viscous diffusion damping shifting residual
// kinetic, potential and compressible are the changes since the start (Energies.hpp's definitions); wall, structure,
// viscous and diffusion are the time integrals from the start of the exchanges the rates give (FluidScene.hpp's
// FluidPower: the walls' and bodies' work, a deforming structure's, the viscous dissipation, the density
// diffusion's), damping what the damping zones took, shifting the potential energy the shifts gave;
//   residual = (kinetic + potential + compressible - the works) / scale,
// scale the largest magnitude any of these columns has reached so far: the relative gap the budget leaves (the time
// integration's error, and what no column counts). The SPS closure's dissipation is not counted: refused with it.
// In fsiCoupled the coupled system's budget follows, the structure's terms as the solid's energyBudget has them:
//   solidKinetic solidElastic solidPlastic solidViscous solidContact solidExternal fluidOnSolid interface
//   coupledResidual
// (changes and integrals since the start; solidExternal the work on the structure other than the fluid's: clamps,
// gravity, moorings; fluidOnSolid the fluid's work on it; interface = structure + fluidOnSolid, the energy the
// interface made, negative where it lost some: the structure's images do work on the fluid at their own velocity,
// which over a fluid step is not the solid particles' own);
//   coupledResidual = (fluid's change + solidKinetic + solidElastic + solidPlastic + solidViscous + solidContact
//                      - wall - viscous - diffusion - damping - shifting - solidExternal - interface) / scale,
// scale the largest magnitude of all the columns so far.
#include <optional>

#include "fluid/FluidScene.hpp"
#include "fluid/functionObjects/Energies.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"

namespace op {

template <int Dim>
class FluidEnergyBudget : public FunctionObject<FluidScene<Dim>> {
public:
    FluidEnergyBudget(const std::string& name, const Dictionary& dict, const Time& time);
    void start(const Time& time, const FluidScene<Dim>& scene) override;
    void execute(const Time& time, const FluidScene<Dim>& scene) override;

private:
    FluidEnergies start_;
    FluidEnergyTotals totals0_;
    StructureEnergy structure0_;
    double scale_ = 0, coupledScale_ = 0;
    std::optional<OutputFile> file_;
};

}  // namespace op
