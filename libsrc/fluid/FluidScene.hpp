#pragma once
// What a delta-SPH run holds: the particles (fluid, then walls, contiguous), the physical constants, the numerical
// choices, and handles to the fields the passes read and write. Function objects receive it read-only.
//
// Fields (all double; names as written to the .vtp files):
//   fluid and wall: position, velocity, density, pressure, mass, volume
//   fluid:          acceleration, densityRate (the last evaluated rates; written so a restart is exact)
//   wall:           wallVelocity (the velocity the fluid sees: prescribed, or the no-slip mirror), wallAcceleration
#include <functional>
#include <string>
#include <vector>

#include "core/Vector.hpp"
#include "fluid/EquationOfState.hpp"
#include "fluid/rigid/FloatingBodyReport.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

enum class DensityDiffusion { none, molteniColagrossi, antuono, fourtakas };
enum class WallSlip { noSlip, freeSlip };
// The wall particles' pressure: Adami et al.'s extrapolation (WallBoundaryAdami.hpp), or from the fluid at each wall
// particle's ghost node, English et al.'s mDBC or Marrone et al.'s fixed ghost particles (WallBoundaryGhostNode.hpp).
enum class WallModel { adami, mdbc, marrone };
// artificial: Monaghan's alpha h c0 pi_ij (a numerical viscosity, the seed's); laminar: the physical viscous term of
// Morris, Fox & Zhu (1997) with a kinematic viscosity nu, the walls' no-slip velocity in it.
enum class ViscosityModel { none, artificial, laminar };

struct FluidParameters {
    double rho0 = 1000;        // reference density [kg/m^3]
    double c0 = 0;             // numerical sound speed [m/s]
    double dx = 0;             // particle spacing [m]
    double h = 0;              // smoothing length [m]
    double supportRadius = 0;  // kernel support [m]
    std::string kernel;        // kernel name (renormalisedGaussian, wendlandC2, cubicSpline)
    ViscosityModel viscosity = ViscosityModel::artificial;
    double alpha = 0;          // artificial viscosity (alpha h c0 rho0 pi_ij)
    double nu = 0;             // laminar kinematic viscosity [m^2/s]
    double delta = 0;          // density diffusion (delta h c0 D_i)
    DensityDiffusion diffusion = DensityDiffusion::antuono;
    WallSlip slip = WallSlip::noSlip;
    WallModel wallModel = WallModel::adami;
    double repulsionRange = 0;     // wall repulsion acts within this distance of a wall particle [m]; 0: none
    double repulsionStrength = 0;  // its potential scale D [m^2/s^2]
    bool sps = false;              // sub-particle-scale turbulence (SpsTurbulence.hpp)
    double smagorinsky = 0.12;     // its C_s
    double blin = 0;               // its C_I (Dalrymple & Rogers: 0.0066)
    EquationOfState eos;
};

// The fluid's energy exchanges, as rates from the last rate evaluation and their time integrals over the run (the
// fluid's energyBudget function object, functionObjects/EnergyBudget.hpp, closes them against the kinetic,
// potential and compressible energy). Per fluid particle i, from the discrete rates:
//   wall       sum over wall (and body) particles k of  m_i u_i . a_ik - V_i p_i V_k F_ik (u_k - u_i) . r_ik:  the
//              pair's momentum term (pressure, repulsion) and its continuity term's compressible work; for a wall
//              at rest it vanishes only on average (Adami's wall particles store no energy: what their pressure
//              does to the fluid on approach it need not give back on parting)
//   structure  the same, with the no-slip shear, over the images of a deforming structure (fsiCoupled)
//   viscous    m_i u_i . (the fluid pairs' viscous term and the walls' no-slip shear)   (dissipation: negative)
//   diffusion  m_i p_i / rho_i^2 delta h c0 D_i                     (the density diffusion's compressible work)
//   damping    the kinetic energy the damping zones took, shifting the potential energy the shifts gave
// The fluid pairs' pressure and continuity terms exchange kinetic and compressible energy exactly (they cancel).
struct FluidPower {
    double wall = 0, structure = 0, viscous = 0, diffusion = 0;
};
struct FluidEnergyTotals {
    double wall = 0, structure = 0, viscous = 0, diffusion = 0, damping = 0, shifting = 0;
};
// fsiCoupled: the structure's side of the coupled budget now (the solid's energyBudget terms: its kinetic and
// elastic energy, the time integrals of its plastic, viscous and contact losses, of the work done on it, and of
// that work's share from the fluid's force), for the fluid's energyBudget.
struct StructureEnergy {
    double kinetic = 0, elastic = 0, plastic = 0, viscous = 0, contact = 0, external = 0, fluidLoad = 0;
};

template <int Dim>
struct FluidScene {
    ParticleSet<Dim> particles;
    FluidParameters parameters;
    Vec<Dim> gravity = Vec<Dim>::Zero();
    std::vector<FloatingBodyReport<Dim>> bodies;  // the floating bodies' state after the last step
    FluidEnergyTotals energy;                      // since the solver's start (FluidPower above) ...
    bool energyRecorded = false;                   // ... if the solver records it (FluidNumerics::energyBudget)
    std::function<StructureEnergy()> structureEnergy;  // fsiCoupled's; empty in a fluid-only run

    // Ranges of the two kinds (valid after every sort).
    std::size_t fluidBegin() const { return particles.kindBegin(ParticleKind::fluid); }
    std::size_t fluidEnd() const { return particles.kindEnd(ParticleKind::fluid); }
    std::size_t wallBegin() const { return particles.kindBegin(ParticleKind::wall); }
    std::size_t wallEnd() const { return particles.kindEnd(ParticleKind::wall); }
    std::size_t nFluid() const { return fluidEnd() - fluidBegin(); }
};

}  // namespace op
