#pragma once
// What an updated-Lagrangian SPH solid run holds: particles, materials, constraints and numerical choices.
//
// Particle fields (names as written to the .vtp files):
//   position, velocity, displacement, acceleration, density, mass, stress (symmTensor; 2D plane strain adds stressZZ)
//   plastic materials only: plasticStrain (equivalent plastic strain), plasticFraction (Marcal's m, 0 elastic),
//                           vonMises (equivalent stress)
//   constraintForce: on clamped and prescribed particles, the force the rest of the body exerts on them
//                    (m_i times the acceleration the momentum equation gives before the constraint overrides it)
//   externalForce:   optional, a load on each particle [N per particle; N/m in 2D] held between setExternalForce
//                    calls (fsiCoupled puts the fluid's force on the wetted particles there; sphSolidFoam's
//                    panelLoads set it at each force evaluation)
//   int fields: material (index into materials), constraint (-1 free, 0 clamped, k > 0 prescribed velocity k-1),
//               body (index into bodyNames), mooringLine (with moorings: the line holding the particle, -1 none)
#include <memory>
#include <string>
#include <vector>

#include "core/Vector.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/neighbours/PeriodicBox.hpp"
#include "solid/PanelPressureLoad.hpp"
#include "solid/SolidMooring.hpp"
#include "solid/constitutive/ConstitutiveModel.hpp"

namespace op {

struct SolidMaterial {
    std::string name;
    double density = 0;  // reference density rho0 [kg/m^3]
    std::shared_ptr<const ConstitutiveModel> model;
    double pWaveSpeed() const { return std::sqrt(model->elastic().pWaveModulus() / density); }
};

// A region moved with a prescribed velocity, piecewise linear in time (constant beyond the ends of the table).
template <int Dim>
struct PrescribedVelocity {
    std::vector<double> times;
    std::vector<Vec<Dim>> values;
    Vec<Dim> at(double t) const;
};

enum class SolidIntegrator { symplectic, forwardEuler };

// Contact between bodies (sets of regions). The SPH sums run within a body only, so bodies can slide and separate;
// particles of different bodies closer than `distance` repel by a spring-dashpot along the line of centres
// (a penalty contact, Campbell, Vignjevic & Libersky 2000 in spirit), with optional regularised Coulomb friction.
// The stiffness k = stiffnessFactor M d^(Dim-2), M the harmonic mean of the two P-wave moduli, makes the contact
// layer of one spacing as stiff as the material: it compresses by the material's own strain, p d / M.
struct SolidContact {
    bool enabled = false;
    double distance = 0;  // d [m]
    double stiffnessFactor = 1.0;
    double dampingRatio = 0.1;   // of the pair's critical damping 2 sqrt(k m_i m_j / (m_i + m_j))
    double friction = 0.0;       // Coulomb mu
    double slipVelocity = 1e-3;  // [m/s] below which friction is proportional to the slip (regularisation)
};

// A symmetry plane x_axis = position: the particles on one side stand for both; the sums see the mirror image of
// every particle within reach of the plane (velocity and stress reflected), so a half (or quarter) model gives the
// full model's symmetric solution. Particles on the plane (within 1 % of dx) are their own image and keep zero
// normal velocity. Contact does not see images.
struct SymmetryPlane {
    int axis = 0;
    double position = 0;
};

// Running totals for the energy budget (time integrals over the run; a few reductions per step).
struct SolidEnergyTotals {
    double external = 0;  // work done by the prescribed-velocity and clamped particles on the rest, and by the loads
                          // (gravity, externalForce, mooring lines) on the free particles
    double plastic = 0;   // sum_i V_i sigma_eq,i d epsbar_p,i
    double viscous = 0;   // dissipated by the artificial viscosity
    double contact = 0;   // taken up by contact (spring energy + damping + friction)
    double load = 0;      // the externalForce's share of external (fsiCoupled: the fluid's work on the structure)
};

struct SolidNumerics {
    std::string kernel = "cubicSpline";
    double dx = 0, h = 0;
    double alpha = 1.0, beta = 0.0;  // Monaghan's artificial viscosity
    SolidIntegrator integrator = SolidIntegrator::symplectic;
    // Bonet & Lok (1999): grad W -> A_i^-T grad W, A_i = sum_j V_j (x_j - x_i) (x) grad W_ij, which makes the
    // velocity gradient exact for linear fields; the momentum uses it in the symmetric (conservative) form.
    bool kernelGradientCorrection = false;
    // Monaghan's artificial stress against the tensile instability (Gray, Monaghan & Swift 2001): in the principal
    // frame R = -epsilon sigma / rho^2 for each tensile principal stress, added to the momentum as
    // sum_j m_j (R_i + R_j) (W_ij / W(dx))^n grad W_ij. epsilon 0 switches it off.
    double artificialStressEpsilon = 0.0;
    int artificialStressExponent = 4;
    // Verlet neighbour list: pairs within (2h + skin) are listed and re-used until a particle has moved skin/2.
    double neighbourSkin = 0;  // [m]; 0 = 0.1 h
};

template <int Dim>
struct SolidScene {
    ParticleSet<Dim> particles;
    std::vector<SolidMaterial> materials;
    std::vector<PrescribedVelocity<Dim>> prescribed;
    PeriodicBox<Dim> box;                  // periodic axes (e.g. a bar in uniaxial strain)
    std::vector<std::string> regionNames;  // by the int field "region"
    std::vector<std::string> bodyNames;    // by the int field "body"
    SolidNumerics numerics;
    SolidContact contact;
    std::vector<SymmetryPlane> symmetryPlanes;
    SolidEnergyTotals energy;
    Vec<Dim> gravity = Vec<Dim>::Zero();  // on every free particle (fsiCoupled: constant/g; sphSolidFoam: none)
    std::vector<SolidMooring<Dim>> moorings;  // SolidMooring.hpp
    std::vector<PanelPressureLoad> panelLoads;  // 2D only: loads { } of constant/solidProperties

    bool anyPlastic() const {
        for (const auto& m : materials)
            if (m.model->plastic()) return true;
        return false;
    }
};

// Adds the solver's fields to `particles` (which already hold positions and "volume" and the int field "material";
// "constraint" and "velocity" are added if missing) and sets mass = rho0 volume, density = rho0.
template <int Dim>
void initialiseSolidFields(SolidScene<Dim>& scene);

}  // namespace op
