#include "solid/constitutive/HardeningCurve.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "core/Vector.hpp"

namespace op {

namespace {

// Empty string when the table is valid, else what is wrong with it.
std::string tableProblem(const std::vector<HardeningCurve::Row>& rows) {
    if (rows.empty()) return "the hardening table needs at least one row (yieldStress hardeningRate)";
    std::ostringstream msg;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (!(rows[k].stress > 0)) {
            msg << "row " << k + 1 << ": the stress must be positive";
            return msg.str();
        }
        if (k > 0 && !(rows[k].stress > rows[k - 1].stress)) {
            msg << "row " << k + 1 << ": the stresses must increase from row to row";
            return msg.str();
        }
        const bool last = k + 1 == rows.size();
        if (last ? !(rows[k].rate >= 0) : !(rows[k].rate > 0)) {
            msg << "row " << k + 1 << ": the hardening rate must be "
                << (last ? "non-negative" : "positive (the next row's stress could never be reached)");
            return msg.str();
        }
    }
    return {};
}

}  // namespace

HardeningCurve::HardeningCurve(std::vector<Row> rows) : rows_(std::move(rows)) {
    if (const std::string problem = tableProblem(rows_); !problem.empty()) throw InputError(problem);
    double strain = 0;
    for (std::size_t k = 0; k < rows_.size(); ++k) {
        const bool last = k + 1 == rows_.size();
        const double end = last ? std::numeric_limits<double>::infinity()
                                : strain + (rows_[k + 1].stress - rows_[k].stress) / rows_[k].rate;
        segments_.push_back({rows_[k].stress, rows_[k].rate, strain, end});
        strain = end;
    }
}

HardeningCurve HardeningCurve::read(const Dictionary& dict, const std::string& key) {
    const auto pairs = dict.get<std::vector<Vec2>>(key);
    std::vector<Row> rows;
    for (const auto& p : pairs) rows.push_back({p[0], p[1]});
    if (const std::string problem = tableProblem(rows); !problem.empty()) dict.failAt(key, problem);
    return HardeningCurve(std::move(rows));
}

const HardeningCurve::Segment& HardeningCurve::segment(double plasticStrain) const {
    const auto it = std::upper_bound(segments_.begin(), segments_.end(), plasticStrain,
                                     [](double e, const Segment& s) { return e < s.strainEnd; });
    return it == segments_.end() ? segments_.back() : *it;
}

double HardeningCurve::yieldStress(double plasticStrain) const {
    const Segment& s = segment(plasticStrain);
    return s.yieldStress + s.rate * (plasticStrain - s.strainBegin);
}

}  // namespace op
