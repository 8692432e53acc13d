#include "solid/functionObjects/DisplacementProbes.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"
#include "solid/MaterialPoint.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& displacementProbesKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "displacementProbes",
        "The displacement of the material points nearest given points (or the mean within a radius)",
        {"sphSolidFoam", "fsiCoupled"},
        {{.name = "<name>/points",
          .type = "list",
          .example = "((0.5 0.465))",
          .units = "m",
          .meaning = "initial positions: each probe follows the solid particle nearest it"},
         {.name = "<name>/radius",
          .type = "scalar",
          .fallback = "0",
          .range = atLeast(0),
          .units = "m",
          .meaning = "> 0: the mean over the particles within this distance of the point at "
                     "the start"}},
        constructs<DisplacementProbes<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
DisplacementProbes<Dim>::DisplacementProbes(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<SolidScene<Dim>>(name, dict, time),
      fileName_(dict.fileName()),
      points_(displacementProbesKeys().get<std::vector<Vec<Dim>>>(dict, "<name>/points")),
      radius_(displacementProbesKeys().get<double>(dict, "<name>/radius")) {
    if (points_.empty()) dict.failAt("points", "give at least one point");
}

template <int Dim>
void DisplacementProbes<Dim>::start(const Time& time, const SolidScene<Dim>& scene) {
    const auto& p = scene.particles;
    const Field& u = p.field("displacement");
    const double r = radius_ > 0 ? radius_ : 0.5 * scene.numerics.dx * (1 + 1e-9);
    std::vector<std::pair<std::int64_t, int>> members;
    std::vector<int> count(points_.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec<Dim> x0 = materialPoint(p, u, i);
        for (std::size_t k = 0; k < points_.size(); ++k)
            if ((x0 - points_[k]).norm() <= r) members.emplace_back(p.ids()[i], static_cast<int>(k)), ++count[k];
    }
    for (std::size_t k = 0; k < points_.size(); ++k)
        if (count[k] == 0) {
            std::ostringstream os;
            os << fileName_ << ": function object '" << this->name() << "': no solid particle starts within " << r
               << " m of point " << k << " (" << points_[k].transpose() << ")";
            throw InputError(os.str());
        }
    std::sort(members.begin(), members.end());
    ids_.clear(), pointOf_.clear();
    for (const auto& [id, k] : members) ids_.push_back(id), pointOf_.push_back(k);
    FunctionObject<SolidScene<Dim>>::start(time, scene);
}

template <int Dim>
std::vector<Vec<Dim>> DisplacementProbes<Dim>::sample(const SolidScene<Dim>& scene) const {
    const auto& p = scene.particles;
    const Field& u = p.field("displacement");
    std::vector<Vec<Dim>> sum(points_.size(), Vec<Dim>::Zero());
    std::vector<int> n(points_.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        auto [lo, hi] = std::equal_range(ids_.begin(), ids_.end(), p.ids()[i]);
        for (auto it = lo; it != hi; ++it) {
            const auto k = static_cast<std::size_t>(pointOf_[static_cast<std::size_t>(it - ids_.begin())]);
            for (int d = 0; d < Dim; ++d) sum[k][d] += u(i, d);
            ++n[k];
        }
    }
    for (std::size_t k = 0; k < sum.size(); ++k) sum[k] /= std::max(1, n[k]);
    return sum;
}

template <int Dim>
void DisplacementProbes<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    const auto values = sample(scene);
    if (!file_) {
        std::string header = "Time[s]";
        for (std::size_t k = 0; k < points_.size(); ++k)
            for (int d = 0; d < Dim; ++d) header += "\tp" + std::to_string(k) + "_u" + "xyz"[d] + "[m]";
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "displacement.dat", header);
    }
    auto& out = file_->stream();
    out << time.value();
    for (const auto& v : values)
        for (int d = 0; d < Dim; ++d) out << '\t' << v[d];
    out << '\n';
    out.flush();
}

template class DisplacementProbes<2>;
template class DisplacementProbes<3>;

namespace {
const bool registered =
    FunctionObjectRegistry<SolidScene<2>>::add<DisplacementProbes<2>>("displacementProbes") &&
    FunctionObjectRegistry<SolidScene<3>>::add<DisplacementProbes<3>>("displacementProbes");
const bool described = (displacementProbesKeys(), true);
}

}  // namespace op
