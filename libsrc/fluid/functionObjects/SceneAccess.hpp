#pragma once
// Small helpers the fluid function objects share: a field looked up with an error that names the function object
// and the fields present, and points written as OpenFOAM writes them in file headers, "(x y)".
#include <sstream>
#include <string>

#include "core/Error.hpp"
#include "core/Vector.hpp"
#include "particles/ParticleSet.hpp"

namespace op {

template <int Dim>
const Field& requireField(const ParticleSet<Dim>& ps, const std::string& field, const std::string& objectName) {
    if (const Field* f = ps.findField(field)) return *f;
    std::string present;
    for (const auto& g : ps.fields()) present += " " + g.name;
    throw InputError("function object '" + objectName + "': no particle field '" + field +
                     "'; the fields are:" + present);
}

template <class V>
std::string formatPoint(const V& x) {
    std::ostringstream s;
    s.precision(10);
    s << '(';
    for (int d = 0; d < static_cast<int>(x.size()); ++d) s << (d ? " " : "") << x[d];
    s << ')';
    return s.str();
}

}  // namespace op
