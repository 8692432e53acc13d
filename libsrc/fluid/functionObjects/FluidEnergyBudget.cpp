#include "fluid/functionObjects/FluidEnergyBudget.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& energyBudgetKeys() {
    static const KeyReference& reference =
        addFunctionObjectKeys("energyBudget",
                              "Where the fluid's released energy went: the walls' work, viscosity, diffusion, damping "
                              "and shifting (in fsiCoupled the structure's terms too)",
                              {"deltaSphFluid", "fsiCoupled"}, {}, constructs<FluidEnergyBudget<2>>());
    return reference;
}

}  // namespace

template <int Dim>
FluidEnergyBudget<Dim>::FluidEnergyBudget(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time) {}

template <int Dim>
void FluidEnergyBudget<Dim>::start(const Time& time, const FluidScene<Dim>& scene) {
    if (scene.parameters.sps)
        throw InputError(time.controlDictPath().string() + ": function object '" + this->name() +
                         "' (energyBudget) does not count the SPS closure's dissipation yet (system/sphSchemes "
                         "turbulence); without it the budget would not close");
    if (!scene.energyRecorded)
        throw InputError(time.controlDictPath().string() + ": function object '" + this->name() +
                         "' (energyBudget): the solver was not asked to record the fluid's energy exchanges "
                         "(FluidNumerics::energyBudget; the applications set it from controlDict's functions)");
    start_ = fluidEnergies<Dim>(scene, Vec<Dim>::Zero(), this->name());
    totals0_ = scene.energy;
    if (scene.structureEnergy) structure0_ = scene.structureEnergy();
    const char* unit = Dim == 2 ? "[J/m]" : "[J]";
    std::string header = "Time[s]";
    for (const char* c :
         {"kinetic", "potential", "compressible", "wall", "structure", "viscous", "diffusion", "damping", "shifting"})
        header += std::string("\t") + c + unit;
    header += "\tresidual[-]";
    if (scene.structureEnergy) {
        for (const char* c : {"solidKinetic", "solidElastic", "solidPlastic", "solidViscous", "solidContact",
                              "solidExternal", "fluidOnSolid", "interface"})
            header += std::string("\t") + c + unit;
        header += "\tcoupledResidual[-]";
    }
    file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "energy.dat", header);
    execute(time, scene);
}

template <int Dim>
void FluidEnergyBudget<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    if (!file_) return;
    const FluidEnergies e = fluidEnergies<Dim>(scene, Vec<Dim>::Zero(), this->name());
    const FluidEnergyTotals& t = scene.energy;
    const double kinetic = e.kinetic - start_.kinetic, potential = e.potential - start_.potential,
                 compressible = e.compressible - start_.compressible;
    const double wall = t.wall - totals0_.wall, structure = t.structure - totals0_.structure,
                 viscous = t.viscous - totals0_.viscous, diffusion = t.diffusion - totals0_.diffusion,
                 damping = t.damping - totals0_.damping, shifting = t.shifting - totals0_.shifting;
    for (const double v : {kinetic, potential, compressible, wall, structure, viscous, diffusion, damping, shifting})
        scale_ = std::max(scale_, std::abs(v));
    const double gap =
        kinetic + potential + compressible - (wall + structure + viscous + diffusion + damping + shifting);
    std::ostream& out = file_->stream();
    out << time.value();
    for (const double v : {kinetic, potential, compressible, wall, structure, viscous, diffusion, damping, shifting,
                           scale_ > 0 ? gap / scale_ : 0.0})
        out << '\t' << v;
    if (scene.structureEnergy) {
        const StructureEnergy now = scene.structureEnergy(), &s0 = structure0_;
        const double sk = now.kinetic - s0.kinetic, se = now.elastic - s0.elastic, sp = now.plastic - s0.plastic,
                     sv = now.viscous - s0.viscous, sc = now.contact - s0.contact,
                     onSolid = now.fluidLoad - s0.fluidLoad, other = now.external - s0.external - onSolid,
                     interface = structure + onSolid;
        coupledScale_ = std::max(coupledScale_, scale_);
        for (const double v : {sk, se, sp, sv, sc, other, onSolid, interface})
            coupledScale_ = std::max(coupledScale_, std::abs(v));
        const double coupledGap = kinetic + potential + compressible + sk + se + sp + sv + sc -
                                  (wall + viscous + diffusion + damping + shifting + other + interface);
        for (const double v : {sk, se, sp, sv, sc, other, onSolid, interface}) out << '\t' << v;
        out << '\t' << (coupledScale_ > 0 ? coupledGap / coupledScale_ : 0.0);
    }
    out << '\n';
    out.flush();
}

template class FluidEnergyBudget<2>;
template class FluidEnergyBudget<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<FluidEnergyBudget<2>>("energyBudget") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<FluidEnergyBudget<3>>("energyBudget");
const bool described = (energyBudgetKeys(), true);
}

}  // namespace op
