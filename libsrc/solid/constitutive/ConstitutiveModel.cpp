#include "solid/constitutive/ConstitutiveModel.hpp"

#include "solid/SolidPropertiesKeys.hpp"

namespace op {

std::vector<KeyDescription> constitutiveModelKeys(const std::string& prefix) {
    std::vector<KeyDescription> keys{
        {.name = prefix + "constitutiveModel", .type = "dictionary", .meaning = "the material's stress response"},
        {.name = prefix + "constitutiveModel/type",
         .type = "word",
         .example = "linearElastic",
         .choices = {"linearElastic", "vonMises"},
         .meaning = "linearElastic: Hooke's law on the Jaumann stress rate; vonMises: J2 plasticity with "
                    "multi-linear isotropic hardening"},
    };
    for (KeyDescription& k : vonMisesKeys(prefix + "constitutiveModel/")) keys.push_back(std::move(k));
    return keys;
}

std::unique_ptr<ConstitutiveModel> selectConstitutiveModel(const Dictionary& material) {
    const KeyReference& keys = solidPropertiesKeys();
    const Dictionary& model = keys.subDict(material, "materials/<material>/constitutiveModel");
    (void)keys.choice(model, "materials/<material>/constitutiveModel/type");
    return ConstitutiveModelRegistry::select(model, "type", material);
}

}  // namespace op
