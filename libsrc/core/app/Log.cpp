#include "core/app/Log.hpp"

#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <ostream>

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

RunMonitor::RunMonitor(std::ostream& os, double startTime, double endTime, double progressInterval)
    : os_(os), startTime_(startTime), endTime_(endTime), interval_(progressInterval),
      start_(std::chrono::steady_clock::now()), lastProgress_(start_) {}

void RunMonitor::timeStep(double time, double deltaT, bool adjustable) {
    os_ << "Time = " << time << "\n\n";
    if (adjustable) os_ << "deltaT = " << deltaT << "\n";
}

void RunMonitor::courant(double mean, double max) { os_ << "Courant Number mean: " << mean << " max: " << max << "\n"; }

void RunMonitor::endStep(double time, std::size_t particles, double cpuSeconds, double clockSeconds) {
    ++steps_;
    particleSteps_ += static_cast<double>(particles);
    char buf[96];
    std::snprintf(buf, sizeof buf, "ExecutionTime = %.6g s  ClockTime = %.0f s\n\n", cpuSeconds, std::round(clockSeconds));
    os_ << buf;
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

void RunMonitor::end() { os_ << "End\n\n"; }

}  // namespace op
