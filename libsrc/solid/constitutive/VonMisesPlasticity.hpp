#pragma once
// von Mises (J2) plasticity with multi-linear isotropic hardening; the two integrators of the flow rule share it.
#include "solid/constitutive/ConstitutiveModel.hpp"
#include "solid/constitutive/HardeningCurve.hpp"

namespace op {

class VonMisesPlasticity : public ConstitutiveModel {
public:
    VonMisesPlasticity(const ElasticConstants& elastic, HardeningCurve hardening)
        : ConstitutiveModel(elastic), hardening_(std::move(hardening)) {}

    bool plastic() const override { return true; }
    double yieldStress(double plasticStrain) const override { return hardening_.yieldStress(plasticStrain); }
    const HardeningCurve& hardening() const { return hardening_; }

private:
    HardeningCurve hardening_;
};

// Radial return (Wilkins 1964; Simo & Hughes 1998): elastic predictor, then the trial deviator is scaled back onto
// the yield surface, solving q* - 3 G dgamma = sigma_y(epsbar_p + dgamma) in closed form segment by segment.
// Unconditionally stable and exactly on the yield surface after every increment.
class VonMisesRadialReturn : public VonMisesPlasticity {
public:
    using VonMisesPlasticity::VonMisesPlasticity;
    std::string name() const override { return "vonMises (radialReturn)"; }
    void update(const Eigen::Matrix3d& strainIncrement, MaterialState& state) const override;
};

// The seed's tangent method: sigma += (De - m Dp) de, Dp = De a a^T De / (H' + a^T De a), a = d q / d sigma,
// with Marcal's m = (q_trial - sigma_y) / (q_trial - q_n) the part of the increment beyond yield. The same split is
// applied where H' changes (a breakpoint of the table falls inside the increment). Forward Euler in the flow rule:
// the stress drifts off the yield surface under non-proportional loading (kept to reproduce the seed).
class VonMisesMarcalDp : public VonMisesPlasticity {
public:
    using VonMisesPlasticity::VonMisesPlasticity;
    std::string name() const override { return "vonMises (marcalDp)"; }
    void update(const Eigen::Matrix3d& strainIncrement, MaterialState& state) const override;
};

}  // namespace op
