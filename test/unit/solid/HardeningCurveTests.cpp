// The multi-linear hardening table (Table 2 form) and the material dictionaries.
#include <catch2/catch.hpp>

#include "StrainPaths.hpp"
#include "core/Error.hpp"
#include "solid/constitutive/ConstitutiveModel.hpp"

using namespace op;

TEST_CASE("hardening table: yield stress is continuous and reaches each row's stress at its breakpoint",
          "[solid][constitutive]") {
    const HardeningCurve h = test::table2();
    REQUIRE(h.segments().size() == 4);
    CHECK(h.initialYieldStress() == 49e6);
    CHECK(h.yieldStress(0) == 49e6);
    // 21 MPa at 50 GPa, then 20 MPa at 20 GPa, then 20 MPa at 5 GPa
    const double e1 = 21e6 / 50e9, e2 = e1 + 20e6 / 20e9, e3 = e2 + 20e6 / 5e9;
    CHECK(h.segments()[1].strainBegin == Approx(e1));
    CHECK(h.yieldStress(e1) == Approx(70e6));
    CHECK(h.yieldStress(e2) == Approx(90e6));
    CHECK(h.yieldStress(e3) == Approx(110e6));
    CHECK(h.yieldStress(e3 + 0.01) == Approx(110e6 + 0.68e9 * 0.01));
    CHECK(&h.segment(e1) == &h.segments()[1]);  // at a breakpoint the new segment applies
}

TEST_CASE("solidProperties: models selected by name, bad tables and constants name the key", "[solid][constitutive]") {
    auto material = [](const std::string& model,
                       const std::string& elastic = "youngsModulus 68e9; shearModulus 26.2e9;") {
        return Dictionary::fromString("aluminium { density 2710; " + elastic + " constitutiveModel { " + model + " } }",
                                      "constant/solidProperties")
            .subDict("aluminium");
    };
    const std::string table = "hardening ((49e6 50e9) (70e6 20e9) (90e6 5e9) (110e6 0.68e9));";
    CHECK(selectConstitutiveModel(material("type linearElastic;"))->name() == "linearElastic");
    CHECK(selectConstitutiveModel(material("type vonMises; " + table))->name() == "vonMises (radialReturn)");
    CHECK(selectConstitutiveModel(material("type vonMises; integration marcalDp; " + table))->name() ==
          "vonMises (marcalDp)");
    CHECK_THROWS_WITH(selectConstitutiveModel(material("type vonMisses;")),
                      Catch::Contains("constitutiveModel/type") && Catch::Contains("vonMises"));
    CHECK_THROWS_WITH(selectConstitutiveModel(material("type vonMises; integration euler; " + table)),
                      Catch::Contains("radialReturn"));
    CHECK_THROWS_WITH(selectConstitutiveModel(material("type vonMises; hardening ((70e6 5e9) (49e6 1e9));")),
                      Catch::Contains("hardening") && Catch::Contains("row 2") && Catch::Contains("increase"));
    CHECK_THROWS_WITH(selectConstitutiveModel(material("type vonMises; hardening ((49e6 0) (70e6 1e9));")),
                      Catch::Contains("row 1") && Catch::Contains("positive"));
    CHECK_THROWS_WITH(
        selectConstitutiveModel(material("type linearElastic;", "youngsModulus 68e9; shearModulus 40e9;")),
        Catch::Contains("shearModulus") && Catch::Contains("E/3, E/2"));
    CHECK_THROWS_WITH(selectConstitutiveModel(material("type linearElastic;", "youngsModulus 68e9;")),
                      Catch::Contains("poissonsRatio"));
    const auto nu =
        selectConstitutiveModel(material("type linearElastic;", "youngsModulus 200e9; poissonsRatio 0.25;"));
    CHECK(nu->elastic().G == Approx(80e9));
}
