#include "core/app/Log.hpp"

#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <ostream>
#include <sstream>

#include "Version.hpp"

namespace op {

void printDivider(std::ostream& os) {
    os << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";
}

void printBanner(std::ostream& os, const CommandLine& cmd) {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    const std::time_t now = std::time(nullptr);
    char date[64], clock[64];
    std::strftime(date, sizeof date, "%b %d %Y", std::localtime(&now));
    std::strftime(clock, sizeof clock, "%H:%M:%S", std::localtime(&now));
    os << "/*---------------------------------------------------------------------------*\\\n"
       << "  OceanParticles | particle and vortex methods for offshore structures\n"
       << "                 | Version:  " << suiteVersion << "\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Build  : " << suiteVersion << "-" << gitHash << "\n"
       << "Exec   : " << cmd.commandLine() << "\n"
       << "Date   : " << date << "\n"
       << "Time   : " << clock << "\n"
       << "Host   : \"" << host << "\"\n"
       << "PID    : " << getpid() << "\n"
       << "Case   : " << cmd.caseDir().string() << "\n"
       << "nProcs : 1\n"
       << "Threads: " << cmd.threads() << "\n";
    printDivider(os);
}

RunMonitor::RunMonitor(std::ostream& os, double startTime, double endTime, double progressInterval, LogInterval log)
    : os_(os), startTime_(startTime), endTime_(endTime), interval_(progressInterval),
      start_(std::chrono::steady_clock::now()), lastProgress_(start_), log_(log), nextLog_(startTime) {}

void RunMonitor::timeStep(double time, double deltaT, bool adjustable) {
    if (log_.seconds > 0) {
        // A step prints when it reaches the next multiple of the interval (to round-off), the first one always.
        printing_ = steps_ == 0 || time >= nextLog_ - 1e-9 * log_.seconds;
        if (printing_) nextLog_ = (std::floor(time / log_.seconds + 1e-9) + 1) * log_.seconds;
    } else {
        printing_ = steps_ % log_.steps == 0;
    }
    std::ostringstream s;
    s << "Time = " << time << "\n\n";
    if (adjustable) s << "deltaT = " << deltaT << "\n";
    block_ = s.str();
    if (printing_) flush();  // at once, so that what the step itself prints comes after its header
}

void RunMonitor::courant(double mean, double max) {
    std::ostringstream s;
    s << "Courant Number mean: " << mean << " max: " << max << "\n";
    block_ += s.str();
    if (printing_) flush();
}

void RunMonitor::flush() {
    os_ << block_;
    block_.clear();
}

void RunMonitor::endStep(double time, std::size_t particles, double cpuSeconds, double clockSeconds) {
    ++steps_;
    particleSteps_ += static_cast<double>(particles);
    char buf[96];
    std::snprintf(buf, sizeof buf, "ExecutionTime = %.6g s  ClockTime = %.0f s\n\n", cpuSeconds, std::round(clockSeconds));
    block_ += buf;
    if (printing_) flush();
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - lastProgress_).count() < interval_) return;
    lastProgress_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = endTime_ > startTime_ ? (time - startTime_) / (endTime_ - startTime_) : 1.0;
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0.0;
    const long etaSec = std::lround(eta);
    std::snprintf(buf, sizeof buf, "Progress: %5.1f %%  ETA %02ld:%02ld:%02ld  %.3g particle-steps/s\n\n", 100 * fraction,
                  etaSec / 3600, (etaSec / 60) % 60, etaSec % 60, particleStepsPerSecond());
    os_ << buf;
}

double RunMonitor::particleStepsPerSecond() const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return elapsed > 0 ? particleSteps_ / elapsed : 0.0;
}

void RunMonitor::closeSteps() { flush(); }

void RunMonitor::end() {
    flush();
    os_ << "End\n\n";
}

}  // namespace op
