// vortexPlate's hydrodynamicCoefficients function object: per period of a forced heave, the added mass and damping
// by Fourier projection of the force. Without vorticity the force is -m_a x'' (VortexFlowTest), so each period's
// added mass is the panel method's and its damping zero; with shedding (Case 3) the plate is damped.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/Error.hpp"
#include "core/time/Time.hpp"
#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/functionObjects/HydrodynamicCoefficients.hpp"
#include "vortex/panels/FlatPlate.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
namespace fs = std::filesystem;

namespace {

fs::path caseFolder(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("opHydrodynamicCoefficients_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict")
        << "endTime 8;\ndeltaT 0.02;\nwriteControl timeStep;\nwriteInterval 1000;\n"
           "functions\n{\n    coefficients { type hydrodynamicCoefficients; }\n}\n";
    return dir;
}

VortexFlow heavingPlate(const std::string& creation, const std::string& motion) {
    VortexFlowParameters p;
    p.core = 0.05;
    p.releaseHeight = 0.025;
    return VortexFlow(FlatPlate(1.0, 0.02, 20, 2).contour(), selectBodyMotion(op::Dictionary::fromString(motion)),
                      std::make_unique<Treecode>(0.5, 10),
                      selectVorticityCreation(op::Dictionary::fromString("type " + creation + ";")),
                      std::make_unique<CoreSpreading>(), p);
}

const std::string heave = "type heave; submergence 0; amplitude 0.1; period 2; rampPeriods 1;";

// Runs the flow with the function object for `steps` steps of 0.02 s (a 2 s period: 100 steps a period).
std::vector<HydrodynamicCoefficients::Period> run(const fs::path& dir, VortexFlow& flow, int steps) {
    op::Time time(dir);
    op::FunctionObjectList<VortexFlow> functions(time, true);
    functions.start(time, flow);
    HydrodynamicCoefficients probe("probe", op::Dictionary::fromString("type hydrodynamicCoefficients;"), time);
    probe.start(time, flow);
    for (int s = 0; s < steps; ++s) {
        time.setDeltaT(0.02);
        ++time;
        flow.step(0.02);
        functions.step(time, flow);
        probe.step(time, flow);
    }
    flow.evaluateForceAtEnd();  // the last step's force, as vortexPlate's run ends
    functions.step(time, flow);
    probe.step(time, flow);
    return probe.periods();
}

}  // namespace

TEST_CASE(
    "hydrodynamicCoefficients: without vorticity each period's added mass is the panel method's and the damping "
    "zero",
    "[vortex][functionObjects]") {
    const fs::path dir = caseFolder("case1");
    VortexFlow flow = heavingPlate("none", heave);
    const double ma = flow.potential().addedMass(1000.0)(1, 1);
    const auto periods = run(dir, flow, 400);  // four periods: the ramp's, then three whole ones
    REQUIRE(periods.size() == 3);
    for (const auto& p : periods) {
        INFO("period " << p.index << ": a " << p.addedMass << " kg/m (potential " << ma << "), b " << p.damping);
        CHECK(p.addedMassRatio == Approx(1.0).epsilon(1e-3));  // the impulse's central difference: (omega dt)^2/24
        CHECK(std::abs(p.damping) < 1e-3 * ma * std::numbers::pi);
        CHECK(std::abs(p.dragCoefficient) < 1e-2);
    }
    CHECK(periods.front().index == 1);
    CHECK(periods.front().start == Approx(2.0));
    // the file: a header of names with units, one row per period
    std::ifstream in(dir / "postProcessing" / "coefficients" / "0" / "coefficients.dat");
    std::string header, row;
    std::getline(in, header);
    CHECK_THAT(header, Catch::Contains("addedMass[kg/m]") && Catch::Contains("CD[-]"));
    int rows = 0;
    while (std::getline(in, row)) ++rows;
    CHECK(rows == 3);
    fs::remove_all(dir);
}

TEST_CASE("hydrodynamicCoefficients: the shedding plate (Case 3) is damped, and a free body is refused",
          "[vortex][functionObjects]") {
    const fs::path dir = caseFolder("case3");
    // a 1 s period: the ramp's and one whole period in 100 steps (the wake's blobs make each step dearer)
    VortexFlow flow =
        heavingPlate("faceSheetAndCorners", "type heave; submergence 0; amplitude 0.1; period 1; rampPeriods 1;");
    const auto periods = run(dir, flow, 100);
    REQUIRE(periods.size() == 1);
    INFO("C_D " << periods.back().dragCoefficient << ", C_a " << periods.back().addedMassRatio);
    CHECK(periods.back().dragCoefficient > 1.0);  // potential flow: below 1e-2; here 6.4 (KC 0.63, after the ramp)
    CHECK(periods.back().damping > 0.0);
    VortexFlow free = heavingPlate("none", "type free; submergence 1; mass 100; stiffness 1000;");
    op::Time time(dir);
    op::FunctionObjectList<VortexFlow> functions(time, true);
    CHECK_THROWS_WITH(functions.start(time, free), Catch::Contains("forced heave or sway"));
    fs::remove_all(dir);
}
