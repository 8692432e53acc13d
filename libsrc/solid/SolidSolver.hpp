#pragma once
// Updated-Lagrangian SPH for elastic-plastic solids (the seed study's formulation, CASES.md section 1):
//   continuity    d rho_i/dt = -rho_i tr(L_i)
//   velocity grad L_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij           (strain rate D = sym L, spin W = skew L)
//   momentum      d u_i/dt = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) grad_i W_ij
//                 (Cauchy stress, tension positive; Pi_ij Monaghan's artificial viscosity)
//   stress        sigma += dt (W sigma - sigma W)   (Jaumann rotation, Gray et al. 2001 eq. 2.6), then the material's
//                 response to the strain increment D dt
// Integrators: symplectic (kick-drift-kick, the default) or the seed's forward Euler. Plane strain in 2D: the
// stress keeps its zz component, the strain rate has none.
#include <iosfwd>

#include "particles/neighbours/CellList.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class SolidSolver {
public:
    explicit SolidSolver(SolidScene<Dim> scene, double startTime = 0.0);

    // Advances by dt to time t + dt (t is the time at the start of the step).
    void step(double dt, double t);
    // CFL h / (c_p + |u|max), c_p the P-wave speed sqrt((K + 4G/3)/rho) of the stiffest material.
    double stableDeltaT(double courant) const;
    void describe(std::ostream& os) const;

    const SolidScene<Dim>& scene() const { return scene_; }
    SolidScene<Dim>& scene() { return scene_; }
    std::size_t particleCount() const { return scene_.particles.size(); }
    void sortParticles();

private:
    template <class Kernel>
    void computeVelocityGradient();
    template <class Kernel>
    void computeAcceleration();
    void updateStressAndDensity(double dt);
    void applyConstraints(double t);
    void drift(double dt);
    void kick(double dt);
    void checkFinite(double t) const;

    template <class F>
    void withKernel(F&& f);

    SolidScene<Dim> scene_;
    CellList<Dim> cells_;
    std::vector<Tensor<Dim>> gradU_;       // per particle, the last velocity gradient
    std::vector<Tensor<Dim>> correction_;  // per particle, Bonet-Lok's A^-T (identity without correction)
    bool accelerationValid_ = false;
};

extern template class SolidSolver<2>;
extern template class SolidSolver<3>;

}  // namespace op
