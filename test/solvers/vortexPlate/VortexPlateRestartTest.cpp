// vortexPlate restarted from a written time folder continues the run bit for bit: a small case (a heaving plate,
// vorticity creation faceSheetAndCorners, under a linear free surface or in unbounded fluid) run straight to t = 1
// and, in a second copy, stopped at 0.5 and continued with startFrom latestTime. The first run takes the straight
// run's steps when it stops at one of the straight run's write times: deltaT = 1/32 makes every time exact, and
// 0.04 (the tutorial's) lands on the write time 2 x 0.25 = 0.5 in both runs. Elsewhere Time::setDeltaT shortens the
// first run's last step by round-off to land on its endTime (deltaT 0.01, writeInterval 0.1, endTime 0.3, while
// the straight run's write time is 3 x 0.1 = 0.30000000000000004), and the runs then agree to round-off only
// (about 1e-13 in the force), the restart itself losing nothing.
// The solver binary runs as a user runs it (OP_VORTEXPLATE, given by CMake).
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/series/SeriesFile.hpp"

namespace fs = std::filesystem;

namespace {

// Unique per process (pid) and per case: ctest runs cases of one executable in parallel processes.
int temporaryCaseCount = 0;

const std::string linearSurface =
    "freeSurface { type linear; g 9.81; length 16; depth 3; spacing 0.2; stretchStart 2; growth 1.1; "
    "farSpacing 0.4; wallSpacing 1; dampingLength 4; dampingStrength 3; gauges (-2 2); vortexClearance 0.3; }\n";
const std::string noSurface = "freeSurface { type none; }\n";
const std::string coreSpreading = "diffusion { type coreSpreading; }\n";
const std::string heave = "motion { type heave; submergence 1; amplitude 0.3; period 2; rampPeriods 1; }";

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) FAIL("cannot read " << file);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The rows of a postProcessing file without its header line.
std::string rows(const fs::path& file) {
    const std::string text = readText(file);
    REQUIRE(text.rfind('#', 0) == 0);
    return text.substr(text.find('\n') + 1);
}

// The row's tab-separated columns.
std::vector<std::string> columns(const std::string& row) {
    std::vector<std::string> c;
    std::istringstream in(row);
    for (std::string item; std::getline(in, item, '\t');) c.push_back(item);
    return c;
}

// A run stopped at t and continued: the first run's last row (the force over the step that ends at t, evaluated at
// its end) equals the straight run's row for that step in the force, the motion, the moment and the angle; its blob
// columns (count, circulations, Kelvin correction) and the pressure force are the state at t, where the straight run's
// row, written a step later, has them after the next release. Every other row is the same, byte for byte.
void checkContinuedRows(const std::string& first, const std::string& second, const std::string& straight) {
    std::vector<std::string> a, b;
    std::istringstream inA(first + second), inB(straight);
    for (std::string row; std::getline(inA, row);) a.push_back(row);
    for (std::string row; std::getline(inB, row);) b.push_back(row);
    REQUIRE(a.size() == b.size());
    const std::size_t boundary = static_cast<std::size_t>(std::count(first.begin(), first.end(), '\n')) - 1;
    for (std::size_t i = 0; i < a.size(); ++i) {
        INFO("row " << i << " (the first run's last: " << boundary << ")");
        if (i != boundary) {
            CHECK(a[i] == b[i]);
            continue;
        }
        const std::vector<std::string> x = columns(a[i]), y = columns(b[i]);
        REQUIRE(x.size() == y.size());
        for (std::size_t c : {0, 1, 2, 3, 4, 5, 6, 7, 8, 14, 15}) CHECK(x[c] == y[c]);
    }
}

struct VortexPlateCase {
    fs::path dir;

    double deltaT;

    VortexPlateCase(const fs::path& root, const std::string& name, const std::string& freeSurface,
                    double deltaT = 0.03125, const std::string& diffusion = coreSpreading,
                    const std::string& motion = heave)
        : dir(root / name), deltaT(deltaT) {
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        std::ofstream(dir / "constant" / "fluidProperties") << "rho 1000;\nnu 1e-6;\n";
        std::ofstream(dir / "constant" / "bodyProperties")
            << "body { type flatPlate; width 1; thickness 0.02; facePanels 10; endPanels 2; }\n"
            << motion << "\n";
        std::ofstream(dir / "system" / "vortexSchemes")
            << "summation { type treecode; }\nvorticityCreation { type faceSheetAndCorners; }\n"
            << diffusion << "nascentCore 0.05;\n"
            << freeSurface;
        setControls("latestTime", 0.0, 1.0);
    }

    void setControls(const std::string& startFrom, double startTime, double endTime) const {
        std::ofstream(dir / "system" / "controlDict")
            << "application vortexPlate;\nstartFrom " << startFrom << ";\nstartTime " << startTime
            << ";\nstopAt endTime;\nendTime " << endTime << ";\ndeltaT " << deltaT
            << ";\nwriteControl adjustableRunTime;\nwriteInterval 0.25;\nwriteFormat binary;\n"
               "runTimeModifiable no;\n";
    }

    // Runs the solver in the case; its exit status, the log in log.<n>, the error stream in err.<n>.
    int run(int n, const std::string& options = "") const {
        const std::string command = std::string("cd '") + dir.string() + "' && '" + OP_VORTEXPLATE +
                                    "' -threads 1 " + options + " > log." + std::to_string(n) + " 2> err." +
                                    std::to_string(n);
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::string err(int n) const { return readText(dir / ("err." + std::to_string(n))); }
    std::vector<double> seriesTimes(const std::string& name) const {
        std::vector<double> times;
        const op::SeriesFile series = op::SeriesFile::load(dir / name);
        for (const auto& e : series.entries()) times.push_back(e.time);
        return times;
    }
};

struct TemporaryFolder {
    fs::path dir = fs::temp_directory_path() / ("vortexPlateRestartTest-" + std::to_string(::getpid()) + "-" +
                                                std::to_string(temporaryCaseCount++));
    TemporaryFolder() { fs::create_directories(dir); }
    ~TemporaryFolder() { fs::remove_all(dir); }
};

void checkRestartContinuesBitForBit(const std::string& freeSurface, double deltaT = 0.03125,
                                    const std::string& diffusion = coreSpreading, bool pressureForce = false,
                                    const std::string& motion = heave) {
    TemporaryFolder tmp;
    const VortexPlateCase straight(tmp.dir, "straight", freeSurface, deltaT, diffusion, motion),
        restarted(tmp.dir, "restarted", freeSurface, deltaT, diffusion, motion);
    REQUIRE(straight.run(1) == 0);
    restarted.setControls("latestTime", 0.0, 0.5);
    REQUIRE(restarted.run(1) == 0);
    restarted.setControls("latestTime", 0.0, 1.0);
    REQUIRE(restarted.run(2) == 0);
    CHECK(readText(restarted.dir / "log.2").find("Continuing from time folder 0.5") != std::string::npos);

    // the state at t = 1, byte for byte: the blobs (binary vtp, double), the surface, the impulse and force
    std::vector<std::string> files = {"vortexElements.vtp", "panels.vtp", "uniform/vortexFlow", "uniform/time"};
    if (freeSurface == linearSurface) files.push_back("freeSurface.vtp");
    for (const std::string& file : files) {
        INFO("1/" << file);
        CHECK(readText(restarted.dir / "1" / file) == readText(straight.dir / "1" / file));
    }
    // the restarted run's rows go to postProcessing/<name>/0.5/ and continue the first run's exactly
    const fs::path forces = restarted.dir / "postProcessing" / "forces";
    checkContinuedRows(rows(forces / "0" / "force.dat"), rows(forces / "0.5" / "force.dat"),
                       rows(straight.dir / "postProcessing" / "forces" / "0" / "force.dat"));
    if (freeSurface == linearSurface) {
        const fs::path surface = restarted.dir / "postProcessing" / "freeSurface";
        CHECK(rows(surface / "0" / "surface.dat") + rows(surface / "0.5" / "surface.dat") ==
              rows(straight.dir / "postProcessing" / "freeSurface" / "0" / "surface.dat"));
    }
    // with the pressure force every row has it (nan marks a row without)
    if (pressureForce) CHECK(rows(forces / "0.5" / "force.dat").find("nan") == std::string::npos);
    const std::vector<double> writes = {0.25, 0.5, 0.75, 1.0};
    CHECK(restarted.seriesTimes("vortexElements.vtp.series") == writes);

    // Restarting the finished run from 0.5 and stopping at 0.75 drops the series entries after 0.5 first.
    straight.setControls("startTime", 0.5, 0.75);
    REQUIRE(straight.run(2) == 0);
    CHECK(straight.seriesTimes("vortexElements.vtp.series") == std::vector<double>{0.25, 0.5, 0.75});
    CHECK(straight.seriesTimes("panels.vtp.series") == std::vector<double>{0.25, 0.5, 0.75});
    if (freeSurface == linearSurface)
        CHECK(straight.seriesTimes("freeSurface.vtp.series") == std::vector<double>{0.25, 0.5, 0.75});
    CHECK(readText(straight.dir / "0.75" / "vortexElements.vtp") ==
          readText(restarted.dir / "0.75" / "vortexElements.vtp"));
}

}  // namespace

TEST_CASE("a restart under a linear free surface continues bit for bit", "[vortex][restart]") {
    checkRestartContinuesBitForBit(linearSurface);
}

TEST_CASE("a restart in unbounded fluid continues bit for bit", "[vortex][restart]") {
    checkRestartContinuesBitForBit(noSurface);
}

TEST_CASE("a restart continues bit for bit with a deltaT that is not a binary fraction", "[vortex][restart]") {
    // 0.04 s, the heavingPlate tutorial's: the first run stops at a write time (0.5), which the straight run lands
    // on exactly too, so both take the same steps
    checkRestartContinuesBitForBit(noSurface, 0.04);
}

TEST_CASE("a restart with particle strength exchange continues bit for bit across its remeshes",
          "[vortex][restart][pse]") {
    // remeshing every 3 steps of 1/32 s: the restart at 0.5 is after step 16, one step past a remesh, so the
    // continued run remeshes in phase (steps 18, 21, ...) only if uniform/vortexFlow kept the count
    checkRestartContinuesBitForBit(
        noSurface, 0.03125, "diffusion { type particleStrengthExchange; remeshSpacing 0.04; remeshInterval 3; }\n");
}

TEST_CASE("a damaged restart folder stops the run, naming the file, before any output is touched",
          "[vortex][restart]") {
    TemporaryFolder tmp;
    // the damage is done to the folder 0.25 of a run to 0.5: a restart from 0.25 that went on would drop the
    // series entry 0.5 and write postProcessing/forces/0.25
    const VortexPlateCase base(tmp.dir, "base", linearSurface);
    base.setControls("latestTime", 0.0, 0.5);
    REQUIRE(base.run(1) == 0);

    struct Damage {
        std::string what, expected;
        void (*apply)(const fs::path& dir);
        std::string alsoExpected = "";
    };
    const Damage damages[] = {
        {"free surface file missing", "0.25/freeSurface.vtp: missing",
         [](const fs::path& d) { fs::remove(d / "0.25" / "freeSurface.vtp"); }},
        {"flow state missing", "0.25/uniform/vortexFlow: missing",
         [](const fs::path& d) { fs::remove(d / "0.25" / "uniform" / "vortexFlow"); }},
        {"a key of the flow state missing", "0.25/uniform/vortexFlow:1: key 'impulse': missing",
         [](const fs::path& d) {
             std::string s = readText(d / "0.25" / "uniform" / "vortexFlow");
             const std::size_t line = s.find("\nimpulse ") + 1;  // the key's line, not a comment's word
             s.erase(line, s.find('\n', line) - line + 1);
             std::ofstream(d / "0.25" / "uniform" / "vortexFlow") << s;
         }},
        {"vortex elements missing", "0.25/vortexElements.vtp: missing",
         [](const fs::path& d) { fs::remove(d / "0.25" / "vortexElements.vtp"); }},
        {"another free-surface spacing",
         "key 'surfacePanels': the restart state has 56 free-surface panels, "
         "system/vortexSchemes freeSurface gives 48",
         [](const fs::path& d) {
             std::string s = readText(d / "system" / "vortexSchemes");
             s.replace(s.find("spacing 0.2;"), 12, "spacing 0.25;");
             std::ofstream(d / "system" / "vortexSchemes") << s;
         }},
        {"a truncated element file", "0.25/vortexElements.vtp'",
         [](const fs::path& d) { fs::resize_file(d / "0.25" / "vortexElements.vtp", 2000); },
         "the restart folder is damaged"},
        {"a start time without a folder", "the run starts at time 0.7 but",
         [](const fs::path& d) {
             std::string s = readText(d / "system" / "controlDict");
             s.replace(s.find("startTime 0.25;"), 15, "startTime 0.7;");
             std::ofstream(d / "system" / "controlDict") << s;
         }},
    };
    int n = 0;
    for (const Damage& damage : damages) {
        INFO(damage.what);
        const fs::path dir = tmp.dir / ("damaged" + std::to_string(n++));
        fs::copy(base.dir, dir, fs::copy_options::recursive);
        const VortexPlateCase damaged(tmp.dir, dir.filename().string(), linearSurface);  // rewrites the same files
        damaged.setControls("startTime", 0.25, 1.0);
        damage.apply(dir);
        const std::string series = readText(dir / "vortexElements.vtp.series");
        const std::string state = readText(dir / "0.5" / "vortexElements.vtp");
        CHECK(damaged.run(2) == 1);
        CHECK_THAT(damaged.err(2), Catch::Contains(damage.expected) && Catch::Contains(damage.alsoExpected));
        CHECK(readText(dir / "vortexElements.vtp.series") == series);
        CHECK(readText(dir / "0.5" / "vortexElements.vtp") == state);
        CHECK(!fs::exists(dir / "postProcessing" / "forces" / "0.25"));
    }
}

TEST_CASE("a restart with the pressure-integration force continues bit for bit", "[vortex][restart][pressure]") {
    // uniform/vortexFlow keeps the pressure force at the last step's start, which the next row is the mean with
    checkRestartContinuesBitForBit(noSurface, 0.03125, coreSpreading + "pressureForce bernoulliFunction;\n", true);
}

TEST_CASE("a restart of a plate rolling with shedding continues bit for bit", "[vortex][restart][roll]") {
    // the state holds the body's vorticity 2 Omega A and the blobs' part behind the wall at the last release
    checkRestartContinuesBitForBit(noSurface, 0.03125, coreSpreading, false,
                                   "motion { type roll; submergence 1; amplitude 20; period 2; rampPeriods 1; }");
}

TEST_CASE("a restart of a free plate on a heave spring continues bit for bit", "[vortex][restart][free]") {
    // uniform/vortexFlow keeps the body's last step (its start, position, velocity and acceleration)
    checkRestartContinuesBitForBit(noSurface, 0.03125, coreSpreading, false,
                                   "motion { type free; submergence 1; mass 400; stiffness 8000; "
                                   "initialDisplacement 0.2; }");
}

TEST_CASE("vortexPlate -steps N runs N steps, writes the write times within them and the force of each step",
          "[vortex][steps]") {
    TemporaryFolder tmp;
    const VortexPlateCase c(tmp.dir, "stepped", noSurface);
    REQUIRE(c.run(1, "-steps 12") == 0);  // 12 steps of 0.03125 s: past the write time 0.25 s, short of 1 s
    CHECK_THAT(readText(c.dir / "log.1"), Catch::Contains("Stopped after 12 steps (-steps)"));
    CHECK(c.seriesTimes("vortexElements.vtp.series") == std::vector<double>{0.25});
    std::istringstream rows(readText(c.dir / "postProcessing" / "forces" / "0" / "force.dat"));
    int count = 0;
    for (std::string line; std::getline(rows, line);)
        if (!line.empty() && line[0] != '#') ++count;
    CHECK(count == 12);  // one row a step: each written by the next step, the last at the run's end
    REQUIRE(c.run(2, "-steps 0") == 1);
    CHECK_THAT(c.err(2), Catch::Contains("-steps") && Catch::Contains("positive whole number"));
}
