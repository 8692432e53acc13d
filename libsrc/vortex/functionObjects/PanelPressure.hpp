#pragma once
// type panelPressure;   (vortexPlate, a body that does not turn, in unbounded fluid with pressureForce
//                        bernoulliFunction in system/vortexSchemes)
// The pressure on each panel of the body's contour as a time series: the load an elastic model of the body takes
// (sphSolidFoam's `loads { <name> { type panelPressure; file ...; } }`, libsrc/solid/PanelPressureLoad.hpp).
// postProcessing/<name>/<startTime>/panelPressure.dat: header lines give the panels in the body's frame (midpoint
// relative to the body's centre, outward normal, length), then one row per pressure integration (each step's
// start, after its release): time, the body's acceleration (the frame's, for a model held at its clamp), and p on
// each panel [Pa], up to a constant (a constant pressure on a closed contour has no resultant).
#include <optional>
#include <string>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "vortex/flow/VortexFlow.hpp"

namespace op::vortex {

class PanelPressure : public FunctionObject<VortexFlow> {
public:
    PanelPressure(const std::string& name, const Dictionary& dict, const Time& time);

    void start(const Time& time, const VortexFlow& flow) override;
    void observe(const Time& time, const VortexFlow& flow) override;
    void execute(const Time&, const VortexFlow&) override {}  // a row for each new pressure, whatever the interval

    const std::filesystem::path& path() const { return file_->path(); }

private:
    std::optional<OutputFile> file_;
    double lastTime_ = 0.0;
    bool written_ = false;
};

}  // namespace op::vortex
