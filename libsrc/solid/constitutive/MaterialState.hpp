#pragma once
// What a constitutive model integrates at one material point (one particle).
#include <Eigen/Dense>

namespace op {

struct MaterialState {
    Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();  // Cauchy stress, tension positive (plane strain keeps zz)
    double plasticStrain = 0;                          // equivalent plastic strain epsbar_p
    double plasticFraction = 0;  // Marcal's m of the last increment: 0 elastic, 1 fully plastic, between in transition
};

// von Mises equivalent stress sqrt(3/2 s:s).
inline double vonMisesStress(const Eigen::Matrix3d& stress) {
    const Eigen::Matrix3d s = stress - stress.trace() / 3.0 * Eigen::Matrix3d::Identity();
    return std::sqrt(1.5 * s.cwiseProduct(s).sum());
}

inline Eigen::Matrix3d deviator(const Eigen::Matrix3d& t) {
    return t - t.trace() / 3.0 * Eigen::Matrix3d::Identity();
}

}  // namespace op
