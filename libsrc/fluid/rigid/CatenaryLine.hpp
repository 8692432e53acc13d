#pragma once
// A quasi-static elastic catenary mooring line (Jonkman 2007, NREL/TP-500-41958, section 4.2; the equations of
// FAST's and MAP's quasi-static lines): a line of unstretched length L, submerged weight w per metre and axial
// stiffness EA hangs in the vertical plane through its anchor and fairlead, in static equilibrium at every instant.
// With x, z the fairlead's horizontal and vertical distance from the anchor, H and V the horizontal and vertical
// tension at the fairlead:
//   suspended:   x = H/w [asinh(V/H) - asinh((V - wL)/H)] + H L / EA
//                z = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + ((V - wL)/H)^2)] + (V L - w L^2 / 2) / EA
//   on a seabed through the anchor, when V < wL (a length L - V/w lies on it, without friction):
//                x = L - V/w + H/w asinh(V/H) + H L / EA
//                z = H/w [sqrt(1 + (V/H)^2) - 1] + V^2 / (2 EA w)
// solved for (H, V) by Newton's method from the previous solution (or from Peyrot and Goulois' 1979 estimate). A
// line whose span is shorter than L - z lies slack on the seabed: H = 0, V = w z.
// The line pulls the fairlead towards the anchor with H and down with V; "down" is along gravity.
#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "fluid/rigid/RigidBody.hpp"

namespace op {

struct CatenaryTension {
    double H = 0, V = 0;
};

// (x, z) of the fairlead for tensions (H, V): the line's equations above.
inline void catenaryGeometry(double H, double V, double L, double w, double EA, bool seabed, double& x, double& z) {
    const double vb = V - w * L;
    if (seabed && vb < 0) {
        x = L - V / w + H / w * std::asinh(V / H) + H * L / EA;
        z = H / w * (std::sqrt(1 + (V / H) * (V / H)) - 1) + V * V / (2 * EA * w);
    } else {
        x = H / w * (std::asinh(V / H) - std::asinh(vb / H)) + H * L / EA;
        z = H / w * (std::sqrt(1 + (V / H) * (V / H)) - std::sqrt(1 + (vb / H) * (vb / H))) +
            (V * L - 0.5 * w * L * L) / EA;
    }
}

// The fairlead tensions of a line spanning (x, z); `guess` (H > 0) is where Newton starts.
inline CatenaryTension solveCatenary(double x, double z, double L, double w, double EA, bool seabed,
                                     CatenaryTension guess = {}) {
    // Slack on the seabed: the span is shorter than the line less its height, the line hangs straight down from
    // the fairlead (H = 0, V its weight w z) and the rest lies on the seabed.
    if (seabed && z >= 0 && x <= L - z) return {0.0, w * z};
    if (guess.H <= 0) {  // Peyrot and Goulois (1979)
        double lambda;
        if (x < 1e-12 * L)
            lambda = 1e3;
        else if (x * x + z * z >= L * L)
            lambda = 0.2;
        else
            lambda = std::sqrt(3 * ((L * L - z * z) / (x * x) - 1));
        guess.H = std::max(std::abs(0.5 * w * x / lambda), 1e-6 * w * L);
        guess.V = 0.5 * w * (z / std::tanh(lambda) + L);
    }
    double H = guess.H, V = guess.V;
    const double scale = std::max(x + std::abs(z), 1e-12);
    for (int it = 0; it < 100; ++it) {
        double fx, fz;
        catenaryGeometry(H, V, L, w, EA, seabed, fx, fz);
        const double rx = fx - x, rz = fz - z;
        if (std::abs(rx) + std::abs(rz) < 1e-12 * scale) return {H, V};
        // Jacobian by central differences (the closed forms switch branch at V = wL).
        const double dH = 1e-7 * std::max(H, 1e-9 * w * L), dV = 1e-7 * std::max(std::abs(V), w * L);
        double xp, zp, xm, zm, xq, zq, xn, zn;
        catenaryGeometry(H + dH, V, L, w, EA, seabed, xp, zp);
        catenaryGeometry(H - dH, V, L, w, EA, seabed, xm, zm);
        catenaryGeometry(H, V + dV, L, w, EA, seabed, xq, zq);
        catenaryGeometry(H, V - dV, L, w, EA, seabed, xn, zn);
        const double a = (xp - xm) / (2 * dH), b = (xq - xn) / (2 * dV);
        const double c = (zp - zm) / (2 * dH), d = (zq - zn) / (2 * dV);
        const double det = a * d - b * c;
        if (det == 0 || !std::isfinite(det)) break;
        double stepH = (d * rx - b * rz) / det, stepV = (-c * rx + a * rz) / det;
        // Keep H positive: halve a step that would cross zero.
        while (H - stepH <= 0) stepH *= 0.5, stepV *= 0.5;
        H -= stepH, V -= stepV;
    }
    throw FatalError("catenary mooring line: no equilibrium found for span (" + std::to_string(x) + ", " +
                     std::to_string(z) + ") m with length " + std::to_string(L) +
                     " m (is the line longer than the span allows, or too short to reach it?)");
}

template <int Dim>
struct CatenaryLine {
    Vec<Dim> anchor = Vec<Dim>::Zero();    // world frame
    Vec<Dim> fairlead = Vec<Dim>::Zero();  // on a rigid body: offset from its centre, body frame
    double length = 0;                     // unstretched L [m]
    double weight = 0;                     // submerged weight per metre w [N/m] (2D: per metre of span too)
    double EA = 0;                         // axial stiffness [N] (2D: per metre of span)
    bool seabed = true;                    // the anchor lies on a seabed the line can rest on
    Vec<Dim> up = Vec<Dim>::UnitY();       // against gravity
    mutable CatenaryTension last;          // Newton's start for the next solve

    // The force on whatever holds the fairlead at x, and the tension there.
    Vec<Dim> forceAt(const Vec<Dim>& x, double* tension = nullptr) const {
        const Vec<Dim> d = x - anchor;
        const double z = d.dot(up);
        const Vec<Dim> horizontal = d - z * up;
        const double span = horizontal.norm();
        last = solveCatenary(span, z, length, weight, EA, seabed, last);
        if (tension) *tension = std::hypot(last.H, last.V);
        const Vec<Dim> towardsAnchor = span > 0 ? Vec<Dim>(-horizontal / span) : Vec<Dim>::Zero();
        return last.H * towardsAnchor - last.V * up;
    }
    // The same with the fairlead on a rigid body (fairlead: body frame).
    Vec<Dim> force(const RigidBody<Dim>& body, double* tension = nullptr) const {
        return forceAt(body.pointPosition(fairlead), tension);
    }
    Vec<Dim> fairleadPosition(const RigidBody<Dim>& body) const { return body.pointPosition(fairlead); }
};

}  // namespace op
