#pragma once
// Weakly compressible equations of state, chosen by name in constant/fluidProperties:
//   linear:  p = c0^2 (rho - rho0) + p0                     (the delta-SPH papers)
//   tait:    p = B ((rho/rho0)^gamma - 1) + p0, B = c0^2 rho0 / gamma   (SPHysics, DualSPHysics)
// Evaluated per particle (not per pair), so a switch on the type costs nothing measurable.
#include <algorithm>
#include <cmath>

namespace op {

struct EquationOfState {
    enum class Type { linear, tait } type = Type::linear;
    double rho0 = 1000, c0 = 0, gamma = 7, backgroundPressure = 0;

    double B() const { return c0 * c0 * rho0 / gamma; }

    double pressure(double rho) const {
        if (type == Type::linear) return c0 * c0 * (rho - rho0) + backgroundPressure;
        const double x = rho / rho0;
        // gamma = 7 without pow: x^7 = x^4 x^2 x
        const double xg = gamma == 7 ? (x * x) * (x * x) * (x * x) * x : std::pow(x, gamma);
        return B() * (xg - 1) + backgroundPressure;
    }

    double density(double p) const {
        const double q = p - backgroundPressure;
        if (type == Type::linear) return rho0 + q / (c0 * c0);
        return rho0 * std::pow(std::max(1 + q / B(), 1e-12), 1 / gamma);
    }
};

}  // namespace op
