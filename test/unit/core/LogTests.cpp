// The log lines that foamLog and PyFoam grep must stay byte for byte as OpenFOAM writes them.
#include <catch2/catch.hpp>
#include <sstream>

#include "core/app/Log.hpp"

TEST_CASE("time-step log lines have OpenFOAM's exact format", "[log]") {
    std::ostringstream os;
    op::RunMonitor monitor(os, 0.0, 1.0, 1e9);
    monitor.timeStep(0.005, 1.2e-05, true);
    monitor.courant(0.0123, 0.198);
    monitor.endStep(0.005, 1000, 0.42, 1.2);
    monitor.end();
    CHECK(os.str() ==
          "Time = 0.005\n\ndeltaT = 1.2e-05\nCourant Number mean: 0.0123 max: 0.198\n"
          "ExecutionTime = 0.42 s  ClockTime = 1 s\n\nEnd\n\n");
    CHECK(monitor.steps() == 1);
}

TEST_CASE("the progress line reports percentage, ETA and throughput", "[log]") {
    std::ostringstream os;
    op::RunMonitor monitor(os, 0.0, 2.0, 0.0);  // a progress line after every step
    monitor.endStep(0.5, 5000, 0.1, 0.1);
    const std::string s = os.str();
    CHECK(s.find("Progress:  25.0 %  ETA ") != std::string::npos);
    CHECK(s.find("particle-steps/s") != std::string::npos);
    CHECK(monitor.particleStepsPerSecond() > 0);
}
