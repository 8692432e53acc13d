// Body shapes are selected by name from a dictionary; bad input names the file, line and key.
#include <catch2/catch.hpp>
#include <string>

#include "core/Error.hpp"
#include "vortex/panels/BodyContour.hpp"

using namespace op::vortex;

TEST_CASE("a flat plate is built from its dictionary", "[vortex][panels]") {
    auto dict = op::Dictionary::fromString("type flatPlate; width 2; thickness 0.02; facePanels 10; endPanels 3;");
    const BodyContour c = selectBodyShape(dict)->contour();
    REQUIRE(c.panels.size() == 2 * 10 + 2 * 3);
    CHECK(c.corners.size() == 2);
    CHECK(c.area == Approx(0.04));
    double perimeter = 0.0, signedArea = 0.0;
    for (const auto& p : c.panels) {
        perimeter += p.length();
        signedArea += 0.5 * (p.start.x() * p.end.y() - p.end.x() * p.start.y());
        // the normal points away from the centre (out of the body)
        CHECK(p.normal().dot(p.midpoint()) > 0.0);
    }
    CHECK(perimeter == Approx(2 * 2 + 2 * 0.02));
    CHECK(signedArea == Approx(0.04));  // counter-clockwise
    dict.checkUnused();
}

TEST_CASE("an unknown shape or an impossible plate is refused with file, line and key", "[vortex][panels]") {
    auto typo = op::Dictionary::fromString("type flatPlat;\nwidth 1;", "constant/bodyProperties");
    try {
        selectBodyShape(typo);
        FAIL("no error for an unknown shape");
    } catch (const op::InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("constant/bodyProperties:1") != std::string::npos);
        CHECK(m.find("circle flatPlate") != std::string::npos);
    }
    auto thick = op::Dictionary::fromString("type flatPlate;\nwidth 1;\nthickness 2;\nfacePanels 10;", "body");
    CHECK_THROWS_WITH(selectBodyShape(thick), Catch::Contains("body:3") && Catch::Contains("thickness"));
    auto negative = op::Dictionary::fromString("type circle;\nradius -1;\npanels 10;", "body");
    CHECK_THROWS_WITH(selectBodyShape(negative), Catch::Contains("body:2") && Catch::Contains("radius"));
}
