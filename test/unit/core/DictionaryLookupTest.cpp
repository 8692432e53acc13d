// Typed look-ups, ranges, choices and unused-key checks.
#include <catch2/catch.hpp>

#include "core/dictionary/Dictionary.hpp"

using Catch::Matchers::Contains;
using op::Dictionary;

TEST_CASE("numbers: integers must be integral and in range", "[dictionary]") {
    auto d = Dictionary::fromString("i 42; big 3000000000; neg -1; f 3.5; e 1e3; z 2.0; huge 1e300;", "f.dict");
    CHECK(d.get<int>("i") == 42);
    CHECK(d.get<long>("big") == 3000000000L);
    CHECK(d.get<std::int64_t>("big") == 3000000000LL);
    CHECK(d.get<std::size_t>("i") == 42u);
    CHECK(d.get<int>("e") == 1000);
    CHECK(d.get<int>("z") == 2);
    CHECK(d.get<float>("f") == 3.5f);
    CHECK_THROWS_WITH(d.get<int>("f"), Contains("f.dict:1") && Contains("key 'f'") && Contains("integer"));
    CHECK_THROWS_WITH(d.get<int>("big"), Contains("key 'big'") && Contains("range"));
    CHECK_THROWS_WITH(d.get<std::size_t>("neg"), Contains("non-negative"));
    CHECK_THROWS_AS(d.get<int>("huge"), op::InputError);
}

TEST_CASE("switches accept on/off, yes/no, true/false, y/n", "[dictionary]") {
    auto d = Dictionary::fromString("a on; b off; c yes; e no; f true; g false; h y; i n; j maybe; k 1;");
    for (const char* k : {"a", "c", "f", "h"}) CHECK(d.get<bool>(k));
    for (const char* k : {"b", "e", "g", "i"}) CHECK_FALSE(d.get<bool>(k));
    CHECK_THROWS_WITH(d.get<bool>("j"), Contains("key 'j'") && Contains("on/off") && Contains("'maybe'"));
    CHECK_THROWS_AS(d.get<bool>("k"), op::InputError);
}

TEST_CASE("ranges", "[dictionary]") {
    auto d = Dictionary::fromString("a 0; b 0.5; c -1; l (1 2 -3);");
    CHECK(d.get<double>("a", op::atLeast(0)) == 0);
    CHECK_THROWS_WITH(d.get<double>("a", op::greaterThan(0)), Contains("> 0") && Contains("key 'a'"));
    CHECK(d.get<double>("b", op::between(0, 1)) == 0.5);
    CHECK_THROWS_WITH(d.get<int>("c", op::atLeast(0)), Contains(">= 0"));
    CHECK(d.getOrDefault<int>("missing", 3, op::atLeast(0)) == 3);
    CHECK_THROWS_WITH(d.getOrDefault<int>("c", 3, op::atLeast(0)), Contains("out of range"));
    CHECK_THROWS_WITH(d.get<std::vector<int>>("l", op::atLeast(0)), Contains("-3"));
    CHECK(op::between(0, 1).describe() == "in [0, 1]");
    op::Range open{0.0, 1.0, false, false};
    CHECK_FALSE(open.contains(0));
    CHECK(open.contains(0.5));
    CHECK(open.describe() == "in (0, 1)");
}

TEST_CASE("getOrDefault returns the fallback only when the key is absent", "[dictionary]") {
    auto d = Dictionary::fromString("a 2; w word;");
    CHECK(d.getOrDefault<int>("a", 5) == 2);
    CHECK(d.getOrDefault<int>("b", 5) == 5);
    CHECK(d.getOrDefault<std::string>("c", "x") == "x");
    CHECK_THROWS_AS(d.getOrDefault<int>("w", 5), op::InputError);
}

TEST_CASE("getChoice lists sorted choices and the nearest one", "[dictionary]") {
    auto d = Dictionary::fromString("\nstartFrom lastestTime;\nok startTime;", "system/controlDict");
    std::vector<std::string> choices{"startTime", "latestTime", "firstTime"};
    CHECK(d.getChoice("ok", choices) == "startTime");
    CHECK(d.getChoice("absent", choices, "latestTime") == "latestTime");
    CHECK_THROWS_WITH(d.getChoice("startFrom", choices),
                      Contains("system/controlDict:2") && Contains("key 'startFrom'") &&
                          Contains("(firstTime latestTime startTime)") && Contains("did you mean 'latestTime'"));
}

TEST_CASE("missing keys list the keys present and the nearest", "[dictionary]") {
    auto d = Dictionary::fromString("solvers\n{\n    P { a 1; }\n    U { a 1; }\n}\n", "system/fvSolution");
    CHECK_THROWS_WITH(d.subDict("solvers").subDict("p"),
                      Contains("system/fvSolution:2") && Contains("key 'solvers/p'") && Contains("did you mean 'P'") &&
                          Contains("(P U)") && Contains("lines 2-5"));
    CHECK_THROWS_WITH(d.get<int>("x"), Contains("system/fvSolution:1") && Contains("key 'x'"));
}

TEST_CASE("checkUnused reports the first unread key with a suggestion", "[dictionary]") {
    auto d = Dictionary::fromString(R"D(application solver;
endTime 1;
purgWrite 2;
functions { probes { fields (p); feilds (U); } }
unreadDict { a 1; }
)D",
                                    "system/controlDict");
    d.markUsed("application");
    CHECK(d.get<double>("endTime") == 1);
    CHECK(d.getOrDefault<int>("purgeWrite", 0) == 0);
    CHECK_THROWS_WITH(d.checkUnused(), Contains("system/controlDict:3") && Contains("key 'purgWrite'") &&
                                           Contains("unknown key") && Contains("did you mean 'purgeWrite'"));
    d.markUsed("purgWrite");
    const auto& probes = d.subDict("functions").subDict("probes");
    CHECK(probes.get<std::vector<std::string>>("fields").size() == 1);
    CHECK_THROWS_WITH(d.checkUnused(), Contains(":4") && Contains("key 'functions/probes/feilds'"));
    CHECK_NOTHROW(d.checkUnused({"functions", "unreadDict"}));
    // an unread sub-dictionary is reported as one key, not looked into
    d.markUsed("functions");
    probes.markUsed("feilds");
    CHECK_THROWS_WITH(d.checkUnused(), Contains(":5") && Contains("key 'unreadDict'"));
    d.markUsed("unreadDict");
    CHECK_THROWS_WITH(d.checkUnused(), Contains(":5") && Contains("key 'unreadDict/a'"));
}

TEST_CASE("found and isDict do not mark keys used", "[dictionary]") {
    auto d = Dictionary::fromString("a 1; s { }");
    CHECK(d.found("a"));
    CHECK(d.isDict("s"));
    CHECK_FALSE(d.isDict("a"));
    CHECK(d.subDictPtr("nope") == nullptr);
    CHECK_THROWS_WITH(d.checkUnused(), Contains("key 'a'"));
    CHECK_THROWS_WITH(d.subDictPtr("a"), Contains("sub-dictionary"));
}

TEST_CASE("fail and failAt name file, line and key", "[dictionary]") {
    auto d = Dictionary::fromString("\n\ns\n{\n  k 1;\n}\n", "constant/x");
    CHECK_THROWS_WITH(d.subDict("s").failAt("k", "bad k"), Contains("constant/x:5") && Contains("key 's/k': bad k"));
    CHECK_THROWS_WITH(d.subDict("s").fail("bad s"), Contains("constant/x:4") && Contains("'s'"));
}

TEST_CASE("editDistance and nearestMatch", "[dictionary]") {
    CHECK(op::editDistance("kitten", "sitting") == 3);
    CHECK(op::editDistance("", "abc") == 3);
    CHECK(op::editDistance("endTime", "endTime") == 0);
    CHECK(op::nearestMatch("endTme", {"startTime", "endTime", "deltaT"}) == "endTime");
    CHECK(op::nearestMatch("xyz", {"startTime", "endTime"}).empty());
    CHECK(op::nearestMatch("p", {"P", "U"}) == "P");
}

TEST_CASE("DimensionSet arithmetic and parsing", "[dictionary]") {
    using op::DimensionSet;
    CHECK(op::dimLength / op::dimTime == op::dimVelocity);
    CHECK(op::dimVelocity / op::dimTime == op::dimAcceleration);
    CHECK(op::dimMass * op::dimAcceleration / op::dimArea == op::dimPressure);
    CHECK(op::pow(op::dimLength, 3) == op::dimVolume);
    CHECK(op::pow(op::dimArea, 0.5) == op::dimLength);
    CHECK(op::dimDensity != op::dimPressure);
    CHECK(DimensionSet::parse("[0 1 -1 0 0 0 0]") == op::dimVelocity);
    CHECK(DimensionSet::parse("[1 -3 0 0 0]") == op::dimDensity);
    CHECK(op::dimVelocity.toString() == "[0 1 -1 0 0 0 0]");
    CHECK(op::dimDensity.units() == "kg m^-3");
    CHECK(op::dimless.units() == "dimensionless");
    CHECK(op::dimless.dimensionless());
    CHECK_THROWS_AS(DimensionSet::parse("[0 1 -1]"), op::InputError);
    CHECK_THROWS_AS(DimensionSet::parse("0 1 -1 0 0"), op::InputError);
}
