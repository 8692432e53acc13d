#pragma once
// When a function object runs, from the keys OpenFOAM users write in controlDict's functions { }:
//   executeControl/writeControl  timeStep | writeTime | outputTime | runTime | adjustableRunTime | none
//   executeInterval/writeInterval  steps (timeStep) or seconds of simulated time (runTime)
//   timeStart, timeEnd           the window in which it runs
#include <string>

#include "core/dictionary/Dictionary.hpp"
#include "core/time/Time.hpp"

namespace op {

class ExecutionControl {
public:
    enum class Mode { timeStep, writeTime, runTime, none };

    // Reads `<prefix>Control` and `<prefix>Interval` (prefix "execute" or "write") and timeStart/timeEnd.
    ExecutionControl(const Dictionary& dict, const std::string& prefix, Mode fallback);

    // True at the steps where the object should act; call once per step.
    bool due(const Time& time);

private:
    Mode mode_;
    double interval_ = 1;
    double timeStart_ = -1e300, timeEnd_ = 1e300;
    long lastIndex_ = -1;
};

}  // namespace op
