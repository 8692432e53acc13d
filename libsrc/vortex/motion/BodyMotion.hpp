#pragma once
// Prescribed rigid motion of the body, selected by name: `heave` or `sway` (the centre translates),
//   x_c(t) = x_0 + A sin(omega t) r(t) e,   r(t) = (1 - cos(pi t / T_ramp)) / 2 for t < T_ramp, else 1,
// with e vertical (heave, x_0 = (0, -h)) or horizontal (sway); or `roll` (the body turns about its centre, fixed
// at x_0), theta(t) = theta_A sin(omega t) r(t), counter-clockwise in the (x, z) plane, `amplitude` in degrees.
// The smooth ramp avoids an impulsive start. Or `free` (FreeHeave.hpp): the body heaves on a spring under the
// fluid's force.
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "core/Vector.hpp"
#include "core/selection/Registry.hpp"

namespace op::vortex {

// A stretch of motion at constant acceleration from `start`: how a free body moves over one step, and what a
// restart needs to continue it.
struct MotionSegment {
    double start = 0.0;
    Vec2 position = Vec2::Zero(), velocity = Vec2::Zero(), acceleration = Vec2::Zero();
};

// A forced translation x_0 + A sin(omega t) r(t) e (heave, sway): what a Fourier projection of the force needs.
struct HarmonicTranslation {
    Vec2 direction = Vec2::Zero();
    double amplitude = 0.0, period = 0.0, rampTime = 0.0;
};

class BodyMotion {
public:
    virtual ~BodyMotion() = default;
    virtual Vec2 position(double t) const = 0;
    virtual Vec2 velocity(double t) const = 0;
    virtual Vec2 acceleration(double t) const = 0;
    virtual double period() const = 0;
    virtual Vec2 meanPosition() const = 0;  // where the linear (mean-position) body condition is applied
    // The largest excursion from the mean position along each axis, |x_c(t) - x_0| <= excursion() component-wise
    // at all times (checked against the tank before a run).
    virtual Vec2 excursion() const = 0;
    // Rotation about the centre (counter-clockwise, radians); none unless the motion rotates.
    virtual bool rotates() const { return false; }
    virtual double angle(double) const { return 0.0; }
    virtual double angularVelocity(double) const { return 0.0; }
    virtual double angularAcceleration(double) const { return 0.0; }
    // The forced harmonic translation, if the motion is one (heave, sway).
    virtual std::optional<HarmonicTranslation> harmonicTranslation() const { return std::nullopt; }

    // A body that moves under the fluid's force instead of a prescribed law (FreeHeave.hpp): the flow gives it
    // the panel method's added mass once, and at the start of each step the fluid's force over the last step.
    virtual bool responds() const { return false; }
    virtual void setAddedMass(const Eigen::Matrix2d&) {}
    virtual void startStep(double /*t*/, double /*dt*/, const Vec2& /*fluidForce*/) {}
    virtual MotionSegment segment() const { return {}; }  // the last step's, for a restart
    virtual void restoreSegment(const MotionSegment&) {}
};

using BodyMotionRegistry = Registry<BodyMotion, const Dictionary&>;
std::unique_ptr<BodyMotion> selectBodyMotion(const Dictionary& dict);

// Harmonic oscillation along a fixed direction with a cosine ramp.
class HarmonicMotion : public BodyMotion {
public:
    HarmonicMotion(const Vec2& centre, const Vec2& direction, double amplitude, double period, double rampTime);
    Vec2 position(double t) const override;
    Vec2 velocity(double t) const override;
    Vec2 acceleration(double t) const override;
    double period() const override { return period_; }
    Vec2 meanPosition() const override { return centre_; }
    Vec2 excursion() const override { return amplitude_ * direction_.cwiseAbs(); }
    std::optional<HarmonicTranslation> harmonicTranslation() const override {
        return HarmonicTranslation{direction_, amplitude_, period_, rampTime_};
    }

private:
    Vec2 centre_, direction_;
    double amplitude_, period_, rampTime_;
};

// Harmonic rotation about a fixed centre with a cosine ramp (roll).
class RollMotion : public BodyMotion {
public:
    RollMotion(const Vec2& centre, double amplitude, double period, double rampTime);
    Vec2 position(double) const override { return centre_; }
    Vec2 velocity(double) const override { return Vec2::Zero(); }
    Vec2 acceleration(double) const override { return Vec2::Zero(); }
    double period() const override { return angle_.period(); }
    Vec2 meanPosition() const override { return centre_; }
    Vec2 excursion() const override { return Vec2::Zero(); }
    bool rotates() const override { return true; }
    double angle(double t) const override;
    double angularVelocity(double t) const override;
    double angularAcceleration(double t) const override;

private:
    Vec2 centre_;
    HarmonicMotion angle_;  // theta(t) as the x of a harmonic motion (amplitude in radians)
};

}  // namespace op::vortex
