// genParticles' imported point sets carry fields: a CSV file's columns after x y [z], named by a header line
// (<field>_x, _y [, _z] a vector), become the particles' start fields; a column no solver reads for the region's
// kind, a column also given in the region's fields { }, a half-named vector and unnamed extra columns are refused
// (they were dropped without a word).
#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/Error.hpp"
#include "particles/generation/ParticleGenerator.hpp"

namespace fs = std::filesystem;

namespace {

fs::path pointFile(const std::string& name, const std::string& text) {
    const fs::path file = fs::temp_directory_path() / ("opPoints_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(file) << text;
    return file;
}

op::GeneratedParticles<2> generate(const fs::path& file, const std::string& kind, const std::string& extra = "") {
    const op::Dictionary d = op::Dictionary::fromString(
        "dimension 2; spacing 0.1; regions { cloud { type points; kind " + kind + "; file \"" + file.string() +
            "\"; " + extra + " } }",
        "system/genParticlesDict");
    return op::generateParticles<2>(d, ".");
}

}  // namespace

TEST_CASE("point files: named columns become the particles' start fields", "[generator][points]") {
    const fs::path file = pointFile("named.csv",
                                    "x,y,velocity_x,velocity_y,density\n"
                                    "0.05,0.05,1.5,-2,1001\n"
                                    "0.15,0.05,2.5,-3,1002\n"
                                    "0.25,0.05,3.5,-4,1003\n");
    const auto g = generate(file, "fluid");
    const auto& p = g.particles;
    REQUIRE(p.size() == 3);
    const auto& u = p.field("velocity");
    const auto& rho = p.field("density");
    for (std::size_t i = 0; i < 3; ++i) {
        const double x = p.x(0)[i];
        const int k = static_cast<int>(std::lround((x - 0.05) / 0.1));
        CHECK(u(i, 0) == Approx(1.5 + k));
        CHECK(u(i, 1) == Approx(-2.0 - k));
        CHECK(rho(i) == Approx(1001.0 + k));
    }
    // without a header: x y [z] only, as before
    const fs::path plain = pointFile("plain.csv", "0.05 0.05\n0.15 0.05 0\n");
    CHECK(generate(plain, "wall").particles.size() == 2);
    fs::remove(file);
    fs::remove(plain);
}

TEST_CASE("point files: columns no solver reads, given twice, half a vector or unnamed are refused",
          "[generator][points]") {
    const fs::path pressure = pointFile("pressure.csv", "x y pressure\n0.05 0.05 3\n");
    CHECK_THROWS_WITH(generate(pressure, "fluid"), Catch::Contains("carries 'pressure'") &&
                                                       Catch::Contains("valid: velocity density"));
    const fs::path misspelt = pointFile("misspelt.csv", "x y qelocity_x qelocity_y\n0.05 0.05 1 2\n");
    CHECK_THROWS_WITH(generate(misspelt, "fluid"), Catch::Contains("did you mean 'velocity'"));
    const fs::path density = pointFile("density.csv", "x y density\n0.05 0.05 1001\n");
    CHECK_THROWS_WITH(generate(density, "wall"), Catch::Contains("valid: velocity"));
    CHECK_THROWS_WITH(generate(density, "fluid", "fields { density 1000; }"),
                      Catch::Contains("'density' is given both here and in"));
    const fs::path half = pointFile("half.csv", "x y velocity_x density\n0.05 0.05 1 1000\n");
    CHECK_THROWS_WITH(generate(half, "fluid"), Catch::Contains("needs 'velocity_y'"));
    const fs::path unnamed = pointFile("unnamed.csv", "0.05 0.05 0 7\n");
    CHECK_THROWS_WITH(generate(unnamed, "fluid"), Catch::Contains("line 1") && Catch::Contains("header line"));
    const fs::path short_ = pointFile("short.csv", "x y density\n0.05 0.05 1000\n0.15 0.05\n");
    CHECK_THROWS_WITH(generate(short_, "fluid"), Catch::Contains("line 3") && Catch::Contains("names 3 columns"));
    for (const auto& f : {pressure, misspelt, density, half, unnamed, short_}) fs::remove(f);
}
