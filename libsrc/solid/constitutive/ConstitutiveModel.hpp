#pragma once
// A material's stress update, chosen by name per material in constant/solidProperties:
//   linearElastic                         Hooke's law in rate form
//   vonMises { integration radialReturn; }  J2 plasticity, multi-linear isotropic hardening, radial return (default)
//   vonMises { integration marcalDp; }      the same, by the seed's Dp-matrix method with Marcal's factor m
//   vonMises { ... rateDependence { type cowperSymonds; D 6500; q 4; } }
//                                           either integration with a strain-rate dependent (Cowper-Symonds) yield
//                                           stress sigma_y,static(epsbar_p) (1 + (rate/D)^(1/q)); absent: rate
//                                           independent (VonMisesPlasticity.hpp)
// The solver applies the Jaumann rotation to the stress first; update() then adds the response to the strain
// increment, so the models are plain functions of (state, increment, dt) and are tested on strain paths alone.
#include <limits>
#include <memory>
#include <string>

#include "core/dictionary/Dictionary.hpp"
#include "core/selection/Registry.hpp"
#include "solid/constitutive/ElasticConstants.hpp"
#include "solid/constitutive/MaterialState.hpp"

namespace op {

class ConstitutiveModel {
public:
    explicit ConstitutiveModel(const ElasticConstants& elastic) : elastic_(elastic) {}
    virtual ~ConstitutiveModel() = default;

    virtual std::string name() const = 0;
    // False for an elastic-only model: the solver then neither runs a plasticity update nor stores plastic fields.
    virtual bool plastic() const = 0;
    virtual double yieldStress(double /*plasticStrain*/) const { return std::numeric_limits<double>::infinity(); }
    // Adds the response to the symmetric strain increment de = D dt to the state. dt gives the strain rate de / dt to
    // rate-dependent models; the others ignore it.
    virtual void update(const Eigen::Matrix3d& strainIncrement, double dt, MaterialState& state) const = 0;

    const ElasticConstants& elastic() const { return elastic_; }

private:
    ElasticConstants elastic_;
};

// Factories take the material's sub-dictionary (which also holds the elastic constants).
using ConstitutiveModelRegistry = Registry<ConstitutiveModel, const Dictionary&>;

// Reads `constitutiveModel { type ...; }` of a material dictionary and builds that model.
std::unique_ptr<ConstitutiveModel> selectConstitutiveModel(const Dictionary& material);

}  // namespace op
