#include "vortex/motion/BodyMotion.hpp"

#include "vortex/case/VortexKeys.hpp"
#include "vortex/motion/FreeHeave.hpp"

#include <cmath>
#include <numbers>

namespace op::vortex {
namespace {

constexpr double pi = std::numbers::pi;

std::unique_ptr<BodyMotion> harmonicFromDict(const Dictionary& dict, const Vec2& direction) {
    const KeyReference& keys = bodyPropertiesKeys();
    const double h = keys.get<double>(dict, "motion/submergence");
    const double A = keys.get<double>(dict, "motion/amplitude");
    const double T = keys.get<double>(dict, "motion/period");
    const double rampPeriods = keys.get<double>(dict, "motion/rampPeriods");
    return std::make_unique<HarmonicMotion>(Vec2(0.0, -h), direction, A, T, rampPeriods * T);
}

const bool registeredHeave =
    BodyMotionRegistry::add("heave", [](const Dictionary& dict) { return harmonicFromDict(dict, Vec2(0.0, 1.0)); });
const bool registeredSway =
    BodyMotionRegistry::add("sway", [](const Dictionary& dict) { return harmonicFromDict(dict, Vec2(1.0, 0.0)); });
const bool registeredRoll = BodyMotionRegistry::add("roll", [](const Dictionary& dict) -> std::unique_ptr<BodyMotion> {
    const KeyReference& keys = bodyPropertiesKeys();
    const double h = keys.get<double>(dict, "motion/submergence");
    const double degrees = keys.require<double>(dict, "motion/amplitude", between(0.0, 90.0));  // [deg]
    const double T = keys.get<double>(dict, "motion/period");
    const double rampPeriods = keys.get<double>(dict, "motion/rampPeriods");
    return std::make_unique<RollMotion>(Vec2(0.0, -h), degrees * pi / 180.0, T, rampPeriods * T);
});
const bool registeredFree = BodyMotionRegistry::add("free", [](const Dictionary& dict) -> std::unique_ptr<BodyMotion> {
    const KeyReference& keys = bodyPropertiesKeys();
    FreeHeaveProperties p;
    p.equilibrium = -keys.get<double>(dict, "motion/submergence");
    p.mass = keys.get<double>(dict, "motion/mass");
    p.stiffness = keys.get<double>(dict, "motion/stiffness");
    p.damping = keys.get<double>(dict, "motion/damping");
    p.initialDisplacement = keys.get<double>(dict, "motion/initialDisplacement");
    p.initialVelocity = keys.get<double>(dict, "motion/initialVelocity");
    return std::make_unique<FreeHeave>(p);
});

}  // namespace

std::vector<KeyDescription> bodyMotionKeys() {
    return {
        {.name = "motion", .type = "dictionary", .meaning = "the body's motion: forced, or free on a spring"},
        {.name = "motion/type",
         .type = "word",
         .example = "heave",
         .choices = {"heave", "sway", "roll", "free"},
         .meaning = "heave: vertical, sway: horizontal, a sinusoid about the mean position; roll: a sinusoidal angle; "
                    "free: the body heaves on a spring under the fluid's force (sway and roll held)"},
        {.name = "motion/submergence",
         .type = "scalar",
         .fallback = "0",
         .range = atLeast(0),
         .units = "m",
         .meaning = "the depth of the body's centre below the still-water line (z = 0); free: at rest, where the "
                    "spring holds the body's weight less its buoyancy"},
        {.name = "motion/amplitude",
         .type = "scalar",
         .example = "0.159",
         .range = atLeast(0),
         .units = "m or deg",
         .meaning = "heave and sway: the displacement amplitude [m] (KC = 2 pi A / B); roll: the angle [deg], at "
                    "most 90",
         .onlyWith = "heave sway roll"},
        {.name = "motion/period",
         .type = "scalar",
         .example = "2",
         .range = greaterThan(0),
         .units = "s",
         .meaning = "the motion's period T",
         .onlyWith = "heave sway roll"},
        {.name = "motion/rampPeriods",
         .type = "scalar",
         .fallback = "1",
         .range = atLeast(0),
         .units = "-",
         .meaning = "the amplitude ramps up smoothly over this many periods",
         .onlyWith = "heave sway roll"},
        {.name = "motion/mass",
         .type = "scalar",
         .example = "100",
         .range = atLeast(0),
         .units = "kg/m",
         .meaning = "the body's mass per unit span M (the panel method's added mass is added to it: zero is a "
                    "massless plate)",
         .onlyWith = "free"},
        {.name = "motion/stiffness",
         .type = "scalar",
         .example = "1000",
         .range = greaterThan(0),
         .units = "N/m^2",
         .meaning = "the heave spring's stiffness per unit span k: the body swings at 2 pi sqrt((M + m_a) / k) "
                    "without vorticity",
         .onlyWith = "free"},
        {.name = "motion/damping",
         .type = "scalar",
         .fallback = "0",
         .range = atLeast(0),
         .units = "N s/m^2",
         .meaning = "a linear damper per unit span c beside the spring (0: the fluid alone damps the motion)",
         .onlyWith = "free"},
        {.name = "motion/initialDisplacement",
         .type = "scalar",
         .fallback = "0",
         .units = "m",
         .meaning = "the body's start above (positive) or below its rest position: a free-decay test",
         .onlyWith = "free"},
        {.name = "motion/initialVelocity",
         .type = "scalar",
         .fallback = "0",
         .units = "m/s",
         .meaning = "the body's upward velocity at the start",
         .onlyWith = "free"},
    };
}

std::unique_ptr<BodyMotion> selectBodyMotion(const Dictionary& dict) {
    return BodyMotionRegistry::select(dict, "type", dict);
}

HarmonicMotion::HarmonicMotion(const Vec2& centre, const Vec2& direction, double amplitude, double period,
                               double rampTime)
    : centre_(centre), direction_(direction), amplitude_(amplitude), period_(period), rampTime_(rampTime) {}

// s(t) = A sin(w t) r(t) and its derivatives, with the ramp r and its derivatives
Vec2 HarmonicMotion::position(double t) const {
    const double w = 2 * pi / period_;
    const double r = t < rampTime_ ? 0.5 * (1 - std::cos(pi * t / rampTime_)) : 1.0;
    return centre_ + amplitude_ * std::sin(w * t) * r * direction_;
}

Vec2 HarmonicMotion::velocity(double t) const {
    const double w = 2 * pi / period_;
    double r = 1.0, dr = 0.0;
    if (t < rampTime_) {
        const double k = pi / rampTime_;
        r = 0.5 * (1 - std::cos(k * t));
        dr = 0.5 * k * std::sin(k * t);
    }
    return amplitude_ * (w * std::cos(w * t) * r + std::sin(w * t) * dr) * direction_;
}

Vec2 HarmonicMotion::acceleration(double t) const {
    const double w = 2 * pi / period_;
    double r = 1.0, dr = 0.0, ddr = 0.0;
    if (t < rampTime_) {
        const double k = pi / rampTime_;
        r = 0.5 * (1 - std::cos(k * t));
        dr = 0.5 * k * std::sin(k * t);
        ddr = 0.5 * k * k * std::cos(k * t);
    }
    const double s = std::sin(w * t), c = std::cos(w * t);
    return amplitude_ * (-w * w * s * r + 2 * w * c * dr + s * ddr) * direction_;
}

// the angle is a harmonic "position" along one axis: theta(t) = its x
RollMotion::RollMotion(const Vec2& centre, double amplitude, double period, double rampTime)
    : centre_(centre), angle_(Vec2::Zero(), Vec2(1.0, 0.0), amplitude, period, rampTime) {}

double RollMotion::angle(double t) const {
    return angle_.position(t).x();
}
double RollMotion::angularVelocity(double t) const {
    return angle_.velocity(t).x();
}
double RollMotion::angularAcceleration(double t) const {
    return angle_.acceleration(t).x();
}

}  // namespace op::vortex
