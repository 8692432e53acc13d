#include "solid/functionObjects/PeakStress.hpp"

#include "functionObjects/FunctionObjectKeys.hpp"
#include "solid/MaterialPoint.hpp"
#include "solid/StressField.hpp"
#include "solid/constitutive/MaterialState.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& peakStressKeys() {
    static const KeyReference& reference =
        addFunctionObjectKeys("peakStress", "The largest von Mises stress and the material point that carries it",
                              {"sphSolidFoam", "fsiCoupled"}, {}, constructs<PeakStress<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
void PeakStress<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    auto& p = const_cast<ParticleSet<Dim>&>(scene.particles);  // StressField binds mutable fields; read only here
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    const Field& disp = p.field("displacement");
    double most = -1;
    std::size_t at = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double s = vonMisesStress(stress.get(i));
        if (s > most) most = s, at = i;
    }
    if (!file_) {
        std::string header = "Time[s]\tvonMises[Pa]";
        for (int d = 0; d < Dim; ++d) header += std::string("\t") + "XYZ"[d] + "[m]";
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "peakStress.dat", header);
    }
    auto& out = file_->stream();
    out << time.value() << '\t' << most;
    const Vec<Dim> x0 = p.size() ? materialPoint<Dim>(p, disp, at) : Vec<Dim>::Zero();
    for (int d = 0; d < Dim; ++d) out << '\t' << x0[d];
    out << '\n';
    out.flush();
}

template class PeakStress<2>;
template class PeakStress<3>;

namespace {
const bool registered = FunctionObjectRegistry<SolidScene<2>>::add<PeakStress<2>>("peakStress") &&
                        FunctionObjectRegistry<SolidScene<3>>::add<PeakStress<3>>("peakStress");
const bool described = (peakStressKeys(), true);
}

}  // namespace op
