#pragma once
// Isotropic linear elasticity from Young's modulus and either the shear modulus (as Table 1 of the seed gives
// them) or Poisson's ratio. Every derived constant is computed once here, so the models never mix conventions.
#include <Eigen/Dense>

#include "core/dictionary/Dictionary.hpp"

namespace op {

struct ElasticConstants {
    double E = 0;   // Young's modulus [Pa]
    double G = 0;   // shear modulus [Pa]
    double nu = 0;  // Poisson's ratio
    double K = 0;   // bulk modulus [Pa]
    double lambda = 0;

    static ElasticConstants fromYoungAndShear(double E, double G);
    // Reads youngsModulus and one of shearModulus or poissonsRatio from a material dictionary.
    static ElasticConstants read(const Dictionary& material);

    // P-wave (constrained) modulus K + 4G/3: sets the fastest wave speed, hence the stable time step.
    double pWaveModulus() const { return K + 4.0 * G / 3.0; }

    // Stress increment of a strain increment: lambda tr(de) I + 2 G de.
    Eigen::Matrix3d stressIncrement(const Eigen::Matrix3d& strainIncrement) const {
        return lambda * strainIncrement.trace() * Eigen::Matrix3d::Identity() + 2.0 * G * strainIncrement;
    }
};

}  // namespace op
