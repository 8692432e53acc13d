#include "solid/functionObjects/StressStrain.hpp"

#include <cmath>

#include "functionObjects/FunctionObjectKeys.hpp"
#include "solid/StressField.hpp"
#include "solid/constitutive/MaterialState.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& stressStrainKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "stressStrain", "The engineering stress-strain curve of a bar between two gauge cross-sections",
        {"sphSolidFoam", "fsiCoupled"},
        {{.name = "<name>/axis",
          .type = "word",
          .fallback = "x",
          .choices = {"x", "y", "z"},
          .meaning = "the bar's axis (z in 3D only)"},
         {.name = "<name>/gauges",
          .type = "list",
          .example = "(0.02 0.08)",
          .units = "m",
          .meaning = "two initial coordinates (x0 x1) along the axis, x0 < x1"}},
        constructs<StressStrain<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
StressStrain<Dim>::StressStrain(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<SolidScene<Dim>>(name, dict, time) {
    const std::vector<std::string> axes =
        Dim == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
    const std::string axis = stressStrainKeys().choice(dict, "<name>/axis");
    if (std::find(axes.begin(), axes.end(), axis) == axes.end()) dict.failAt("axis", "z is a 3D axis; in 2D: x or y");
    axis_ = static_cast<int>(std::find(axes.begin(), axes.end(), axis) - axes.begin());
    const auto g = stressStrainKeys().get<std::vector<double>>(dict, "<name>/gauges");
    if (g.size() != 2 || !(g[1] > g[0])) dict.failAt("gauges", "two coordinates (x0 x1) with x0 < x1");
    x0_ = g[0];
    x1_ = g[1];
}

template <int Dim>
typename StressStrain<Dim>::Sample StressStrain<Dim>::sample(const SolidScene<Dim>& scene) const {
    auto& p = const_cast<ParticleSet<Dim>&>(scene.particles);  // StressField binds mutable fields; read only here
    const Field& disp = p.field("displacement");
    const Field* ep = p.findField("plasticStrain");
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    const double half = 0.5 * scene.numerics.dx * (1 + 1e-6);  // a gauge midway between layers takes both
    double u0 = 0, u1 = 0;
    int n0 = 0, n1 = 0, n = 0;
    Sample s;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double X = p.x(axis_)[i] - disp(i, axis_);
        if (std::abs(X - x0_) <= half) u0 += disp(i, axis_), ++n0;
        if (std::abs(X - x1_) <= half) u1 += disp(i, axis_), ++n1;
        if (X >= x0_ && X <= x1_) {
            const Eigen::Matrix3d sigma = stress.get(i);
            s.stress += sigma(axis_, axis_);
            s.vonMises += vonMisesStress(sigma);
            if (ep) s.plasticStrain += (*ep)(i);
            ++n;
        }
    }
    if (n0 == 0 || n1 == 0 || n == 0)
        throw FatalError("function object '" + this->name() + "': no particles at the gauges (" + std::to_string(x0_) +
                         ", " + std::to_string(x1_) + ")");
    s.strain = (u1 / n1 - u0 / n0) / (x1_ - x0_);
    s.stress /= n;
    s.vonMises /= n;
    s.plasticStrain /= n;
    return s;
}

template <int Dim>
void StressStrain<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    const Sample s = sample(scene);
    if (!file_)
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "stressStrain.dat",
                      "Time\tstrain\tstress\tvonMises\tplasticStrain");
    file_->row(time.value(), s.strain, s.stress, s.vonMises, s.plasticStrain);
}

template class StressStrain<2>;
template class StressStrain<3>;

namespace {
const bool registered = FunctionObjectRegistry<SolidScene<2>>::add<StressStrain<2>>("stressStrain") &&
                        FunctionObjectRegistry<SolidScene<3>>::add<StressStrain<3>>("stressStrain");
const bool described = (stressStrainKeys(), true);
}

}  // namespace op
