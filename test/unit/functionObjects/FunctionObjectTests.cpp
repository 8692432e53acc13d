// Function objects: selection by type, execution control, postProcessing output, key checking.
#include <catch2/catch.hpp>
#include <fstream>

#include "functionObjects/FunctionObject.hpp"
#include "particles/ParticleSet.hpp"

namespace fs = std::filesystem;

namespace {

fs::path caseWith(const std::string& name, const std::string& functions) {
    const fs::path dir = fs::temp_directory_path() / ("opFunctionObjects_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict")
        << "endTime 1;\ndeltaT 0.25;\nwriteControl timeStep;\nwriteInterval 100;\nfunctions\n{\n" << functions << "}\n";
    return dir;
}

op::ParticleSet<2> particles() {
    op::ParticleSet<2> ps;
    for (int i = 0; i < 4; ++i) ps.append(op::Vec2(i, 0), op::ParticleKind::fluid, i);
    ps.append(op::Vec2(9, 9), op::ParticleKind::wall, 4);
    auto& p = ps.addField("p", op::FieldType::scalar);
    for (int i = 0; i < 5; ++i) p(i) = i + 1;  // fluid 1..4, wall 5
    auto& u = ps.addField("u", op::FieldType::vector);
    u(0, 0) = 3, u(0, 1) = 4;
    return ps;
}

std::vector<std::string> lines(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> result;
    for (std::string l; std::getline(in, l);) result.push_back(l);
    return result;
}

}  // namespace

TEST_CASE("fieldStatistics writes min, max and mean at its interval", "[functionObjects]") {
    const auto dir = caseWith("stats", "  stats { type fieldStatistics; fields (p u); writeControl timeStep; writeInterval 2; }\n");
    op::Time time(dir);
    op::FunctionObjectList<op::ParticleSet<2>> functions(time, true);
    REQUIRE(functions.size() == 1);
    const auto ps = particles();
    functions.start(time, ps);
    while (time.run()) {
        ++time;
        functions.step(time, ps);
    }
    const auto p = lines(dir / "postProcessing" / "stats" / "0" / "p.dat");
    REQUIRE(p.size() == 4);  // header, t = 0, 0.5, 1
    CHECK(p[0] == "# Time\tmin\tmax\tmean");
    CHECK(p[1] == "0\t1\t4\t2.5");  // the wall particle (p = 5) is not fluid
    CHECK(p[3] == "1\t1\t4\t2.5");
    const auto u = lines(dir / "postProcessing" / "stats" / "0" / "u.dat");
    CHECK(u[1] == "0\t0\t5\t1.25");  // magnitude |(3, 4)| = 5
}

TEST_CASE("function object dictionaries are checked before the run", "[functionObjects]") {
    const auto misspelt = caseWith("misspelt", "  stats\n  {\n    type fieldStatistics;\n    feilds (p);\n  }\n");
    op::Time t1(misspelt);
    CHECK_THROWS_WITH((op::FunctionObjectList<op::ParticleSet<2>>(t1, true)),
                      Catch::Contains("feilds") && Catch::Contains("controlDict"));
    const auto unknown = caseWith("unknown", "  probe1\n  {\n    type probez;\n  }\n");
    op::Time t2(unknown);
    CHECK_THROWS_WITH((op::FunctionObjectList<op::ParticleSet<2>>(t2, true)),
                      Catch::Contains("probez") && Catch::Contains("fieldStatistics") && Catch::Contains(":9:"));
    // A window that ends before it starts would leave the object silent for the whole run.
    const auto backwards = caseWith("backwards",
                                    "  stats\n  {\n    type fieldStatistics;\n    fields (p);\n    timeStart 0.5;\n"
                                    "    timeEnd 0.25;\n  }\n");
    op::Time t4(backwards);
    CHECK_THROWS_WITH((op::FunctionObjectList<op::ParticleSet<2>>(t4, true)),
                      Catch::Contains("timeEnd") && Catch::Contains("before timeStart") && Catch::Contains(":12:"));
    // -noFunctionObjects: nothing is built, nothing runs.
    op::Time t3(unknown);
    CHECK(op::FunctionObjectList<op::ParticleSet<2>>(t3, false).size() == 0);
}

TEST_CASE("a missing field names the fields present", "[functionObjects]") {
    const auto dir = caseWith("missing", "  stats { type fieldStatistics; fields (rho); }\n");
    op::Time time(dir);
    op::FunctionObjectList<op::ParticleSet<2>> functions(time, true);
    CHECK_THROWS_WITH(functions.start(time, particles()), Catch::Contains("rho") && Catch::Contains("position p u"));
}
