// Reading an sphSolidFoam case: materials by region, constraints by region name, numerics; bad input names the key.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/Error.hpp"
#include "solid/SolidSetup.hpp"

namespace fs = std::filesystem;
using namespace op;

namespace {

const char* particleInfo =
    "dimension 2; spacing 0.01; wallLayers 1; nParticles 3;\n"
    "regions { clamp { index 0; kind solid; material aluminium; count 1; }\n"
    "          bar { index 1; kind solid; material aluminium; count 1; }\n"
    "          grip { index 2; kind solid; material aluminium; count 1; } }\n";
const char* materials =
    "materials { aluminium { density 2710; youngsModulus 68e9; shearModulus 26.2e9;\n"
    "            constitutiveModel { type linearElastic; } } }\n";

fs::path writeCase(const std::string& name, const std::string& constraints, const std::string& schemes) {
    const fs::path dir = fs::temp_directory_path() / ("opSolidSetup_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "constant" / "particles");
    fs::create_directories(dir / "system");
    std::ofstream(dir / "constant" / "particles" / "particleInfo") << particleInfo;
    std::ofstream(dir / "constant" / "solidProperties") << materials << constraints;
    std::ofstream(dir / "system" / "sphSchemes") << schemes;
    return dir;
}

const std::string goodSchemes = "kernel { type cubicSpline; hdx 1.3; } integrator forwardEuler;\n";
const std::string goodConstraints =
    "constraints { clamp { type fixed; } grip { type prescribedVelocity; times (0 1); values ((0 0) (1 0)); } }\n";

}  // namespace

TEST_CASE("solid case: regions map to materials and constraints, numerics by name", "[solid][setup]") {
    const auto dir = writeCase("good", goodConstraints, goodSchemes);
    const auto dicts = SolidCaseDictionaries::read(dir);
    const auto setup = readSolidCase<2>(dicts);
    dicts.checkUnused();
    CHECK(setup.scene.numerics.integrator == SolidIntegrator::forwardEuler);
    CHECK(setup.scene.numerics.h == Approx(0.013));
    CHECK_FALSE(setup.scene.numerics.kernelGradientCorrection);
    REQUIRE(setup.regionConstraint.size() == 3);
    CHECK(setup.regionConstraint[0] == 0);
    CHECK(setup.regionConstraint[1] == -1);
    CHECK(setup.regionConstraint[2] == 1);
    CHECK(setup.scene.prescribed[0].at(0.25)[0] == Approx(0.25));
    CHECK(setup.scene.prescribed[0].at(5.0)[0] == Approx(1.0));  // constant beyond the table
    fs::remove_all(dir);
}

TEST_CASE("solid case: bad constraints and schemes are errors naming the key and the choices", "[solid][setup]") {
    auto error = [](const std::string& name, const std::string& constraints, const std::string& schemes) {
        const auto dir = writeCase(name, constraints, schemes);
        std::string message;
        try {
            const auto dicts = SolidCaseDictionaries::read(dir);
            (void)readSolidCase<2>(dicts);
            dicts.checkUnused();
        } catch (const InputError& e) {
            message = e.what();
        }
        fs::remove_all(dir);
        return message;
    };
    CHECK_THAT(error("region", "constraints { grp { type fixed; } }\n", goodSchemes),
               Catch::Contains("grp") && Catch::Contains("clamp bar grip"));
    CHECK_THAT(error("type", "constraints { grip { type moving; } }\n", goodSchemes),
               Catch::Contains("grip/type") && Catch::Contains("prescribedVelocity"));
    CHECK_THAT(error("values", "constraints { grip { type prescribedVelocity; times (0 1); values ((0 0)); } }\n",
                     goodSchemes),
               Catch::Contains("values") && Catch::Contains("one velocity per entry"));
    CHECK_THAT(error("integrator", goodConstraints, "kernel { type cubicSpline; hdx 1.3; } integrator euler;\n"),
               Catch::Contains("integrator") && Catch::Contains("symplectic"));
    CHECK_THAT(error("unused", goodConstraints, goodSchemes + "kernelGradientCorection bonetLok;\n"),
               Catch::Contains("kernelGradientCorrection"));
}

TEST_CASE("solid case: bodies group regions, contact needs two of them, bad bodies name the key", "[solid][setup]") {
    auto read = [](const std::string& name, const std::string& extra) {
        const auto dir = writeCase(name, goodConstraints + extra, goodSchemes);
        std::string message;
        SolidCaseSetup<2> setup;
        try {
            const auto dicts = SolidCaseDictionaries::read(dir);
            setup = readSolidCase<2>(dicts);
            dicts.checkUnused();
        } catch (const InputError& e) {
            message = e.what();
        }
        fs::remove_all(dir);
        return std::make_pair(setup, message);
    };
    {
        const auto [setup, message] = read("bodies",
                                           "bodies { left { regions (clamp bar); } right { regions (grip); } }\n"
                                           "contact { type penalty; friction 0.2; }\n");
        CHECK(message.empty());
        CHECK(setup.regionBody == std::vector<int>{0, 0, 1});
        CHECK(setup.scene.contact.enabled);
        CHECK(setup.scene.contact.distance == Approx(0.01));  // auto: one spacing
        CHECK(setup.scene.contact.friction == Approx(0.2));
    }
    {
        const auto [setup, message] = read("oneBody", "");
        CHECK(message.empty());
        CHECK(setup.regionBody == std::vector<int>{0, 0, 0});
        CHECK_FALSE(setup.scene.contact.enabled);  // no contact search without bodies
    }
    CHECK_THAT(read("noContact", "bodies { a { regions (clamp bar); } b { regions (grip); } }\n").second,
               Catch::Contains("contact { type penalty; }"));
    CHECK_THAT(read("twice",
                    "bodies { a { regions (clamp bar); } b { regions (bar grip); } }\n"
                    "contact { type penalty; }\n")
                   .second,
               Catch::Contains("'bar' is already in body 'a'"));
    CHECK_THAT(
        read("missing", "bodies { a { regions (clamp); } b { regions (grip); } }\ncontact { type penalty; }\n").second,
        Catch::Contains("'bar' is in no body"));
    CHECK_THAT(read("unknown",
                    "bodies { a { regions (clamp bar); } b { regions (grp); } }\n"
                    "contact { type penalty; }\n")
                   .second,
               Catch::Contains("no region 'grp'") && Catch::Contains("clamp bar grip"));
    CHECK_THAT(read("alone", "contact { type penalty; }\n").second, Catch::Contains("two or more"));
    {
        const auto [setup, message] = read("plane", "symmetryPlanes { mid { normal y; position 0.05; } }\n");
        CHECK(message.empty());
        REQUIRE(setup.scene.symmetryPlanes.size() == 1);
        CHECK(setup.scene.symmetryPlanes[0].axis == 1);
        CHECK(setup.scene.symmetryPlanes[0].position == Approx(0.05));
    }
    CHECK_THAT(read("planeNormal", "symmetryPlanes { mid { normal z; position 0.05; } }\n").second,
               Catch::Contains("mid/normal") && Catch::Contains("x y"));  // a 2D case has no z
    CHECK_THAT(
        read("planeTwice", "symmetryPlanes { a { normal x; position 0; } b { normal x; position 1; } }\n").second,
        Catch::Contains("same normal"));
    CHECK_THAT(
        read("type", "bodies { a { regions (clamp bar); } b { regions (grip); } }\ncontact { type glue; }\n").second,
        Catch::Contains("contact/type") && Catch::Contains("penalty"));
    CHECK_THAT(read("key",
                    "bodies { a { regions (clamp bar); } b { regions (grip); } }\n"
                    "contact { type penalty; fricton 0.3; }\n")
                   .second,
               Catch::Contains("friction"));
}
