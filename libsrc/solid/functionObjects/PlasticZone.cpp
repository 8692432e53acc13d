#include "solid/functionObjects/PlasticZone.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"
#include "solid/MaterialPoint.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& plasticZoneKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "plasticZone", "The yielded particles: their count and volume, the largest plastic strain and where",
        {"sphSolidFoam", "fsiCoupled"},
        {{.name = "<name>/threshold",
          .type = "scalar",
          .fallback = "0",
          .range = atLeast(0),
          .units = "-",
          .meaning = "a particle has yielded once its equivalent plastic strain exceeds this"}},
        constructs<PlasticZone<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
PlasticZone<Dim>::PlasticZone(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<SolidScene<Dim>>(name, dict, time),
      fileName_(dict.fileName()),
      threshold_(plasticZoneKeys().get<double>(dict, "<name>/threshold")) {}

template <int Dim>
void PlasticZone<Dim>::start(const Time& time, const SolidScene<Dim>& scene) {
    if (!scene.particles.findField("plasticStrain"))
        throw InputError(fileName_ + ": function object '" + this->name() +
                         "' (type plasticZone): no material of this case is plastic (constitutiveModel vonMises), "
                         "so nothing can yield");
    execute(time, scene);
}

template <int Dim>
PlasticZoneSample<Dim> PlasticZone<Dim>::sample(const SolidScene<Dim>& scene) const {
    const auto& p = scene.particles;
    const Field& strain = p.field("plasticStrain");
    const Field& disp = p.field("displacement");
    const Field& m = p.field("mass");
    const Field& rho = p.field("density");
    const Field* w = p.findField("symmetryWeight");  // the shares of particles on symmetry planes
    PlasticZoneSample<Dim> s;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!(strain(i) > threshold_)) continue;
        const Vec<Dim> x0 = materialPoint(p, disp, i);
        if (s.particles == 0) s.min = s.max = x0;
        s.min = s.min.cwiseMin(x0);
        s.max = s.max.cwiseMax(x0);
        s.volume += (w ? (*w)(i) : 1.0) * m(i) / rho(i);
        if (strain(i) > s.largest) s.largest = strain(i), s.largestAt = x0;
        ++s.particles;
    }
    return s;
}

template <int Dim>
void PlasticZone<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    const PlasticZoneSample<Dim> s = sample(scene);
    if (!file_) {
        std::string header = std::string("Time[s]\tparticles\tvolume[") + (Dim == 2 ? "m^2" : "m^3") +
                             "]\tmaxPlasticStrain[-]";
        for (int d = 0; d < Dim; ++d) header += std::string("\t") + "XYZ"[d] + "[m]";
        for (int d = 0; d < Dim; ++d)
            header += std::string("\tmin_") + "XYZ"[d] + "[m]\tmax_" + "XYZ"[d] + "[m]";
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "plasticZone.dat", header);
    }
    auto& out = file_->stream();
    out << time.value() << '\t' << s.particles << '\t' << s.volume << '\t' << s.largest;
    for (int d = 0; d < Dim; ++d) out << '\t' << s.largestAt[d];
    for (int d = 0; d < Dim; ++d) out << '\t' << s.min[d] << '\t' << s.max[d];
    out << '\n';
    out.flush();
}

template class PlasticZone<2>;
template class PlasticZone<3>;

namespace {
const bool registered = FunctionObjectRegistry<SolidScene<2>>::add<PlasticZone<2>>("plasticZone") &&
                        FunctionObjectRegistry<SolidScene<3>>::add<PlasticZone<3>>("plasticZone");
const bool described = (plasticZoneKeys(), true);
}

}  // namespace op
