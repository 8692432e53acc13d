#include "fluid/DeltaSphSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "core/Error.hpp"
#include "fluid/FluidRates.hpp"
#include "fluid/RenormalisedDensityGradient.hpp"
#include "fluid/SpsTurbulence.hpp"
#include "fluid/WallBoundaryAdami.hpp"
#include "fluid/WallBoundaryGhostNode.hpp"
#include "fluid/WallGhostNodes.hpp"
#include "particles/kernels/KernelSelection.hpp"

namespace op {

namespace {

const char* diffusionName(DensityDiffusion d) {
    switch (d) {
        case DensityDiffusion::none:
            return "none";
        case DensityDiffusion::molteniColagrossi:
            return "molteniColagrossi";
        case DensityDiffusion::antuono:
            return "antuono";
        case DensityDiffusion::fourtakas:
            return "fourtakas";
    }
    return "none";
}

const char* wallModelName(WallModel m) {
    switch (m) {
        case WallModel::adami:
            return "adami";
        case WallModel::mdbc:
            return "mdbc";
        case WallModel::marrone:
            return "marrone";
    }
    return "adami";
}

template <int Dim>
PeriodicBox<Dim> periodicBox(const FluidNumerics& num) {
    PeriodicBox<Dim> box;
    for (int d = 0; d < Dim; ++d)
        if (num.periodic[d]) box.setPeriodic(d, num.domainMin[d], num.domainMax[d]);
    return box;
}

}  // namespace

template <int Dim>
DeltaSphSolver<Dim>::DeltaSphSolver(FluidScene<Dim> scene, const FluidNumerics& numerics, bool restart,
                                    double startTime, WallMotion<Dim> motion, FloatingBodies<Dim> bodies,
                                    StructureWalls<Dim> structure)
    : scene_(std::move(scene)),
      numerics_(numerics),
      cells_(scene_.parameters.supportRadius, periodicBox<Dim>(numerics),
             numerics.skinFraction * scene_.parameters.supportRadius, numerics.cellsPerRadius) {
    auto& ps = scene_.particles;
    if (ps.count(ParticleKind::fluid) == 0) throw InputError("the case has no fluid particles (kind fluid)");
    if (ps.count(ParticleKind::solid) + ps.count(ParticleKind::rigid) > 0)
        throw InputError("deltaSphFluid handles fluid and wall particles; solid and rigid kinds need another solver");
    scene_.energyRecorded = numerics_.energyBudget;
    const bool hadMass = ps.findField("mass") != nullptr;
    // A start density the region gave (genParticlesDict's fields { density ...; }) would be overwritten by the
    // hydrostatic start without a word: one of the two must go.
    if (!restart && numerics_.hydrostaticInit)
        if (const Field* given = ps.findField("density"))
            for (std::size_t i = ps.kindBegin(ParticleKind::fluid); i < ps.kindEnd(ParticleKind::fluid); ++i)
                if ((*given)(i) != 0) {
                    std::ostringstream value;
                    value << (*given)(i) << " kg/m^3 at particle " << ps.ids()[i];
                    throw InputError(
                        "constant/fluidProperties: initialisation/type hydrostatic sets each fluid particle's density "
                        "from its depth, but the start folder's fluid particles carry a density (" +
                        value.str() +
                        ": genParticlesDict's region fields { density ...; }): give one or the other "
                        "(initialisation { type none; } keeps the given density)");
                }
    bindFields();
    const FluidParameters& par = scene_.parameters;

    if (!restart) {
        // Hydrostatic start: p = rho0 |g| (H - height) below the free surface, density from the inverse EoS.
        if (numerics_.hydrostaticInit) {
            const Vec<Dim> up = -scene_.gravity.normalized();
            double H = numerics_.freeSurfaceLevel;
            if (H == 0) {
                H = -std::numeric_limits<double>::infinity();
                for (std::size_t i = f_.fluidBegin; i < f_.fluidEnd; ++i) H = std::max(H, ps.position(i).dot(up));
                H += 0.5 * par.dx;
            }
            const double g = scene_.gravity.norm();
            for (std::size_t i = f_.fluidBegin; i < f_.fluidEnd; ++i) {
                const double depth = std::max(0.0, H - ps.position(i).dot(up));
                f_.p[i] = par.eos.backgroundPressure + par.rho0 * g * depth;
                f_.rho[i] = par.eos.density(f_.p[i]);
            }
        } else {
            for (std::size_t i = f_.fluidBegin; i < f_.fluidEnd; ++i)
                if (f_.rho[i] == 0) f_.rho[i] = par.rho0;
        }
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (f_.V[i] <= 0) f_.V[i] = std::pow(par.dx, Dim);
            if (!hadMass || f_.m[i] <= 0)
                f_.m[i] = (ps.kind(i) == ParticleKind::fluid ? f_.rho[i] : par.rho0) * f_.V[i];
        }
    }
    // The domain: given, or the particles' box widened by one support (and by its own height upwards).
    if (numerics_.hasDomain) {
        domainMin_ = numerics_.domainMin, domainMax_ = numerics_.domainMax;
    } else {
        for (int d = 0; d < Dim; ++d) {
            domainMin_[d] = *std::min_element(f_.x[d], f_.x[d] + ps.size());
            domainMax_[d] = *std::max_element(f_.x[d], f_.x[d] + ps.size());
        }
        for (int d = 0; d < Dim; ++d) {
            const double extra = scene_.gravity[d] < 0 ? domainMax_[d] - domainMin_[d] : 0.0;
            domainMin_[d] -= par.supportRadius + (scene_.gravity[d] > 0 ? domainMax_[d] - domainMin_[d] : 0.0);
            domainMax_[d] += par.supportRadius + extra;
        }
    }
    // A wrapped wall particle would leave the place its motion or body puts it: periodic axes take fixed walls only.
    if (std::find(numerics_.periodic.begin(), numerics_.periodic.end(), true) != numerics_.periodic.end() &&
        (!motion.empty() || !bodies.empty() || !structure.empty()))
        throw InputError("constant/fluidProperties: domain/periodic: periodic axes work with fixed walls only; this "
                         "case has " + std::string(!structure.empty() ? "a wetted structure"
                                                   : motion.empty()   ? "floating bodies (constant/rigidBodies)"
                                                                      : "moving walls (constant/wallMotion)"));
    // The ghost nodes are computed once and kept as offsets: walls that turn (flaps, floating bodies, a deforming
    // structure) would need them turned too, which is not done yet; nor a ghost node's periodic images.
    if (par.wallModel != WallModel::adami) {
        const char* why = motion.rotates()                     ? "a turning wall (a flap in constant/wallMotion)"
                          : !bodies.empty()                   ? "floating bodies (constant/rigidBodies)"
                          : !structure.empty()                ? "a wetted structure"
                          : std::find(numerics_.periodic.begin(), numerics_.periodic.end(), true) !=
                                    numerics_.periodic.end() ? "a periodic axis"
                                                              : nullptr;
        if (why)
            throw InputError(std::string("system/sphSchemes: boundary/type ") + wallModelName(par.wallModel) +
                             ": not available with " + why + " yet; use boundary/type adami");
        if (!ps.findField("ghostOffset")) {
            const std::vector<Vec<Dim>> offsets = wallGhostOffsets(ps, par.dx, par.supportRadius);
            auto& g = ps.addField("ghostOffset", FieldType::vector);
            const std::size_t wb = ps.kindBegin(ParticleKind::wall);
            for (std::size_t k = 0; k < offsets.size(); ++k)
                for (int d = 0; d < Dim; ++d) g(wb + k, d) = offsets[k][d];
            bindFields();
        }
    }
    bodies.checkNotPrescribed(motion);
    motion_ = std::move(motion);
    bodies_ = std::move(bodies);
    structure_ = std::move(structure);
    if (!restart) placeBoundaries(startTime);
    sortParticles();
    if (!restart) {
        evaluateRates();
        // Lines that start at the body's static equilibrium, where asked; the rates again with them.
        if (bodies_.pretension()) evaluateRates();
    }
    bodies_.report(scene_.bodies);
}

template <int Dim>
void DeltaSphSolver<Dim>::placeBoundaries(double time) {
    motion_.apply(f_, scene_.particles, time);
    bodies_.prescribe(time);
    bodies_.place(f_, scene_.particles);
    structure_.place(f_, scene_.particles, time);
}

template <int Dim>
void DeltaSphSolver<Dim>::bindFields() {
    f_ = FluidFields<Dim>::bind(scene_.particles);
    f_.power = numerics_.energyBudget ? &power_ : nullptr;
}

template <int Dim>
double DeltaSphSolver<Dim>::kineticEnergy() const {
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    double k = 0;
#pragma omp parallel for schedule(static) reduction(+ : k)
    for (std::ptrdiff_t i = b; i < e; ++i)
        for (int d = 0; d < Dim; ++d) k += 0.5 * f_.m[i] * f_.u[d][i] * f_.u[d][i];
    return k;
}

template <int Dim>
void DeltaSphSolver<Dim>::accumulatePower(double dt) {
    if (!numerics_.energyBudget) return;
    FluidEnergyTotals& e = scene_.energy;
    e.wall += dt * power_.wall;
    e.structure += dt * power_.structure;
    e.viscous += dt * power_.viscous;
    e.diffusion += dt * power_.diffusion;
}

template <int Dim>
void DeltaSphSolver<Dim>::sortParticles() {
    verletStep_ = 0;
    sortNow();
}

template <int Dim>
void DeltaSphSolver<Dim>::sortNow() {
    cells_.sortParticles(scene_.particles);
    bindFields();
    displacementSinceSort_ = 0;
}

template <int Dim>
template <class Kernel>
void DeltaSphSolver<Dim>::evaluateWith() {
    const FluidParameters& par = scene_.parameters;
    if (f_.wallEnd > f_.wallBegin) {
        if (par.wallModel != WallModel::adami) {
            std::array<const double*, Dim> ghost;
            for (int d = 0; d < Dim; ++d) ghost[d] = scene_.particles.field("ghostOffset").data(d);
            if (par.wallModel == WallModel::mdbc)
                wallBoundaryGhostNode<Dim, Kernel, WallModel::mdbc>(f_, cells_, par, scene_.gravity, ghost);
            else
                wallBoundaryGhostNode<Dim, Kernel, WallModel::marrone>(f_, cells_, par, scene_.gravity, ghost);
        } else {
            wallBoundaryAdami<Dim, Kernel>(f_, cells_, par, scene_.gravity);
        }
    }
    if (par.diffusion == DensityDiffusion::antuono) renormalisedDensityGradient<Dim, Kernel>(f_, cells_, par, gradRho_);
    const ViscosityModel viscosity = PairCoefficients(par).model;
    auto run = [&](auto diffusionTag) {
        constexpr DensityDiffusion D = decltype(diffusionTag)::value;
        switch (viscosity) {
            case ViscosityModel::none:
                fluidRates<Dim, Kernel, D, ViscosityModel::none>(f_, cells_, par, scene_.gravity, gradRho_);
                break;
            case ViscosityModel::artificial:
                fluidRates<Dim, Kernel, D, ViscosityModel::artificial>(f_, cells_, par, scene_.gravity, gradRho_);
                break;
            case ViscosityModel::laminar:
                fluidRates<Dim, Kernel, D, ViscosityModel::laminar>(f_, cells_, par, scene_.gravity, gradRho_);
                break;
        }
    };
    switch (par.diffusion) {
        case DensityDiffusion::none:
            run(std::integral_constant<DensityDiffusion, DensityDiffusion::none>{});
            break;
        case DensityDiffusion::molteniColagrossi:
            run(std::integral_constant<DensityDiffusion, DensityDiffusion::molteniColagrossi>{});
            break;
        case DensityDiffusion::antuono:
            run(std::integral_constant<DensityDiffusion, DensityDiffusion::antuono>{});
            break;
        case DensityDiffusion::fourtakas:
            run(std::integral_constant<DensityDiffusion, DensityDiffusion::fourtakas>{});
            break;
    }
    if (par.sps) {
        spsStress<Dim, Kernel>(f_, cells_, par, spsStress_);
        addSpsAcceleration<Dim, Kernel>(f_, cells_, par, spsStress_);
    }
    // The floating bodies' fluid forces, from the rates just evaluated.
    bodies_.template computeForces<Kernel>(f_, scene_.particles, cells_, par);
    structure_.template computeForces<Kernel>(f_, scene_.particles, cells_, par);
}

// Pressure from the equation of state and the current volumes m / rho (walls: their fixed volume), in the
// current particle order: a sort (which rebinds the fields) leaves f_.Vc unset until this runs again.
template <int Dim>
void DeltaSphSolver<Dim>::updatePressureAndVolumes() {
    const FluidParameters& par = scene_.parameters;
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    volume_.resize(scene_.particles.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        f_.p[i] = par.eos.pressure(f_.rho[i]);
        volume_[i] = f_.m[i] / f_.rho[i];
    }
    std::copy(f_.V + f_.wallBegin, f_.V + f_.wallEnd, volume_.begin() + static_cast<std::ptrdiff_t>(f_.wallBegin));
    f_.Vc = volume_.data();
}

template <int Dim>
void DeltaSphSolver<Dim>::evaluateRates() {
    updatePressureAndVolumes();
    withKernel<Dim>(scene_.parameters.kernel, [&](auto kernel) { evaluateWith<decltype(kernel)>(); });
}

template <int Dim>
double DeltaSphSolver<Dim>::stableDeltaT(double maxCo) const {
    const FluidParameters& par = scene_.parameters;
    const StepStatistics s = statistics(0);
    double dt = maxCo * par.h / (par.c0 + s.umax);
    if (s.amax > 0) dt = std::min(dt, maxCo * std::sqrt(par.h / s.amax));
    // The viscous limit dt < 0.125 h^2 / nu (Morris et al. 1997); the artificial viscosity's equivalent nu is
    // alpha h c0 / (2 (Dim + 2)) (Monaghan 2005).
    const double nu = par.viscosity == ViscosityModel::laminar      ? par.nu
                      : par.viscosity == ViscosityModel::artificial ? par.alpha * par.h * par.c0 / (2.0 * (Dim + 2))
                                                                    : 0.0;
    if (nu > 0) dt = std::min(dt, 0.125 * par.h * par.h / nu);
    return dt;
}

template <int Dim>
StepStatistics DeltaSphSolver<Dim>::statistics(double dt) const {
    const FluidParameters& par = scene_.parameters;
    double umax2 = 0, amax2 = 0, sumU = 0;
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
#pragma omp parallel for schedule(static) reduction(max : umax2, amax2) reduction(+ : sumU)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        double u2 = 0, a2 = 0;
        for (int d = 0; d < Dim; ++d) u2 += f_.u[d][i] * f_.u[d][i], a2 += f_.a[d][i] * f_.a[d][i];
        umax2 = std::max(umax2, u2), amax2 = std::max(amax2, a2);
        sumU += std::sqrt(u2);
    }
    StepStatistics s;
    s.umax = std::sqrt(umax2);
    s.amax = std::sqrt(amax2);
    const double n = static_cast<double>(std::max<std::ptrdiff_t>(1, e - b));
    s.courantMean = (par.c0 + sumU / n) * dt / par.h;
    s.courantMax = (par.c0 + s.umax) * dt / par.h;
    return s;
}

template <int Dim>
double DeltaSphSolver<Dim>::boundarySpeed(double dt) const {
    return std::max({motion_.maxSpeed(), bodies_.maxPointSpeed(), structure_.maxSpeed(dt)});
}

template <int Dim>
void DeltaSphSolver<Dim>::moved(double distance) {
    displacementSinceSort_ += distance;
    if (displacementSinceSort_ <= 0.5 * cells_.skin()) return;
    if (numerics_.integrator == "verlet")
        sortCarrying();  // the previous level travels with its particles
    else
        sortNow();
}

template <int Dim>
void DeltaSphSolver<Dim>::step(double dt, double time) {
    if (numerics_.integrator == "forwardEuler")
        stepForwardEuler(dt, time);
    else if (numerics_.integrator == "verlet")
        stepVerlet(dt, time);
    else
        stepSymplectic(dt, time);
    if (numerics_.shifting.enabled) shift(dt);
    if (!numerics_.damping.empty()) {
        const double before = numerics_.energyBudget ? kineticEnergy() : 0.0;
        applyDamping(f_, numerics_.damping, dt);
        if (numerics_.energyBudget) scene_.energy.damping += kineticEnergy() - before;
    }
    if (motion_.hasState()) motion_.absorb(scene_, time);
    checkState(time);
    bodies_.report(scene_.bodies);
}

// The seed's explicit Euler: every state variable advanced with the rates of the start of the step. First order
// and not stable for undamped modes; kept to reproduce the seed.
template <int Dim>
void DeltaSphSolver<Dim>::stepForwardEuler(double dt, double time) {
    accumulatePower(dt);  // the step runs on the rates of its start
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    double umax2 = 0;
#pragma omp parallel for schedule(static) reduction(max : umax2)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        double u2 = 0;
        for (int d = 0; d < Dim; ++d) {
            u2 += f_.u[d][i] * f_.u[d][i];
            f_.x[d][i] += dt * f_.u[d][i];
            f_.u[d][i] += dt * f_.a[d][i];
        }
        f_.rho[i] += dt * f_.drho[i];
        umax2 = std::max(umax2, u2);
    }
    bodies_.kick(0.5 * dt), bodies_.drift(dt), bodies_.kick(0.5 * dt);
    placeBoundaries(time);
    moved(std::max(std::sqrt(umax2), boundarySpeed(dt)) * dt);
    evaluateRates();
}

// Symplectic position-Verlet predictor-corrector (DualSPHysics' Symplectic, with one rate evaluation per step
// instead of two: the predictor reuses the rates of the previous step's midpoint). Density and positions advance
// together, so the acoustic coupling of density and velocity is integrated consistently.
//   predictor: rho*, x*, u* = state + dt/2 rates(n-1/2);   rates(n+1/2) at the predicted state
//   corrector: u(n+1) = u(n) + dt a(n+1/2);  x(n+1) = x(n) + dt/2 (u(n) + u(n+1));
//              rho(n+1) = rho(n) (2 - eps) / (2 + eps),  eps = -dt Drho(n+1/2) / rho(n+1/2)
template <int Dim>
void DeltaSphSolver<Dim>::stepSymplectic(double dt, double time) {
    const std::size_t n = f_.fluidEnd;
    for (int d = 0; d < Dim; ++d) x0_[d].resize(n), u0_[d].resize(n);
    rho0_.resize(n);
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    double umax2 = 0;
#pragma omp parallel for schedule(static) reduction(max : umax2)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        double u2 = 0;
        for (int d = 0; d < Dim; ++d) {
            x0_[d][i] = f_.x[d][i], u0_[d][i] = f_.u[d][i];
            f_.x[d][i] += 0.5 * dt * f_.u[d][i];
            f_.u[d][i] += 0.5 * dt * f_.a[d][i];
            u2 += u0_[d][i] * u0_[d][i];
        }
        rho0_[i] = f_.rho[i];
        f_.rho[i] += 0.5 * dt * f_.drho[i];
        umax2 = std::max(umax2, u2);
    }
    bodies_.saveStart();
    bodies_.drift(0.5 * dt), bodies_.kick(0.5 * dt);
    placeBoundaries(time - 0.5 * dt);
    // The start-of-step copies must follow the particles if the predictor's move triggers a re-sort.
    displacementSinceSort_ += 0.5 * std::max(std::sqrt(umax2), boundarySpeed(dt)) * dt;
    if (displacementSinceSort_ > 0.5 * cells_.skin()) sortCarrying();
    evaluateRates();
    accumulatePower(dt);  // the corrector runs on the midpoint's rates over the whole step
    umax2 = 0;
#pragma omp parallel for schedule(static) reduction(max : umax2)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        double u2 = 0;
        for (int d = 0; d < Dim; ++d) {
            const double u1 = u0_[d][i] + dt * f_.a[d][i];
            f_.x[d][i] = x0_[d][i] + 0.5 * dt * (u0_[d][i] + u1);
            f_.u[d][i] = u1;
            u2 += u1 * u1;
        }
        const double eps = -dt * f_.drho[i] / f_.rho[i];
        f_.rho[i] = rho0_[i] * (2 - eps) / (2 + eps);
        umax2 = std::max(umax2, u2);
    }
    bodies_.restoreStart();
    bodies_.drift(0.5 * dt), bodies_.kick(dt), bodies_.drift(0.5 * dt);
    placeBoundaries(time);
    moved(0.5 * std::max(std::sqrt(umax2), boundarySpeed(dt)) * dt);
}

// Verlet (Verlet 1967; DualSPHysics' default scheme), one rate evaluation per step:
//   u(n+1) = u(n-1) + (dt(n-1) + dt) a(n),  rho(n+1) = rho(n-1) + (dt(n-1) + dt) Drho(n),
//   x(n+1) = x(n) + dt u(n) + dt^2/2 a(n),
// with every eulerEvery-th step (and the first after a sort for a write, so restarts are exact) the Euler form
// u(n+1) = u(n) + dt a(n), rho(n+1) = rho(n) + dt Drho(n), which damps the leapfrog's odd-even mode.
template <int Dim>
void DeltaSphSolver<Dim>::stepVerlet(double dt, double time) {
    const std::size_t n = f_.fluidEnd;
    for (int d = 0; d < Dim; ++d) u0_[d].resize(n), x0_[d].clear();
    rho0_.resize(n);
    const bool euler = verletStep_ == 0;
    const double span = euler ? dt : previousDeltaT_ + dt;
    accumulatePower(dt);  // the rates of the step's start, over its length
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    double umax2 = 0;
#pragma omp parallel for schedule(static) reduction(max : umax2)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        double u2 = 0;
        for (int d = 0; d < Dim; ++d) {
            const double u = f_.u[d][i], a = f_.a[d][i];
            f_.x[d][i] += dt * u + 0.5 * dt * dt * a;
            f_.u[d][i] = (euler ? u : u0_[d][i]) + span * a;
            u0_[d][i] = u;
            u2 += u * u;
        }
        const double rho = f_.rho[i];
        f_.rho[i] = (euler ? rho : rho0_[i]) + span * f_.drho[i];
        rho0_[i] = rho;
        umax2 = std::max(umax2, u2);
    }
    verletStep_ = (verletStep_ + 1) % numerics_.eulerEvery;
    previousDeltaT_ = dt;
    bodies_.kick(0.5 * dt), bodies_.drift(dt), bodies_.kick(0.5 * dt);
    placeBoundaries(time);
    moved(std::max(std::sqrt(umax2), boundarySpeed(dt)) * dt);
    evaluateRates();
}

// delta+-SPH particle shifting, once per step after the integrator.
template <int Dim>
void DeltaSphSolver<Dim>::shift(double dt) {
    const double umax = statistics(0).umax;
    updatePressureAndVolumes();  // the step may have re-sorted the particles since the last rate evaluation
    double largest = 0;
    withKernel<Dim>(scene_.parameters.kernel, [&](auto kernel) {
        largest =
            particleShifts<Dim, decltype(kernel)>(f_, cells_, scene_.parameters, numerics_.shifting, dt, umax, shift_);
    });
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    double work = 0;  // the potential energy the shifts give: - sum m g . dx
#pragma omp parallel for schedule(static) reduction(+ : work)
    for (std::ptrdiff_t i = b; i < e; ++i)
        for (int d = 0; d < Dim; ++d) {
            f_.x[d][i] += shift_[d][i];
            work -= f_.m[i] * scene_.gravity[d] * shift_[d][i];
        }
    scene_.energy.shifting += work;
    moved(largest);
}

// Sorts in the middle of a symplectic step: the start-of-step copies travel with their particles as fields.
template <int Dim>
void DeltaSphSolver<Dim>::sortCarrying() {
    auto& ps = scene_.particles;
    const bool withPosition = !x0_[0].empty();  // Verlet carries only u and rho
    // All three added before any is written: an addField may move the fields added before it.
    ps.addField("stepStartPosition", FieldType::vector);
    ps.addField("stepStartVelocity", FieldType::vector);
    ps.addField("stepStartDensity", FieldType::scalar);
    Field& x0 = ps.field("stepStartPosition");
    Field& u0 = ps.field("stepStartVelocity");
    Field& r0 = ps.field("stepStartDensity");
    for (int d = 0; d < Dim; ++d) {
        if (withPosition) std::copy(x0_[d].begin(), x0_[d].end(), x0.comp[d].begin());
        std::copy(u0_[d].begin(), u0_[d].end(), u0.comp[d].begin());
    }
    std::copy(rho0_.begin(), rho0_.end(), r0.comp[0].begin());
    sortNow();
    const Field& x1 = ps.field("stepStartPosition");
    const Field& u1 = ps.field("stepStartVelocity");
    const std::size_t n = f_.fluidEnd;
    for (int d = 0; d < Dim; ++d) {
        if (withPosition) std::copy_n(x1.comp[d].begin(), n, x0_[d].begin());
        // The sort wrapped the positions into the periodic box: the start-of-step copy follows by whole periods.
        if (withPosition && numerics_.periodic[d]) {
            const double L = numerics_.domainMax[d] - numerics_.domainMin[d];
            for (std::size_t i = 0; i < n; ++i) x0_[d][i] -= L * std::round((x0_[d][i] - f_.x[d][i]) / L);
        }
        std::copy_n(u1.comp[d].begin(), n, u0_[d].begin());
    }
    std::copy_n(ps.field("stepStartDensity").comp[0].begin(), n, rho0_.begin());
    ps.removeField("stepStartPosition");
    ps.removeField("stepStartVelocity");
    ps.removeField("stepStartDensity");
    bindFields();
}

template <int Dim>
void DeltaSphSolver<Dim>::checkState(double time) const {
    const FluidParameters& par = scene_.parameters;
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    std::ptrdiff_t bad = std::numeric_limits<std::ptrdiff_t>::max();
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        bool ok = std::isfinite(f_.rho[i]) && std::abs(f_.rho[i] / par.rho0 - 1) < 0.5;
        for (int d = 0; d < Dim; ++d)
            ok = ok && std::isfinite(f_.u[d][i]) &&
                 (numerics_.periodic[d] || (f_.x[d][i] >= domainMin_[d] && f_.x[d][i] <= domainMax_[d]));
        if (!ok) bad = std::min(bad, i);
    }
    if (bad == std::numeric_limits<std::ptrdiff_t>::max()) return;
    const auto& ps = scene_.particles;
    const std::size_t i = static_cast<std::size_t>(bad);
    std::ostringstream os;
    os.precision(6);
    os << "the run diverged at time " << time << ": fluid particle " << ps.ids()[i] << " at (";
    for (int d = 0; d < Dim; ++d) os << (d ? " " : "") << f_.x[d][i];
    os << ") has density " << f_.rho[i] << " (rho0 " << par.rho0 << ") and velocity (";
    for (int d = 0; d < Dim; ++d) os << (d ? " " : "") << f_.u[d][i];
    os << ")";
    bool outside = false;
    for (int d = 0; d < Dim; ++d)
        outside = outside || (!numerics_.periodic[d] && !(f_.x[d][i] >= domainMin_[d] && f_.x[d][i] <= domainMax_[d]));
    if (outside)
        os << "; it left the domain (through a wall or too fast)";
    else if (!std::isfinite(f_.rho[i]))
        os << "; the state is not a number";
    else
        os << "; its density is more than 50 % away from rho0";
    os << ". The last time folder written is intact. Try a smaller maxCo, a larger c0, or more viscosity.";
    throw FatalError(os.str());
}

template <int Dim>
std::string DeltaSphSolver<Dim>::throughputDetail(double particleStepsPerSecond) const {
    const double neighbours = meanNeighbours();
    const double fluidShare = static_cast<double>(scene_.nFluid()) / static_cast<double>(particleCount());
    std::ostringstream s;
    s << ", mean neighbours of a fluid particle: " << neighbours
      << ", pair interactions/s: " << particleStepsPerSecond * fluidShare * neighbours;
    return s.str();
}

template <int Dim>
double DeltaSphSolver<Dim>::meanNeighbours() const {
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f_.fluidBegin), e = static_cast<std::ptrdiff_t>(f_.fluidEnd);
    double total = 0;
#pragma omp parallel for schedule(static) reduction(+ : total)
    for (std::ptrdiff_t i = b; i < e; ++i) {
        std::size_t n = 0;
        cells_.forEachNeighbour(static_cast<std::size_t>(i), [&](std::size_t, const Vec<Dim>&, double) { ++n; });
        total += static_cast<double>(n);
    }
    return e > b ? total / static_cast<double>(e - b) : 0.0;
}

template <int Dim>
void DeltaSphSolver<Dim>::describe(std::ostream& os) const {
    const FluidParameters& par = scene_.parameters;
    const auto& ps = scene_.particles;
    os << "Particles: fluid " << ps.count(ParticleKind::fluid) << ", wall " << ps.count(ParticleKind::wall) << "\n";
    os << "Fluid: rho0 " << par.rho0 << ", c0 " << par.c0 << " m/s, "
       << (par.eos.type == EquationOfState::Type::linear ? "linear" : "tait") << " equation of state\n";
    os << "Kernel: " << par.kernel << ", dx " << par.dx << ", h " << par.h << " (h/dx " << par.h / par.dx
       << "), support " << par.supportRadius << "\n";
    os << "Passes:";
    if (f_.wallEnd > f_.wallBegin) {
        os << " wallBoundary(" << wallModelName(par.wallModel) << ", "
           << (par.slip == WallSlip::noSlip ? "noSlip" : "freeSlip");
        if (par.repulsionRange > 0)
            os << ", repulsion within " << par.repulsionRange / par.dx << " dx, D " << par.repulsionStrength
               << " m^2/s^2";
        os << ")";
    }
    if (par.diffusion == DensityDiffusion::antuono) os << " densityGradient(renormalised)";
    os << " rates(continuity, momentum";
    if (par.viscosity == ViscosityModel::artificial && par.alpha > 0) os << ", artificialViscosity alpha " << par.alpha;
    if (par.viscosity == ViscosityModel::laminar && par.nu > 0) os << ", laminarViscosity nu " << par.nu;
    if (par.sps) os << ", SPS turbulence C_s " << par.smagorinsky << " C_I " << par.blin;
    if (par.diffusion != DensityDiffusion::none)
        os << ", diffusion " << diffusionName(par.diffusion) << " delta " << par.delta;
    if (numerics_.energyBudget) os << ", energy exchanges for energyBudget";
    os << ")\n";
    for (const auto& z : numerics_.damping)
        os << "Damping zone: " << z.name << " (strength " << z.strength << " 1/s, exponent " << z.exponent << ")\n";
    for (const auto& m : motion_.describe()) os << "Moving walls: " << m << "\n";
    for (const auto& b : bodies_.describe()) os << "Floating body: " << b << "\n";
    if (!structure_.empty())
        os << "Structure: " << structure_.size() << " wall particles follow the wetted solid particles\n";
    if (numerics_.shifting.enabled)
        os << "Shifting: deltaPlus (R " << numerics_.shifting.R << ", n " << numerics_.shifting.n
           << ", free-surface detection by the renormalisation matrix)\n";
    os << "Integrator: " << numerics_.integrator;
    if (numerics_.integrator == "verlet") os << " (Euler step every " << numerics_.eulerEvery << ")";
    os << "; neighbour search: cell list, skin " << cells_.skin() << ", " << cells_.cellsPerRadius()
       << " cells per search radius";
    for (int d = 0; d < Dim; ++d)
        if (numerics_.periodic[d]) os << ", periodic " << "xyz"[d];
    os << "\n";
    os << "Fields:";
    for (const auto& fld : ps.fields()) os << " " << fld.name;
    os << "\n";
}

template class DeltaSphSolver<2>;
template class DeltaSphSolver<3>;

}  // namespace op
