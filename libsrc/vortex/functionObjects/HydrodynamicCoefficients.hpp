#pragma once
// type hydrodynamicCoefficients;   (vortexPlate, a body in forced heave or sway)
// The force's added mass and damping per period of the forced motion x(t) = A sin(omega t), by Fourier projection
// of the force along the motion, F = -a x'' - b x' + (mean, higher harmonics), over each whole period after the
// ramp (the midpoint rule on the force's samples, each at the middle of its step; FourierProjection.hpp's trapezoid
// needs samples at the period's ends, which mid-step forces are not; its decomposition is used):
//   a = (2 / T) int F sin(omega t) dt / (A omega^2),   b = -(2 / T) int F cos(omega t) dt / (A omega),
// with a / a_pot against the panel method's potential added mass, and the energy-equivalent drag coefficient
//   C_D = 3 pi b / (4 rho B A omega)   (int F U dt = -1/2 rho C_D B (A omega)^3 T 4 / (3 pi)),
// B the body's width across the motion, and KC = 2 pi A / B.
// postProcessing/<name>/<startTime>/coefficients.dat: one row per period, at its end.
#include <optional>
#include <string>
#include <vector>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "vortex/flow/VortexFlow.hpp"

namespace op::vortex {

class HydrodynamicCoefficients : public FunctionObject<VortexFlow> {
public:
    HydrodynamicCoefficients(const std::string& name, const Dictionary& dict, const Time& time);

    void start(const Time& time, const VortexFlow& flow) override;
    void observe(const Time& time, const VortexFlow& flow) override;
    void execute(const Time&, const VortexFlow&) override {}  // rows are written as periods end

    struct Period {
        int index = 0;
        double start = 0.0, end = 0.0, addedMass = 0.0, damping = 0.0, addedMassRatio = 0.0, dragCoefficient = 0.0;
    };
    const std::vector<Period>& periods() const { return periods_; }

private:
    void finishPeriod(const VortexFlow& flow);

    std::optional<OutputFile> file_;
    Vec2 direction_ = Vec2::Zero();
    double amplitude_ = 0.0, period_ = 0.0, width_ = 0.0, potential_ = 0.0, windowStart_ = 0.0;
    int index_ = 0;
    double lastSampleTime_ = 0.0, covered_ = 0.0;
    bool haveSample_ = false;
    std::vector<double> t_, force_, weight_;  // the samples of the current period
    std::vector<Period> periods_;
};

}  // namespace op::vortex
