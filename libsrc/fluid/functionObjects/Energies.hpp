#pragma once
// type energies;   optional: reference (x y);
// The energy budget of the fluid particles, to check that a run conserves or dissipates as it should:
//   kinetic       sum 0.5 m |u|^2
//   potential     sum -m g . x, relative to its value at the first execution, or -m g . (x - reference)
//   compressible  sum m e(rho), e(rho) = integral from rho0 to rho of p(r)/r^2 dr (the elastic energy the
//                 weakly compressible fluid stores; see compressibleEnergyPerMass)
//   total         their sum
//   mass          sum m (constant unless particles leave the domain)
// postProcessing/<name>/<startTime>/energies.dat: Time kinetic potential compressible total mass
#include <optional>
#include <string>

#include "fluid/FluidScene.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"

namespace op {

// The integral of p(r)/r^2 from rho0 to rho for the equation of state, in closed form:
//   linear: c0^2 (ln(rho/rho0) + rho0/rho - 1) + p0 (1/rho0 - 1/rho)
//   tait:   B/((gamma-1) rho0) ((rho/rho0)^(gamma-1) - 1) + (p0 - B)(1/rho0 - 1/rho)
double compressibleEnergyPerMass(const EquationOfState& eos, double rho);

struct FluidEnergies {
    double kinetic = 0, potential = 0, compressible = 0, mass = 0;
    double total() const { return kinetic + potential + compressible; }
};

// The fluid particles' energies now, the potential -m g . (x - reference); `who` names the function object in the
// error for a missing field.
template <int Dim>
FluidEnergies fluidEnergies(const FluidScene<Dim>& scene, const Vec<Dim>& reference, const std::string& who);

template <int Dim>
class Energies : public FunctionObject<FluidScene<Dim>> {
public:
    Energies(const std::string& name, const Dictionary& dict, const Time& time);

    void execute(const Time& time, const FluidScene<Dim>& scene) override;

    // The potential energy is absolute here: -m g . (x - reference), reference 0 if none was given.
    FluidEnergies compute(const FluidScene<Dim>& scene) const;

private:
    Vec<Dim> reference_ = Vec<Dim>::Zero();
    bool relative_ = true;
    double initialPotential_ = 0;
    std::optional<OutputFile> file_;
};

}  // namespace op
