#pragma once
// Gaussian kernel truncated at 3h, shifted so that it reaches zero at the cut-off and renormalised so that it
// integrates to one over the truncated support:
//   W = (exp(-q^2) - exp(-9)) / (norm h^Dim),
//   2D: norm = pi (1 - 10 exp(-9))                      [int_0^3 2 pi q (exp(-q^2) - exp(-9)) dq]
//   3D: norm = pi^(3/2) (erf(3) - 42 exp(-9)/sqrt(pi))   [int_0^3 4 pi q^2 (exp(-q^2) - exp(-9)) dq]
#include <algorithm>
#include <cmath>

#include "core/math/VectorisableExp.hpp"

namespace op {

template <int Dim>
struct RenormalisedGaussian {
    static_assert(Dim == 2 || Dim == 3, "kernels are defined in 2D and 3D");
    static constexpr double supportFactor = 3.0;
    static constexpr const char* name() { return "renormalisedGaussian"; }

    static double W(double r, double h) {
        const double q = r / h;
        if (q >= 3.0) return 0.0;
        return std::max(std::exp(-q * q) - c0, 0.0) / (norm * hPow(h));  // never negative by rounding
    }

    // (dW/dr)/r = -2 exp(-q^2) / (norm h^(Dim+2)); the shift C0 does not enter the derivative. The exp is one the
    // compiler vectorises: this is the innermost expression of every pair loop.
    static double gradFactor(double r, double h) {
        const double q = r / h;
        if (q >= 3.0) return 0.0;
        return -2.0 * vectorisableExp(-q * q) / (norm * hPow(h) * h * h);
    }

    // The same from r^2 (pair loops have r^2): q^2 = r^2 / h^2 needs no square root, and 1 / h^2 is loop-invariant.
    static double gradFactorSquared(double r2, double h) {
        const double q2 = r2 * (1.0 / (h * h));
        if (q2 >= 9.0) return 0.0;
        return -2.0 * vectorisableExp(-q2) / (norm * hPow(h) * h * h);
    }

    // exp(-9), the value at the cut-off, and the normalisation times h^Dim (literals so that they fold into the
    // pair loop; the unit tests recompute both from std::exp and std::erf).
    static constexpr double c0 = 1.2340980408667956e-4;
    static constexpr double norm = Dim == 2 ? 3.1377156202507965 : 5.551921449675021;

private:
    static double hPow(double h) { return Dim == 2 ? h * h : h * h * h; }
};

}  // namespace op
