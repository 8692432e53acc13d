#pragma once
// Monaghan's M4 cubic B-spline, support 2h. The oldest SPH kernel; kept for comparison with published results
// (it is prone to pairing instability at large neighbour counts, where Wendland kernels are preferred).
#include <algorithm>
#include <cmath>
#include <numbers>

namespace op {

template <int Dim>
struct CubicSpline {
    static_assert(Dim == 2 || Dim == 3, "kernels are defined in 2D and 3D");
    static constexpr double supportFactor = 2.0;
    static constexpr const char* name() { return "cubicSpline"; }

    // Normalisation times h^Dim: 10/(7 pi) in 2D, 1/pi in 3D.
    static constexpr double sigma = Dim == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;

    static double W(double r, double h) {
        const double q = r / h;
        const double s = sigma / hPow(h);
        if (q < 1.0) return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        if (q < 2.0) {
            const double t = 2.0 - q;
            return s * 0.25 * t * t * t;
        }
        return 0.0;
    }

    // (dW/dr)/r, finite at r = 0 because dW/dq vanishes linearly there.
    static double gradFactor(double r, double h) {
        const double q = r * (1.0 / h);  // 1/h is loop-invariant in a pair loop: a multiply instead of a divide
        const double s = sigma / (hPow(h) * h * h);
        // Both pieces computed and blended arithmetically, so the pair loops have no unpredictable branch here
        // (q < 1 holds for about a third of the pairs, at random); the outer piece is evaluated at q >= 1 only.
        const double inner = -3.0 + 2.25 * q;
        const double t = std::max(2.0 - q, 0.0);  // std::max is one instruction; std::fmax a libm call
        const double outer = -0.75 * t * t / std::max(q, 1.0);
        const double isInner = q < 1.0 ? 1.0 : 0.0;
        return s * (outer + isInner * (inner - outer));
    }

    static double gradFactorSquared(double r2, double h) { return gradFactor(std::sqrt(r2), h); }

private:
    static double hPow(double h) { return Dim == 2 ? h * h : h * h * h; }
};

}  // namespace op
