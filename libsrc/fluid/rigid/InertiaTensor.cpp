#include "fluid/rigid/InertiaTensor.hpp"

#include <sstream>

namespace op {

void requirePhysicalInertia(const Dictionary& d, const std::string& key, const Eigen::Matrix3d& I) {
    const double scale = I.cwiseAbs().maxCoeff();
    if (!I.allFinite() || !(scale > 0.0))
        d.failAt(key, "the inertia tensor must be finite and not zero (xx xy xz yx yy yz zx zy zz, kg m^2)");
    if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
        d.failAt(key, "the inertia tensor must be symmetric (xy = yx, xz = zx, yz = zy)");
    const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    std::ostringstream moments;
    moments << m[0] << ", " << m[1] << ", " << m[2];
    if (!(m[0] > 0.0))
        d.failAt(key, "the inertia tensor must be positive definite; its principal moments are " + moments.str());
    if (m[0] + m[1] < m[2] * (1.0 - 1e-12))
        d.failAt(key, "no rigid body has the principal moments " + moments.str() +
                          ": the two smaller must add up to at least the largest");
}

}  // namespace op
