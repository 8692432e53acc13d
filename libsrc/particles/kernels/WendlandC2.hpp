#pragma once
// Wendland C2 kernel, support 2h: W = sigma (1 - q/2)^4 (2q + 1). Positive Fourier transform, so no pairing
// instability however many neighbours; the default for the SPH solvers.
#include <cmath>
#include <numbers>

namespace op {

template <int Dim>
struct WendlandC2 {
    static_assert(Dim == 2 || Dim == 3, "kernels are defined in 2D and 3D");
    static constexpr double supportFactor = 2.0;
    static constexpr const char* name() { return "wendlandC2"; }

    // Normalisation times h^Dim: 7/(4 pi) in 2D, 21/(16 pi) in 3D.
    static constexpr double sigma = Dim == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);

    static double W(double r, double h) {
        const double q = r / h;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t;
        return sigma / hPow(h) * t2 * t2 * (2.0 * q + 1.0);
    }

    // (dW/dr)/r: d/dq[(1 - q/2)^4 (2q + 1)] = -5 q (1 - q/2)^3, so the 1/q cancels exactly.
    static double gradFactor(double r, double h) {
        const double q = r / h;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        return -5.0 * sigma / (hPow(h) * h * h) * t * t * t;
    }

    static double gradFactorSquared(double r2, double h) { return gradFactor(std::sqrt(r2), h); }

private:
    static double hPow(double h) { return Dim == 2 ? h * h : h * h * h; }
};

}  // namespace op
