#pragma once
// type energyBudget;
// Where the work of the loading went: postProcessing/<name>/<startTime>/energy.dat with columns
//   Time kinetic elastic plastic viscous contact external residual load
// kinetic and elastic are the state now (elastic: sum V (s:s / 4G + p^2 / 2K)), plastic, viscous (artificial
// viscosity), contact (penalty springs, damping, friction) and external (the work the clamped and prescribed
// particles did) are time integrals from the start; residual = (external - the rest, changes since the start) /
// max(external, the largest of the others), the relative gap the budget leaves; load is the externalForce's share
// of external (fsiCoupled: the fluid's work on the structure).
#include <optional>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class EnergyBudget : public FunctionObject<SolidScene<Dim>> {
public:
    EnergyBudget(const std::string& name, const Dictionary& dict, const Time& time);
    void start(const Time& time, const SolidScene<Dim>& scene) override;
    void execute(const Time& time, const SolidScene<Dim>& scene) override;

    static double kineticEnergy(const SolidScene<Dim>& scene);
    static double elasticEnergy(const SolidScene<Dim>& scene);

private:
    double kinetic0_ = 0, elastic0_ = 0;
    SolidEnergyTotals totals0_;
    std::optional<OutputFile> file_;
};

}  // namespace op
