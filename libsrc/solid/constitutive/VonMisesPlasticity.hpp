#pragma once
// von Mises (J2) plasticity with multi-linear isotropic hardening; the two integrators of the flow rule share it.
// Optional strain-rate dependence of the yield stress (the seed's research plan), in constitutiveModel:
//   rateDependence { type cowperSymonds; D 6500; q 4; }   // D [1/s], q [-]; absent: rate independent
// sigma_y(epsbar_p, rate) = sigma_y,static(epsbar_p) (1 + (rate/D)^(1/q)), rate the equivalent strain rate
// sqrt(2/3 e':e') of the total deviatoric strain increment e' over dt. Taken from the increment (not the unknown
// plastic rate), the factor is fixed within an increment, so the radial return stays closed form and the Dp method's
// hardening rate is simply scaled by it.
#include <cmath>
#include <optional>

#include "solid/constitutive/ConstitutiveModel.hpp"
#include "solid/constitutive/HardeningCurve.hpp"

namespace op {

struct CowperSymonds {
    double D = 0;  // [1/s]
    double q = 0;
    // 1 + (rate/D)^(1/q), the factor on the static yield stress.
    double factor(double rate) const { return 1.0 + std::pow(rate / D, 1.0 / q); }
    // Reads the optional `rateDependence` sub-dictionary of a constitutiveModel dictionary.
    static std::optional<CowperSymonds> read(const Dictionary& model);
};

// Equivalent strain rate sqrt(2/3 e':e') / dt of a strain increment (0 for dt <= 0).
double equivalentStrainRate(const Eigen::Matrix3d& strainIncrement, double dt);

class VonMisesPlasticity : public ConstitutiveModel {
public:
    VonMisesPlasticity(const ElasticConstants& elastic, HardeningCurve hardening,
                       std::optional<CowperSymonds> rateDependence = std::nullopt)
        : ConstitutiveModel(elastic), hardening_(std::move(hardening)), rateDependence_(rateDependence) {}

    bool plastic() const override { return true; }
    // The static (zero-rate) yield stress.
    double yieldStress(double plasticStrain) const override { return hardening_.yieldStress(plasticStrain); }
    const HardeningCurve& hardening() const { return hardening_; }
    // The factor on the static yield stress for this increment: 1 without rate dependence.
    double rateFactor(const Eigen::Matrix3d& strainIncrement, double dt) const {
        return rateDependence_ ? rateDependence_->factor(equivalentStrainRate(strainIncrement, dt)) : 1.0;
    }

protected:
    std::string rateName() const;  // "" or " + Cowper-Symonds (D .. /s, q ..)"

private:
    HardeningCurve hardening_;
    std::optional<CowperSymonds> rateDependence_;
};

// Radial return (Wilkins 1964; Simo & Hughes 1998): elastic predictor, then the trial deviator is scaled back onto
// the yield surface, solving q* - 3 G dgamma = sigma_y(epsbar_p + dgamma) in closed form segment by segment.
// Unconditionally stable and exactly on the yield surface after every increment. With rate dependence the
// surface is the rate-scaled one: q* - 3 G dgamma = f sigma_y(epsbar_p + dgamma), f = rateFactor.
class VonMisesRadialReturn : public VonMisesPlasticity {
public:
    using VonMisesPlasticity::VonMisesPlasticity;
    std::string name() const override { return "vonMises (radialReturn)" + rateName(); }
    void update(const Eigen::Matrix3d& strainIncrement, double dt, MaterialState& state) const override;
};

// The seed's tangent method: sigma += (De - m Dp) de, Dp = De a a^T De / (H' + a^T De a), a = d q / d sigma,
// with Marcal's m = (q_trial - sigma_y) / (q_trial - q_n) the part of the increment beyond yield. The same split is
// applied where H' changes (a breakpoint of the table falls inside the increment). Forward Euler in the flow rule:
// the stress drifts off the yield surface under non-proportional loading (kept to reproduce the seed). With rate
// dependence the yield check and m use f sigma_y and H' becomes f H' (f = rateFactor of the increment); a stress
// left above the surface by a falling rate is not returned to it (the same forward-Euler drift).
class VonMisesMarcalDp : public VonMisesPlasticity {
public:
    using VonMisesPlasticity::VonMisesPlasticity;
    std::string name() const override { return "vonMises (marcalDp)" + rateName(); }
    void update(const Eigen::Matrix3d& strainIncrement, double dt, MaterialState& state) const override;
};

}  // namespace op
