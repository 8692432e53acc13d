#include "fluid/functionObjects/WaveReflection.hpp"

#include <cmath>

#include "fluid/functionObjects/WaterGauges.hpp"
#include "fluid/waves/LinearWaveTheory.hpp"
#include "fluid/waves/WaveSeparation.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& waveReflectionKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "waveReflection", "Incident and reflected regular waves, bound and free second harmonics, from a gauge array",
        {"deltaSphFluid", "fsiCoupled"},
        {{.name = "<name>/gauges",
          .type = "list",
          .example = "(1.5 2.5)",
          .units = "m",
          .meaning = "the array's gauges, at least two (Mansard and Funke's spacings for three: L/10, and between L/6 "
                     "and L/3, not L/5 or 3L/10): horizontal positions, (x0 x1 ...) in 2D, ((x y) ...) in 3D"},
         {.name = "<name>/period",
          .type = "scalar",
          .example = "1.2",
          .range = greaterThan(0),
          .units = "s",
          .meaning = "the regular waves' period"},
         {.name = "<name>/depth",
          .type = "scalar",
          .example = "0.4",
          .range = greaterThan(0),
          .units = "m",
          .meaning = "the still-water depth, for the wave numbers"},
         {.name = "<name>/window",
          .type = "scalar",
          .fallback = "4",
          .range = atLeast(1),
          .units = "periods",
          .meaning = "the trailing record each write analyses"},
         {.name = "<name>/direction",
          .type = "vector",
          .example = "(1 0)",
          .meaning = "the incident waves' way; positions along the array are x . direction "
                     "(default +x)",
          .optional = true},
         {.name = "<name>/sampleInterval",
          .type = "scalar",
          .example = "0.03",
          .units = "s",
          .meaning = "the surface's sampling interval, in (0, period/8] (default period/40)",
          .optional = true}},
        constructs<WaveReflection<2>>());
    return reference;
}

}  // namespace

namespace {

// The sampling interval of the record: T/40 unless given, within (0, T/8] so three harmonics are resolved.
double sampleIntervalOf(const Dictionary& dict, double period) {
    const double dt = dict.getDimensionedOrDefault("sampleInterval", dimTime, period / 40);
    if (!(dt > 0) || dt > period / 8)
        dict.failAt("sampleInterval", "the sampling interval must lie in (0, period/8] to resolve three harmonics");
    return dt;
}

}  // namespace

template <int Dim>
WaveReflection<Dim>::WaveReflection(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time),
      period_(waveReflectionKeys().getDimensioned(dict, "<name>/period", dimTime)),
      depth_(waveReflectionKeys().getDimensioned(dict, "<name>/depth", dimLength)),
      windowPeriods_(waveReflectionKeys().get<double>(dict, "<name>/window")),
      record_(dict, period_ > 0 ? sampleIntervalOf(dict, period_) : 1.0) {
    if (!(period_ > 0)) dict.failAt("period", "the wave period must be > 0 [s]");
    if (!(depth_ > 0)) dict.failAt("depth", "the still-water depth must be > 0 [m]");
    Vec<Dim> e = waveReflectionKeys().getOr<Vec<Dim>>(dict, "<name>/direction", Vec<Dim>::Unit(0), {});
    e[Dim - 1] = 0;
    if (e.norm() == 0) dict.failAt("direction", "the direction must have a horizontal component");
    e.normalize();
    if (record_.gauges().size() < 2) dict.failAt("gauges", "a reflection analysis needs at least two gauges");
    for (const auto& g : record_.gauges()) along_.push_back(g.dot(e));
    for (std::size_t a = 0; a < along_.size(); ++a)
        for (std::size_t b = 0; b < a; ++b)
            if (std::abs(along_[a] - along_[b]) == 0)
                dict.failAt("gauges", "two gauges at the same place along the direction of the waves");
}

template <int Dim>
void WaveReflection<Dim>::observe(const Time& time, const FluidScene<Dim>& scene) {
    record_.sample(time, scene, this->name());
}

template <int Dim>
void WaveReflection<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    const double window = windowPeriods_ * period_;
    const std::vector<double>& t = record_.times();
    if (t.empty() || time.value() - t.front() < window) return;
    const double g = scene.gravity.norm();
    const double omega = 2 * M_PI / period_;
    const double k = waves::waveNumber(omega, depth_, g), k2 = waves::waveNumber(2 * omega, depth_, g);
    std::vector<waves::Complex> first, second;
    for (const auto& eta : record_.heights()) {
        const auto A = waves::harmonicFit(t, eta, omega, 3, time.value() - window, time.value());
        first.push_back(A[1]);
        second.push_back(A[2]);
    }
    const waves::WaveSplit s1 = waves::separateWaves(along_, first, {k, -k});
    const double HI = 2 * std::abs(s1.amplitudes[0]), HR = 2 * std::abs(s1.amplitudes[1]);
    double bound = NAN, free = NAN;
    if (along_.size() >= 3) {
        const waves::WaveSplit s2 = waves::separateWaves(along_, second, {2 * k, k2});
        bound = std::abs(s2.amplitudes[0]), free = std::abs(s2.amplitudes[1]);
    }
    if (!file_)
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "reflection.dat",
                      "Time\tincidentHeight\treflectedHeight\treflectionCoefficient\tboundSecondHarmonic\t"
                      "freeSecondHarmonic\tstokesBoundSecondHarmonic\tcondition");
    file_->row(time.value(), HI, HR, HI > 0 ? HR / HI : NAN, bound, free,
               waves::stokesSecondOrderAmplitude(HI, k, depth_), s1.condition);
}

template class WaveReflection<2>;
template class WaveReflection<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<WaveReflection<2>>("waveReflection") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<WaveReflection<3>>("waveReflection");
const bool described = (waveReflectionKeys(), true);
}

}  // namespace op
