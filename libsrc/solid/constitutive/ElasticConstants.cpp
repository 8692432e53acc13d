#include "solid/constitutive/ElasticConstants.hpp"

#include <sstream>

#include "core/dictionary/DimensionSet.hpp"
#include "solid/SolidPropertiesKeys.hpp"

namespace op {

std::vector<KeyDescription> elasticConstantsKeys(const std::string& prefix) {
    return {
        {.name = prefix + "youngsModulus",
         .type = "scalar",
         .example = "210e9",
         .range = greaterThan(0),
         .units = "Pa",
         .meaning = "Young's modulus E (a dimension set before the value is checked)"},
        {.name = prefix + "poissonsRatio",
         .type = "scalar",
         .example = "0.3",
         .range = between(0, 0.5),
         .units = "-",
         .meaning = "Poisson's ratio nu, below 0.5 (incompressible is not supported)"},
        {.name = prefix + "shearModulus",
         .type = "scalar",
         .example = "80.8e9",
         .units = "Pa",
         .meaning = "the shear modulus G, in (E/3, E/2)",
         .alternativeTo = "poissonsRatio"},
    };
}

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
    const KeyReference& keys = solidPropertiesKeys();
    const double E = keys.getDimensioned(material, "materials/<material>/youngsModulus", dimPressure);
    if (!(E > 0)) material.failAt("youngsModulus", "Young's modulus must be positive");
    const bool hasG = material.found("shearModulus");
    const bool hasNu = material.found("poissonsRatio");
    if (hasG == hasNu) material.fail("give exactly one of 'shearModulus' and 'poissonsRatio' with 'youngsModulus'");
    if (hasG) {
        keys.markUsed(material, "materials/<material>/shearModulus");  // given instead of poissonsRatio: no default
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
    const double nu = keys.get<double>(material, "materials/<material>/poissonsRatio");
    if (!(nu < 0.5)) material.failAt("poissonsRatio", "Poisson's ratio 0.5 (incompressible) is not supported");
    return fromYoungAndShear(E, E / (2.0 * (1.0 + nu)));
}

}  // namespace op
