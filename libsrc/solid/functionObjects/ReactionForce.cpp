#include "solid/functionObjects/ReactionForce.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& reactionForceKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "reactionForce", "The force the constraints of a region exert on the solid (a support's reaction)",
        {"sphSolidFoam", "fsiCoupled"},
        {{.name = "<name>/region",
          .type = "word",
          .example = "clamp",
          .meaning = "the constrained region (genParticlesDict's regions) whose reaction is summed"}},
        constructs<ReactionForce<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
ReactionForce<Dim>::ReactionForce(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<SolidScene<Dim>>(name, dict, time),
      fileName_(dict.fileName()),
      region_(reactionForceKeys().get<std::string>(dict, "<name>/region")) {}

template <int Dim>
Vec<Dim> ReactionForce<Dim>::force(const SolidScene<Dim>& scene) const {
    const auto& p = scene.particles;
    const auto it = std::find(scene.regionNames.begin(), scene.regionNames.end(), region_);
    if (it == scene.regionNames.end()) {
        std::string names;
        for (const auto& n : scene.regionNames) names += (names.empty() ? "" : " ") + n;
        throw InputError(fileName_ + ": function object '" + this->name() + "': no region '" + region_ +
                         "'; regions: " + names);
    }
    const auto index = static_cast<std::int64_t>(it - scene.regionNames.begin());
    const auto& region = p.intField("region").values;
    const Field& f = p.field("constraintForce");
    Vec<Dim> F = Vec<Dim>::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (region[i] == index)
            for (int d = 0; d < Dim; ++d) F[d] += f(i, d);
    return F;
}

template <int Dim>
void ReactionForce<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    const Vec<Dim> F = force(scene);
    if (!file_)
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "force.dat",
                      Dim == 2 ? "Time\tFx\tFy" : "Time\tFx\tFy\tFz");
    if constexpr (Dim == 2)
        file_->row(time.value(), F[0], F[1]);
    else
        file_->row(time.value(), F[0], F[1], F[2]);
}

template class ReactionForce<2>;
template class ReactionForce<3>;

namespace {
const bool registered = FunctionObjectRegistry<SolidScene<2>>::add<ReactionForce<2>>("reactionForce") &&
                        FunctionObjectRegistry<SolidScene<3>>::add<ReactionForce<3>>("reactionForce");
const bool described = (reactionForceKeys(), true);
}

}  // namespace op
