// The log lines that foamLog and PyFoam grep must stay byte for byte as OpenFOAM writes them.
#include <catch2/catch.hpp>
#include <sstream>

#include "core/app/Log.hpp"
#include "core/time/Time.hpp"

#include <vector>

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

namespace {
// Runs `n` steps of dt through a monitor and returns the times whose block it printed.
std::vector<double> printedTimes(op::LogInterval log, int n, double dt) {
    std::ostringstream os;
    op::RunMonitor monitor(os, 0.0, n * dt, 1e9, log);
    for (int k = 1; k <= n; ++k) {
        monitor.timeStep(k * dt, dt, true);
        monitor.courant(0.1, 0.2);
        monitor.endStep(k * dt, 10, 0.0, 0.0);
    }
    monitor.end();
    std::vector<double> times;
    std::istringstream in(os.str());
    for (std::string line; std::getline(in, line);)
        if (line.rfind("Time = ", 0) == 0) times.push_back(std::stod(line.substr(7)));
    return times;
}
}  // namespace

TEST_CASE("logInterval prints every Nth step or once per simulated interval, the first and last always", "[log]") {
    SECTION("every step by default") { CHECK(printedTimes({}, 5, 0.1).size() == 5); }
    SECTION("every 4th step of 10: steps 1, 5, 9 and the last") {
        const auto t = printedTimes({4, 0}, 10, 0.1);
        REQUIRE(t.size() == 4);
        CHECK(t[0] == Approx(0.1));
        CHECK(t[1] == Approx(0.5));
        CHECK(t[2] == Approx(0.9));
        CHECK(t[3] == Approx(1.0));
    }
    SECTION("by simulated time: once per 0.25 s of 0.1 s steps") {
        const auto t = printedTimes({1, 0.25}, 10, 0.1);  // 0.1 (first), 0.3, 0.5, 0.8, 1.0
        REQUIRE(t.size() == 5);
        CHECK(t[1] == Approx(0.3));
        CHECK(t[2] == Approx(0.5));
        CHECK(t[3] == Approx(0.8));
        CHECK(t[4] == Approx(1.0));
    }
}

TEST_CASE("logControl and logInterval are read and checked from controlDict", "[log]") {
    const auto read = [](const std::string& extra) {
        return op::TimeControls::read(
            op::Dictionary::fromString("endTime 1; deltaT 0.1; writeInterval 1; " + extra, "system/controlDict"));
    };
    CHECK(read("").log.steps == 1);
    CHECK(read("logInterval 100;").log.steps == 100);
    CHECK(read("logControl runTime; logInterval 0.01;").log.seconds == Approx(0.01));
    CHECK_THROWS_WITH(read("logControl runtime;"), Catch::Contains("runTime"));
    CHECK_THROWS_WITH(read("logInterval 0;"), Catch::Contains("logInterval"));
    CHECK_THROWS_WITH(read("logControl runTime;"), Catch::Contains("logInterval"));
}
