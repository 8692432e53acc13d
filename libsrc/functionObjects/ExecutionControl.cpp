#include "functionObjects/ExecutionControl.hpp"

#include <cmath>
#include <string>

#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {
// A function (not a namespace-scope object): the references that list them are built at static initialisation.
const std::vector<std::string>& modeNames() {
    static const std::vector<std::string> names{"adjustableRunTime", "none", "outputTime", "runTime", "timeStep",
                                                "writeTime"};
    return names;
}
}  // namespace

// The keys ExecutionControl reads below (and FunctionObject and FunctionObjectList read: log, enabled, libs), as
// each function object's reference describes them.
std::vector<KeyDescription> functionObjectControlKeys() {
    const std::vector<std::string>& modes = modeNames();
    return {
        {.name = "<name>/writeControl",
         .type = "word",
         .fallback = "timeStep",
         .choices = modes,
         .meaning = "when the object acts and writes: every writeInterval steps (timeStep), every writeInterval "
                    "seconds of simulated time (adjustableRunTime, runTime), at the solver's writes (writeTime, "
                    "outputTime), or never (none)"},
        {.name = "<name>/writeInterval",
         .type = "scalar",
         .fallback = "1",
         .meaning = "steps (an integer >= 1) with timeStep; seconds (> 0, then required) with adjustableRunTime "
                    "and runTime; unused otherwise"},
        {.name = "<name>/executeControl",
         .type = "word",
         .example = "timeStep",
         .choices = modes,
         .meaning = "as writeControl (OpenFOAM's name for when an object acts); when given, writeControl and "
                    "writeInterval are not read",
         .alternativeTo = "writeControl"},
        {.name = "<name>/executeInterval",
         .type = "scalar",
         .example = "1",
         .meaning = "as writeInterval, with executeControl",
         .alternativeTo = "writeInterval"},
        {.name = "<name>/timeStart",
         .type = "scalar",
         .example = "0",
         .units = "s",
         .meaning = "the object acts from this time on (default: always)",
         .optional = true},
        {.name = "<name>/timeEnd",
         .type = "scalar",
         .example = "1",
         .units = "s",
         .meaning = "and until this time (default: the end)",
         .optional = true},
        {.name = "<name>/log",
         .type = "switch",
         .fallback = "no",
         .meaning = "yes: the object also prints what it writes to the log"},
        {.name = "<name>/enabled", .type = "switch", .fallback = "yes", .meaning = "no: the object is not built"},
        {.name = "<name>/libs",
         .type = "list",
         .example = "(fieldFunctionObjects)",
         .meaning = "accepted and ignored (OpenFOAM's libraries): every function object here is built in",
         .optional = true},
    };
}

ExecutionControl::ExecutionControl(const Dictionary& dict, const std::string& prefix, Mode fallback) : mode_(fallback) {
    const std::string controlKey = prefix + "Control", intervalKey = prefix + "Interval";
    if (dict.found(controlKey)) {
        const std::string m = dict.getChoice(controlKey, modeNames());
        if (m == "timeStep") mode_ = Mode::timeStep;
        else if (m == "writeTime" || m == "outputTime") mode_ = Mode::writeTime;
        else if (m == "none") mode_ = Mode::none;
        else mode_ = Mode::runTime;
    }
    if (mode_ == Mode::timeStep) interval_ = static_cast<double>(dict.getOrDefault<long>(intervalKey, 1, atLeast(1)));
    else if (mode_ == Mode::runTime) interval_ = dict.get<double>(intervalKey, greaterThan(0));
    else if (dict.found(intervalKey)) dict.markUsed(intervalKey);
    timeStart_ = dict.getOrDefault<double>("timeStart", timeStart_);
    timeEnd_ = dict.getOrDefault<double>("timeEnd", timeEnd_);
    // An empty window would leave the object silent for the whole run.
    if (dict.found("timeEnd") && !(timeEnd_ >= timeStart_))
        dict.failAt("timeEnd", "timeEnd " + std::to_string(timeEnd_) + " is before timeStart " +
                                   std::to_string(timeStart_) + ": the object would never act");
}

bool ExecutionControl::due(const Time& time) {
    const double t = time.value();
    if (t < timeStart_ - 0.5 * time.deltaT() || t > timeEnd_ + 0.5 * time.deltaT()) return false;
    switch (mode_) {
        case Mode::none: return false;
        case Mode::writeTime: return time.writeTime();
        case Mode::timeStep: return time.timeIndex() % static_cast<long>(interval_) == 0;
        case Mode::runTime: {
            const long index = static_cast<long>(std::floor((t + 0.5 * time.deltaT()) / interval_));
            if (index == lastIndex_) return false;
            lastIndex_ = index;
            return true;
        }
    }
    return false;
}

}  // namespace op
