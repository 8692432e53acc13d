#pragma once
// A linear mooring line between a fixed anchor and a fairlead point on a rigid body (numerics.md 3.2):
//   d = x_fairlead - x_anchor,  T = k (|d| - L0) + c (u_fairlead . e),  e = d / |d|,  F_body = -T e
// Tension-only lines go slack (T = 0) when shorter than their rest length, and never push (T >= 0).
#include <algorithm>
#include <cmath>

#include "fluid/rigid/RigidBody.hpp"

namespace op {

template <int Dim>
struct MooringSpring {
    Vec<Dim> anchor = Vec<Dim>::Zero();    // world frame
    Vec<Dim> fairlead = Vec<Dim>::Zero();  // offset from the body's centre, body frame
    double stiffness = 0;                  // k [N/m] (2D: per unit span)
    double restLength = 0;                 // L0 [m]
    double damping = 0;                    // c [N s/m]
    bool tensionOnly = true;

    // Line tension (positive when pulling the body towards the anchor).
    double tension(const RigidBody<Dim>& body) const {
        const Vec<Dim> d = body.pointPosition(fairlead) - anchor;
        const double length = d.norm();
        if (length == 0) return 0;
        const double rate = body.pointVelocity(fairlead).dot(d) / length;
        const double T = stiffness * (length - restLength) + damping * rate;
        return tensionOnly ? std::max(T, 0.0) : T;
    }
    // The force on the body, applied at the fairlead.
    Vec<Dim> force(const RigidBody<Dim>& body) const {
        const Vec<Dim> d = body.pointPosition(fairlead) - anchor;
        const double length = d.norm();
        return length > 0 ? Vec<Dim>(-tension(body) / length * d) : Vec<Dim>::Zero();
    }
    Vec<Dim> fairleadPosition(const RigidBody<Dim>& body) const { return body.pointPosition(fairlead); }
};

}  // namespace op
