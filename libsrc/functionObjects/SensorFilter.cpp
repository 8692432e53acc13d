#include "functionObjects/SensorFilter.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

// The keys the constructor below reads, as the reference of an object with a sensor describes them.
std::vector<KeyDescription> sensorFilterKeys(const std::string& prefix) {
    return {
        {.name = prefix + "/type",
         .type = "word",
         .example = "movingAverage",
         .choices = {"none", "firstOrder", "movingAverage"},
         .meaning = "the sensor's response, applied to every time step's sample: a first-order low-pass (an RC "
                    "filter), or a causal moving average, as SPH papers filter their pressure sensors"},
        {.name = prefix + "/cutoffFrequency",
         .type = "scalar",
         .example = "100",
         .range = greaterThan(0),
         .units = "Hz",
         .meaning = "the low-pass's -3 dB frequency, 1 / (2 pi tau)",
         .onlyWith = "firstOrder"},
        {.name = prefix + "/window",
         .type = "scalar",
         .example = "0.01",
         .range = greaterThan(0),
         .units = "s",
         .meaning = "the moving average's length",
         .onlyWith = "movingAverage"},
    };
}

SensorFilter::SensorFilter(const Dictionary& dict, std::size_t nChannels) : n_(nChannels) {
    const std::string type = dict.getChoice("type", {"none", "firstOrder", "movingAverage"});
    if (type == "firstOrder") {
        type_ = Type::firstOrder;
        cutoff_ = dict.getDimensioned("cutoffFrequency", dimFrequency);
        if (!(cutoff_ > 0)) dict.failAt("cutoffFrequency", "the cutoff frequency must be > 0 [Hz]");
        tau_ = 1 / (2 * std::numbers::pi * cutoff_);
    } else if (type == "movingAverage") {
        type_ = Type::movingAverage;
        window_ = dict.getDimensioned("window", dimTime);
        if (!(window_ > 0)) dict.failAt("window", "the averaging window must be > 0 [s]");
    }
}

SensorFilter::SensorFilter(Type type, double parameter, std::size_t nChannels) : type_(type), n_(nChannels) {
    if (type == Type::firstOrder) {
        cutoff_ = parameter;
        tau_ = 1 / (2 * std::numbers::pi * cutoff_);
    } else if (type == Type::movingAverage)
        window_ = parameter;
}

void SensorFilter::add(double t, const std::vector<double>& x) {
    if (!started_) {
        started_ = true;
        tFirst_ = tLast_ = t;
        xLast_ = y_ = x;
        if (type_ == Type::movingAverage) history_.push_back({t, x});
        return;
    }
    const double h = t - tLast_;
    if (h <= 0) {  // a repeated sample (the same time fed twice) changes nothing
        return;
    }
    switch (type_) {
        case Type::none:
            y_ = x;
            break;
        case Type::firstOrder: {
            // Exact for x linear from xLast_ to x over h.
            const double a = std::exp(-h / tau_);
            const double b = 1 - tau_ / h * (1 - a);
            for (std::size_t c = 0; c < n_; ++c) y_[c] = a * y_[c] + (1 - a) * xLast_[c] + b * (x[c] - xLast_[c]);
            break;
        }
        case Type::movingAverage: {
            history_.push_back({t, x});
            const double from = std::max(tFirst_, t - window_);
            while (history_.size() > 2 && history_[1].t <= from) history_.pop_front();
            // Trapezoids of the piecewise-linear signal over [from, t], the first one clipped at `from`.
            std::vector<double> sum(n_, 0.0);
            for (std::size_t k = 0; k + 1 < history_.size(); ++k) {
                const Sample& p = history_[k];
                const Sample& q = history_[k + 1];
                const double t0 = std::max(p.t, from);
                if (q.t <= t0) continue;
                const double s0 = (t0 - p.t) / (q.t - p.t);
                for (std::size_t c = 0; c < n_; ++c) {
                    const double x0 = p.x[c] + s0 * (q.x[c] - p.x[c]);
                    sum[c] += 0.5 * (x0 + q.x[c]) * (q.t - t0);
                }
            }
            const double span = t - from;
            for (std::size_t c = 0; c < n_; ++c) y_[c] = sum[c] / span;
            break;
        }
    }
    tLast_ = t;
    xLast_ = x;
}

std::string SensorFilter::describe() const {
    std::ostringstream s;
    switch (type_) {
        case Type::none: s << "none"; break;
        case Type::firstOrder: s << "first-order low-pass, cutoff " << cutoff_ << " Hz (time constant " << tau_ << " s)"; break;
        case Type::movingAverage: s << "causal moving average over " << window_ << " s"; break;
    }
    return s.str();
}

}  // namespace op
