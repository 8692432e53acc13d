#include "particles/ParticleSet.hpp"

namespace op {

ParticleKind kindFromName(const std::string& name) {
    for (int k = 0; k < nParticleKinds; ++k)
        if (name == particleKindNames[k]) return static_cast<ParticleKind>(k);
    std::string valid;
    for (auto n : particleKindNames) valid += std::string(" ") + n;
    throw InputError("unknown particle kind '" + name + "'; valid kinds are:" + valid);
}

const char* fieldTypeName(FieldType type) {
    switch (type) {
        case FieldType::scalar: return "scalar";
        case FieldType::vector: return "vector";
        case FieldType::symmTensor: return "symmTensor";
        case FieldType::tensor: return "tensor";
    }
    return "scalar";
}

}  // namespace op
