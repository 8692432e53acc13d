#include "solid/constitutive/ConstitutiveModel.hpp"

namespace op {

std::unique_ptr<ConstitutiveModel> selectConstitutiveModel(const Dictionary& material) {
    return ConstitutiveModelRegistry::select(material.subDict("constitutiveModel"), "type", material);
}

}  // namespace op
