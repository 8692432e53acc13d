#pragma once
// Floating rigid bodies made of wall particles, from constant/rigidBodies (numerics.md 3.1-3.2):
//
//   buoy
//   {
//       region      buoy;              // a wall region of constant/particles/particleInfo
//       density     500;               // or: mass 12.5;  (centre of mass and inertia from the particles)
//       velocity    (0 0);             // initial, optional
//       fixed       no;                // held in place (the fluid force is still measured)
//       fixedAxes   (x);               // optional: translation locked along these axes
//       fixedRotation no;
//       motion      { type sinusoidal; amplitude (0 0.01); period 0.5; rampTime 0.5; }   // optional: prescribed
//                                      // translation (sinusoidal or table, as constant/wallMotion), no rotation; the
//                                      // fluid force is still measured (a forced-oscillation test)
//       pretension  no;                // yes: rest lengths set so that the lines balance the body's net load at
//                                      // the start (its static equilibrium), instead of untensioned lines
//       pretensionOffset (0.01 0);     // optional: the equilibrium is the start shifted by this; the body starts
//                                      // displaced from it (a free-decay test)
//       contact     { type springDashpot; stiffness auto; restitution 0.5; }   // see BodyContact.hpp; or none
//       moorings
//       {
//           left { anchor (0.2 0); fairlead (0.45 0.3); stiffness 10000; restLength 0.35; damping 0; }
//           right { type catenary; anchor (2 0); fairlead (0.65 0.3); length 1.6; weight 20; EA 1e6; seabed yes; }
//       }                              // fairlead: world point at the start; restLength: default the start length;
//                                      // type linearSpring (default, MooringSpring.hpp) or catenary (CatenaryLine.hpp)
//   }
//
// A body does not pass through other walls (fixed, moving, other bodies): BodyContact's spring-dashpot acts between
// its particles and theirs (on by default).
// The fluid sees the body's particles as Adami walls moving with the body, with the fluid's own particle mass
// (their volume): the body's density enters only its mass and inertia, so a light body does not let the fluid in.
// The force on a body is the reaction of the fluid-wall pair terms of the momentum equation (pressure and
// viscosity) summed over its particles; with gravity and the moorings it drives the body inside the fluid
// integrator's own stages.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fluid/FluidFields.hpp"
#include "fluid/FluidScene.hpp"
#include "fluid/WallPairAcceleration.hpp"
#include "fluid/WallMotion.hpp"
#include "fluid/rigid/BodyContact.hpp"
#include "fluid/rigid/CatenaryLine.hpp"
#include "fluid/rigid/MooringSpring.hpp"
#include "fluid/rigid/RigidBody.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

template <int Dim>
class FloatingBodies {
public:
    using AngularVector = typename RigidBody<Dim>::AngularVector;

    FloatingBodies() = default;
    // Reads constant/rigidBodies if it exists. Adds the particle field bodyOffset (body-frame offsets). A restart
    // (restartFolder not empty) takes the offsets from the particles and the bodies' state from
    // <restartFolder>/uniform/rigidBodies.
    FloatingBodies(const std::filesystem::path& caseDir, ParticleSet<Dim>& particles, const Vec<Dim>& gravity,
                   const std::filesystem::path& restartFolder = {});

    bool empty() const { return bodies_.empty(); }
    // Fails (naming both files) if a body's region is also moved by constant/wallMotion.
    void checkNotPrescribed(const WallMotion<Dim>& motion) const;
    // Is wall region r part of a body?
    bool isBodyRegion(int region) const {
        return region >= 0 && region < static_cast<int>(bodyOfRegion_.size()) && bodyOfRegion_[region] >= 0;
    }

    // Sums the fluid force and torque, and the contact force and torque, on every body at the current state and
    // updates its accelerations.
    template <class Kernel>
    void computeForces(const FluidFields<Dim>& f, const ParticleSet<Dim>& ps, const CellList<Dim>& cells,
                       const FluidParameters& par);
    // For bodies with `pretension yes`: sets the lines' rest lengths so that, at the current state, their
    // tensions (non-negative, least squares) balance the fluid force and the weight. Call after computeForces.
    void pretension();
    // Bodies with a prescribed motion take its position, velocity and acceleration at time t.
    void prescribe(double t);
    // Places every body particle rigidly: position, velocity and acceleration.
    void place(FluidFields<Dim>& f, const ParticleSet<Dim>& ps) const;

    // Integrator stages: remember / return to the start-of-step state, then kick and drift every body.
    void saveStart();
    void restoreStart();
    void kick(double dt);
    void drift(double dt);
    // The fastest point of any body (for the neighbour-list skin).
    double maxPointSpeed() const;

    void report(std::vector<FloatingBodyReport<Dim>>& out) const;
    // The bodies' whole state (17 significant digits, so that a restart continues bit for bit), as the dictionary
    // <time>/uniform/rigidBodies.
    std::string stateDictionary(const std::string& timeName) const;
    std::vector<std::string> describe() const;

private:
    struct Body {
        RigidBody<Dim> rb, start;
        Vec<Dim> A = Vec<Dim>::Zero(), fluidForce = Vec<Dim>::Zero(), contactForce = Vec<Dim>::Zero();
        AngularVector alpha = RigidBody<Dim>::zeroAngular(), fluidTorque = RigidBody<Dim>::zeroAngular(),
                      contactTorque = RigidBody<Dim>::zeroAngular();
        BodyContact<Dim> contact;
        std::vector<MooringSpring<Dim>> moorings;
        std::vector<CatenaryLine<Dim>> catenaries;
        std::string region;
        int regionIndex = -1;
        double radius = 0;  // farthest particle from the centre
        std::size_t particles = 0;
        bool pretension = false;
        Vec<Dim> pretensionOffset = Vec<Dim>::Zero();
        std::shared_ptr<const MotionLaw<Dim>> motion;  // prescribed translation, if any
        Vec<Dim> motionOrigin = Vec<Dim>::Zero();      // the centre the law moves from
    };
    void updateAccelerations(Body& b) const;
    void readState(const std::filesystem::path& file);

    std::vector<Body> bodies_;
    std::vector<int> bodyOfRegion_;  // region index -> body index, -1 for other regions
    Vec<Dim> gravity_ = Vec<Dim>::Zero();
    std::vector<double> particleForce_, contactParticleForce_;  // scratch: Dim per wall particle
};

extern template class FloatingBodies<2>;
extern template class FloatingBodies<3>;

}  // namespace op

namespace op {

template <int Dim>
template <class Kernel>
void FloatingBodies<Dim>::computeForces(const FluidFields<Dim>& f, const ParticleSet<Dim>& ps,
                                        const CellList<Dim>& cells, const FluidParameters& par) {
    if (bodies_.empty()) return;
    const double h = par.h;
    const PairCoefficients vc(par);
    const IntField& region = ps.intField("region");
    particleForce_.assign(Dim * f.wallEnd, 0.0);
    contactParticleForce_.assign(Dim * f.wallEnd, 0.0);
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.wallBegin), e = static_cast<std::ptrdiff_t>(f.wallEnd);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t kk = b; kk < e; ++kk) {
        const std::size_t k = static_cast<std::size_t>(kk);
        if (!isBodyRegion(region.values[k])) continue;
        Vec<Dim> Fk = Vec<Dim>::Zero();
        // The acceleration fluid particle i receives from k (FluidRates' wall term), with r_ik = -r_ki.
        cells.forEachNeighbour(k, ParticleKind::fluid, [&](std::size_t i, const Vec<Dim>& rki, double r2) {
            const Vec<Dim> rik = -rki;
            Fk -= f.m[i] * wallPairAcceleration(f, vc, i, k, rik, r2, Kernel::gradFactor(std::sqrt(r2), h));
        });
        for (int d = 0; d < Dim; ++d) particleForce_[Dim * k + d] = Fk[d];
        // Contact with the wall particles of everything else (not this body's own).
        const int self = bodyOfRegion_[region.values[k]];
        const BodyContact<Dim>& contact = bodies_[static_cast<std::size_t>(self)].contact;
        if (!contact.enabled()) continue;
        Vec<Dim> Ck = Vec<Dim>::Zero();
        const double d2 = contact.distance * contact.distance;
        cells.forEachNeighbour(k, ParticleKind::wall, [&](std::size_t j, const Vec<Dim>& rkj, double r2) {
            if (r2 >= d2 || (isBodyRegion(region.values[j]) && bodyOfRegion_[region.values[j]] == self)) return;
            Vec<Dim> ukj;
            for (int d = 0; d < Dim; ++d) ukj[d] = f.u[d][k] - f.u[d][j];
            Ck += contact.force(rkj, ukj);
        });
        for (int d = 0; d < Dim; ++d) contactParticleForce_[Dim * k + d] = Ck[d];
    }
    for (auto& body : bodies_) {
        body.fluidForce.setZero(), body.fluidTorque = RigidBody<Dim>::zeroAngular();
        body.contactForce.setZero(), body.contactTorque = RigidBody<Dim>::zeroAngular();
    }
    for (std::size_t k = f.wallBegin; k < f.wallEnd; ++k) {
        const int r = region.values[k];
        if (!isBodyRegion(r)) continue;
        Body& body = bodies_[static_cast<std::size_t>(bodyOfRegion_[r])];
        Vec<Dim> Fk, Ck, xk;
        for (int d = 0; d < Dim; ++d)
            Fk[d] = particleForce_[Dim * k + d], Ck[d] = contactParticleForce_[Dim * k + d], xk[d] = f.x[d][k];
        body.fluidForce += Fk;
        body.fluidTorque += body.rb.torque(xk, Fk);
        body.contactForce += Ck;
        body.contactTorque += body.rb.torque(xk, Ck);
    }
    for (auto& body : bodies_) updateAccelerations(body);
}

}  // namespace op
