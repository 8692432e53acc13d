// The vorticity grid output: one blob's vorticity integrates to its circulation and peaks at Gamma / (pi sigma^2),
// the grid velocity is the solver's, the time folders get the .vti and its series, bad grid keys are named.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/Error.hpp"
#include "core/time/Time.hpp"
#include "vortex/blobs/BlobKernel.hpp"
#include "vortex/case/VortexCase.hpp"
#include "vortex/case/VortexOutput.hpp"
#include "vortex/case/VorticityGrid.hpp"

namespace fs = std::filesystem;
using namespace op::vortex;
using op::Vec2;
constexpr double pi = std::numbers::pi;

namespace {

// Unique per process (pid) and per case: ctest runs cases of one executable in parallel processes.
int temporaryCaseCount = 0;

struct TemporaryCase {
    fs::path dir;
    TemporaryCase(const std::string& freeSurface, const std::string& grid) {
        dir = fs::temp_directory_path() /
              ("vorticityGridTest-" + std::to_string(::getpid()) + "-" + std::to_string(temporaryCaseCount++));
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        std::ofstream(dir / "constant" / "fluidProperties") << "rho 1000;\nnu 1e-6;\n";
        std::ofstream(dir / "constant" / "bodyProperties")
            << "body { type flatPlate; width 1; thickness 0.02; facePanels 10; }\n"
               "motion { type heave; submergence 1; amplitude 0.1; period 1; rampPeriods 0; }\n";
        std::ofstream(dir / "system" / "vortexSchemes")
            << "summation { type treecode; theta 0.5; order 10; }\n"
               "vorticityCreation { type faceSheetAndCorners; }\ndiffusion { type coreSpreading; }\n"
               "nascentCore 0.05;\nfreeSurface { "
            << freeSurface << " }\n"
            << grid;
        std::ofstream(dir / "system" / "controlDict")
            << "startTime 0;\nendTime 1;\ndeltaT 0.02;\nwriteControl timeStep;\nwriteInterval 1;\n";
    }
    ~TemporaryCase() { fs::remove_all(dir); }
};

const std::string tank = "type linear; length 20; depth 4; spacing 0.2; dampingLength 5;";
const std::string plateGrid = "vorticityGrid { min (-1 -1.6); max (1 -0.4); cells (40 24); }\n";

}  // namespace

TEST_CASE("vorticity grid: one blob sums to its circulation and peaks at Gamma / (pi sigma^2)", "[vortex][grid]") {
    const double gamma = 0.7, sigma = 0.05;
    // h = sigma / 10: the trapezoidal sum of a Gaussian is then exact far below round-off
    const VorticityGrid grid(Vec2(-0.4, -0.4), Vec2(0.4, 0.4), 160, 160);
    const double cell = 0.005 * 0.005;
    {
        VortexBlobs blobs;
        const Vec2 c(0.0123, -0.0371);  // between grid points
        blobs.add(c, gamma, sigma);
        const std::vector<double> w = grid.vorticity(blobs);
        const std::vector<Vec2> x = grid.points();
        double circulation = 0.0;
        Vec2 moment = Vec2::Zero();
        for (std::size_t p = 0; p < w.size(); ++p) {
            circulation += w[p] * cell;
            moment += w[p] * cell * x[p];
        }
        const double error = std::abs(circulation - gamma) / gamma;
        std::printf("grid circulation of one blob: relative error %.2e\n", error);
        CHECK(error < 1e-3);
        // the centroid is the blob's centre: x runs fastest in the arrays, z slowest
        CHECK(std::abs(moment.x() / circulation - c.x()) < 1e-9);
        CHECK(std::abs(moment.y() / circulation - c.y()) < 1e-9);
    }
    {
        VortexBlobs blobs;
        const Vec2 node = grid.point(83, 71);
        blobs.add(node, gamma, sigma);
        const std::vector<double> w = grid.vorticity(blobs);
        const double peak = gamma / (pi * sigma * sigma);
        const double error = std::abs(w[71 * 161 + 83] - peak) / peak;
        std::printf("grid peak vorticity of one blob: relative error %.2e\n", error);
        CHECK(error < 1e-14);
        CHECK(*std::max_element(w.begin(), w.end()) == w[71 * 161 + 83]);
        // exp(-r^2 / sigma^2), not exp(-r^2 / 2 sigma^2): one core away (10 cells) the vorticity is peak / e
        CHECK(w[71 * 161 + 93] == Approx(peak / std::exp(1.0)).epsilon(1e-12));
    }
}

TEST_CASE("blob vorticity is the curl of the blob velocity", "[vortex][grid]") {
    const double gamma = 1.3, sigma = 0.2, h = 1e-5;
    for (double r : {0.05, 0.2, 0.5}) {
        const Vec2 x(0.6 * r, 0.8 * r);
        const double curl =
            (blobVelocity(x + Vec2(h, 0), gamma, sigma).y() - blobVelocity(x - Vec2(h, 0), gamma, sigma).y() -
             blobVelocity(x + Vec2(0, h), gamma, sigma).x() + blobVelocity(x - Vec2(0, h), gamma, sigma).x()) /
            (2 * h);
        // central differences err by O(h^2 / sigma^2) = 2.5e-9 of the vorticity
        CHECK(curl == Approx(blobVorticity(r * r, gamma, sigma)).epsilon(1e-7));
    }
}

TEST_CASE("vorticity grid: the velocity is the solver's at the same points", "[vortex][grid]") {
    for (const std::string& surface : {std::string("type none;"), tank}) {
        TemporaryCase c(surface, plateGrid);
        VortexCase vc = readVortexCase(c.dir, 0.0);
        REQUIRE(vc.grid);
        VortexFlow& flow = *vc.flow;
        // a twin flow never sampled: sampling must not change the run (the tank solver's cache)
        VortexCase twinCase = readVortexCase(c.dir, 0.0);
        VortexFlow& twin = *twinCase.flow;
        for (int s = 0; s < 6; ++s) {
            flow.step(0.02);
            twin.step(0.02);
            const std::vector<Vec2> u = vc.grid->velocity(flow);
            REQUIRE(u.size() == 41 * 25);
            const BoundaryState b = flow.solveBoundary(flow.time(), flow.blobs());
            double largest = 0.0, worst = 0.0;
            for (std::size_t k = 0; k <= 24; k += 3)
                for (std::size_t i = 0; i <= 40; i += 4) {
                    const Vec2 x(-1.0 + 2.0 * static_cast<double>(i) / 40, -1.6 + 1.2 * static_cast<double>(k) / 24);
                    std::vector<Vec2> one;
                    flow.velocities({x}, flow.time(), b, one);
                    largest = std::max(largest, one[0].norm());
                    worst = std::max(worst, (u[k * 41 + i] - one[0]).norm());
                }
            CHECK(largest > 0.1);  // the plate moves at up to 2 pi A / T = 0.63 m/s
            CHECK(worst <= 1e-13 * largest);
        }
        REQUIRE(flow.blobs().size() > 0);
        REQUIRE(flow.blobs().size() == twin.blobs().size());
        for (std::size_t k = 0; k < flow.blobs().size(); ++k)
            REQUIRE(flow.blobs().position[k] == twin.blobs().position[k]);
    }
}

TEST_CASE("vorticity grid: written in the time folder with its series", "[vortex][grid]") {
    TemporaryCase c("type none;", plateGrid);
    VortexCase vc = readVortexCase(c.dir, 0.0);
    CHECK(vc.summary.find("Vorticity grid: x -1 .. 1 m, z -1.6 .. -0.4 m, 40 x 24 cells") != std::string::npos);
    op::Time time(c.dir);
    VortexOutput output(time, vc.grid);
    vc.flow->step(0.02);
    output.write(time, *vc.flow);
    CHECK(fs::file_size(c.dir / "0" / "vorticityGrid.vti") > 41 * 25 * 4 * 8);
    std::ifstream in(c.dir / "vorticityGrid.vti.series");
    std::stringstream series;
    series << in.rdbuf();
    CHECK(series.str().find("\"0/vorticityGrid.vti\"") != std::string::npos);
}

TEST_CASE("vorticity grid: absent means none, bad keys are named", "[vortex][grid][case]") {
    {
        TemporaryCase c("type none;", "");
        VortexCase vc = readVortexCase(c.dir, 0.0);
        CHECK(!vc.grid);
        CHECK(vc.summary.find("No vorticity grid") != std::string::npos);
    }
    {
        TemporaryCase c("type none;", "vorticityGrid { min (-1 -1.6); max (1 -0.4); cels (40 24); }\n");
        CHECK_THROWS_WITH(readVortexCase(c.dir, 0.0), Catch::Contains("vortexSchemes:6") &&
                                                          Catch::Contains("vorticityGrid/cells") &&
                                                          Catch::Contains("did you mean 'cels'"));
    }
    {
        TemporaryCase c("type none;", "vorticityGrid { min (-1 -1.6); max (1 -0.4); cells (40 24); spacing 0.05; }\n");
        CHECK_THROWS_WITH(readVortexCase(c.dir, 0.0),
                          Catch::Contains("vorticityGrid/spacing") && Catch::Contains("unknown key"));
    }
    {
        TemporaryCase c("type none;", "vorticityGird { min (-1 -1.6); max (1 -0.4); cells (40 24); }\n");
        CHECK_THROWS_WITH(readVortexCase(c.dir, 0.0),
                          Catch::Contains("vorticityGird") && Catch::Contains("did you mean 'vorticityGrid'"));
    }
    {
        TemporaryCase c("type none;", "vorticityGrid { min (-1 -1.6); max (1 -1.6); cells (40 24); }\n");
        CHECK_THROWS_WITH(readVortexCase(c.dir, 0.0),
                          Catch::Contains("vorticityGrid/max") && Catch::Contains("must exceed min"));
    }
    {
        TemporaryCase c("type none;", "vorticityGrid { min (-1 -1.6); max (1 -0.4); cells (40); }\n");
        CHECK_THROWS_WITH(readVortexCase(c.dir, 0.0), Catch::Contains("vorticityGrid/cells"));
    }
}
