// Cowper-Symonds rate dependence of the von Mises yield stress on prescribed strain paths (no SPH): at a constant
// strain rate the flow stress is the static curve times 1 + (rate/D)^(1/q), and as the rate goes to zero the
// rate-independent curve comes back; both integrators; read from constitutiveModel { rateDependence { ... } }.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "StrainPaths.hpp"
#include "core/Error.hpp"
#include "solid/constitutive/VonMisesPlasticity.hpp"

using namespace op;
using namespace op::test;

namespace {

// Aluminium alloy constants often used with Cowper-Symonds (Jones, Structural Impact).
const CowperSymonds aluminiumRate{6500.0, 4.0};

std::unique_ptr<ConstitutiveModel> makeModel(const std::string& integration, std::optional<CowperSymonds> rate) {
    if (integration == "marcalDp") return std::make_unique<VonMisesMarcalDp>(aluminium(), table2(), rate);
    return std::make_unique<VonMisesRadialReturn>(aluminium(), table2(), rate);
}

// The static yield stress at plastic strain ep straight from the table (independent of HardeningCurve).
double staticYieldAt(const std::vector<HardeningCurve::Row>& rows, double ep) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const double span = k + 1 < rows.size() ? (rows[k + 1].stress - rows[k].stress) / rows[k].rate
                                                : std::numeric_limits<double>::infinity();
        if (ep <= span) return rows[k].stress + rows[k].rate * ep;
        ep -= span;
    }
    return rows.back().stress;
}

// Monotonic axial strain to 1.2 % (past Table 2's last breakpoint) in steps of 2e-6.
std::vector<double> monotonicPath() {
    std::vector<double> eps;
    for (int n = 0; n <= 6000; ++n) eps.push_back(2e-6 * n);
    return eps;
}

}  // namespace

TEST_CASE("Cowper-Symonds, uniaxial stress at constant rate: flow stress = static (1 + (rate/D)^(1/q)) to 1e-6",
          "[solid][constitutive]") {
    const auto rows = table2().rows();
    const auto axial = monotonicPath();
    for (const std::string integration : {"radialReturn", "marcalDp"})
        for (const double axialRate : {10.0, 1000.0}) {
            INFO("integration " << integration << ", axial strain rate " << axialRate << " /s");
            const double dt = (axial[1] - axial[0]) / axialRate;
            const auto model = makeModel(integration, aluminiumRate);
            const auto path = driveUniaxialStress(*model, axial, dt);
            double maxError = 0, factor = 0;
            int plasticSteps = 0;
            for (std::size_t n = 1; n < path.size(); ++n) {
                if (!(path[n].plasticStrain > path[n - 1].plasticStrain)) continue;
                ++plasticSteps;
                // The equivalent rate of this step's increment diag(da, dl, dl): sqrt(2/3 e':e') = 2/3 |da - dl|.
                const double da = path[n].strain - path[n - 1].strain, dl = path[n].lateral - path[n - 1].lateral;
                const double rate = 2.0 / 3.0 * std::abs(da - dl) / dt;
                factor = 1.0 + std::pow(rate / aluminiumRate.D, 1.0 / aluminiumRate.q);
                const double expected = staticYieldAt(rows, path[n].plasticStrain) * factor;
                maxError = std::max(maxError, std::abs(path[n].stress / expected - 1));
            }
            INFO("plastic steps " << plasticSteps << ", last factor " << factor << ", max relative error " << maxError);
            CHECK(plasticSteps > 5000);
            CHECK(maxError < 1e-6);
            // Plastic flow is isochoric, so the equivalent rate approaches the axial one: the factor is that of it.
            CHECK(factor == Approx(aluminiumRate.factor(axialRate)).epsilon(0.01));
        }
}

TEST_CASE("Cowper-Symonds: as the rate goes to zero the rate-independent curve comes back", "[solid][constitutive]") {
    const auto axial = monotonicPath();
    for (const std::string integration : {"radialReturn", "marcalDp"}) {
        INFO("integration " << integration);
        const auto reference = driveUniaxialStress(*makeModel(integration, std::nullopt), axial);
        double previous = std::numeric_limits<double>::infinity();
        for (const double axialRate : {1e2, 1.0, 1e-2, 1e-30}) {
            const auto model = makeModel(integration, aluminiumRate);
            const auto path = driveUniaxialStress(*model, axial, (axial[1] - axial[0]) / axialRate);
            double maxDeviation = 0;
            for (std::size_t n = 1; n < path.size(); ++n)
                maxDeviation = std::max(maxDeviation, std::abs(path[n].stress / reference[n].stress - 1));
            INFO("axial strain rate " << axialRate << " /s: max relative deviation " << maxDeviation);
            CHECK(maxDeviation < previous);
            CHECK(maxDeviation < aluminiumRate.factor(axialRate) - 1);  // part of the excess is elastic strain
            previous = maxDeviation;
        }
        // At 1e-30 /s the factor is 1 + 4e-9.
        CHECK(previous < 1e-6);
    }
}

namespace {

std::string material(const std::string& rateDependence) {
    return "aluminium { youngsModulus 68.0e9; shearModulus 26.2e9;\n"
           "  constitutiveModel { type vonMises; integration marcalDp;\n"
           "    hardening ((49e6 50.0e9) (70e6 20.0e9) (90e6 5.0e9) (110e6 0.68e9));\n" +
           rateDependence + " } }\n";
}

std::unique_ptr<ConstitutiveModel> readModel(const std::string& rateDependence) {
    const Dictionary dict = Dictionary::fromString(material(rateDependence), "solidProperties");
    auto model = selectConstitutiveModel(dict.subDict("aluminium"));
    dict.checkUnused();
    return model;
}

}  // namespace

TEST_CASE("Cowper-Symonds from constitutiveModel: rateDependence read, absent = rate independent, bad input named",
          "[solid][constitutive]") {
    std::vector<double> axial;
    for (int n = 0; n <= 2500; ++n) axial.push_back(2e-6 * n);  // to 0.5 %
    const double dt = 2e-6 / 100.0;                             // 100 /s
    const auto read = readModel("rateDependence { type cowperSymonds; D 6500; q 4; }");
    CHECK_THAT(read->name(), Catch::Contains("Cowper-Symonds") && Catch::Contains("6500"));
    const auto fromDict = driveUniaxialStress(*read, axial, dt);
    const auto direct = driveUniaxialStress(*makeModel("marcalDp", aluminiumRate), axial, dt);
    const auto absent = driveUniaxialStress(*readModel(""), axial, dt);
    const auto independent = driveUniaxialStress(*makeModel("marcalDp", std::nullopt), axial, dt);
    CHECK(fromDict.back().stress == direct.back().stress);
    CHECK(absent.back().stress == independent.back().stress);
    CHECK(fromDict.back().stress > 1.1 * absent.back().stress);

    CHECK_THROWS_WITH(readModel("rateDependence { type johnsonCook; D 6500; q 4; }"),
                      Catch::Contains("rateDependence/type") && Catch::Contains("cowperSymonds"));
    CHECK_THROWS_WITH(readModel("rateDependence { type cowperSymonds; D 0; q 4; }"), Catch::Contains("D"));
    CHECK_THROWS_WITH(readModel("rateDependence { type cowperSymonds; D 6500; q 4; p 5; }"),
                      Catch::Contains("rateDependence/p") && Catch::Contains("unknown key"));
}
