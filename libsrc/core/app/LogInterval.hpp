#pragma once
// How often a run prints its per-step block ("Time = ...", "deltaT = ...", "Courant Number ...",
// "ExecutionTime = ..."): controlDict's logControl timeStep (every `steps` steps, 1 by default as in OpenFOAM) or
// runTime (once per `seconds` of simulated time). The first and the last step are always printed.
namespace op {

struct LogInterval {
    long steps = 1;
    double seconds = 0;  // > 0: by simulated time instead of steps
};

}  // namespace op
