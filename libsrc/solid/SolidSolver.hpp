#pragma once
// Updated-Lagrangian SPH for elastic-plastic solids (the seed study's formulation):
//   continuity    d rho_i/dt = -rho_i tr(L_i)
//   velocity grad L_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij           (strain rate D = sym L, spin W = skew L)
//   momentum      d u_i/dt = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) grad_i W_ij
//                 (Cauchy stress, tension positive; Pi_ij Monaghan's artificial viscosity)
//   stress        sigma += dt (W sigma - sigma W)   (Jaumann rotation, Gray et al. 2001 eq. 2.6), then the material's
//                 response to the strain increment D dt
// Integrators: symplectic (kick-drift-kick, the default) or the seed's forward Euler. Plane strain in 2D: the
// stress keeps its zz component, the strain rate has none.
//
// The sums run over a Verlet list (pairs within 2h + skin, rebuilt with a cell sort once a particle has moved
// skin/2): a solid's particles keep their neighbours, so the list is built rarely and the kernel gradient of each
// pair is computed once per step and shared by the velocity-gradient and momentum sums. The sums run within a
// body; pairs of different bodies closer than the contact distance get the penalty contact force instead.
#include <map>
#include <string>
#include <iosfwd>

#include "particles/neighbours/CellList.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class SolidSolver {
public:
    // With restart (the start folder a solver wrote), the stored acceleration is the step's first kick, as it was
    // in the run that wrote it; otherwise the rates are evaluated from the start state.
    explicit SolidSolver(SolidScene<Dim> scene, bool restart = false);

    // Advances by dt to time t + dt (t is the time at the start of the step).
    void step(double dt, double t);
    // CFL h / (c_p + |u|max), c_p the P-wave speed sqrt((K + 4G/3)/rho) of the stiffest material.
    double stableDeltaT(double courant) const;
    void describe(std::ostream& os) const;

    const SolidScene<Dim>& scene() const { return scene_; }
    SolidScene<Dim>& scene() { return scene_; }
    std::size_t particleCount() const { return scene_.particles.size(); }
    std::size_t pairCount() const { return nbr_.size(); }  // listed same-body pairs, both directions
    std::size_t neighbourListBuilds() const { return builds_; }
    // Cell sort and a new Verlet list (also after the particles were changed from outside).
    void sortParticles();
    // Sets particle i's load (field externalForce, added if missing) and the stored acceleration with it, so the
    // next kick already applies the new load: over a coupled step the solid then receives exactly the impulse the
    // loads are held for.
    void setExternalForce(std::size_t i, const Vec<Dim>& force);

    // The time loop's interface (functionObjects/SphTimeLoop.hpp): a step starts at t0; a write sorts the particles
    // and builds a new list first, as a restart from the written folder does, so the two continue alike.
    void advance(double dt, double t0, double /*t1*/) { step(dt, t0); }
    std::map<std::string, std::string> prepareWrite(const std::string& /*timeName*/) {
        sortParticles();
        return {};
    }

private:
    template <class Kernel, bool Periodic>
    void computeVelocityGradient();
    template <class Kernel, bool Periodic, bool Correct>
    void velocityGradientSum();
    template <class Kernel, bool Periodic>
    void computeAcceleration();
    template <bool Periodic>
    void addContactForces();
    void addLoads();
    void applyPanelLoads(double t);
    void accumulateWork(double weight);
    void updateStressAndDensity(double dt);
    void applyConstraints(double t);
    void drift(double dt);
    void kick(double dt);
    void checkFinite(double t) const;
    void rebuildIfMoved();
    void buildMirrorList();
    Vec<Dim> reflected(Vec<Dim> x, std::uint8_t mask) const;  // across the planes in mask
    Vec<Dim> mirrorSigns(std::uint8_t mask) const;            // -1 on the normals of the planes in mask

    template <class F>
    void withKernel(F&& f);
    template <bool Periodic>
    Vec<Dim> pairVector(const Vec<Dim>& xi, std::size_t j, std::uint8_t shift) const;
    Vec<Dim> position(std::size_t i) const;

    SolidScene<Dim> scene_;
    double skin_;
    CellList<Dim> cells_;  // search radius 2h + skin: builds the Verlet list
    // Verlet list in CSR form: the same-body neighbours of i are nbr_[start_[i] .. start_[i+1]), the other bodies'
    // particles within contact distance + skin are contactNbr_[contactStart_[i] ..). Periodic boxes: the image
    // of each pair as a code into shifts_ (x_i - x_j - shifts_[code] is the pair vector).
    std::vector<std::uint32_t> start_, nbr_, contactStart_, contactNbr_;
    std::vector<std::uint8_t> shift_, contactShift_;
    std::array<Vec<Dim>, 27> shifts_{};
    std::vector<double> xBuilt_;             // positions at the last build, Dim per particle
    std::vector<Vec<Dim>> gradW_;            // per listed pair, at the current positions
    std::vector<double> artificialStressW_;  // per listed pair, (W_ij / W(dx))^n, with artificial stress only
    // Images across symmetry planes: for i, the particles j whose image (across the planes in mirrorMask_) is in
    // reach; onPlane_ has the bits of the planes a particle lies on.
    std::vector<std::uint32_t> mirrorStart_, mirrorNbr_;
    std::vector<std::uint8_t> mirrorMask_, onPlane_;
    std::vector<Vec<Dim>> mirrorGradW_;
    std::vector<double> mirrorMu_;
    std::vector<double> mu_;                // per listed pair, Monaghan's mu_ij (0 for separating pairs)
    std::vector<std::size_t> constrained_;  // clamped and prescribed particles
    // Scratch per particle, kept to avoid reallocation every step.
    std::vector<double> volume_, c_;
    std::vector<Tensor<Dim>> sOverRho2_, principalR_;
    std::vector<Vec<Dim>> aVisc_, aContact_;  // the viscous and contact parts of the last acceleration
    std::vector<Tensor<Dim>> gradU_;          // per particle, the last velocity gradient
    std::vector<Tensor<Dim>> correction_;     // per particle, Bonet-Lok's A^-T (identity without correction)
    bool accelerationValid_ = false;
    std::size_t builds_ = 0;
};

extern template class SolidSolver<2>;
extern template class SolidSolver<3>;

}  // namespace op
