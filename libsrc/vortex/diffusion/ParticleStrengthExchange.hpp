#pragma once
// Particle strength exchange (Degond & Mas-Gallic 1989): the Laplacian of the vorticity is replaced by the integral
//   Lap(omega)(x) ~ 1/eps^2 int (omega(y) - omega(x)) eta_eps(x - y) dy,  eta_eps(z) = eps^-2 eta(z / eps),
// which is second order in eps when eta is even with int eta(z) z_1^2 dz = 2 (Taylor expansion: the odd moments
// vanish, the second gives Lap(omega) int eta z_1^2 / 2). The blobs' Gaussian satisfies it as
//   eta(z) = (4 / pi) exp(-|z|^2):  int eta z_1^2 dz = (1/2) int eta |z|^2 dz = (1/2) (4 / pi) 2 pi int r^3 e^-r^2 dr
//   = (1/2) (4 / pi) pi = 2.
// Quadrature over blobs of equal area A = h^2 (the remeshing lattice's cell), omega_j = Gamma_j / A, gives
//   dGamma_i/dt = nu A / eps^2 sum_j (Gamma_j - Gamma_i) eta_eps(x_i - x_j),
// antisymmetric in i, j, so the total circulation is kept to round-off; eps^2 = (sigma_i^2 + sigma_j^2) / 2 keeps
// it so for unequal cores. The cores stay fixed. Time: Heun's method (second order) over the step, stable for
// nu dt / sigma^2 <= 1/2 (the operator's eigenvalues lie in [-4 nu / eps^2, 0]). Pairs farther than
// blobVorticityCutoff widths exchange nothing in double precision and are skipped (a cell list finds the rest).
// Between remeshes the flow moves the blobs off the lattice; every remeshInterval steps they are put back
// (LatticeRemeshing.hpp) with the core coreRatio h. Blobs created since (the sheet's) are taken to have the area
// A too until the next remesh gives them their lattice cells.
#include "vortex/diffusion/Diffusion.hpp"
#include "vortex/diffusion/LatticeRemeshing.hpp"

namespace op::vortex {

struct ExchangeSettings {
    double spacing = 0.0;         // h, the remeshing lattice's spacing
    int remeshInterval = 5;       // steps between remeshes (0: never)
    double coreRatio = 1.2;       // sigma / h of the remeshed blobs
    double dropThreshold = 1e-6;  // lattice points with |Gamma| below this times the largest are dropped
};

class ParticleStrengthExchange : public Diffusion {
public:
    explicit ParticleStrengthExchange(const Dictionary& dict);
    explicit ParticleStrengthExchange(ExchangeSettings settings);
    void diffuse(VortexBlobs& blobs, double nu, double dt) override;
    long steps() const override { return steps_; }
    void setSteps(long steps) override { steps_ = steps; }
    std::string lastStepReport() const override;

    const ExchangeSettings& settings() const { return settings_; }
    // The last remesh (before = 0 if none yet) and whether the last step remeshed.
    const RemeshReport& lastRemesh() const { return lastRemesh_; }
    bool remeshedLastStep() const { return remeshedLastStep_; }
    // dGamma_i/dt / nu for the circulations `gamma` carried by the blobs' positions and cores.
    void exchangeRates(const VortexBlobs& blobs, const std::vector<double>& gamma, std::vector<double>& rate) const;

private:
    ExchangeSettings settings_;
    long steps_ = 0;
    RemeshReport lastRemesh_;
    bool remeshedLastStep_ = false;
};

}  // namespace op::vortex
