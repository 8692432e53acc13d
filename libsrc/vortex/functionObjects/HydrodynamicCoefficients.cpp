#include "vortex/functionObjects/HydrodynamicCoefficients.hpp"

#include <cmath>
#include <numbers>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"
#include "vortex/forces/FourierProjection.hpp"

namespace op::vortex {

namespace {

// The keys the constructor below reads.
const KeyReference& hydrodynamicCoefficientsKeys() {
    static const KeyReference& reference =
        addFunctionObjectKeys("hydrodynamicCoefficients",
                              "Added mass, damping, a / a_pot, C_D and KC per period of a forced heave or sway, by "
                              "Fourier projection of the force",
                              {"vortexPlate"}, {}, constructs<HydrodynamicCoefficients>());
    return reference;
}

}  // namespace

namespace {

constexpr double pi = std::numbers::pi;

const bool registered = FunctionObjectRegistry<VortexFlow>::add<HydrodynamicCoefficients>("hydrodynamicCoefficients");
const bool described = (hydrodynamicCoefficientsKeys(), true);

}  // namespace

HydrodynamicCoefficients::HydrodynamicCoefficients(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<VortexFlow>(name, dict, time) {}

void HydrodynamicCoefficients::start(const Time& time, const VortexFlow& flow) {
    const std::optional<HarmonicTranslation> h = flow.motion().harmonicTranslation();
    if (!h)
        throw InputError(time.controlDictPath().string() + ": function object '" + name() +
                         "' (hydrodynamicCoefficients) needs a body in forced heave or sway (constant/bodyProperties "
                         "motion type heave or sway)");
    direction_ = h->direction;
    amplitude_ = h->amplitude;
    period_ = h->period;
    // the body's width across the motion, and the panel method's added mass along it
    const Vec2 across(-direction_.y(), direction_.x());
    double lo = 1e300, hi = -1e300;
    for (const Panel& p : flow.potential().contour().panels)
        for (const Vec2& x : {p.start, p.end}) lo = std::min(lo, x.dot(across)), hi = std::max(hi, x.dot(across));
    width_ = hi - lo;
    potential_ = direction_.dot(flow.potential().addedMass(flow.parameters().rho) * direction_);
    // whole periods from the first one that starts after the ramp (and after the run's start, on a restart)
    index_ = static_cast<int>(std::ceil(std::max(h->rampTime, time.value()) / period_ - 1e-9));
    windowStart_ = index_ * period_;
    file_.emplace(caseDir(), name(), startTimeName(), "coefficients.dat",
                  "time[s]\tperiod[-]\tstart[s]\taddedMass[kg/m]\tdamping[kg/(m*s)]\taddedMassRatio[-]\tCD[-]\tKC[-]");
}

void HydrodynamicCoefficients::observe(const Time&, const VortexFlow& flow) {
    if (!file_) return;
    const double t = flow.forceTime();
    if (haveSample_ && t <= lastSampleTime_) return;  // no new force since the last step (the first step has none)
    if (!haveSample_ && flow.time() == t) return;
    const double weight = haveSample_ ? t - lastSampleTime_ : 0.0;
    lastSampleTime_ = t;
    if (!haveSample_) {
        haveSample_ = true;
        return;  // the first force has no step length to weigh it by
    }
    while (t >= windowStart_ + period_) finishPeriod(flow);
    if (t < windowStart_) return;
    t_.push_back(t);
    force_.push_back(flow.force().dot(direction_));
    weight_.push_back(weight);
    covered_ += weight;
    // the period's samples complete (a step that ends on the period's end): its row now, not at the next step
    if (covered_ >= period_ * (1.0 - 1e-6)) finishPeriod(flow);
}

void HydrodynamicCoefficients::finishPeriod(const VortexFlow& flow) {
    const double end = windowStart_ + period_, w = 2.0 * pi / period_;
    double c = 0.0, s = 0.0, covered = 0.0;
    for (std::size_t k = 0; k < t_.size(); ++k) {
        c += force_[k] * std::cos(w * t_[k]) * weight_[k];
        s += force_[k] * std::sin(w * t_[k]) * weight_[k];
        covered += weight_[k];
    }
    // a period the samples cover (not one the run began inside of)
    if (covered > 0.99 * period_) {
        const AddedMassDamping ab = addedMassAndDamping(Harmonic{2.0 * c / covered, 2.0 * s / covered}, amplitude_, w);
        Period p;
        p.index = index_;
        p.start = windowStart_;
        p.end = end;
        p.addedMass = ab.addedMass;
        p.damping = ab.damping;
        p.addedMassRatio = p.addedMass / potential_;
        p.dragCoefficient = 3.0 * pi * p.damping / (4.0 * flow.parameters().rho * width_ * amplitude_ * w);
        periods_.push_back(p);
        file_->row(end, p.index, p.start, p.addedMass, p.damping, p.addedMassRatio, p.dragCoefficient,
                   2.0 * pi * amplitude_ / width_);
    }
    t_.clear();
    force_.clear();
    weight_.clear();
    covered_ = 0.0;
    windowStart_ = end;
    ++index_;
}

}  // namespace op::vortex
