#include "solid/functionObjects/MooringTensions.hpp"

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& mooringTensionsKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "mooringTensions", "Each mooring line's tension at its fairlead and the fairlead's position",
        {"sphSolidFoam", "fsiCoupled"}, {}, constructs<MooringTensions<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
MooringTensions<Dim>::MooringTensions(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<SolidScene<Dim>>(name, dict, time), fileName_(dict.fileName()) {}

template <int Dim>
void MooringTensions<Dim>::start(const Time& time, const SolidScene<Dim>& scene) {
    if (scene.moorings.empty())
        throw InputError(fileName_ + ": function object '" + this->name() +
                         "': the solid has no mooring lines (constant/solidProperties moorings { })");
    FunctionObject<SolidScene<Dim>>::start(time, scene);
}

template <int Dim>
void MooringTensions<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    if (!file_) {
        std::string header = "Time[s]";
        for (const auto& m : scene.moorings) {
            header += "\t" + m.name + "_T[N]";
            for (int d = 0; d < Dim; ++d) header += "\t" + m.name + "_F" + "xyz"[d] + "[N]";
            for (int d = 0; d < Dim; ++d) header += "\t" + m.name + "_" + "xyz"[d] + "[m]";
        }
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "tensions.dat", header);
    }
    auto& out = file_->stream();
    out << time.value();
    for (const auto& m : scene.moorings) {
        out << '\t' << m.tension;
        for (int d = 0; d < Dim; ++d) out << '\t' << m.force[d];
        for (int d = 0; d < Dim; ++d) out << '\t' << m.fairlead[d];
    }
    out << '\n';
    out.flush();
}

template class MooringTensions<2>;
template class MooringTensions<3>;

namespace {
const bool registered = FunctionObjectRegistry<SolidScene<2>>::add<MooringTensions<2>>("mooringTensions") &&
                        FunctionObjectRegistry<SolidScene<3>>::add<MooringTensions<3>>("mooringTensions");
const bool described = (mooringTensionsKeys(), true);
}

}  // namespace op
