#include "vortex/panels/PanelInfluence.hpp"

#include <cmath>
#include <numbers>

namespace op::vortex {
namespace {

// The field point in panel coordinates: u1, u2 are the panel ends measured along the tangent from the point's
// foot, y the height of the point above the panel along its normal.
struct Local {
    double u1, u2, y;
    Vec2 t, n;
};

Local toLocal(const Panel& panel, const Vec2& x) {
    const Vec2 t = panel.tangent();
    const Vec2 n = panel.normal();
    const Vec2 d1 = panel.start - x;
    const Vec2 d2 = panel.end - x;
    return {d1.dot(t), d2.dot(t), -d1.dot(n), t, n};
}

// Angle subtended by the panel at the point, atan(u2/y) - atan(u1/y), without a branch jump.
double subtendedAngle(const Local& l) {
    return std::atan2(l.y * (l.u2 - l.u1), l.y * l.y + l.u1 * l.u2);
}

// Antiderivative of ln(u^2 + y^2) / 2 in u.
double logAntiderivative(double u, double y) {
    const double r2 = u * u + y * y;
    const double logTerm = r2 > 0.0 ? u * std::log(r2) : 0.0;
    const double angleTerm = y != 0.0 ? 2.0 * y * std::atan(u / y) : 0.0;
    return 0.5 * (logTerm - 2.0 * u + angleTerm);
}

constexpr double inv2Pi = 0.5 / std::numbers::pi;

}  // namespace

double sourcePotential(const Panel& panel, const Vec2& x) {
    const Local l = toLocal(panel, x);
    return inv2Pi * (logAntiderivative(l.u2, l.y) - logAntiderivative(l.u1, l.y));
}

double doubletPotential(const Panel& panel, const Vec2& x) {
    // dG/dn_xi = (xi - x).n / (2 pi r^2) = -y / (2 pi r^2)
    return -inv2Pi * subtendedAngle(toLocal(panel, x));
}

Vec2 sourceVelocity(const Panel& panel, const Vec2& x) {
    const Local l = toLocal(panel, x);
    const double r1sq = l.u1 * l.u1 + l.y * l.y;
    const double r2sq = l.u2 * l.u2 + l.y * l.y;
    // d/d(along) = (1/4pi) ln(r1^2/r2^2), d/d(normal) = (1/2pi) * subtended angle
    const double along = 0.5 * inv2Pi * std::log(r1sq / r2sq);
    const double normal = inv2Pi * subtendedAngle(l);
    return along * l.t + normal * l.n;
}

Vec2 doubletVelocity(const Panel& panel, const Vec2& x) {
    const Local l = toLocal(panel, x);
    const double r1sq = l.u1 * l.u1 + l.y * l.y;
    const double r2sq = l.u2 * l.u2 + l.y * l.y;
    // gradient of atan(u_k/y) in the point's coordinates: (-y, -u_k) / r_k^2 (u_k = xi_k - x decreases with x)
    const double along = -l.y / r2sq + l.y / r1sq;
    const double normal = -l.u2 / r2sq + l.u1 / r1sq;
    return -inv2Pi * (along * l.t + normal * l.n);
}

}  // namespace op::vortex
