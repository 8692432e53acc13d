#include "solid/constitutive/VonMisesPlasticity.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solid/SolidPropertiesKeys.hpp"

namespace op {

namespace {

// Marcal's m: the part of a trial increment (q_n -> q_trial) that lies beyond the yield stress.
double marcalFraction(double qOld, double qTrial, double yield) {
    if (qOld >= yield) return 1.0;
    return std::clamp((qTrial - yield) / (qTrial - qOld), 0.0, 1.0);
}

constexpr const char* vonMisesPath = "materials/<material>/constitutiveModel/";

std::unique_ptr<ConstitutiveModel> makeVonMises(const Dictionary& material) {
    const KeyReference& keys = solidPropertiesKeys();
    const Dictionary& model = keys.subDict(material, "materials/<material>/constitutiveModel");
    const std::string integration = keys.choice(model, std::string(vonMisesPath) + "integration");
    const ElasticConstants elastic = ElasticConstants::read(material);
    HardeningCurve hardening = HardeningCurve::read(model, "hardening");
    const std::optional<CowperSymonds> rate = CowperSymonds::read(model);
    if (integration == "marcalDp") return std::make_unique<VonMisesMarcalDp>(elastic, std::move(hardening), rate);
    return std::make_unique<VonMisesRadialReturn>(elastic, std::move(hardening), rate);
}

const bool registered = ConstitutiveModelRegistry::add("vonMises", makeVonMises);

}  // namespace

std::vector<KeyDescription> vonMisesKeys(const std::string& prefix) {
    return {
        {.name = prefix + "hardening",
         .type = "list",
         .example = "((250e6 2e9))",
         .units = "Pa",
         .meaning = "the yield stress's multi-linear hardening: rows (stress, d sigma_y / d epsbar_p), each slope "
                    "from its stress on; the first stress is the initial yield stress",
         .onlyWith = "vonMises"},
        {.name = prefix + "integration",
         .type = "word",
         .fallback = "radialReturn",
         .choices = {"marcalDp", "radialReturn"},
         .meaning = "radialReturn: the implicit return map; marcalDp: the seed's Dp-matrix with Marcal's fraction",
         .onlyWith = "vonMises"},
        {.name = prefix + "rateDependence",
         .type = "dictionary",
         .meaning = "a strain-rate dependent yield stress (absent: none)",
         .optional = true,
         .onlyWith = "vonMises"},
        {.name = prefix + "rateDependence/type",
         .type = "word",
         .example = "cowperSymonds",
         .choices = {"cowperSymonds"},
         .meaning = "Cowper-Symonds: sigma_y (1 + (epsdot / D)^(1/q))"},
        {.name = prefix + "rateDependence/D",
         .type = "scalar",
         .example = "40.4",
         .range = greaterThan(0),
         .units = "1/s",
         .meaning = "the law's reference strain rate"},
        {.name = prefix + "rateDependence/q",
         .type = "scalar",
         .example = "5",
         .range = greaterThan(0),
         .units = "-",
         .meaning = "the law's exponent"},
    };
}

std::optional<CowperSymonds> CowperSymonds::read(const Dictionary& model) {
    const KeyReference& keys = solidPropertiesKeys();
    const std::string path = std::string(vonMisesPath) + "rateDependence";
    const Dictionary* dict = keys.subDictPtr(model, path);
    if (!dict) return std::nullopt;
    (void)keys.choice(*dict, path + "/type");  // the one law so far: a misspelt or other type names it
    return CowperSymonds{keys.get<double>(*dict, path + "/D"), keys.get<double>(*dict, path + "/q")};
}

double equivalentStrainRate(const Eigen::Matrix3d& strainIncrement, double dt) {
    if (!(dt > 0)) return 0;
    const Eigen::Matrix3d e = deviator(strainIncrement);
    return std::sqrt(2.0 / 3.0 * e.cwiseProduct(e).sum()) / dt;
}

std::string VonMisesPlasticity::rateName() const {
    if (!rateDependence_) return "";
    std::ostringstream os;
    os << " + Cowper-Symonds (D " << rateDependence_->D << " /s, q " << rateDependence_->q << ")";
    return os.str();
}

void VonMisesRadialReturn::update(const Eigen::Matrix3d& strainIncrement, double dt, MaterialState& state) const {
    const double G = elastic().G;
    const double qOld = vonMisesStress(state.stress);
    const Eigen::Matrix3d trial = state.stress + elastic().stressIncrement(strainIncrement);
    const Eigen::Matrix3d sTrial = deviator(trial);
    const double qTrial = std::sqrt(1.5 * sTrial.cwiseProduct(sTrial).sum());
    double ep = state.plasticStrain;
    const double f = rateFactor(strainIncrement, dt);
    const double yield = f * hardening().yieldStress(ep);
    // Elastic, or a trial stress that is not a number (a diverging run: the solver's state check stops it; the walk
    // below would never end).
    if (qTrial <= yield || !std::isfinite(qTrial)) {
        state.stress = trial;
        state.plasticFraction = 0;
        return;
    }
    // Walk the table: inside a segment sigma_y is linear in epsbar_p, so the return is closed form; if the
    // solution lies past the segment's end, go to the breakpoint and continue on the next segment.
    double dGamma = 0;
    for (;;) {
        const HardeningCurve::Segment& seg = hardening().segment(ep);
        const double sy = f * (seg.yieldStress + seg.rate * (ep - seg.strainBegin));
        const double x = (qTrial - 3.0 * G * dGamma - sy) / (3.0 * G + f * seg.rate);
        if (ep + x <= seg.strainEnd) {
            dGamma += x;
            ep += x;
            break;
        }
        dGamma += seg.strainEnd - ep;
        ep = seg.strainEnd;
    }
    state.stress = (1.0 - 3.0 * G * dGamma / qTrial) * sTrial + trial.trace() / 3.0 * Eigen::Matrix3d::Identity();
    state.plasticStrain = ep;
    state.plasticFraction = marcalFraction(qOld, qTrial, yield);
}

void VonMisesMarcalDp::update(const Eigen::Matrix3d& strainIncrement, double dt, MaterialState& state) const {
    const double G = elastic().G;
    const Eigen::Matrix3d elasticStep = elastic().stressIncrement(strainIncrement);
    const double qOld = vonMisesStress(state.stress);
    const double qTrial = vonMisesStress(state.stress + elasticStep);
    double ep = state.plasticStrain;
    const double f = rateFactor(strainIncrement, dt);
    const double yield = f * hardening().yieldStress(ep);
    // Elastic: below the yield surface after the increment, or unloading from it (a : De de <= 0).
    const bool unloading = qOld > 0 && (deviator(state.stress).cwiseProduct(strainIncrement).sum() <= 0);
    if (qTrial <= yield || (qOld >= yield && unloading) || !std::isfinite(qTrial)) {
        state.stress += elasticStep;
        state.plasticFraction = 0;
        return;
    }
    const double m = marcalFraction(qOld, qTrial, yield);
    state.stress += (1.0 - m) * elasticStep;  // the elastic part takes the stress to the yield surface
    Eigen::Matrix3d remaining = m * strainIncrement;
    // Plastic part, sigma += (De - Dp) de. For von Mises De a = 2 G a and a^T De a = 3 G, so
    // Dp de = 2 G a (2 G a : de) / (H' + 3 G) and d epsbar_p = 2 G a : de / (H' + 3 G), H' = f d sigma_y / d epsbar_p
    // on the rate-scaled curve.
    // At a breakpoint of the table inside the increment the same Marcal split is made with the new H'.
    for (int pass = 0; pass < 64; ++pass) {
        const double q = vonMisesStress(state.stress);
        if (q <= 0) break;
        const Eigen::Matrix3d a = 1.5 / q * deviator(state.stress);
        const HardeningCurve::Segment& seg = hardening().segment(ep);
        const double projected = 2.0 * G * a.cwiseProduct(remaining).sum();
        const double dEp = projected / (f * seg.rate + 3.0 * G);
        if (dEp <= 0) {
            state.stress += elastic().stressIncrement(remaining);
            break;
        }
        const double part = ep + dEp > seg.strainEnd ? (seg.strainEnd - ep) / dEp : 1.0;
        const Eigen::Matrix3d de = part * remaining;
        state.stress += elastic().stressIncrement(de) - 2.0 * G * a * (part * dEp);
        ep = part < 1.0 ? seg.strainEnd : ep + dEp;
        remaining -= de;
        if (part >= 1.0) break;
    }
    state.plasticStrain = ep;
    state.plasticFraction = m;
}

}  // namespace op
