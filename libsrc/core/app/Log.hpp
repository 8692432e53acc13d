#pragma once
// What every run prints, in the byte formats that existing log tools (foamLog, PyFoam) grep:
// the banner, "Time = t" blocks, "deltaT = dt", "Courant Number mean: a max: b",
// "ExecutionTime = a s  ClockTime = b s", "End"; plus a progress line at a set wall-clock interval.
#include <chrono>
#include <iosfwd>
#include <string>

#include "core/app/CommandLine.hpp"
#include "core/app/LogInterval.hpp"

namespace op {

// Banner: suite, version and git hash, executable and arguments, date, host, PID, case, threads.
void printBanner(std::ostream& os, const CommandLine& cmd);
// "// * * * ... //" divider line.
void printDivider(std::ostream& os);

// Prints the per-step block (every step, or as `log` says: LogInterval.hpp; the first and last always) and, every
// `progressInterval` seconds of wall time, a progress line with the percentage, the estimated time to the end and
// the throughput in particle-steps per second.
class RunMonitor {
public:
    RunMonitor(std::ostream& os, double startTime, double endTime, double progressInterval = 10.0,
               LogInterval log = {});

    void timeStep(double time, double deltaT, bool adjustable);
    void courant(double mean, double max);
    // Call at the end of each step with the particle count that step advanced.
    void endStep(double time, std::size_t particles, double cpuSeconds, double clockSeconds);
    // Prints the last step's block if the interval held it back (call after the loop).
    void closeSteps();
    // closeSteps(), then "End".
    void end();

    double particleStepsPerSecond() const;
    long steps() const { return steps_; }

private:
    std::ostream& os_;
    double startTime_, endTime_, interval_;
    std::chrono::steady_clock::time_point start_, lastProgress_;
    double particleSteps_ = 0;
    long steps_ = 0;
    LogInterval log_;
    double nextLog_ = 0;  // by simulated time: the next time whose step prints
    bool printing_ = true;
    // The step's block as printed (or held back when the interval skips it, for end()).
    std::string block_;
    void flush();
};

}  // namespace op
