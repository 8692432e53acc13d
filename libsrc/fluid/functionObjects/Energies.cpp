#include "fluid/functionObjects/Energies.hpp"

#include <cmath>

#include "fluid/functionObjects/SceneAccess.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& energiesKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "energies", "The fluid particles' kinetic, potential and compressible energy, their total and the mass",
        {"deltaSphFluid", "fsiCoupled"},
        {{.name = "<name>/reference",
          .type = "vector",
          .example = "(0 0)",
          .units = "m",
          .meaning = "the potential energy is -m g . (x - reference); default: relative to its "
                     "value at the first execution",
          .optional = true}},
        constructs<Energies<2>>());
    return reference;
}

}  // namespace

double compressibleEnergyPerMass(const EquationOfState& eos, double rho) {
    const double rho0 = eos.rho0, p0 = eos.backgroundPressure;
    // eps = rho/rho0 - 1 is small; log1p and the combined fraction avoid cancelling the leading terms.
    const double eps = rho / rho0 - 1;
    const double backgroundTerm = p0 * eps / rho;  // p0 (1/rho0 - 1/rho)
    if (eos.type == EquationOfState::Type::linear)
        return eos.c0 * eos.c0 * (std::log1p(eps) - eps / (1 + eps)) + backgroundTerm;
    const double B = eos.B(), g = eos.gamma;
    const double stiff = std::abs(g - 1) < 1e-12 ? B / rho0 * std::log1p(eps)
                                                 : B / ((g - 1) * rho0) * std::expm1((g - 1) * std::log1p(eps));
    return stiff - B * eps / rho + backgroundTerm;
}

template <int Dim>
Energies<Dim>::Energies(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time),
      reference_(energiesKeys().getOr<Vec<Dim>>(dict, "<name>/reference", Vec<Dim>::Zero(), {})),
      relative_(!dict.found("reference")) {}

template <int Dim>
FluidEnergies Energies<Dim>::compute(const FluidScene<Dim>& scene) const {
    return fluidEnergies(scene, reference_, this->name());
}

template <int Dim>
FluidEnergies fluidEnergies(const FluidScene<Dim>& scene, const Vec<Dim>& reference_, const std::string& who) {
    const auto& ps = scene.particles;
    const Field& u = requireField(ps, "velocity", who);
    const Field& m = requireField(ps, "mass", who);
    const Field& rho = requireField(ps, "density", who);
    const EquationOfState& eos = scene.parameters.eos;
    FluidEnergies e;
    for (std::size_t i = scene.fluidBegin(); i < scene.fluidEnd(); ++i) {
        double u2 = 0, gx = 0;
        for (int d = 0; d < Dim; ++d) u2 += u(i, d) * u(i, d), gx += scene.gravity[d] * (ps.x(d)[i] - reference_[d]);
        e.kinetic += 0.5 * m(i) * u2;
        e.potential -= m(i) * gx;
        e.compressible += m(i) * compressibleEnergyPerMass(eos, rho(i));
        e.mass += m(i);
    }
    return e;
}

template <int Dim>
void Energies<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    FluidEnergies e = compute(scene);
    if (!file_) {
        initialPotential_ = e.potential;
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "energies.dat",
                      "Time\tkinetic\tpotential\tcompressible\ttotal\tmass");
    }
    if (relative_) e.potential -= initialPotential_;
    file_->row(time.value(), e.kinetic, e.potential, e.compressible, e.total(), e.mass);
}

template class Energies<2>;
template class Energies<3>;
template FluidEnergies fluidEnergies<2>(const FluidScene<2>&, const Vec<2>&, const std::string&);
template FluidEnergies fluidEnergies<3>(const FluidScene<3>&, const Vec<3>&, const std::string&);

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<Energies<2>>("energies") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<Energies<3>>("energies");
const bool described = (energiesKeys(), true);
}

}  // namespace op
