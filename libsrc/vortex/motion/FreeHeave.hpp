#pragma once
// A body on a heave spring, moved by the vortex method's force (motion { type free; }): per unit span,
//   M z'' = F_z - k (z - z_eq) - c z',
// where F_z is the fluid's force (pressure and vorticity, hydrostatics left out: the spring carries the body's
// weight less its buoyancy at z_eq, the submergence). Sway and roll are held; their forces go to the mounting.
//
// F_z holds the added-mass reaction -m_a z''. The flow's force is the change of impulse over the last step, so
// fed back explicitly that reaction would be one step late, and a body lighter than its added mass (a plate: m_a
// = rho pi B^2 / 4 per unit span) would diverge. The panel method's own m_a is therefore taken out of the
// force with the acceleration the body had over that step, F' = F_z + m_a z''_last, and put on the left:
//   (M + m_a) z'' = F' - k (z - z_eq) - c z'.
// Without vorticity F' vanishes to the impulse's differencing error, and the body swings at 2 pi sqrt((M + m_a)/k).
// Under a free surface m_a is the tank's with the surface held at Phi = 0 (VortexFlow::tankAddedMass, the
// infinite-frequency limit: the part of the force that follows the acceleration at once); the waves' part of the
// force, which depends on the motion's history, stays in F'.
// Each step the body moves at one constant acceleration, taken from the spring and damper at the step's middle
// (implicit, so a stiff spring is no limit: for F' = 0 the step map keeps the energy exactly and errs in phase
// by (omega dt)^2 / 24) and from F' of the last step (first order in dt: a force from shedding acts one step late).
#include "vortex/motion/BodyMotion.hpp"

namespace op::vortex {

struct FreeHeaveProperties {
    double mass = 0.0;         // M [kg/m]
    double stiffness = 0.0;    // k [N/m per m]
    double damping = 0.0;      // c [N s/m per m]
    double equilibrium = 0.0;  // z_eq [m], the centre's depth at rest (negative below the still-water line)
    double initialDisplacement = 0.0, initialVelocity = 0.0;  // z(0) - z_eq [m], z'(0) [m/s]
};

class FreeHeave : public BodyMotion {
public:
    explicit FreeHeave(const FreeHeaveProperties& properties);  // at rest at t = 0 (a restart restores its segment)

    Vec2 position(double t) const override;
    Vec2 velocity(double t) const override;
    Vec2 acceleration(double t) const override;
    // the natural period with the panel method's added mass (in vacuo until the flow sets it)
    double period() const override;
    Vec2 meanPosition() const override { return Vec2(0.0, properties_.equilibrium); }
    // the undamped swing's amplitude from the initial state: the body's energy only falls in a fluid at rest
    Vec2 excursion() const override;

    bool responds() const override { return true; }
    void setAddedMass(const Eigen::Matrix2d& addedMass) override { addedMass_ = addedMass(1, 1); }
    void startStep(double t, double dt, const Vec2& fluidForce) override;
    MotionSegment segment() const override { return current_; }
    void restoreSegment(const MotionSegment& segment) override { previous_ = current_ = segment; }

    const FreeHeaveProperties& properties() const { return properties_; }
    double addedMass() const { return addedMass_; }
    // F' of the last step: the fluid's force without the added-mass reaction
    double forceWithoutAddedMass() const { return lastForce_; }

private:
    const MotionSegment& segmentAt(double t) const { return t < current_.start ? previous_ : current_; }

    FreeHeaveProperties properties_;
    double addedMass_ = 0.0, lastForce_ = 0.0;
    MotionSegment previous_, current_;  // the queries of the last step's force need the segment before
};

}  // namespace op::vortex
