// Values no scene means (the 1e308 examples) are refused when read, naming the file, line and key, instead
// of running to a zero time step or a NaN: gravity above a thousand Earth's, a density or sound speed beyond any
// material's, and a soundSpeed { } whose factor and height make such a c0.
#include <catch2/catch.hpp>

#include "core/Error.hpp"
#include "fluid/FluidSetup.hpp"

namespace {

void readFluid(const std::string& text) {
    const op::Dictionary d = op::Dictionary::fromString(text, "constant/fluidProperties");
    op::FluidParameters p;
    op::FluidNumerics num;
    op::readFluidProperties<2>(d, 9.81, p, num);
}

const std::string eos = "\nequationOfState { type linear; }\n";

}  // namespace

TEST_CASE("gravity, density and sound speed beyond any scene's are refused by file, line and key", "[fluid][input]") {
    CHECK(op::readGravity<2>(op::Dictionary::fromString("value (0 -9.81);", "constant/g")).y() == -9.81);
    CHECK_THROWS_WITH(op::readGravity<2>(op::Dictionary::fromString("\nvalue (0 -1e308);", "constant/g")),
                      Catch::Contains("constant/g:2") && Catch::Contains("'value'") && Catch::Contains("1e4"));
    CHECK_NOTHROW(readFluid("rho0 1000;\nc0 20;" + eos));
    CHECK_THROWS_WITH(readFluid("rho0 1e308;\nc0 20;" + eos),
                      Catch::Contains("constant/fluidProperties:1") && Catch::Contains("'rho0'") &&
                          Catch::Contains("1e+308") && Catch::Contains("(0, 1e+05]"));
    CHECK_THROWS_WITH(readFluid("rho0 1000;\nc0 1e308;" + eos),
                      Catch::Contains("constant/fluidProperties:2") && Catch::Contains("'c0'"));
    CHECK_THROWS_WITH(readFluid("rho0 1000;\nsoundSpeed { factor 1e308; referenceHeight 0.5; }" + eos),
                      Catch::Contains("constant/fluidProperties:2") && Catch::Contains("soundSpeed") &&
                          Catch::Contains("factor and referenceHeight"));
    CHECK_THROWS_WITH(readFluid("rho0 1000;\nsoundSpeed { factor 10; referenceHeight 1e308; }" + eos),
                      Catch::Contains("c0 = inf"));
}
