#include "particles/kernels/KernelSelection.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "core/dictionary/Dictionary.hpp"

namespace op {

std::vector<std::string> kernelNames() {
    std::vector<std::string> names{CubicSpline<2>::name(), RenormalisedGaussian<2>::name(), WendlandC2<2>::name()};
    std::sort(names.begin(), names.end());
    return names;
}

void throwUnknownKernel(const std::string& name) {
    const std::vector<std::string> names = kernelNames();
    std::string message = "unknown kernel '" + name + "'; valid kernels are:";
    for (const auto& n : names) message += " " + n;
    const std::string near = nearestMatch(name, names);
    if (!near.empty()) message += ". Did you mean '" + near + "'?";
    throw InputError(message);
}

}  // namespace op
