#include "solid/functionObjects/EnergyBudget.hpp"

#include <algorithm>
#include <cmath>

#include "functionObjects/FunctionObjectKeys.hpp"
#include "solid/StressField.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& solidEnergyBudgetKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "energyBudget",
        "The solid's energy budget: kinetic, elastic, plastic, viscous, contact, external work and the residual",
        {"sphSolidFoam", "fsiCoupled"}, {}, constructs<EnergyBudget<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
EnergyBudget<Dim>::EnergyBudget(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<SolidScene<Dim>>(name, dict, time) {}

template <int Dim>
double EnergyBudget<Dim>::kineticEnergy(const SolidScene<Dim>& scene) {
    const auto& p = scene.particles;
    const Field& u = p.field("velocity");
    const Field& m = p.field("mass");
    const Field* w = p.findField("symmetryWeight");  // the shares of particles on symmetry planes
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        double u2 = 0;
        for (int d = 0; d < Dim; ++d) u2 += u(i, d) * u(i, d);
        e += 0.5 * m(i) * (w ? (*w)(i) : 1.0) * u2;
    }
    return e;
}

template <int Dim>
double EnergyBudget<Dim>::elasticEnergy(const SolidScene<Dim>& scene) {
    auto& p = const_cast<ParticleSet<Dim>&>(scene.particles);  // StressField binds mutable fields; read only here
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    const Field& m = p.field("mass");
    const Field& rho = p.field("density");
    const auto& material = p.intField("material").values;
    const Field* w = p.findField("symmetryWeight");
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& el = scene.materials[static_cast<std::size_t>(material[i])].model->elastic();
        const Eigen::Matrix3d s = stress.get(i);
        const double pressure = s.trace() / 3.0;
        const Eigen::Matrix3d dev = s - pressure * Eigen::Matrix3d::Identity();
        e += (w ? (*w)(i) : 1.0) * m(i) / rho(i) *
             (dev.cwiseProduct(dev).sum() / (4.0 * el.G) + pressure * pressure / (2.0 * el.K));
    }
    return e;
}

template <int Dim>
void EnergyBudget<Dim>::start(const Time& time, const SolidScene<Dim>& scene) {
    kinetic0_ = kineticEnergy(scene);
    elastic0_ = elasticEnergy(scene);
    totals0_ = scene.energy;
    execute(time, scene);
}

template <int Dim>
void EnergyBudget<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    const double kinetic = kineticEnergy(scene), elastic = elasticEnergy(scene);
    const SolidEnergyTotals& e = scene.energy;
    const double plastic = e.plastic - totals0_.plastic, viscous = e.viscous - totals0_.viscous;
    const double contact = e.contact - totals0_.contact, external = e.external - totals0_.external;
    const double stored = (kinetic - kinetic0_) + (elastic - elastic0_) + plastic + viscous + contact;
    const double scale = std::max({std::abs(external), std::abs(kinetic - kinetic0_), std::abs(elastic - elastic0_),
                                   std::abs(plastic), std::abs(viscous), std::abs(contact), 1e-300});
    if (!file_)
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "energy.dat",
                      "Time\tkinetic\telastic\tplastic\tviscous\tcontact\texternal\tresidual\tload");
    file_->row(time.value(), kinetic, elastic, plastic, viscous, contact, external, (external - stored) / scale,
               e.load - totals0_.load);
}

template class EnergyBudget<2>;
template class EnergyBudget<3>;

namespace {
const bool registered = FunctionObjectRegistry<SolidScene<2>>::add<EnergyBudget<2>>("energyBudget") &&
                        FunctionObjectRegistry<SolidScene<3>>::add<EnergyBudget<3>>("energyBudget");
const bool described = (solidEnergyBudgetKeys(), true);
}

}  // namespace op
