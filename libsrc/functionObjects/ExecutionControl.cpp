#include "functionObjects/ExecutionControl.hpp"

#include <cmath>

namespace op {

ExecutionControl::ExecutionControl(const Dictionary& dict, const std::string& prefix, Mode fallback) : mode_(fallback) {
    const std::string controlKey = prefix + "Control", intervalKey = prefix + "Interval";
    const std::vector<std::string> names{"adjustableRunTime", "none", "outputTime", "runTime", "timeStep", "writeTime"};
    if (dict.found(controlKey)) {
        const std::string m = dict.getChoice(controlKey, names);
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
