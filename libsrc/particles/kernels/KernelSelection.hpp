#pragma once
// Run-time choice of the SPH kernel by name. The kernel is a template parameter of the pair loops so that W and
// gradFactor inline; withKernel turns the name read from a dictionary into that compile-time type once, outside
// the loops:
//   op::withKernel<2>(name, [&](auto kernel) { using K = decltype(kernel); solver.run<K>(); });
#include <string>
#include <vector>

#include "particles/kernels/CubicSpline.hpp"
#include "particles/kernels/RenormalisedGaussian.hpp"
#include "particles/kernels/WendlandC2.hpp"

namespace op {

// Name and support radius / h of a kernel, for code that needs them without the type (cell sizes, logs).
struct KernelInfo {
    std::string name;
    double supportFactor = 0.0;
};

// The valid kernel names, sorted.
std::vector<std::string> kernelNames();

// Throws InputError: unknown kernel, the sorted valid names and the nearest one.
[[noreturn]] void throwUnknownKernel(const std::string& name);

// Calls f(Kernel{}) with the kernel type named `name` and returns its result.
template <int Dim, class F>
decltype(auto) withKernel(const std::string& name, F&& f) {
    if (name == CubicSpline<Dim>::name()) return f(CubicSpline<Dim>{});
    if (name == RenormalisedGaussian<Dim>::name()) return f(RenormalisedGaussian<Dim>{});
    if (name == WendlandC2<Dim>::name()) return f(WendlandC2<Dim>{});
    throwUnknownKernel(name);
}

// The same lookup for the name and support only (identical in 2D and 3D).
inline KernelInfo kernelInfo(const std::string& name) {
    return withKernel<2>(name, [](auto kernel) { return KernelInfo{kernel.name(), kernel.supportFactor}; });
}

}  // namespace op
