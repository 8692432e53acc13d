#include "fsi/FsiSolver.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "core/Error.hpp"
#include "solid/functionObjects/EnergyBudget.hpp"

namespace op {

const KeyReference& couplingPropertiesKeys() {
    static const KeyReference& reference = KeyReference::add({
        .name = "couplingProperties",
        .file = "constant/couplingProperties",
        .summary = "How fsiCoupled's fluid and solid meet and are stepped",
        .usedBy = {"fsiCoupled"},
        .keys =
            {
                {.name = "wettedBodies",
                 .type = "list of words",
                 .example = "(solid)",
                 .meaning = "the solid bodies (constant/solidProperties bodies { }) the fluid sees as moving walls "
                            "(default: all)",
                 .optional = true},
                {.name = "subSteps",
                 .type = "integer or auto",
                 .fallback = "auto",
                 .range = between(1, 100000),
                 .meaning = "solid steps per fluid step; auto: from both stable steps and solidCourant"},
                {.name = "solidCourant",
                 .type = "scalar",
                 .fallback = "0.5",
                 .range = between(1e-3, 1),
                 .units = "-",
                 .meaning = "with subSteps auto: the solid step as this fraction of its stable one"},
                {.name = "maxSubSteps",
                 .type = "integer",
                 .fallback = "10000",
                 .range = between(1, 100000000),
                 .meaning = "a fluid step that needs more sub-steps stops the run with the likely cause"},
                {.name = "wallAcceleration",
                 .type = "word",
                 .fallback = "zero",
                 .choices = {"zero", "mean"},
                 .meaning = "the solid's acceleration in the fluid's wall pressure: zero (stable for light bodies) or "
                            "its mean over the last step (explicit added mass)"},
            },
        .reader = [](const Dictionary& d) { (void)readCouplingSettings(d, {"solid"}); },
    });
    return reference;
}

namespace {

const bool described = (couplingPropertiesKeys(), true);

}  // namespace

CouplingSettings readCouplingSettings(const Dictionary& dict, const std::vector<std::string>& bodyNames) {
    const KeyReference& keys = couplingPropertiesKeys();
    CouplingSettings s;
    s.wettedBodies = keys.getOr<std::vector<std::string>>(dict, "wettedBodies", bodyNames, Range{});
    for (const auto& b : s.wettedBodies)
        if (std::find(bodyNames.begin(), bodyNames.end(), b) == bodyNames.end()) {
            std::string valid;
            for (const auto& n : bodyNames) valid += (valid.empty() ? "" : " ") + n;
            dict.failAt("wettedBodies", "no solid body '" + b + "'; bodies: " + valid);
        }
    if (s.wettedBodies.empty()) dict.failAt("wettedBodies", "list at least one body: the fluid sees nothing else");
    keys.markUsed(dict, "subSteps");  // a key read here, given or not (for the nearest-key hint)
    const Entry* n = dict.findEntry("subSteps");
    if (n && !n->startsWithWord("auto")) s.subSteps = keys.require<int>(dict, "subSteps", between(1, 100000));
    s.solidCourant = keys.get<double>(dict, "solidCourant");
    s.maxSubSteps = keys.get<int>(dict, "maxSubSteps");
    s.wallAcceleration = keys.choice(dict, "wallAcceleration") == "mean";
    return s;
}

template <int Dim>
FsiSolver<Dim>::FsiSolver(std::unique_ptr<DeltaSphSolver<Dim>> fluid, std::unique_ptr<SolidSolver<Dim>> solid,
                          const CouplingSettings& settings)
    : fluid_(std::move(fluid)), solid_(std::move(solid)), settings_(settings) {
    fluid_->structure().useAcceleration(settings_.wallAcceleration);
    // the solid's side of the coupled energy budget, for the fluid's energyBudget function object
    fluid_->setStructureEnergy([solid = solid_.get()] {
        const SolidScene<Dim>& s = solid->scene();
        const SolidEnergyTotals& e = s.energy;
        return StructureEnergy{EnergyBudget<Dim>::kineticEnergy(s), EnergyBudget<Dim>::elasticEnergy(s), e.plastic,
                               e.viscous, e.contact, e.external, e.load};
    });
    if (fluid_->structure().empty())
        throw InputError(
            "constant/couplingProperties: the wetted bodies have no particles; the fluid would see no "
            "structure");
}

template <int Dim>
std::vector<std::size_t> FsiSolver<Dim>::wettedParticles(const SolidScene<Dim>& solid,
                                                         const CouplingSettings& settings) {
    const auto& body = solid.particles.intField("body").values;
    std::vector<std::size_t> wetted;
    for (std::size_t i = 0; i < solid.particles.size(); ++i) {
        const std::string& name = solid.bodyNames.at(static_cast<std::size_t>(body[i]));
        if (std::find(settings.wettedBodies.begin(), settings.wettedBodies.end(), name) != settings.wettedBodies.end())
            wetted.push_back(i);
    }
    return wetted;
}

template <int Dim>
int FsiSolver<Dim>::subStepsFor(double dt) const {
    const double solidStable = solid_->stableDeltaT(settings_.solidCourant);
    if (settings_.subSteps == 0) {
        const double n = std::ceil(dt / solidStable * (1 - 1e-12));
        if (!(n <= settings_.maxSubSteps)) {
            std::ostringstream os;
            os << "fsiCoupled: a fluid step of " << dt << " s needs " << n << " solid steps of at most " << solidStable
               << " s (the solid's stable step at solidCourant " << settings_.solidCourant
               << "), more than constant/couplingProperties' maxSubSteps " << settings_.maxSubSteps
               << ": the structure is much stiffer than the fluid's step allows (P-wave speed against c0), or a "
                  "solid particle moves fast (a diverging structure); raise maxSubSteps if this is meant";
            throw FatalError(os.str());
        }
        return std::max(1, static_cast<int>(n));
    }
    // A fixed count that makes the solid's step unstable would only diverge later, with a less clear message.
    if (dt / settings_.subSteps > solid_->stableDeltaT(1.0)) {
        std::ostringstream os;
        os << "constant/couplingProperties: subSteps " << settings_.subSteps << " gives solid steps of "
           << dt / settings_.subSteps << " s, above the solid's stable step " << solid_->stableDeltaT(1.0)
           << " s (Courant 1); use subSteps auto or at least " << std::ceil(dt / solid_->stableDeltaT(1.0));
        throw FatalError(os.str());
    }
    return settings_.subSteps;
}

template <int Dim>
void FsiSolver<Dim>::advance(double dt, double t0, double t1) {
    auto& solidParticles = solid_->scene().particles;
    fluid_->structure().start(solidParticles, t0);
    fluid_->advance(dt, t0, t1);
    const StructureWalls<Dim>& images = fluid_->structure();
    for (std::size_t i = 0; i < solidParticles.size(); ++i)
        solid_->setExternalForce(i, images.force(solidParticles.ids()[i]));
    const int n = subStepsFor(dt);
    const double h = dt / n;
    for (int k = 0; k < n; ++k) solid_->step(h, t0 + k * h);
    fluid_->structure().finish(solidParticles, t1);
    fluid_->placeStructure(t1);
    ++steps_;
    solidSteps_ += n;
    mostSubSteps_ = std::max(mostSubSteps_, n);
}

template <int Dim>
std::map<std::string, std::string> FsiSolver<Dim>::prepareWrite(const std::string& timeName) {
    auto uniform = fluid_->prepareWrite(timeName);
    for (auto& [name, text] : solid_->prepareWrite(timeName)) uniform[name] = text;
    return uniform;
}

template <int Dim>
void FsiSolver<Dim>::describe(std::ostream& os) const {
    fluid_->describe(os);
    solid_->describe(os);
    os << "Coupling: " << fluid_->structure().size() << " wetted solid particles (bodies";
    for (const auto& b : settings_.wettedBodies) os << " " << b;
    os << ") are moving walls for the fluid; the fluid's force on each is its load; the solid sub-steps "
       << (settings_.subSteps == 0 ? "auto (solidCourant " + std::to_string(settings_.solidCourant) + ")"
                                   : std::to_string(settings_.subSteps) + " times")
       << " per fluid step; the structure's acceleration in its wall pressure: "
       << (settings_.wallAcceleration ? "mean over the last step" : "zero") << "\n";
}

template <int Dim>
std::string FsiSolver<Dim>::startStepDetail(double dt) const {
    std::ostringstream s;
    s << "; the solid's stable step " << solid_->stableDeltaT(settings_.solidCourant) << " s (solidCourant "
      << settings_.solidCourant << "): " << subStepsFor(dt) << " solid steps per fluid step";
    return s.str();
}

template <int Dim>
std::string FsiSolver<Dim>::throughputDetail(double particleStepsPerSecond) const {
    std::ostringstream s;
    s << fluid_->throughputDetail(particleStepsPerSecond) << "; solid steps per fluid step: mean "
      << (steps_ > 0 ? static_cast<double>(solidSteps_) / static_cast<double>(steps_) : 0.0) << ", most "
      << mostSubSteps_;
    return s.str();
}

template class FsiSolver<2>;
template class FsiSolver<3>;

}  // namespace op
