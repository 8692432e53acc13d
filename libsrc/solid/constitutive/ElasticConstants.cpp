#include "solid/constitutive/ElasticConstants.hpp"

#include <sstream>

#include "core/dictionary/DimensionSet.hpp"

namespace op {

ElasticConstants ElasticConstants::fromYoungAndShear(double E, double G) {
    ElasticConstants c;
    c.E = E;
    c.G = G;
    c.nu = E / (2.0 * G) - 1.0;
    c.K = E / (3.0 * (1.0 - 2.0 * c.nu));
    c.lambda = c.K - 2.0 * G / 3.0;
    return c;
}

ElasticConstants ElasticConstants::read(const Dictionary& material) {
    const double E = material.getDimensioned("youngsModulus", dimPressure);
    if (!(E > 0)) material.failAt("youngsModulus", "Young's modulus must be positive");
    const bool hasG = material.found("shearModulus");
    const bool hasNu = material.found("poissonsRatio");
    if (hasG == hasNu) material.fail("give exactly one of 'shearModulus' and 'poissonsRatio' with 'youngsModulus'");
    if (hasG) {
        const double G = material.getDimensioned("shearModulus", dimPressure);
        // 0 < nu < 1/2 is E/3 < G < E/2; outside it the bulk modulus is negative or infinite.
        if (!(G > E / 3.0 && G < E / 2.0)) {
            std::ostringstream msg;
            msg << "the shear modulus must lie in (E/3, E/2) = (" << E / 3.0 << ", " << E / 2.0
                << ") for a Poisson's ratio in (0, 1/2)";
            material.failAt("shearModulus", msg.str());
        }
        return fromYoungAndShear(E, G);
    }
    const double nu = material.get<double>("poissonsRatio", between(0.0, 0.5));
    if (!(nu < 0.5)) material.failAt("poissonsRatio", "Poisson's ratio 0.5 (incompressible) is not supported");
    return fromYoungAndShear(E, E / (2.0 * (1.0 + nu)));
}

}  // namespace op
