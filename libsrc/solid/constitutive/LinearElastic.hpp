#pragma once
// Hooke's law in rate form: d sigma = lambda tr(de) I + 2 G de.
#include "solid/constitutive/ConstitutiveModel.hpp"

namespace op {

class LinearElastic : public ConstitutiveModel {
public:
    explicit LinearElastic(const ElasticConstants& elastic) : ConstitutiveModel(elastic) {}
    explicit LinearElastic(const Dictionary& material) : ConstitutiveModel(ElasticConstants::read(material)) {}

    std::string name() const override { return "linearElastic"; }
    bool plastic() const override { return false; }
    void update(const Eigen::Matrix3d& strainIncrement, double /*dt*/, MaterialState& state) const override {
        state.stress += elastic().stressIncrement(strainIncrement);
        state.plasticFraction = 0;
    }
};

}  // namespace op
