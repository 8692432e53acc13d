#include "solid/SolidScene.hpp"

#include <algorithm>

namespace op {

template <int Dim>
Vec<Dim> PrescribedVelocity<Dim>::at(double t) const {
    if (times.empty()) return Vec<Dim>::Zero();
    if (t <= times.front()) return values.front();
    if (t >= times.back()) return values.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
    return (1.0 - w) * values[k - 1] + w * values[k];
}

template <int Dim>
void initialiseSolidFields(SolidScene<Dim>& scene) {
    auto& p = scene.particles;
    p.addField("velocity", FieldType::vector);
    p.addField("displacement", FieldType::vector);
    p.addField("acceleration", FieldType::vector);
    p.addField("constraintForce", FieldType::vector);
    p.addField("stress", FieldType::symmTensor);
    if constexpr (Dim == 2) p.addField("stressZZ", FieldType::scalar);
    if (scene.anyPlastic()) {
        p.addField("plasticStrain", FieldType::scalar);
        p.addField("plasticFraction", FieldType::scalar);
        p.addField("vonMises", FieldType::scalar);
    }
    const bool fresh = p.findField("density") == nullptr;
    p.addField("density", FieldType::scalar);
    p.addField("mass", FieldType::scalar);
    p.addIntField("constraint", -1);
    // With symmetry planes, the share of each particle in the model's totals (energy): 1/2 on one plane, 1/4 on
    // two, so the sums are the full model's divided by the number of images.
    if (!scene.symmetryPlanes.empty()) p.addField("symmetryWeight", FieldType::scalar, 1.0);
    p.addIntField("body");  // one body unless the case divides it
    if (scene.bodyNames.empty()) scene.bodyNames = {"solid"};
    const auto& material = p.intField("material").values;
    const Field& volume = p.field("volume");
    Field& density = p.field("density");
    Field& mass = p.field("mass");
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double rho0 = scene.materials.at(static_cast<std::size_t>(material[i])).density;
        if (fresh) density(i) = rho0;
        mass(i) = rho0 * volume(i);
    }
}

template struct PrescribedVelocity<2>;
template struct PrescribedVelocity<3>;
template void initialiseSolidFields(SolidScene<2>&);
template void initialiseSolidFields(SolidScene<3>&);

}  // namespace op
