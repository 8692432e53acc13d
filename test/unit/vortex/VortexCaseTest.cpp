// Reading a vortexPlate case: every key checked, bad input named by file, line and key before anything runs.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/Error.hpp"
#include "vortex/case/VortexCase.hpp"

namespace fs = std::filesystem;

namespace {

// Unique per process (pid) and per case: ctest runs cases of one executable in parallel processes.
int temporaryCaseCount = 0;

struct TemporaryCase {
    fs::path dir;
    explicit TemporaryCase(const std::string& schemes) {
        dir = fs::temp_directory_path() /
              ("vortexCaseTest-" + std::to_string(::getpid()) + "-" + std::to_string(temporaryCaseCount++));
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        std::ofstream(dir / "constant" / "fluidProperties") << "rho 1000;\nnu 1e-6;\n";
        std::ofstream(dir / "constant" / "bodyProperties")
            << "body { type flatPlate; width 1; thickness 0.02; facePanels 10; }\n"
               "motion { type heave; amplitude 0.1; period 2; }\n";
        std::ofstream(dir / "system" / "vortexSchemes") << schemes;
    }
    ~TemporaryCase() { fs::remove_all(dir); }
};

const std::string goodSchemes =
    "summation { type treecode; }\nvorticityCreation { type faceSheetAndCorners; }\n"
    "diffusion { type coreSpreading; }\nnascentCore 0.05;\nfreeSurface { type none; }\n";

}  // namespace

TEST_CASE("a complete vortexPlate case is read into a flow", "[vortex][case]") {
    TemporaryCase c(goodSchemes);
    auto vc = op::vortex::readVortexCase(c.dir, 0.0);
    REQUIRE(vc.flow);
    CHECK(vc.flow->potential().size() == 2 * 10 + 2 * 2);
    CHECK(vc.flow->parameters().releaseHeight == 0.05);  // defaults to the nascent core
    CHECK(vc.summary.find("faceSheetAndCorners") != std::string::npos);
}

TEST_CASE("a misspelt key, an unknown model or a missing file stops the case", "[vortex][case]") {
    {
        TemporaryCase c(goodSchemes + "releaseHieght 0.01;\n");
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0),
                          Catch::Contains("vortexSchemes:6") && Catch::Contains("did you mean 'releaseHeight'"));
    }
    {
        std::string s = goodSchemes;
        s.replace(s.find("faceSheetAndCorners"), 19, "cornersOnly");
        TemporaryCase c(s);
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0),
                          Catch::Contains("vortexSchemes:2") && Catch::Contains("faceSheet faceSheetAndCorners none"));
    }
    {
        std::string s = goodSchemes;
        s.replace(s.find("type none"), 9, "type linear");
        TemporaryCase c(s);  // linear needs the tank's keys
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0),
                          Catch::Contains("freeSurface") && Catch::Contains("missing"));
    }
    {
        std::string s = goodSchemes;
        s.replace(s.find("type coreSpreading;"), 19, "type particleStrengthExchange; remeshSpacing 0.04;");
        TemporaryCase c(s + "merging { bodyDistance 1; }\n");
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0), Catch::Contains("vortexSchemes:6") &&
                                                                      Catch::Contains("merging") &&
                                                                      Catch::Contains("particleStrengthExchange"));
    }
    {
        TemporaryCase c(goodSchemes + "merging { bodyDistance 1; }\n");  // with core spreading it is read
        auto vc = op::vortex::readVortexCase(c.dir, 0.0);
        REQUIRE(vc.flow->merging());
        CHECK(vc.flow->merging()->bodyDistance() == 1.0);
    }
    {
        TemporaryCase c(goodSchemes + "pressureForce bernoulli;\n");
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0),
                          Catch::Contains("vortexSchemes:6") && Catch::Contains("bernoulliFunction"));
    }
    {
        TemporaryCase c(goodSchemes + "interiorVorticity inclde;\n");
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0), Catch::Contains("vortexSchemes:6") &&
                                                                      Catch::Contains("exclude") &&
                                                                      Catch::Contains("include"));
        TemporaryCase d(goodSchemes + "interiorVorticity include;\n");
        CHECK_FALSE(op::vortex::readVortexCase(d.dir, 0.0).flow->parameters().excludeInteriorVorticity);
        CHECK(op::vortex::readVortexCase(d.dir, 0.0).summary.find("include") != std::string::npos);
    }
    {
        TemporaryCase c(goodSchemes + "pressureForce bernoulliFunction;\n");  // read in unbounded fluid
        CHECK(op::vortex::readVortexCase(c.dir, 0.0).flow->parameters().pressureForce);
    }
    {
        std::string s = goodSchemes;
        s.replace(s.find("freeSurface { type none; }"), 26,
                  "freeSurface { type linear; g 9.81; length 20; depth 4; spacing 0.2; stretchStart 2; growth 1.1; "
                  "farSpacing 0.5; wallSpacing 1; dampingLength 4; dampingStrength 3; bodyPosition moving; }");
        TemporaryCase c(s + "pressureForce bernoulliFunction;\n");  // not under a free surface
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0), Catch::Contains("vortexSchemes:6") &&
                                                                      Catch::Contains("pressureForce") &&
                                                                      Catch::Contains("unbounded fluid"));
    }
    {
        TemporaryCase c(goodSchemes);
        fs::remove(c.dir / "constant" / "fluidProperties");
        CHECK_THROWS_WITH(op::vortex::readVortexCase(c.dir, 0.0), Catch::Contains("fluidProperties: file not found"));
    }
}
