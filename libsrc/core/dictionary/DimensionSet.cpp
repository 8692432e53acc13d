#include "core/dictionary/DimensionSet.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/dictionary/Tokenizer.hpp"

namespace op {

namespace {
// Exponents come from small integers or simple fractions, so a loose tolerance is safe.
constexpr double tolerance = 1e-10;

std::string formatExponent(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}
}  // namespace

DimensionSet DimensionSet::fromExponents(const std::vector<double>& x) {
    if (x.size() != 5 && x.size() != 7)
        throw InputError("a dimension set needs 5 or 7 exponents [kg m s K mol A cd], found " +
                         std::to_string(x.size()));
    DimensionSet d;
    for (std::size_t i = 0; i < x.size(); ++i) d.e_[i] = x[i];
    return d;
}

DimensionSet DimensionSet::parse(const std::string& text) {
    auto name = std::make_shared<const std::string>("<dimensions>");
    std::vector<Token> tokens = tokenize(text, name);
    std::vector<double> x;
    bool ok = tokens.size() >= 2 && tokens.front().isPunct('[') && tokens.back().isPunct(']');
    for (std::size_t i = 1; ok && i + 1 < tokens.size(); ++i) {
        if (!tokens[i].isNumber())
            ok = false;
        else
            x.push_back(tokens[i].number);
    }
    if (!ok) throw InputError("expected a dimension set such as [0 1 -1 0 0 0 0], found '" + text + "'");
    return fromExponents(x);
}

bool DimensionSet::operator==(const DimensionSet& o) const {
    for (int i = 0; i < nBase; ++i)
        if (std::abs(e_[i] - o.e_[i]) > tolerance) return false;
    return true;
}

DimensionSet DimensionSet::operator*(const DimensionSet& o) const {
    DimensionSet d;
    for (int i = 0; i < nBase; ++i) d.e_[i] = e_[i] + o.e_[i];
    return d;
}

DimensionSet DimensionSet::operator/(const DimensionSet& o) const {
    DimensionSet d;
    for (int i = 0; i < nBase; ++i) d.e_[i] = e_[i] - o.e_[i];
    return d;
}

DimensionSet pow(const DimensionSet& d, double p) {
    std::vector<double> x(DimensionSet::nBase);
    for (int i = 0; i < DimensionSet::nBase; ++i) x[static_cast<std::size_t>(i)] = d[i] * p;
    return DimensionSet::fromExponents(x);
}

std::string DimensionSet::toString() const {
    std::string s = "[";
    for (int i = 0; i < nBase; ++i) s += (i ? " " : "") + formatExponent(e_[i]);
    return s + "]";
}

std::string DimensionSet::units() const {
    static const char* names[nBase] = {"kg", "m", "s", "K", "mol", "A", "cd"};
    std::string s;
    for (int i = 0; i < nBase; ++i) {
        if (std::abs(e_[i]) <= tolerance) continue;
        if (!s.empty()) s += ' ';
        s += names[i];
        if (std::abs(e_[i] - 1) > tolerance) s += "^" + formatExponent(e_[i]);
    }
    return s.empty() ? "dimensionless" : s;
}

}  // namespace op
