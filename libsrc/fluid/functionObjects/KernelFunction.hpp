#pragma once
// The scene's kernel as plain function pointers, for function objects: they make few kernel evaluations, so an
// indirect call costs nothing measurable and spares each of them a template over the kernel type.
#include "fluid/FluidScene.hpp"
#include "particles/kernels/KernelSelection.hpp"

namespace op {

struct KernelFunction {
    double (*W)(double r, double h) = nullptr;
    double (*gradFactor)(double r, double h) = nullptr;  // (dW/dr)/r
    double h = 0;
    double support = 0;  // radius beyond which W = 0
};

template <int Dim>
KernelFunction kernelFunction(const FluidParameters& par) {
    return withKernel<Dim>(par.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        return KernelFunction{&K::W, &K::gradFactor, par.h, K::supportFactor * par.h};
    });
}

}  // namespace op
