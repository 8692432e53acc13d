// Time control: folder names, write scheduling, landing on write times, restart state, run-time modification.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <set>

#include "core/time/Time.hpp"

namespace fs = std::filesystem;
using op::Time;
using op::TimeControls;
using op::WriteControl;

namespace {

fs::path freshCase(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("opTimeTest_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    return dir;
}

void writeFile(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

TimeControls controls(WriteControl wc, double endTime, double deltaT, double interval) {
    TimeControls c;
    c.writeControl = wc;
    c.endTime = endTime;
    c.deltaT = deltaT;
    c.writeInterval = interval;
    return c;
}

}  // namespace

TEST_CASE("time folder names follow OpenFOAM's general format", "[time]") {
    using op::formatTimeName;
    using op::TimeFormat;
    CHECK(formatTimeName(0, TimeFormat::general, 6) == "0");
    CHECK(formatTimeName(0.005, TimeFormat::general, 6) == "0.005");
    CHECK(formatTimeName(1e-5, TimeFormat::general, 6) == "1e-05");
    CHECK(formatTimeName(100, TimeFormat::general, 6) == "100");
    CHECK(formatTimeName(0.1 + 0.2, TimeFormat::general, 6) == "0.3");
    CHECK(formatTimeName(-0.0, TimeFormat::general, 6) == "0");
    CHECK(formatTimeName(0.5, TimeFormat::fixed, 3) == "0.500");
}

TEST_CASE("adjustableRunTime shortens steps to land exactly on write times", "[time]") {
    const auto dir = freshCase("adjustable");
    Time time(dir, controls(WriteControl::adjustableRunTime, 0.05, 0.003, 0.01));
    std::vector<double> writes;
    while (time.run()) {
        time.setDeltaT(0.003);
        CHECK(time.deltaT() <= 0.003);
        ++time;
        if (time.writeTime()) writes.push_back(time.value());
    }
    REQUIRE(writes.size() == 5);
    for (std::size_t k = 0; k < writes.size(); ++k) CHECK(writes[k] == Approx(0.01 * (k + 1)).margin(1e-13));
    CHECK(time.value() == Approx(0.05).margin(1e-13));
}

TEST_CASE("timeStep writes every N steps and always at the end", "[time]") {
    const auto dir = freshCase("timeStep");
    Time time(dir, controls(WriteControl::timeStep, 1.0, 0.1, 3));
    std::vector<long> writes;
    while (time.run()) {
        ++time;
        if (time.writeTime()) writes.push_back(time.timeIndex());
    }
    CHECK(writes == std::vector<long>{3, 6, 9, 10});
}

TEST_CASE("runTime writes at the first step past each interval", "[time]") {
    const auto dir = freshCase("runTime");
    Time time(dir, controls(WriteControl::runTime, 0.01, 0.001, 0.0024));
    std::vector<long> writes;
    while (time.run()) {
        ++time;
        if (time.writeTime()) writes.push_back(time.timeIndex());
    }
    // floor((t + dt/2) / 0.0024) first reaches 1, 2, 3, 4 at steps 2, 5, 7, 10 (OpenFOAM's rule).
    CHECK(writes == std::vector<long>{2, 5, 7, 10});
}

TEST_CASE("time names never collide: the precision grows", "[time]") {
    const auto dir = freshCase("precision");
    auto c = controls(WriteControl::timeStep, 0.01, 0.001, 1);
    c.timePrecision = 1;
    Time time(dir, c);
    std::set<std::string> names;
    while (time.run()) {
        ++time;
        REQUIRE(time.writeTime());
        CHECK(names.insert(time.timeName()).second);
    }
    CHECK(names.size() == 10);
}

TEST_CASE("the restart dictionary restores the time state exactly", "[time]") {
    const auto dir = freshCase("restart");
    auto c = controls(WriteControl::adjustableRunTime, 1.0, 0.0123456789, 0.1);
    c.adjustTimeStep = true;
    Time a(dir, c);
    for (int k = 0; k < 20; ++k) {
        a.setDeltaT(0.0123456789 * (1 + 0.01 * k));
        ++a;
    }
    writeFile(dir / a.timeName() / "uniform" / "time", a.restartDictionary());
    Time b(dir, c);  // startFrom latestTime by default
    CHECK(b.value() == a.value());
    CHECK(b.timeIndex() == a.timeIndex());
    CHECK(b.deltaT() == a.deltaT());
    CHECK(b.startTimeName() == a.timeName());
    // Both continue identically.
    for (int k = 0; k < 30; ++k) {
        a.setDeltaT(0.02), b.setDeltaT(0.02);
        ++a, ++b;
        REQUIRE(a.value() == b.value());
        REQUIRE(a.writeTime() == b.writeTime());
    }
}

TEST_CASE("controlDict keys are read and checked", "[time]") {
    const auto dir = freshCase("controlDict");
    writeFile(dir / "system" / "controlDict",
              "FoamFile { format ascii; class dictionary; object controlDict; }\n"
              "application deltaSphFluid;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 2;\n"
              "deltaT 1e-3;\nwriteControl adjustableRunTime;\nwriteInterval 0.1;\npurgeWrite 2;\n"
              "writeFormat ascii;\nadjustTimeStep yes;\nmaxCo 0.2;\nmaxDeltaT 0.01;\nrunTimeModifiable no;\n"
              "functions { probes { type probes; } }\n");
    Time time(dir);
    CHECK(time.controls().application == "deltaSphFluid");
    CHECK(time.endTime() == 2);
    CHECK(time.controls().purgeWrite == 2);
    CHECK_FALSE(time.controls().binary);
    CHECK(time.controls().adjustTimeStep);
    CHECK(time.controls().maxCo == 0.2);
    CHECK(time.functions().found("probes"));
    time.setDeltaT(1.0);
    CHECK(time.deltaT() == 0.01);  // maxDeltaT

    writeFile(dir / "system" / "controlDict", "endTme 2;\ndeltaT 1e-3;\nendTime 1;\nwriteInterval 1;\n");
    try {
        Time bad(dir);
        FAIL("a misspelled key must stop the run");
    } catch (const op::InputError& e) {
        const std::string msg = e.what();
        CHECK_THAT(msg, Catch::Contains("controlDict"));
        CHECK_THAT(msg, Catch::Contains("endTme"));
        CHECK_THAT(msg, Catch::Contains("endTime"));
        CHECK_THAT(msg, Catch::Contains("controlDict:1:"));
    }
    writeFile(dir / "system" / "controlDict", "endTime 1;\ndeltaT 1e-3;\nwriteControl sometimes;\nwriteInterval 1;\n");
    CHECK_THROWS_WITH(Time(dir), Catch::Contains("adjustableRunTime") && Catch::Contains("controlDict:3:"));
    writeFile(dir / "system" / "controlDict", "endTime 1;\ndeltaT -1;\nwriteInterval 1;\n");
    CHECK_THROWS_WITH(Time(dir), Catch::Contains("deltaT") && Catch::Contains("controlDict:2:"));
    fs::remove(dir / "system" / "controlDict");
    CHECK_THROWS_AS(Time(dir), op::InputError);
}

TEST_CASE("an edited controlDict with stopAt writeNow ends the run with a write", "[time]") {
    const auto dir = freshCase("writeNow");
    const std::string base = "endTime 1;\ndeltaT 0.01;\nwriteControl timeStep;\nwriteInterval 1;\n";
    writeFile(dir / "system" / "controlDict", base);
    Time time(dir);
    for (int k = 0; k < 3; ++k) ++time;
    writeFile(dir / "system" / "controlDict", base + "stopAt writeNow;\n");
    fs::last_write_time(dir / "system" / "controlDict",
                        fs::last_write_time(dir / "system" / "controlDict") + std::chrono::seconds(5));
    ++time;
    CHECK(time.writeTime());
    CHECK_FALSE(time.run());
    CHECK(time.timeIndex() == 4);
}

TEST_CASE("startFrom latestTime picks the newest numeric folder", "[time]") {
    const auto dir = freshCase("latest");
    for (const char* t : {"0", "0.5", "1e-05", "2", "constant"}) fs::create_directories(dir / t);
    const auto dirs = op::findTimeDirectories(dir);
    REQUIRE(dirs.size() == 4);
    CHECK(dirs.back().name == "2");
    CHECK(dirs[1].name == "1e-05");
    Time time(dir, controls(WriteControl::timeStep, 10, 0.1, 1));
    CHECK(time.value() == 2);
    CHECK(time.startTimeName() == "2");
}

TEST_CASE("the annotated controlDict users copy runs a case with the defaults it shows", "[time]") {
    const auto dir = freshCase("annotated");
    fs::copy_file(fs::path(OP_SOURCE_DIR) / "etc" / "caseDicts" / "annotated" / "controlDict",
                  dir / "system" / "controlDict");
    Time time(dir);
    CHECK(time.controls().writeControl == WriteControl::timeStep);
    CHECK(time.controls().writeInterval == 100);
    CHECK(time.controls().maxCo == 1.0);
    CHECK(time.controls().compress);
    CHECK(time.functions().entries().empty());
}

TEST_CASE("a run that would take no step, or one fixed step longer than the run, is refused naming the key", "[time]") {
    const auto dir = freshCase("noStep");
    const std::string head = "FoamFile { format ascii; class dictionary; object controlDict; }\nwriteInterval 10;\n";
    writeFile(dir / "system" / "controlDict", head + "endTime 0;\ndeltaT 1e-3;\n");
    CHECK_THROWS_WITH(Time(dir), Catch::Contains("controlDict:3: key 'endTime'") && Catch::Contains("no step"));
    writeFile(dir / "1" / "uniform" / "keep", "");  // a case already at its endTime (latestTime 1)
    writeFile(dir / "system" / "controlDict", head + "endTime 1;\ndeltaT 1e-3;\n");
    CHECK_THROWS_WITH(Time(dir), Catch::Contains("key 'endTime'") && Catch::Contains("time folder 1"));
    writeFile(dir / "system" / "controlDict", head + "endTime 1.5;\ndeltaT 1;\n");
    CHECK_THROWS_WITH(Time(dir), Catch::Contains("controlDict:4: key 'deltaT'") && Catch::Contains("longer than"));
    writeFile(dir / "system" / "controlDict", head + "endTime 1.5;\ndeltaT 1;\nadjustTimeStep on;\n");
    CHECK_THROWS_WITH(Time(dir), Catch::Contains("key 'deltaT'") && Catch::Contains("no step"));
    writeFile(dir / "system" / "controlDict", head + "endTime 1.5;\ndeltaT 0.5;\n");
    CHECK_NOTHROW(Time(dir));
    writeFile(dir / "system" / "controlDict", head + "endTime 1.5;\ndeltaT 0.6;\nadjustTimeStep on;\n");
    CHECK_NOTHROW(Time(dir));  // adjustable: the step is clipped to land on endTime
}
