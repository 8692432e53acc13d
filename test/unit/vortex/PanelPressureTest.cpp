// vortexPlate's panelPressure function object: the record an elastic model of the plate is loaded with. Its rows
// are the pressure integration's instants, so the pressure summed over the panels of two consecutive rows, halved,
// is the pressure force the flow reports for the step between them; without the pressure integration it is refused.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "core/time/Time.hpp"
#include "vortex/diffusion/CoreSpreading.hpp"
#include "vortex/flow/VortexFlow.hpp"
#include "vortex/functionObjects/PanelPressure.hpp"
#include "vortex/panels/FlatPlate.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
namespace fs = std::filesystem;

namespace {

VortexFlow sheddingPlate(bool pressureForce) {
    VortexFlowParameters p;
    p.core = 0.05;
    p.releaseHeight = 0.025;
    p.pressureForce = pressureForce;
    return VortexFlow(FlatPlate(1.0, 0.02, 20, 2).contour(),
                      selectBodyMotion(op::Dictionary::fromString(
                          "type heave; submergence 0; amplitude 0.1; period 1; rampPeriods 1;")),
                      std::make_unique<Treecode>(0.5, 10),
                      selectVorticityCreation(op::Dictionary::fromString("type faceSheetAndCorners;")),
                      std::make_unique<CoreSpreading>(), p);
}

// The heave force -sum p n_z l of each row of a record.
std::vector<std::pair<double, double>> heaveForces(const fs::path& file, int& panels) {
    std::ifstream in(file);
    std::vector<double> nz, length;
    std::vector<std::pair<double, double>> rows;
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string hash, label;
        if (line[0] == '#') {
            words >> hash >> label;
            std::vector<double>* into = label == "nz" ? &nz : label == "length[m]" ? &length : nullptr;
            for (double v; into && words >> v;) into->push_back(v);
            continue;
        }
        double t, ax, az, f = 0, p;
        words >> t >> ax >> az;
        for (std::size_t j = 0; words >> p; ++j) f -= p * nz.at(j) * length.at(j);
        rows.emplace_back(t, f);
    }
    panels = static_cast<int>(nz.size());
    return rows;
}

}  // namespace

TEST_CASE("panelPressure: the record's rows sum to the flow's pressure force; without it the object is refused",
          "[vortex][functionObjects]") {
    const fs::path dir = fs::temp_directory_path() / ("opPanelPressure_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict") << "endTime 1;\ndeltaT 0.02;\nwriteControl timeStep;\n"
                                                     "writeInterval 1000;\n";
    op::Time time(dir);
    VortexFlow flow = sheddingPlate(true);
    PanelPressure record("pressure", op::Dictionary::fromString("type panelPressure;"), time);
    record.start(time, flow);
    std::vector<double> reported;
    for (int s = 0; s < 30; ++s) {
        time.setDeltaT(0.02);
        ++time;
        flow.step(0.02);
        record.step(time, flow);
        if (flow.hasBernoulliForce()) reported.push_back(flow.bernoulliForce().y());
    }
    int panels = 0;
    const auto rows = heaveForces(record.path(), panels);
    CHECK(panels == 44);
    REQUIRE(rows.size() == 30);  // each step's start, after its release
    CHECK(rows.front().first == Approx(0.0).margin(1e-15));
    CHECK(rows.back().first == Approx(0.58));
    // the flow's force over step k (from the second on) is the mean of its two ends: rows k and k + 1
    REQUIRE(reported.size() == 29);
    double largest = 0;
    for (const double f : reported) largest = std::max(largest, std::abs(f));
    for (std::size_t k = 0; k + 1 < rows.size(); ++k)
        CHECK(0.5 * (rows[k].second + rows[k + 1].second) == Approx(reported[k]).margin(1e-9 * largest));

    VortexFlow without = sheddingPlate(false);
    PanelPressure refused("pressure", op::Dictionary::fromString("type panelPressure;"), time);
    CHECK_THROWS_WITH(refused.start(time, without), Catch::Contains("pressureForce bernoulliFunction"));
    fs::remove_all(dir);
}
