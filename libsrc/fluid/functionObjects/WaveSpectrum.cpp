#include "fluid/functionObjects/WaveSpectrum.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "fluid/functionObjects/WaterGauges.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& waveSpectrumKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "waveSpectrum", "The free surface's spectrum at gauges: Hm0, Tp, Tm01, Tm02 and the smoothed periodogram",
        {"deltaSphFluid", "fsiCoupled"},
        {{.name = "<name>/gauges",
          .type = "list",
          .example = "(1.5 2.5)",
          .units = "m",
          .meaning = "the gauges: horizontal positions, (x0 x1 ...) in 2D, ((x y) ...) in 3D"},
         {.name = "<name>/analysisStart",
          .type = "scalar",
          .fallback = "0",
          .units = "s",
          .meaning = "the record starts here (once the sea is in)"},
         {.name = "<name>/sampleInterval",
          .type = "scalar",
          .fallback = "0.02",
          .range = greaterThan(0),
          .units = "s",
          .meaning = "the surface's sampling interval"},
         {.name = "<name>/bandWidth",
          .type = "integer",
          .fallback = "5",
          .range = between(1, 1000),
          .meaning = "adjacent frequencies averaged to smooth the periodogram"}},
        constructs<WaveSpectrum<2>>());
    return reference;
}

}  // namespace

SpectrumSummary waveSpectrumOf(const std::vector<double>& t, const std::vector<double>& eta, double dt, int bandWidth) {
    SpectrumSummary s;
    if (t.size() < 4 || t.back() - t.front() < 4 * dt) return s;
    // Resample onto t0 + n dt, linearly between the samples (which the solver's steps place up to a step late).
    const auto n = static_cast<std::size_t>(std::floor((t.back() - t.front()) / dt)) + 1;
    std::vector<double> y(n);
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double ti = t.front() + static_cast<double>(i) * dt;
        while (k + 2 < t.size() && t[k + 1] < ti) ++k;
        const double w = t[k + 1] > t[k] ? std::clamp((ti - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0) : 0.0;
        y[i] = (1 - w) * eta[k] + w * eta[k + 1];
    }
    double mean = 0;
    for (double v : y) mean += v;
    mean /= static_cast<double>(n);
    double m0 = 0;
    for (double& v : y) v -= mean, m0 += v * v;
    m0 /= static_cast<double>(n);
    // The periodogram at f_j = j / (n dt), j = 1 .. n/2 (direct DFT: records of a few thousand samples).
    const std::size_t half = n / 2;
    const double df = 1 / (static_cast<double>(n) * dt);
    std::vector<double> raw(half + 1, 0.0);
    for (std::size_t j = 1; j <= half; ++j) {
        double re = 0, im = 0;
        const double w = 2 * M_PI * static_cast<double>(j) / static_cast<double>(n);
        // e^{-i w i} by rotation, re-anchored every 256 samples to keep the recurrence's round-off down
        const double cw = std::cos(w), sw = std::sin(w);
        double c = 1, sn = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (i % 256 == 0) c = std::cos(w * static_cast<double>(i)), sn = std::sin(w * static_cast<double>(i));
            re += y[i] * c;
            im -= y[i] * sn;
            const double cNext = c * cw - sn * sw;
            sn = sn * cw + c * sw;
            c = cNext;
        }
        raw[j] = 2 * (re * re + im * im) * dt / static_cast<double>(n);  // one-sided, sum S df = variance
    }
    if (n % 2 == 0) raw[half] *= 0.5;  // the Nyquist bin is not doubled
    double m1 = 0, m2 = 0;
    for (std::size_t j = 1; j <= half; ++j) {
        const double f = static_cast<double>(j) * df;
        m1 += f * raw[j] * df;
        m2 += f * f * raw[j] * df;
    }
    s.Hm0 = 4 * std::sqrt(m0);
    s.Tm01 = m1 > 0 ? m0 / m1 : 0;
    s.Tm02 = m2 > 0 ? std::sqrt(m0 / m2) : 0;
    // Band averages of bandWidth bins.
    const auto b = static_cast<std::size_t>(std::max(1, bandWidth));
    for (std::size_t j = 1; j + b - 1 <= half; j += b) {
        double sum = 0, fsum = 0;
        for (std::size_t q = j; q < j + b; ++q) sum += raw[q], fsum += static_cast<double>(q) * df;
        s.frequency.push_back(fsum / static_cast<double>(b));
        s.density.push_back(sum / static_cast<double>(b));
    }
    // The peak between bands: a parabola through the largest band and its neighbours (the bands are b df wide, a
    // tenth of fp or more on short records, too coarse to read Tp from the band centre alone).
    const auto& S = s.density;
    const std::size_t p = static_cast<std::size_t>(std::max_element(S.begin(), S.end()) - S.begin());
    double fp = s.frequency[p];
    if (p > 0 && p + 1 < S.size()) {
        const double curvature = S[p - 1] - 2 * S[p] + S[p + 1];
        if (curvature < 0) fp += 0.5 * (S[p - 1] - S[p + 1]) / curvature * (s.frequency[p + 1] - s.frequency[p]);
    }
    s.Tp = 1 / fp;
    return s;
}

template <int Dim>
WaveSpectrum<Dim>::WaveSpectrum(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time),
      start_(waveSpectrumKeys().getDimensioned(dict, "<name>/analysisStart", dimTime)),
      sampleInterval_(waveSpectrumKeys().getDimensioned(dict, "<name>/sampleInterval", dimTime)),
      bandWidth_(waveSpectrumKeys().get<int>(dict, "<name>/bandWidth")),
      record_(dict, sampleInterval_ > 0 ? sampleInterval_ : 1.0, start_) {
    if (!(sampleInterval_ > 0)) dict.failAt("sampleInterval", "the sampling interval must be > 0 [s]");
}

template <int Dim>
void WaveSpectrum<Dim>::observe(const Time& time, const FluidScene<Dim>& scene) {
    record_.sample(time, scene, this->name());
}

template <int Dim>
void WaveSpectrum<Dim>::execute(const Time& time, const FluidScene<Dim>&) {
    std::vector<SpectrumSummary> s;
    const std::vector<double>& t = record_.times();
    for (const auto& eta : record_.heights()) s.push_back(waveSpectrumOf(t, eta, sampleInterval_, bandWidth_));
    if (s.front().frequency.empty()) return;  // too short a record yet
    if (!file_) {
        std::string head = "Time";
        for (std::size_t g = 0; g < record_.gauges().size(); ++g) {
            const std::string i = std::to_string(g);
            head += "\tHm0_" + i + "\tTp_" + i + "\tTm01_" + i + "\tTm02_" + i;
        }
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "waveSpectrum.dat", head);
    }
    std::ostream& out = file_->stream();
    out << time.value();
    for (const auto& x : s) out << '\t' << x.Hm0 << '\t' << x.Tp << '\t' << x.Tm01 << '\t' << x.Tm02;
    out << '\n';
    out.flush();
    // The latest spectrum, written whole to a temporary file and renamed, so a reader never sees half of it.
    const auto path = file_->path().parent_path() / "spectrum.dat";
    const auto tmp = path.string() + ".tmp";
    {
        std::ofstream sp(tmp);
        sp.precision(8);
        sp << "# f [Hz]";
        for (std::size_t g = 0; g < record_.gauges().size(); ++g) sp << "\tS_" << g << " [m^2/Hz]";
        sp << "\n# record " << t.front() << " to " << t.back() << " s\n";
        for (std::size_t j = 0; j < s.front().frequency.size(); ++j) {
            sp << s.front().frequency[j];
            for (const auto& x : s) sp << '\t' << x.density[j];
            sp << '\n';
        }
    }
    std::filesystem::rename(tmp, path);
}

template class WaveSpectrum<2>;
template class WaveSpectrum<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<WaveSpectrum<2>>("waveSpectrum") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<WaveSpectrum<3>>("waveSpectrum");
const bool described = (waveSpectrumKeys(), true);
}

}  // namespace op
