#include "vortex/functionObjects/PanelPressure.hpp"

#include <sstream>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op::vortex {

namespace {

// The keys the constructor below reads.
const KeyReference& panelPressureKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "panelPressure", "The pressure on each panel at each step (the load record sphSolidFoam's loads read)",
        {"vortexPlate"}, {}, constructs<PanelPressure>());
    return reference;
}

}  // namespace

namespace {

const bool registered = FunctionObjectRegistry<VortexFlow>::add<PanelPressure>("panelPressure");
const bool described = (panelPressureKeys(), true);

}  // namespace

PanelPressure::PanelPressure(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<VortexFlow>(name, dict, time) {}

void PanelPressure::start(const Time& time, const VortexFlow& flow) {
    const VortexFlowParameters& p = flow.parameters();
    if (!p.pressureForce || flow.motion().rotates())
        throw InputError(time.controlDictPath().string() + ": function object '" + name() +
                         "' (panelPressure) needs the pressure integration: system/vortexSchemes pressureForce "
                         "bernoulliFunction, in unbounded fluid, for a body that does not turn");
    const auto& panels = flow.potential().contour().panels;
    std::ostringstream header;
    header.precision(10);
    header << "panelPressure: p [Pa] on each of " << panels.size()
           << " panels (up to a constant), in the body's frame\n";
    auto line = [&](const char* label, auto value) {
        header << "# " << label;
        for (const Panel& panel : panels) header << '\t' << value(panel);
        header << '\n';
    };
    line("x[m]", [](const Panel& q) { return q.midpoint().x(); });
    line("z[m]", [](const Panel& q) { return q.midpoint().y(); });
    line("nx", [](const Panel& q) { return q.normal().x(); });
    line("nz", [](const Panel& q) { return q.normal().y(); });
    line("length[m]", [](const Panel& q) { return q.length(); });
    header << "# time[s]\tax[m/s^2]\taz[m/s^2]\tp_1[Pa] ... p_" << panels.size() << "[Pa]";
    file_.emplace(caseDir(), name(), startTimeName(), "panelPressure.dat", header.str());
    observe(time, flow);
}

void PanelPressure::observe(const Time&, const VortexFlow& flow) {
    if (!file_) return;
    const Eigen::VectorXd& pressure = flow.bernoulliPanelPressure();
    const double t = flow.bernoulliPressureTime();
    if (pressure.size() == 0 || (written_ && t <= lastTime_)) return;
    const Vec2 a = flow.motion().acceleration(t);
    std::ofstream& out = file_->stream();
    out << t << '\t' << a.x() << '\t' << a.y();
    for (const double v : pressure) out << '\t' << v;
    out << '\n';
    out.flush();
    lastTime_ = t;
    written_ = true;
}

}  // namespace op::vortex
