#include "fluid/rigid/RigidBody.hpp"

#include <cmath>

namespace op {

template <int Dim>
Vec<Dim> RigidBody<Dim>::pointAcceleration(const Vec<Dim>& s, const Vec<Dim>& A, const AngularVector& alpha) const {
    const Vec<Dim> r = rotation() * s;
    return A + cross(alpha, r) + cross(omega, cross(omega, r));
}

template <int Dim>
void RigidBody<Dim>::accelerations(const Vec<Dim>& F, const AngularVector& T, Vec<Dim>& A, AngularVector& alpha) const {
    A = F / mass;
    for (int d = 0; d < Dim; ++d)
        if (translationFixed[d]) A[d] = 0;
    if (rotationFixed) {
        alpha = zeroAngular();
        return;
    }
    if constexpr (Dim == 2) {
        alpha = T / inertia;
    } else {
        const Eigen::Matrix3d R = rotation();
        const Eigen::Matrix3d Iw = R * inertia * R.transpose();
        alpha = Iw.ldlt().solve(T - omega.cross(Iw * omega));
    }
}

template <int Dim>
void RigidBody<Dim>::kick(double dt, const Vec<Dim>& A, const AngularVector& alpha) {
    velocity += dt * A;
    for (int d = 0; d < Dim; ++d)
        if (translationFixed[d]) velocity[d] = 0;
    if (rotationFixed)
        omega = zeroAngular();
    else
        omega += dt * alpha;
}

template <int Dim>
void RigidBody<Dim>::drift(double dt) {
    centre += dt * velocity;
    if (rotationFixed) return;
    if constexpr (Dim == 2) {
        orientation += dt * omega;
    } else {
        // Exact rotation by |omega| dt about omega (world frame), then renormalised against round-off drift.
        const double angle = omega.norm() * dt;
        if (angle > 0) orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized())) * orientation;
        orientation.normalize();
    }
}

template <int Dim>
double RigidBody<Dim>::kineticEnergy() const {
    double e = 0.5 * mass * velocity.squaredNorm();
    if constexpr (Dim == 2) {
        e += 0.5 * inertia * omega * omega;
    } else {
        const Eigen::Matrix3d R = rotation();
        e += 0.5 * omega.dot(R * inertia * R.transpose() * omega);
    }
    return e;
}

template class RigidBody<2>;
template class RigidBody<3>;

}  // namespace op
