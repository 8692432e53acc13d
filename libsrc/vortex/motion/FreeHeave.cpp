#include "vortex/motion/FreeHeave.hpp"

#include <cmath>
#include <numbers>

namespace op::vortex {

FreeHeave::FreeHeave(const FreeHeaveProperties& properties) : properties_(properties) {
    current_.position = Vec2(0.0, properties.equilibrium + properties.initialDisplacement);
    current_.velocity = Vec2(0.0, properties.initialVelocity);
    previous_ = current_;
}

Vec2 FreeHeave::position(double t) const {
    const MotionSegment& s = segmentAt(t);
    const double tau = t - s.start;
    return s.position + tau * s.velocity + 0.5 * tau * tau * s.acceleration;
}

Vec2 FreeHeave::velocity(double t) const {
    const MotionSegment& s = segmentAt(t);
    return s.velocity + (t - s.start) * s.acceleration;
}

Vec2 FreeHeave::acceleration(double t) const {
    return segmentAt(t).acceleration;
}

double FreeHeave::period() const {
    return 2.0 * std::numbers::pi * std::sqrt((properties_.mass + addedMass_) / properties_.stiffness);
}

Vec2 FreeHeave::excursion() const {
    const double omega = 2.0 * std::numbers::pi / period();
    return Vec2(0.0, std::hypot(properties_.initialDisplacement, properties_.initialVelocity / omega));
}

void FreeHeave::startStep(double t, double dt, const Vec2& fluidForce) {
    const MotionSegment last = current_;
    lastForce_ = fluidForce.y() + addedMass_ * last.acceleration.y();
    MotionSegment next;
    next.start = t;
    next.position = position(t);
    next.velocity = velocity(t);
    // the spring and damper at the step's middle, z + z' dt/2 + z'' dt^2/8 and z' + z'' dt/2, solved for z''
    const double k = properties_.stiffness, c = properties_.damping;
    const double z = next.position.y() - properties_.equilibrium, w = next.velocity.y();
    const double inertia = properties_.mass + addedMass_ + k * dt * dt / 8.0 + c * dt / 2.0;
    next.acceleration = Vec2(0.0, (lastForce_ - k * (z + 0.5 * dt * w) - c * w) / inertia);
    previous_ = last;
    current_ = next;
}

}  // namespace op::vortex
