#pragma once
// How a stored particle field maps onto a ParaView array, shared by the writer and the reader so that a round trip
// restores exactly the stored components. ParaView wants vectors with 3 components, symmetric tensors with 6 in the
// order XX YY ZZ XY YZ XZ and full tensors with 9 (row-major), whatever the dimension; 2D fields are padded with 0.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "particles/ParticleSet.hpp"

namespace op::vtp {

// Extra XML attribute on each array we write, naming what the array holds, so the reader need not guess.
inline constexpr const char* typeAttribute = "op_type";
inline constexpr const char* idsName = "Idp";     // as DualSPHysics names particle ids
inline constexpr const char* kindsName = "Type";  // particle kind, values of ParticleKind
inline constexpr const char* timeName = "TimeValue";
inline constexpr const char* dimensionName = "Dimension";
inline constexpr const char* idsType = "id";
inline constexpr const char* kindsType = "kind";
inline constexpr const char* intFieldType = "int";

// Components of the ParaView array holding a field of `type`.
constexpr int paraviewComponents(FieldType type) {
    switch (type) {
        case FieldType::scalar:
            return 1;
        case FieldType::vector:
            return 3;
        case FieldType::symmTensor:
            return 6;
        case FieldType::tensor:
            return 9;
    }
    return 1;
}

// For each ParaView component, the stored component it holds, or -1 for a padding zero.
// Stored order (ParticleSet.hpp): symmTensor 2D xx xy yy, 3D xx xy xz yy yz zz; tensor row-major Dim x Dim.
inline std::vector<int> paraviewToStored(FieldType type, int dim) {
    switch (type) {
        case FieldType::scalar:
            return {0};
        case FieldType::vector:
            return dim == 2 ? std::vector<int>{0, 1, -1} : std::vector<int>{0, 1, 2};
        case FieldType::symmTensor:
            return dim == 2 ? std::vector<int>{0, 2, -1, 1, -1, -1} : std::vector<int>{0, 3, 5, 1, 4, 2};
        case FieldType::tensor:
            return dim == 2 ? std::vector<int>{0, 1, -1, 2, 3, -1, -1, -1, -1}
                            : std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8};
    }
    return {0};
}

// The FieldType named by an op_type value; false if the value names no double field.
inline bool fieldTypeFromName(std::string_view name, FieldType& type) {
    for (FieldType t : {FieldType::scalar, FieldType::vector, FieldType::symmTensor, FieldType::tensor}) {
        if (name == fieldTypeName(t)) {
            type = t;
            return true;
        }
    }
    return false;
}

}  // namespace op::vtp
