// constant/couplingProperties: every key checked, a wrong one named with the valid choices or the nearest key.
#include <catch2/catch.hpp>

#include "fsi/FsiSolver.hpp"

namespace {

std::string error(const std::string& text) {
    try {
        const op::Dictionary d = op::Dictionary::fromString(text, "couplingProperties");
        (void)op::readCouplingSettings(d, {"plate", "clamp"});
        d.checkUnused();
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

}  // namespace

TEST_CASE("coupling settings: defaults, and each wrong key named", "[fsi]") {
    const op::CouplingSettings s = op::readCouplingSettings(op::Dictionary::fromString("", "c"), {"plate", "clamp"});
    CHECK(s.wettedBodies == std::vector<std::string>{"plate", "clamp"});
    CHECK(s.subSteps == 0);
    CHECK(s.solidCourant == 0.5);
    CHECK(!s.wallAcceleration);  // zero: tutorials/fsiCoupled/floatingBlock shows why
    CHECK(op::readCouplingSettings(op::Dictionary::fromString("wallAcceleration mean;", "c"), {"plate"}).wallAcceleration);
    CHECK(op::readCouplingSettings(op::Dictionary::fromString("subSteps 20;", "c"), {"plate"}).subSteps == 20);
    CHECK(s.maxSubSteps == 10000);
    CHECK(error("wettedBodies (plate); subSteps auto; solidCourant 0.3; maxSubSteps 50;").empty());
    CHECK_THAT(error("maxSubSteps 0;"), Catch::Contains("maxSubSteps"));
    CHECK_THAT(error("wettedBodies (plat);"), Catch::Contains("wettedBodies") && Catch::Contains("plate clamp"));
    CHECK_THAT(error("wettedBodies ();"), Catch::Contains("wettedBodies"));
    CHECK_THAT(error("subSteps 0;"), Catch::Contains("subSteps"));
    CHECK_THAT(error("subSteps often;"), Catch::Contains("subSteps"));
    CHECK_THAT(error("solidCourant 2;"), Catch::Contains("solidCourant"));
    CHECK_THAT(error("subStep 10;"), Catch::Contains("subStep") && Catch::Contains("subSteps"));
    CHECK_THAT(error("wallAcceleration full;"), Catch::Contains("wallAcceleration") && Catch::Contains("mean"));
}
