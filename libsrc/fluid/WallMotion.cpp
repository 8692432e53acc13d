#include "fluid/WallMotion.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "fluid/functionObjects/WaterGauges.hpp"
#include "fluid/waves/IrregularSea.hpp"
#include "fluid/waves/LinearWaveTheory.hpp"
#include "fluid/waves/SecondOrderWavemaker.hpp"
#include "particles/generation/ParticleGenerator.hpp"

namespace op {

namespace {

void readWallMotionKeys(const Dictionary& wallMotion);  // every entry as the solver reads it (the reference's reader)

const std::string waveMakers = "regularWave irregularWave focusedWave";
const std::string spectral = "irregularWave focusedWave";

// constant/wallMotion's keys, read through these descriptions by readMotionLaw (one entry per moving wall region)
// and by spectralWaveComponents.
const KeyReference& wallMotionKeys() {
    static const KeyReference& reference = []() -> const KeyReference& {
        std::vector<KeyDescription> keys{
            {.name = "<paddle>",
             .type = "dictionary",
             .example = "paddle",
             .meaning = "one moving wall region; its name is yours (the log, a restart's uniform/wallMotion)"},
            {.name = "<paddle>/region",
             .type = "word",
             .example = "paddle",
             .meaning = "the wall region it moves, by its name in genParticlesDict's regions"},
            {.name = "<paddle>/type",
             .type = "word",
             .example = "regularWave",
             .choices = {"sinusoidal", "table", "flap", "regularWave", "irregularWave", "focusedWave"},
             .meaning = "the motion: sinusoidal translation, a table of displacements, a flap's sinusoidal turn "
                        "(2D), or a wave-maker from wave theory (regular, a JONSWAP sea, a NewWave group); each "
                        "starts from the region's initial position, smoothly ramped in over rampTime"},
            {.name = "<paddle>/amplitude",
             .type = "vector",
             .example = "(0.015 0)",
             .units = "m",
             .meaning = "the displacement's amplitude: x = x0 + A sin(omega t + phase)",
             .onlyWith = "sinusoidal"},
            {.name = "<paddle>/file",
             .type = "word",
             .example = "\"constant/paddleMotion.csv\"",
             .meaning = "the table, one row per time: t dx dy [dz] (spaces, commas or tabs; '#' comments), "
                        "times increasing, at least two rows; linear in between, held before and after; "
                        "relative to the case",
             .onlyWith = "table"},
            {.name = "<paddle>/hinge",
             .type = "vector",
             .example = "(0.1 0)",
             .units = "m",
             .meaning = "the flap's hinge (2D); read too by a regularWave with wavemaker flap, whose hinge is on "
                        "the floor, depth below the still-water level",
             .onlyWith = "flap"},
            {.name = "<paddle>/angle",
             .type = "scalar",
             .example = "5",
             .units = "degrees",
             .meaning = "the flap's largest angle from its rest, counter-clockwise positive",
             .onlyWith = "flap"},
            {.name = "<paddle>/wavemaker",
             .type = "word",
             .example = "piston",
             .choices = {"piston", "flap"},
             .meaning = "the paddle's shape: a piston, or a bottom-hinged flap (2D, regularWave only; give "
                        "its hinge)",
             .onlyWith = waveMakers},
            {.name = "<paddle>/waveHeight",
             .type = "scalar",
             .example = "0.06",
             .range = greaterThan(0),
             .units = "m",
             .meaning = "the target wave height; the stroke from Biesel's transfer function; a wave above "
                        "Miche's breaking limit 0.142 L tanh(kd) is refused",
             .onlyWith = "regularWave"},
            {.name = "<paddle>/period",
             .type = "scalar",
             .example = "1.2",
             .range = greaterThan(0),
             .units = "s",
             .meaning = "the period of the motion (of the waves for a regularWave)",
             .onlyWith = "sinusoidal flap regularWave"},
            {.name = "<paddle>/phase",
             .type = "scalar",
             .fallback = "0",
             .units = "rad",
             .meaning = "the phase of the motion at t = 0",
             .onlyWith = "sinusoidal flap regularWave"},
            {.name = "<paddle>/depth",
             .type = "scalar",
             .example = "0.4",
             .range = greaterThan(0),
             .units = "m",
             .meaning = "the still-water depth at the paddle, for wave theory",
             .onlyWith = waveMakers},
            {.name = "<paddle>/order",
             .type = "integer",
             .fallback = "2",
             .range = between(1, 2),
             .meaning = "1: Biesel's first-order stroke; 2: with the second-order stroke that leaves no free "
                        "second harmonic",
             .onlyWith = "regularWave"},
            {.name = "<paddle>/secondOrderTheory",
             .type = "word",
             .fallback = "schaffer",
             .choices = {"schaffer", "madsen"},
             .meaning = "the second-order stroke: the complete theory (Schaffer 1996) or Madsen's (1971) "
                        "long-wave limit, a piston's only (within 3 % of the complete theory for kd < 0.5)",
             .onlyWith = "regularWave"},
            {.name = "<paddle>/direction",
             .type = "vector",
             .example = "(1 0)",
             .meaning = "the way the waves go (the piston's stroke); a flap's is (1 0) or (-1 0)",
             .onlyWith = waveMakers},
            {.name = "<paddle>/spectrum",
             .type = "word",
             .fallback = "jonswap",
             .choices = {"jonswap"},
             .meaning = "the sea's spectrum (gamma 1: Pierson-Moskowitz)",
             .onlyWith = "irregularWave"},
            {.name = "<paddle>/significantWaveHeight",
             .type = "scalar",
             .example = "0.05",
             .range = greaterThan(0),
             .units = "m",
             .meaning = "the sea's Hs (= Hm0 of the components), below Miche's limit at the peak period",
             .onlyWith = "irregularWave"},
            {.name = "<paddle>/crestAmplitude",
             .type = "scalar",
             .example = "0.04",
             .range = greaterThan(0),
             .units = "m",
             .meaning = "the focused group's linear crest (twice it below Miche's limit at the peak period)",
             .onlyWith = "focusedWave"},
            {.name = "<paddle>/focusDistance",
             .type = "scalar",
             .example = "4",
             .range = atLeast(0),
             .units = "m",
             .meaning = "where the group focuses, from the paddle's rest face",
             .onlyWith = "focusedWave"},
            {.name = "<paddle>/focusTime",
             .type = "scalar",
             .example = "20",
             .range = atLeast(0),
             .units = "s",
             .meaning = "when the group focuses",
             .onlyWith = "focusedWave"},
            {.name = "<paddle>/peakPeriod",
             .type = "scalar",
             .example = "1.2",
             .range = greaterThan(0),
             .units = "s",
             .meaning = "the spectrum's peak period Tp",
             .onlyWith = spectral},
            {.name = "<paddle>/gamma",
             .type = "scalar",
             .fallback = "3.3",
             .range = between(1, 20),
             .units = "-",
             .meaning = "JONSWAP's peak enhancement factor",
             .onlyWith = spectral},
            {.name = "<paddle>/frequencyRange",
             .type = "vector",
             .fallback = "(0.5 3)",
             .meaning = "(low high): the components' frequencies, in multiples of 1/Tp, 0 < low < high",
             .onlyWith = spectral},
            {.name = "<paddle>/components",
             .type = "integer",
             .fallback = "200",
             .range = between(1, 100000),
             .meaning = "how many equally spaced components (a sea repeats after components / (high - low) "
                        "peak periods)",
             .onlyWith = spectral},
            {.name = "<paddle>/seed",
             .type = "integer",
             .fallback = "1",
             .range = between(0, 2147483647),
             .meaning = "the random phases' seed: the same seed, the same sea",
             .onlyWith = "irregularWave"},
            {.name = "<paddle>/rampTime",
             .type = "scalar",
             .fallback = "0",
             .range = atLeast(0),
             .units = "s",
             .meaning = "the motion ramps in as 0.5 (1 - cos(pi t / rampTime)); 0: no ramp",
             .onlyWith = "sinusoidal flap regularWave irregularWave focusedWave"},
            {.name = "<paddle>/activeAbsorption",
             .type = "dictionary",
             .meaning = "the paddle absorbs the waves that come back to it: after each step it reads the "
                        "surface in front of its face and corrects its velocity, U_c = -G (eta - eta_target) - "
                        "X_c / driftTime (piston wave-makers only)",
             .optional = true,
             .onlyWith = waveMakers},
            {.name = "<paddle>/activeAbsorption/gaugeDistance",
             .type = "scalar",
             .fallback = "0.05",
             .range = atLeast(0),
             .units = "m",
             .meaning = "where the surface is read, in front of the moving face"},
            {.name = "<paddle>/activeAbsorption/driftTime",
             .type = "scalar",
             .example = "12",
             .range = greaterThan(0),
             .units = "s",
             .meaning = "the drift term's time, which keeps the paddle from walking away; default 10 periods "
                        "(peak periods)",
             .optional = true},
            {.name = "<paddle>/activeAbsorption/gain",
             .type = "word",
             .example = "shallowWater",
             .choices = {"linear", "shallowWater"},
             .meaning = "G: linear, omega / (H/S)(kd) at a regularWave piston's own period (its default; exact "
                        "for a returning wave of that period), or shallowWater, sqrt(g / d) (the only one and the "
                        "default for a spectral paddle; 17 % too strong at kd 1.3)",
             .optional = true},
        };
        return KeyReference::add({
            .name = "wallMotion",
            .file = "constant/wallMotion",
            .summary = "Prescribed motion of wall regions: moving walls and wave-makers, with active absorption",
            .usedBy = {"deltaSphFluid", "fsiCoupled"},
            .keys = std::move(keys),
            .reader = readWallMotionKeys,
        });
    }();
    return reference;
}

const bool wallMotionDescribed = (wallMotionKeys(), true);

// The description of a key of one entry (`key` without its "<paddle>/").
std::string at(const std::string& key) {
    return "<paddle>/" + key;
}

}  // namespace

// The linear components of an irregularWave (JONSWAP) or focusedWave (NewWave) entry; errors name the key.
std::vector<waves::WaveComponent> spectralWaveComponents(const Dictionary& d, double g, std::string* description) {
    const KeyReference& keys = wallMotionKeys();
    const std::string type = keys.choice(d, at("type"));
    if (type != "irregularWave" && type != "focusedWave")
        d.failAt("type", "'" + type + "' is not a spectral wave-maker (irregularWave or focusedWave)");
    const double depth = keys.get<double>(d, at("depth"));
    const double Tp = keys.get<double>(d, at("peakPeriod"));
    const double gamma = keys.get<double>(d, at("gamma"));
    const auto range = keys.get<Vec2>(d, at("frequencyRange"));  // in multiples of 1/Tp
    if (!(range[0] > 0) || !(range[1] > range[0]))
        d.failAt("frequencyRange", "give (low high) in multiples of the peak frequency, 0 < low < high");
    const int count = keys.get<int>(d, at("components"));
    const double fLow = range[0] / Tp, fHigh = range[1] / Tp;
    std::vector<waves::WaveComponent> components;
    std::ostringstream s;
    if (type == "irregularWave") {
        const double Hs = keys.get<double>(d, at("significantWaveHeight"));
        const auto seed = static_cast<std::uint32_t>(keys.get<int>(d, at("seed")));
        components = waves::jonswapComponents(Hs, Tp, gamma, fLow, fHigh, count, seed, depth, g);
        s << "JONSWAP Hs " << Hs << " m, Tp " << Tp << " s, gamma " << gamma << ", " << count << " components over "
          << fLow << ".." << fHigh << " Hz (repeats after " << 1 / ((fHigh - fLow) / count) << " s), seed " << seed;
    } else {
        const double A = keys.get<double>(d, at("crestAmplitude"));
        const double xf = keys.get<double>(d, at("focusDistance")), tf = keys.get<double>(d, at("focusTime"));
        components = waves::newWaveComponents(A, Tp, gamma, fLow, fHigh, count, xf, tf, depth, g);
        s << "NewWave crest " << A << " m at " << xf << " m from the paddle at t = " << tf << " s, Tp " << Tp
          << " s, gamma " << gamma << ", " << count << " components over " << fLow << ".." << fHigh << " Hz";
    }
    // The peak wave must not break at the paddle (Miche's limit at Tp for the sea's highest linear crest).
    const double kp = waves::waveNumber(2 * M_PI / Tp, depth, g);
    const double Hmax = waves::micheBreakingHeight(kp, depth);
    double crest = 0;
    for (const auto& w : components) crest += w.amplitude;
    if (type == "focusedWave" && 2 * crest > Hmax)
        d.failAt("crestAmplitude", "a focused crest of " + std::to_string(crest) + " m makes a wave higher than "
                                   "Miche's breaking limit " + std::to_string(Hmax) + " m at the peak period");
    if (type == "irregularWave" && keys.get<double>(d, at("significantWaveHeight")) > Hmax)
        d.failAt("significantWaveHeight", "Hs above Miche's breaking limit " + std::to_string(Hmax) +
                                              " m at the peak period: the sea breaks at the paddle");
    if (description) *description = s.str();
    return components;
}

namespace {

// 0.5 (1 - cos(pi t / T)) and its first two time derivatives; 1, 0, 0 after the ramp.
struct Ramp {
    double r = 1, dr = 0, ddr = 0;
    Ramp(double t, double T) {
        if (T <= 0 || t >= T) return;
        const double w = M_PI / T;
        r = 0.5 * (1 - std::cos(w * t));
        dr = 0.5 * w * std::sin(w * t);
        ddr = 0.5 * w * w * std::cos(w * t);
    }
};

template <int Dim>
Vec<Dim> readVector(const Dictionary& d, const std::string& key) {
    if constexpr (Dim == 2)
        return d.get<Vec2>(key);
    else
        return d.get<Vec3>(key);
}

// The descriptions a translation law's keys are read through: a reference and the entry's path in it.
struct LawKeys {
    const KeyReference& keys;
    std::string prefix;
    template <class T>
    T get(const Dictionary& d, const std::string& key) const {
        return keys.get<T>(d, prefix + key);
    }
};

const LawKeys paddleKeys{wallMotionKeys(), "<paddle>/"};

// x = x0 + ramp(t) A sin(omega t + phase)
template <int Dim>
class Sinusoidal : public MotionLaw<Dim> {
public:
    Sinusoidal(const Dictionary& d, const LawKeys& k)
        : A_(k.get<Vec<Dim>>(d, "amplitude")),
          omega_(2 * M_PI / k.get<double>(d, "period")),
          phase_(k.get<double>(d, "phase")),
          ramp_(k.get<double>(d, "rampTime")) {}
    void evaluate(double t, const Vec<Dim>& x0, Vec<Dim>& x, Vec<Dim>& u, Vec<Dim>& a) const override {
        const Ramp r(t, ramp_);
        const double s = std::sin(omega_ * t + phase_), c = std::cos(omega_ * t + phase_);
        x = x0 + (r.r * s) * A_;
        u = (r.dr * s + r.r * omega_ * c) * A_;
        a = (r.ddr * s + 2 * r.dr * omega_ * c - r.r * omega_ * omega_ * s) * A_;
    }
    double maxSpeed(const Vec<Dim>&) const override { return A_.norm() * (omega_ + (ramp_ > 0 ? M_PI / ramp_ : 0.0)); }

private:
    Vec<Dim> A_;
    double omega_, phase_, ramp_;
};

// The stroke of a regular-wave paddle from wave theory, X(t) = r X1 + r^2 X2 with the ramp r(t) (the second-order
// term is quadratic in the wave's amplitude, so it ramps in as r^2):
//   X1 = (S/2) sin(theta), theta = omega t + phase, S = H / (H/S)(kd) from Biesel's transfer function
//        (waves/LinearWaveTheory.hpp; a piston's stroke, or a flap's at the still-water level);
//   X2 = Re(X2^ e^{2 i theta}), order 2: the complete second-order theory (secondOrderTheory schaffer, the default:
//        waves/SecondOrderWavemaker.hpp) or Madsen's long-wave approximation for a piston (madsen); order 1: none.
// Reads waveHeight, period, depth, phase, rampTime, order and secondOrderTheory; refuses a height above Miche's
// breaking limit. Gravity from constant/g.
class RegularWaveStroke {
public:
    RegularWaveStroke(const Dictionary& d, double g, waves::PaddleShape shape)
        : omega_(2 * M_PI / wallMotionKeys().get<double>(d, at("period"))),
          phase_(wallMotionKeys().get<double>(d, at("phase"))),
          ramp_(wallMotionKeys().get<double>(d, at("rampTime"))),
          H_(wallMotionKeys().get<double>(d, at("waveHeight"))),
          depth_(wallMotionKeys().get<double>(d, at("depth"))) {
        const int order = wallMotionKeys().get<int>(d, at("order"));
        k_ = waves::waveNumber(omega_, depth_, g);
        const double kd = k_ * depth_;
        // Miche's limit: a regular wave higher than 0.142 L tanh(kd) breaks; no paddle motion makes it.
        const double Hmax = waves::micheBreakingHeight(k_, depth_);
        if (H_ > Hmax)
            d.failAt("waveHeight", "a wave of height " + std::to_string(H_) + " m and period " +
                                       std::to_string(2 * M_PI / omega_) + " s in " + std::to_string(depth_) +
                                       " m of water breaks (Miche's limit 0.142 L tanh(kd) = " + std::to_string(Hmax) +
                                       " m)");
        const bool piston = shape == waves::PaddleShape::piston;
        half_ = 0.5 * H_ / (piston ? waves::pistonHeightPerStroke(kd) : waves::flapHeightPerStroke(kd));
        std::ostringstream s;
        s << (piston ? "stroke " : "stroke at the still-water level ") << 2 * half_ << " m, k " << k_ << " 1/m";
        if (order == 2) {
            const std::string theory = wallMotionKeys().choice(d, at("secondOrderTheory"));
            if (theory == "madsen" && !piston)
                d.failAt("secondOrderTheory", "madsen is a piston's long-wave stroke; a flap has schaffer only");
            const waves::SecondOrderStroke full = waves::secondOrderStroke(shape, H_, omega_, depth_, g);
            X2_ = theory == "madsen" ? std::complex<double>(0, -waves::madsenSecondOrderAmplitude(H_, depth_, k_))
                                      : full.amplitude;
            s << ", second order (" << theory << ") " << std::abs(X2_) << " m at phase " << std::arg(X2_)
              << " rad (the first-order stroke alone would make a free second harmonic of " << full.spuriousFreeAmplitude
              << " m, " << std::lround(100 * full.spuriousFreeAmplitude / full.boundAmplitude)
              << " % of the bound one)";
        } else
            s << ", first order";
        describe_ = s.str();
    }
    // The stroke X and its first two time derivatives at time t.
    void evaluate(double t, double& X, double& dX, double& ddX) const {
        const Ramp r(t, ramp_);
        const double th = omega_ * t + phase_, w = omega_;
        const double s1 = std::sin(th), c1 = std::cos(th), s2 = std::sin(2 * th), c2 = std::cos(2 * th);
        const double x1 = half_ * s1, dx1 = w * half_ * c1, ddx1 = -w * w * x1;
        const double x2 = X2_.real() * c2 - X2_.imag() * s2;
        const double dx2 = -2 * w * (X2_.real() * s2 + X2_.imag() * c2), ddx2 = -4 * w * w * x2;
        const double rr = r.r * r.r, drr = 2 * r.r * r.dr, ddrr = 2 * (r.dr * r.dr + r.r * r.ddr);
        X = r.r * x1 + rr * x2;
        dX = r.dr * x1 + r.r * dx1 + drr * x2 + rr * dx2;
        ddX = r.ddr * x1 + 2 * r.dr * dx1 + r.r * ddx1 + ddrr * x2 + 2 * drr * dx2 + rr * ddx2;
    }
    // An upper bound of |dX/dt|.
    double maxRate() const { return (std::abs(half_) + std::abs(X2_)) * (2 * omega_ + (ramp_ > 0 ? M_PI / ramp_ : 0.0)); }
    // Linear: the wave is in phase with the paddle's velocity (Dean & Dalrymple 1991, section 6.2).
    double targetElevation(double t, double x) const {
        return Ramp(t, ramp_).r * 0.5 * H_ * std::cos(omega_ * t + phase_ - k_ * x);
    }
    double depth() const { return depth_; }
    // omega / (H/S): the stroke velocity per unit elevation of a progressive wave of this period (piston).
    double absorptionGain() const { return omega_ * half_ / (0.5 * H_); }
    const std::string& describe() const { return describe_; }

private:
    double omega_, phase_, ramp_, H_, depth_, k_ = 0, half_ = 0;
    std::complex<double> X2_ = 0;
    std::string describe_;
};

// A piston wave-maker from wave theory, the regular-wave stroke (RegularWaveStroke) along `direction`.
template <int Dim>
class RegularWavePiston : public MotionLaw<Dim> {
public:
    RegularWavePiston(const Dictionary& d, double g)
        : e_(wallMotionKeys().get<Vec<Dim>>(d, at("direction"))), stroke_(d, g, waves::PaddleShape::piston) {
        if (e_.norm() == 0) d.failAt("direction", "the paddle's direction must not be zero");
        e_.normalize();
    }
    void evaluate(double t, const Vec<Dim>& x0, Vec<Dim>& x, Vec<Dim>& u, Vec<Dim>& a) const override {
        double X, dX, ddX;
        stroke_.evaluate(t, X, dX, ddX);
        x = x0 + X * e_;
        u = dX * e_;
        a = ddX * e_;
    }
    double maxSpeed(const Vec<Dim>&) const override { return stroke_.maxRate(); }
    const std::string& describe() const { return stroke_.describe(); }
    double targetElevation(double t, double x) const override { return stroke_.targetElevation(t, x); }
    double stillWaterDepth() const override { return stroke_.depth(); }
    double regularWaveAbsorptionGain() const override { return stroke_.absorptionGain(); }

private:
    Vec<Dim> e_;
    RegularWaveStroke stroke_;
};

// A piston driven by a sum of linear components (waves/IrregularSea.hpp): an irregular sea from a JONSWAP spectrum
// or a focused NewWave group. Each component's stroke comes from Biesel's piston transfer function at its own kd:
//   x = x0 + ramp(t) sum_i a_i / (H/S)(k_i d) sin(omega_i t + phi_i) e.
template <int Dim>
class SpectralPiston : public MotionLaw<Dim> {
public:
    SpectralPiston(const Dictionary& d, double g)
        : e_(wallMotionKeys().get<Vec<Dim>>(d, at("direction"))),
          ramp_(wallMotionKeys().get<double>(d, at("rampTime"))) {
        if (e_.norm() == 0) d.failAt("direction", "the paddle's direction must not be zero");
        e_.normalize();
        components_ = spectralWaveComponents(d, g, &describe_);
        const double depth = wallMotionKeys().get<double>(d, at("depth"));
        depth_ = depth;
        for (const auto& w : components_) stroke_.push_back(w.amplitude / waves::pistonHeightPerStroke(w.k * depth));
    }
    void evaluate(double t, const Vec<Dim>& x0, Vec<Dim>& x, Vec<Dim>& u, Vec<Dim>& a) const override {
        const Ramp r(t, ramp_);
        double X = 0, dX = 0, ddX = 0;
        for (std::size_t i = 0; i < components_.size(); ++i) {
            const double w = components_[i].omega, th = w * t + components_[i].phase;
            const double s = std::sin(th), c = std::cos(th);
            X += stroke_[i] * s;
            dX += stroke_[i] * w * c;
            ddX -= stroke_[i] * w * w * s;
        }
        x = x0 + (r.r * X) * e_;
        u = (r.dr * X + r.r * dX) * e_;
        a = (r.ddr * X + 2 * r.dr * dX + r.r * ddX) * e_;
    }
    double maxSpeed(const Vec<Dim>&) const override {
        double v = 0;
        for (std::size_t i = 0; i < components_.size(); ++i)
            v += stroke_[i] * (components_[i].omega + (ramp_ > 0 ? M_PI / ramp_ : 0.0));
        return v;
    }
    const std::string& describe() const { return describe_; }
    double targetElevation(double t, double x) const override {
        return Ramp(t, ramp_).r * waves::linearElevation(components_, x, t);
    }
    double stillWaterDepth() const override { return depth_; }

private:
    Vec<Dim> e_;
    double ramp_, depth_ = 0;
    std::vector<waves::WaveComponent> components_;
    std::vector<double> stroke_;  // a_i / (H/S)_i
    std::string describe_;
};

// Turns the point x0 about `hinge` through the angle th, with angular velocity w and acceleration al (2D).
void rotateAbout(const Vec2& hinge, const Vec2& x0, double th, double w, double al, Vec2& x, Vec2& u, Vec2& a) {
    const Vec2 d0 = x0 - hinge;
    const Vec2 rr(std::cos(th) * d0.x() - std::sin(th) * d0.y(), std::sin(th) * d0.x() + std::cos(th) * d0.y());
    x = hinge + rr;
    const Vec2 perp(-rr.y(), rr.x());
    u = w * perp;
    a = al * perp - w * w * rr;
}

// A flap hinged at `hinge`, angle(t) = ramp(t) angle sin(omega t + phase) (2D, counter-clockwise positive).
class Flap : public MotionLaw<2> {
public:
    explicit Flap(const Dictionary& d)
        : Flap(wallMotionKeys().get<Vec2>(d, at("hinge")), wallMotionKeys().get<double>(d, at("angle")) * M_PI / 180,
               2 * M_PI / wallMotionKeys().get<double>(d, at("period")), wallMotionKeys().get<double>(d, at("phase")),
               wallMotionKeys().get<double>(d, at("rampTime"))) {}
    Flap(const Vec2& hinge, double angle, double omega, double phase, double ramp)
        : hinge_(hinge), angle_(angle), omega_(omega), phase_(phase), ramp_(ramp) {}
    void evaluate(double t, const Vec2& x0, Vec2& x, Vec2& u, Vec2& a) const override {
        const Ramp r(t, ramp_);
        const double s = std::sin(omega_ * t + phase_), c = std::cos(omega_ * t + phase_);
        const double th = r.r * angle_ * s;
        const double w = (r.dr * s + r.r * omega_ * c) * angle_;
        const double al = (r.ddr * s + 2 * r.dr * omega_ * c - r.r * omega_ * omega_ * s) * angle_;
        rotateAbout(hinge_, x0, th, w, al, x, u, a);
    }
    double maxSpeed(const Vec2& p) const override {
        return std::abs(angle_) * (omega_ + (ramp_ > 0 ? M_PI / ramp_ : 0.0)) * (p - hinge_).norm();
    }
    bool rotates() const override { return true; }

private:
    Vec2 hinge_;
    double angle_, omega_, phase_, ramp_;
};

// A bottom-hinged flap wave-maker from wave theory: the regular-wave stroke X(t) (RegularWaveStroke) at the
// still-water level, the hinge on the floor `depth` below it, so the flap stands at the angle atan(X / depth);
// `direction` (1 0) or (-1 0) says which way the waves go.
class RegularWaveFlap : public MotionLaw<2> {
public:
    RegularWaveFlap(const Dictionary& d, double g)
        : hinge_(wallMotionKeys().get<Vec2>(d, at("hinge"))), stroke_(d, g, waves::PaddleShape::flap) {
        const Vec2 e = wallMotionKeys().get<Vec2>(d, at("direction"));
        if (std::abs(e.y()) > 1e-12 * e.norm() || e.x() == 0)
            d.failAt("direction", "a flap makes waves along x: direction (1 0) or (-1 0)");
        // Waves towards +x: the top of the flap moves +x first, a clockwise (negative) turn about the hinge.
        sign_ = -std::copysign(1.0, e.x());
    }
    void evaluate(double t, const Vec2& x0, Vec2& x, Vec2& u, Vec2& a) const override {
        double X, dX, ddX;
        stroke_.evaluate(t, X, dX, ddX);
        const double d = stroke_.depth(), q = X / d, f1 = 1 / (d * (1 + q * q)), f2 = -2 * q / (d * d * (1 + q * q) * (1 + q * q));
        rotateAbout(hinge_, x0, sign_ * std::atan(q), sign_ * f1 * dX, sign_ * (f2 * dX * dX + f1 * ddX), x, u, a);
    }
    double maxSpeed(const Vec2& p) const override { return stroke_.maxRate() / stroke_.depth() * (p - hinge_).norm(); }
    bool rotates() const override { return true; }
    const std::string& describe() const { return stroke_.describe(); }

private:
    Vec2 hinge_;
    RegularWaveStroke stroke_;
    double sign_ = -1;
};

// Displacement from a time table (t dx dy [dz] per line), interpolated linearly; the velocity is the slope of the
// current interval and the acceleration zero within it.
template <int Dim>
class Table : public MotionLaw<Dim> {
public:
    // loadFiles false: the key only (the key reference's reader).
    Table(const Dictionary& d, const std::filesystem::path& caseDir, const LawKeys& k, bool loadFiles) {
        std::filesystem::path file = k.get<std::string>(d, "file");
        if (!loadFiles) return;
        if (file.is_relative()) file = caseDir / file;
        std::ifstream in(file);
        if (!in) d.failAt("file", "cannot open the motion table " + file.string());
        std::string line;
        int lineNo = 0;
        while (std::getline(in, line)) {
            ++lineNo;
            for (char& ch : line)
                if (ch == ',' || ch == '\t') ch = ' ';
            std::istringstream is(line);
            double v[Dim + 1];
            int n = 0;
            while (n <= Dim && is >> v[n]) ++n;
            if (n == 0 || line.find('#') == 0) continue;
            if (n != Dim + 1)
                throw InputError(file.string() + ":" + std::to_string(lineNo) + ": expected t and " +
                                 std::to_string(Dim) + " displacement components");
            if (!t_.empty() && v[0] <= t_.back())
                throw InputError(file.string() + ":" + std::to_string(lineNo) + ": times must increase");
            t_.push_back(v[0]);
            Vec<Dim> disp;
            for (int k = 0; k < Dim; ++k) disp[k] = v[k + 1];
            d_.push_back(disp);
        }
        if (t_.size() < 2) d.failAt("file", "the motion table needs at least two rows");
    }
    void evaluate(double t, const Vec<Dim>& x0, Vec<Dim>& x, Vec<Dim>& u, Vec<Dim>& a) const override {
        a.setZero();
        if (t <= t_.front() || t >= t_.back()) {
            x = x0 + (t <= t_.front() ? d_.front() : d_.back());
            u.setZero();
            return;
        }
        const std::size_t k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
        const double w = (t - t_[k]) / (t_[k + 1] - t_[k]);
        x = x0 + (1 - w) * d_[k] + w * d_[k + 1];
        u = (d_[k + 1] - d_[k]) / (t_[k + 1] - t_[k]);
    }
    double maxSpeed(const Vec<Dim>&) const override {
        double v = 0;
        for (std::size_t k = 0; k + 1 < t_.size(); ++k)
            v = std::max(v, (d_[k + 1] - d_[k]).norm() / (t_[k + 1] - t_[k]));
        return v;
    }

private:
    std::vector<double> t_;
    std::vector<Vec<Dim>> d_;
};

// One entry of constant/wallMotion: its law, what the log says of it and its active absorption.
template <int Dim>
struct ParsedLaw {
    std::unique_ptr<MotionLaw<Dim>> law;
    std::string type, detail;
    bool absorbs = false;
    Vec<Dim> direction = Vec<Dim>::Zero();
    double gaugeDistance = 0, driftTime = 0, gain = 0;
};

// Reads one entry through wallMotionKeys (its region is checked by the caller against the case's regions); gravity
// g for the wave-makers; loadFiles false reads a table's key without its file (the key reference's reader).
template <int Dim>
ParsedLaw<Dim> readMotionLaw(const Dictionary& d, double g, const std::filesystem::path& caseDir, bool loadFiles) {
    const KeyReference& keys = wallMotionKeys();
    ParsedLaw<Dim> p;
    (void)keys.get<std::string>(d, at("region"));
    p.type = keys.choice(d, at("type"));
    if (Dim == 3 && p.type == "flap")
        d.failAt("type", "a flap turns about a hinge line, 2D only; in 3D: sinusoidal, table or a piston wave-maker");
    std::string maker;
    if (waveMakers.find(p.type) != std::string::npos) {
        maker = keys.choice(d, at("wavemaker"));
        if (maker == "flap" && (Dim == 3 || p.type != "regularWave"))
            d.failAt("wavemaker", "a flap wave-maker is a 2D regularWave's; " + p.type + " in " + std::to_string(Dim) +
                                      "D is a piston");
    }
    if (p.type == "regularWave" && maker == "piston") {
        auto law = std::make_unique<RegularWavePiston<Dim>>(d, g);
        p.detail = ", piston, " + law->describe();
        p.law = std::move(law);
    } else if (p.type == "regularWave") {
        if constexpr (Dim == 2) {
            auto law = std::make_unique<RegularWaveFlap>(d, g);
            p.detail = ", flap, " + law->describe();
            p.law = std::move(law);
        }
    } else if (p.type == "irregularWave" || p.type == "focusedWave") {
        if (p.type == "irregularWave") (void)keys.choice(d, at("spectrum"));
        auto law = std::make_unique<SpectralPiston<Dim>>(d, g);
        p.detail = ", piston, " + law->describe();
        p.law = std::move(law);
    } else if (p.type == "sinusoidal")
        p.law = std::make_unique<Sinusoidal<Dim>>(d, paddleKeys);
    else if (p.type == "table")
        p.law = std::make_unique<Table<Dim>>(d, caseDir, paddleKeys, loadFiles);
    else if constexpr (Dim == 2)
        p.law = std::make_unique<Flap>(d);
    if (const Dictionary* ab = keys.subDictPtr(d, at("activeAbsorption"))) {
        if (!(p.law->stillWaterDepth() > 0) || maker != "piston")
            d.failAt("activeAbsorption",
                     "active absorption needs a piston wave-maker (type regularWave, "
                     "irregularWave or focusedWave with wavemaker piston)");
        p.absorbs = true;
        p.direction = keys.get<Vec<Dim>>(d, at("direction")).normalized();
        p.gaugeDistance = keys.getDimensioned(*ab, at("activeAbsorption/gaugeDistance"), dimLength);
        const double T =
            p.type == "regularWave" ? keys.get<double>(d, at("period")) : keys.get<double>(d, at("peakPeriod"));
        p.driftTime = 10 * T;
        if (ab->found("driftTime")) {
            (void)keys.key(at("activeAbsorption/driftTime"));
            p.driftTime = ab->getDimensioned("driftTime", dimTime);
            if (!(p.driftTime > 0)) ab->failAt("driftTime", "the drift time must be > 0 [s]");
        }
        const bool regular = p.law->regularWaveAbsorptionGain() > 0;
        std::string gain = regular ? "linear" : "shallowWater";
        if (ab->found("gain")) gain = keys.choice(*ab, at("activeAbsorption/gain"));
        if (gain == "linear" && !regular)
            ab->failAt("gain",
                       "linear is a regularWave piston's gain at its own period; a spectral paddle's is "
                       "shallowWater");
        p.gain = gain == "linear" ? p.law->regularWaveAbsorptionGain() : std::sqrt(g / p.law->stillWaterDepth());
        ab->checkUnused();
        p.detail += ", active absorption (gauge " + std::to_string(p.gaugeDistance) + " m in front, gain " + gain +
                    " " + std::to_string(p.gain) + " 1/s)";
    }
    d.checkUnused();
    return p;
}

void readWallMotionKeys(const Dictionary& wallMotion) {
    for (const auto& e : wallMotion.entries()) {
        wallMotion.markUsed(e.keyword());
        (void)readMotionLaw<2>(e.dict(), 9.81, {}, false);
    }
}

}  // namespace

template <int Dim>
std::unique_ptr<MotionLaw<Dim>> makeTranslationLaw(const Dictionary& d, const std::filesystem::path& caseDir,
                                                   const KeyReference& keys, const std::string& prefix,
                                                   bool loadFiles) {
    const LawKeys k{keys, prefix};
    std::unique_ptr<MotionLaw<Dim>> law;
    if (keys.choice(d, prefix + "type") == "sinusoidal")
        law = std::make_unique<Sinusoidal<Dim>>(d, k);
    else
        law = std::make_unique<Table<Dim>>(d, caseDir, k, loadFiles);
    d.checkUnused();
    return law;
}

template std::unique_ptr<MotionLaw<2>> makeTranslationLaw<2>(const Dictionary&, const std::filesystem::path&,
                                                             const KeyReference&, const std::string&, bool);
template std::unique_ptr<MotionLaw<3>> makeTranslationLaw<3>(const Dictionary&, const std::filesystem::path&,
                                                             const KeyReference&, const std::string&, bool);

template <int Dim>
WallMotion<Dim>::WallMotion(const std::filesystem::path& caseDir, ParticleSet<Dim>& particles,
                            const std::filesystem::path& restartFolder) {
    const auto file = caseDir / "constant" / "wallMotion";
    if (!std::filesystem::is_regular_file(file)) return;
    const Dictionary dict = Dictionary::fromFile(file);
    const Dictionary info = Dictionary::fromFile(caseDir / "constant" / "particles" / "particleInfo");
    // Gravity's magnitude from constant/g, read once and only if a wave-maker needs it.
    std::optional<double> gravity;
    auto g = [&] {
        if (!gravity) gravity = readVector<Dim>(Dictionary::fromFile(caseDir / "constant" / "g"), "value").norm();
        return *gravity;
    };
    const Dictionary& regions = info.subDict("regions");
    std::vector<std::string> regionNames = regions.keys();
    lawOfRegion_.assign(regionNames.size(), -1);
    for (const auto& e : dict.entries()) {
        if (!e.isDict()) dict.failAt(e.keyword(), "each moving region is a dictionary { region ...; type ...; }");
        dict.markUsed(e.keyword());
        const Dictionary& d = e.dict();
        ParsedLaw<Dim> parsed = readMotionLaw<Dim>(d, g(), caseDir, true);
        const std::string region = d.getChoice("region", regionNames);
        const Dictionary& r = regions.subDict(region);
        if (r.get<std::string>("kind") != "wall") d.failAt("region", "region '" + region + "' is not a wall region");
        const int index = r.get<int>("index");
        if (index < 0 || index >= static_cast<int>(lawOfRegion_.size())) d.failAt("region", "bad region index");
        std::string detail = parsed.detail;
        laws_.push_back(std::move(parsed.law));
        absorberOfLaw_.push_back(-1);
        if (parsed.absorbs) {
            Absorber a;
            a.name = e.keyword();
            a.law = static_cast<int>(laws_.size()) - 1;
            a.e = parsed.direction;
            a.depth = laws_.back()->stillWaterDepth();
            a.g = g();
            a.gaugeDistance = parsed.gaugeDistance;
            a.driftTime = parsed.driftTime;
            a.gain = parsed.gain;
            absorberOfLaw_.back() = static_cast<int>(absorbers_.size());
            absorbers_.push_back(a);
        }
        lawOfRegion_[index] = static_cast<int>(laws_.size()) - 1;
        names_.push_back(e.keyword() + " (" + parsed.type + ", region " + region + detail + ")");
    }
    // The start positions the laws move from travel with the particles as a field (exact restarts).
    if (!particles.findField("initialPosition")) {
        Field& x0 = particles.addField("initialPosition", FieldType::vector);
        for (int k = 0; k < Dim; ++k) x0.comp[k] = particles.positions().comp[k];
    }
    const Field& x0 = particles.field("initialPosition");
    const IntField& reg = particles.intField("region");
    for (std::size_t i = particles.kindBegin(ParticleKind::wall); i < particles.kindEnd(ParticleKind::wall); ++i) {
        const int law = lawOfRegion_[static_cast<std::size_t>(reg.values[i])];
        if (law < 0) continue;
        Vec<Dim> p;
        for (int k = 0; k < Dim; ++k) p[k] = x0.comp[k][i];
        double v = laws_[static_cast<std::size_t>(law)]->maxSpeed(p);
        if (absorberOfLaw_[static_cast<std::size_t>(law)] >= 0) {
            // The absorber's face: the region's foremost particle along e, half a spacing on; its limit the law's speed.
            Absorber& a = absorbers_[static_cast<std::size_t>(absorberOfLaw_[static_cast<std::size_t>(law)])];
            a.speedLimit = std::max(a.speedLimit, v);
            if (p.dot(a.e) > a.face) a.face = p.dot(a.e), a.lateral = p;
            v *= 2;
        }
        maxSpeed_ = std::max(maxSpeed_, v);
    }
    if (!absorbers_.empty()) {
        const double dx = info.get<double>("spacing");
        for (auto& a : absorbers_) {
            a.face += 0.5 * dx;
            a.lateral -= a.lateral.dot(a.e) * a.e;
        }
    }
    if (!restartFolder.empty() && !absorbers_.empty()) readState(restartFolder / "uniform" / "wallMotion");
}

template <int Dim>
void WallMotion<Dim>::absorb(const FluidScene<Dim>& scene, double t) {
    for (auto& a : absorbers_) {
        const auto& law = *laws_[static_cast<std::size_t>(a.law)];
        Vec<Dim> x, u, acc;
        law.evaluate(t, Vec<Dim>::Zero(), x, u, acc);
        const double moved = x.dot(a.e) + a.correction(t);  // the face's displacement from rest
        const Vec<Dim> gauge = a.lateral + (a.face + moved + a.gaugeDistance) * a.e;
        const double h = surfaceHeights(scene, {gauge}, "wallMotion " + a.name)[0];
        if (std::isnan(a.stillWater)) a.stillWater = h;
        const double eta = h - a.stillWater, target = law.targetElevation(t, moved + a.gaugeDistance);
        double U = -a.gain * (eta - target) - a.correction(t) / a.driftTime;
        U = std::clamp(U, -a.speedLimit, a.speedLimit);
        a.displacement = a.correction(t);
        a.velocity = U;
        a.time = t;
    }
}

template <int Dim>
std::string WallMotion<Dim>::stateDictionary(const std::string& timeName) const {
    std::ostringstream os;
    os << std::setprecision(17);
    os << "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n    location    \"" << timeName
       << "/uniform\";\n    object      wallMotion;\n}\n\n";
    for (const auto& a : absorbers_)
        os << a.name << "\n{\n    stillWater    " << a.stillWater << ";\n    time          " << a.time
           << ";\n    displacement  " << a.displacement << ";\n    velocity      " << a.velocity << ";\n}\n\n";
    return os.str();
}

template <int Dim>
void WallMotion<Dim>::readState(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file))
        throw InputError(file.string() + ": missing: the absorbing paddles' state of the restart folder; restart from "
                                         "a folder written by a run with activeAbsorption, or from time 0");
    const Dictionary dict = Dictionary::fromFile(file);
    for (auto& a : absorbers_) {
        const Dictionary& d = dict.subDict(a.name);
        a.stillWater = d.get<double>("stillWater");
        a.time = d.get<double>("time");
        a.displacement = d.get<double>("displacement");
        a.velocity = d.get<double>("velocity");
    }
}

template <int Dim>
void WallMotion<Dim>::apply(FluidFields<Dim>& f, const ParticleSet<Dim>& particles, double t) const {
    if (laws_.empty()) return;
    const Field& x0f = particles.field("initialPosition");
    const IntField& reg = particles.intField("region");
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.wallBegin), e = static_cast<std::ptrdiff_t>(f.wallEnd);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t w = b; w < e; ++w) {
        const int law = lawOfRegion_[static_cast<std::size_t>(reg.values[w])];
        if (law < 0) continue;
        Vec<Dim> x0, x, u, a;
        for (int k = 0; k < Dim; ++k) x0[k] = x0f.comp[k][w];
        laws_[static_cast<std::size_t>(law)]->evaluate(t, x0, x, u, a);
        if (const int ab = absorberOfLaw_[static_cast<std::size_t>(law)]; ab >= 0) {
            const Absorber& c = absorbers_[static_cast<std::size_t>(ab)];
            x += c.correction(t) * c.e;
            u += c.velocity * c.e;
        }
        for (int k = 0; k < Dim; ++k) f.x[k][w] = x[k], f.u[k][w] = u[k], f.a[k][w] = a[k];
    }
}

template class WallMotion<2>;
template class WallMotion<3>;

}  // namespace op
