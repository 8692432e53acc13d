#pragma once
// Fluid-structure coupling of the delta-SPH fluid and the SPH elastic-plastic solid (fsiCoupled). One coupled step
// from t0 to t1 = t0 + dt, dt the fluid's stable step:
//   (1) the wetted solid particles' images (StructureWalls.hpp) start from the solid's state at t0;
//   (2) the fluid advances to t1 with the images as moving Adami walls (symplectic: its one rate evaluation is at
//       mid-step, and the force on each image from that evaluation is what the fluid's own momentum update used);
//   (3) each wetted solid particle takes that force as its load, held over the step;
//   (4) the solid sub-steps n times to t1, n = ceil(dt / dt_solid) (dt_solid its stable step at the coupling's
//       solidCourant) or a fixed number;
//   (5) the images take the solid's state at t1 and its mean acceleration over the step.
// The fluid's impulse on the structure over a step is -dt sum F_k, the structure's dt sum F_k: linear momentum of
// fluid + structure is conserved to round-off (a test). The step is explicit in the interface (the structure's
// motion lags the force by one step), which is stable while the structure is heavier than the fluid it moves: a
// light, flexible structure would need the fluid's added mass in the solid's step.
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"
#include "fluid/DeltaSphSolver.hpp"
#include "solid/SolidSolver.hpp"

namespace op {

// constant/couplingProperties' keys: couplingPropertiesKeys() below. wallAcceleration mean is an explicit added-mass
// feedback (StructureWalls.hpp): a floating block of density 500 rings by 0.13 m with it and floats at its draft
// without it (tutorials/fsiCoupled/floatingBlock); a structure heavier than the fluid it moves rings less with it
// (hydrostaticPlate selects it).
struct CouplingSettings {
    std::vector<std::string> wettedBodies;
    int subSteps = 0;  // 0: auto
    double solidCourant = 0.5;
    int maxSubSteps = 10000;
    bool wallAcceleration = false;  // mean (true) or zero
};

// constant/couplingProperties, each key described in couplingPropertiesKeys() (FsiSolver.cpp): -doc couplingProperties.
const KeyReference& couplingPropertiesKeys();
CouplingSettings readCouplingSettings(const Dictionary& dict, const std::vector<std::string>& bodyNames);

template <int Dim>
class FsiSolver {
public:
    // The two solvers stay where they were built (their neighbour lists point at their particles): held by pointer.
    FsiSolver(std::unique_ptr<DeltaSphSolver<Dim>> fluid, std::unique_ptr<SolidSolver<Dim>> solid,
              const CouplingSettings& settings);

    // The solid particles (indices) of the wetted bodies.
    static std::vector<std::size_t> wettedParticles(const SolidScene<Dim>& solid, const CouplingSettings& settings);

    // The time loop's interface (functionObjects/SphTimeLoop.hpp); the function objects see the fluid's scene.
    double stableDeltaT(double maxCo) const { return fluid_->stableDeltaT(maxCo); }
    void advance(double dt, double t0, double t1);
    const FluidScene<Dim>& scene() const { return fluid_->scene(); }
    const SolidScene<Dim>& solidScene() const { return solid_->scene(); }
    std::size_t particleCount() const { return fluid_->particleCount() + solid_->particleCount(); }
    StepStatistics statistics(double dt) const { return fluid_->statistics(dt); }
    std::map<std::string, std::string> prepareWrite(const std::string& timeName);
    std::vector<const ParticleSet<Dim>*> writtenSets() const {
        return {&fluid_->scene().particles, &solid_->scene().particles};
    }
    void describe(std::ostream& os) const;
    std::string throughputDetail(double particleStepsPerSecond) const;
    std::string startStepDetail(double dt) const;  // the solid's steps in a fluid step of dt

    // The solid steps the next fluid step of dt takes.
    int subStepsFor(double dt) const;
    const DeltaSphSolver<Dim>& fluid() const { return *fluid_; }
    const SolidSolver<Dim>& solid() const { return *solid_; }

private:
    std::unique_ptr<DeltaSphSolver<Dim>> fluid_;
    std::unique_ptr<SolidSolver<Dim>> solid_;
    CouplingSettings settings_;
    long steps_ = 0, solidSteps_ = 0;
    int mostSubSteps_ = 0;
};

extern template class FsiSolver<2>;
extern template class FsiSolver<3>;

}  // namespace op
