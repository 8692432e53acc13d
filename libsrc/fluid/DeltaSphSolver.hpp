#pragma once
// The delta-SPH free-surface solver: one time step is
//   (1) wall boundary: Adami extrapolation of pressure, density and no-slip velocity onto the dummy particles,
//   (2) renormalised density gradient (only with Antuono's diffusion),
//   (3) continuity and momentum rates of every fluid particle,
// composed into the chosen integrator (symplectic predictor-corrector by default; Verlet, as DualSPHysics' default;
// the seed's forward Euler). Each evaluates the rates once per step.
// Only the passes a case needs are assembled: delta = 0 drops the diffusion and its gradient pass, alpha = 0 drops
// the viscous term, a case without walls runs no wall pass.
#include <array>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "fluid/FluidFields.hpp"
#include "fluid/FluidSetup.hpp"
#include "fluid/StructureWalls.hpp"
#include "fluid/WallMotion.hpp"
#include "fluid/rigid/FloatingBodies.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

struct StepStatistics {
    double umax = 0, amax = 0;
    double courantMean = 0, courantMax = 0;
};

template <int Dim>
class DeltaSphSolver {
public:
    // Takes the scene (particles read from the start folder, parameters set), prepares the fields, and, at the
    // first start (no stored rates), initialises a hydrostatic state if asked and evaluates the rates once.
    DeltaSphSolver(FluidScene<Dim> scene, const FluidNumerics& numerics, bool restart, double startTime = 0,
                   WallMotion<Dim> motion = {}, FloatingBodies<Dim> bodies = {}, StructureWalls<Dim> structure = {});

    // The largest stable step from the acoustic (maxCo), force and viscous limits.
    double stableDeltaT(double maxCo) const;
    // Advances the state by dt; throws FatalError naming the particle when the run diverges.
    void step(double dt, double time);
    // Sorts particles by cell now (before a write, so that a restart continues with the same order). It also ends
    // the Verlet scheme's two-level history: the next step is its Euler step, in a run and in its restart alike.
    void sortParticles();

    // The walls that follow a deforming structure (fsiCoupled drives them); placeStructure(t) puts them where
    // their state says they are at t, after the structure has moved.
    StructureWalls<Dim>& structure() { return structure_; }
    const StructureWalls<Dim>& structure() const { return structure_; }
    void placeStructure(double time) { structure_.place(f_, scene_.particles, time); }

    StepStatistics statistics(double dt) const;
    // fsiCoupled: the structure's energies, for the fluid's energyBudget (FluidScene.hpp).
    void setStructureEnergy(std::function<StructureEnergy()> energy) { scene_.structureEnergy = std::move(energy); }
    const FluidScene<Dim>& scene() const { return scene_; }
    // State beyond the particles that a restart needs, as <time>/uniform/<name> files: the floating bodies' and the
    // absorbing paddles'.
    std::map<std::string, std::string> uniformState(const std::string& timeName) const {
        std::map<std::string, std::string> state;
        if (!bodies_.empty()) state["rigidBodies"] = bodies_.stateDictionary(timeName);
        if (motion_.hasState()) state["wallMotion"] = motion_.stateDictionary(timeName);
        return state;
    }
    std::size_t particleCount() const { return scene_.particles.size(); }
    // Mean number of neighbours (fluid and wall) of a fluid particle now; one extra pass, for throughput reports.
    double meanNeighbours() const;
    // The passes and fields this case assembled, for the log.
    void describe(std::ostream& os) const;

    // The time loop's interface (functionObjects/SphTimeLoop.hpp): a step ends at t1; a write sorts the particles
    // first (a restart then continues in the same order) and carries the uniform state; the throughput line adds
    // the neighbour count and the pair interactions per second.
    void advance(double dt, double /*t0*/, double t1) { step(dt, t1); }
    std::map<std::string, std::string> prepareWrite(const std::string& timeName) {
        sortParticles();
        return uniformState(timeName);
    }
    std::string throughputDetail(double particleStepsPerSecond) const;

private:
    void bindFields();
    void evaluateRates();
    void updatePressureAndVolumes();
    void checkState(double time) const;
    void stepForwardEuler(double dt, double time);
    void stepSymplectic(double dt, double time);
    void stepVerlet(double dt, double time);
    void sortNow();
    void moved(double distance);
    double boundarySpeed(double dt) const;  // the fastest moving wall, body or structure particle over a step
    void placeBoundaries(double time);  // prescribed walls at time, floating bodies at their current state
    void sortCarrying();
    void shift(double dt);
    template <class Kernel>
    void evaluateWith();

    FluidScene<Dim> scene_;
    FluidNumerics numerics_;
    FluidFields<Dim> f_;
    CellList<Dim> cells_;
    std::array<std::vector<double>, Dim> gradRho_;
    std::vector<double> spsStress_;  // SPS stress per unit density, Dim x Dim per fluid particle (scratch)
    // Start-of-step state of the symplectic scheme; Verlet keeps the previous level's u and rho in u0_ and rho0_.
    std::array<std::vector<double>, Dim> x0_, u0_;
    std::vector<double> rho0_;
    int verletStep_ = 0;  // steps since the last Verlet Euler step; 0: the next one is an Euler step
    double previousDeltaT_ = 0;
    std::array<std::vector<double>, Dim> shift_;
    std::vector<double> volume_;
    WallMotion<Dim> motion_;
    FloatingBodies<Dim> bodies_;
    StructureWalls<Dim> structure_;
    double displacementSinceSort_ = 0;
    FluidPower power_;  // from the last rate evaluation (FluidScene.hpp)
    void accumulatePower(double dt);  // adds power_ over dt to scene_.energy
    double kineticEnergy() const;     // of the fluid particles
    std::array<double, 3> domainMin_{}, domainMax_{};
};

extern template class DeltaSphSolver<2>;
extern template class DeltaSphSolver<3>;

}  // namespace op
