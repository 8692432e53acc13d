#include "solid/SolidMooring.hpp"

#include <limits>

#include "core/Error.hpp"
#include "solid/SolidPropertiesKeys.hpp"

namespace op {

std::vector<KeyDescription> solidMooringKeys() {
    std::vector<KeyDescription> keys{
        // a default of no lines (not `optional`), so that the annotated file shows both kinds of line, the
        // default's with the optional parts left out and the other with them
        {.name = "moorings",
         .type = "dictionary",
         .fallback = "{}",
         .meaning = "mooring lines on the solid, each a sub-dictionary named as you like (default: none; the "
                    "line the annotated file shows is an example)"},
        {.name = "moorings/<line>", .type = "dictionary", .example = "left", .meaning = "one line"},
    };
    for (KeyDescription& k : mooringLineKeys("moorings/<line>/")) keys.push_back(std::move(k));
    keys.push_back({.name = "moorings/<line>/radius",
                    .type = "scalar",
                    .fallback = "0",
                    .range = atLeast(0),
                    .units = "m",
                    .meaning = "the line holds the solid particles within this distance of the fairlead at the "
                               "start (0: the nearest particle only)"});
    return keys;
}

template <int Dim>
std::vector<SolidMooring<Dim>> readSolidMoorings(const Dictionary& solidProperties, const Vec<Dim>& gravity) {
    std::vector<SolidMooring<Dim>> out;
    const KeyReference& keys = solidPropertiesKeys();
    const Dictionary* moorings = keys.subDictPtr(solidProperties, "moorings");
    if (!moorings) return out;
    for (const auto& e : moorings->entries()) {
        if (!e.isDict()) moorings->failAt(e.keyword(), "each mooring line is a dictionary { anchor ...; fairlead ...; }");
        moorings->markUsed(e.keyword());
        const Dictionary& md = e.dict();
        SolidMooring<Dim> m;
        m.name = e.keyword();
        m.line = readMooringLine<Dim>(md, gravity, keys, "moorings/<line>/");
        m.radius = keys.get<double>(md, "moorings/<line>/radius");
        md.checkUnused();
        out.push_back(std::move(m));
    }
    return out;
}

template <int Dim>
void attachSolidMoorings(const std::vector<SolidMooring<Dim>>& moorings, ParticleSet<Dim>& particles) {
    if (moorings.empty()) return;
    if (particles.findIntField("mooringLine")) return;  // a restart: the written attachment
    auto& line = particles.addIntField("mooringLine", -1).values;
    const auto& constraint = particles.intField("constraint").values;
    for (std::size_t l = 0; l < moorings.size(); ++l) {
        const SolidMooring<Dim>& m = moorings[l];
        std::size_t nearest = particles.size(), held = 0;
        double best = std::numeric_limits<double>::max();
        for (std::size_t i = 0; i < particles.size(); ++i) {
            if (constraint[i] >= 0) continue;
            Vec<Dim> x;
            for (int d = 0; d < Dim; ++d) x[d] = particles.x(d)[i];
            const double r = (x - m.line.fairlead).norm();
            if (r < best) best = r, nearest = i;
            if (m.radius > 0 && r <= m.radius) {
                if (line[i] >= 0)
                    throw InputError("constant/solidProperties: moorings: lines '" +
                                     moorings[static_cast<std::size_t>(line[i])].name + "' and '" + m.name +
                                     "' both hold particle " + std::to_string(particles.ids()[i]) +
                                     "; move their fairleads apart or give smaller radii");
                line[i] = static_cast<std::int64_t>(l), ++held;
            }
        }
        if (held == 0 && nearest < particles.size()) {
            if (line[nearest] >= 0)
                throw InputError("constant/solidProperties: moorings: lines '" +
                                 moorings[static_cast<std::size_t>(line[nearest])].name + "' and '" + m.name +
                                 "' have the same nearest particle; move their fairleads apart");
            line[nearest] = static_cast<std::int64_t>(l), ++held;
        }
        if (held == 0)
            throw InputError("constant/solidProperties: moorings: line '" + m.name +
                             "' finds no free solid particle to hold");
    }
}

template <int Dim>
void evaluateSolidMoorings(std::vector<SolidMooring<Dim>>& moorings, const ParticleSet<Dim>& particles) {
    if (moorings.empty()) return;
    const auto& line = particles.intField("mooringLine").values;
    const Field& m = particles.field("mass");
    const Field& u = particles.field("velocity");
    for (auto& ml : moorings) ml.mass = 0, ml.fairlead.setZero(), ml.velocity.setZero();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (line[i] < 0) continue;
        SolidMooring<Dim>& ml = moorings[static_cast<std::size_t>(line[i])];
        ml.mass += m(i);
        for (int d = 0; d < Dim; ++d) ml.fairlead[d] += m(i) * particles.x(d)[i], ml.velocity[d] += m(i) * u(i, d);
    }
    for (auto& ml : moorings) {
        ml.fairlead /= ml.mass, ml.velocity /= ml.mass;
        ml.line.hangingLine.last = {};  // the same start for Newton at every evaluation: restarts are exact
        ml.force = ml.line.forceAt(ml.fairlead, ml.velocity, &ml.tension);
    }
}

template <int Dim>
void applySolidMoorings(std::vector<SolidMooring<Dim>>& moorings, ParticleSet<Dim>& particles) {
    if (moorings.empty()) return;
    evaluateSolidMoorings(moorings, particles);
    const auto& line = particles.intField("mooringLine").values;
    Field& a = particles.field("acceleration");
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (line[i] < 0) continue;
        const SolidMooring<Dim>& ml = moorings[static_cast<std::size_t>(line[i])];
        for (int d = 0; d < Dim; ++d) a(i, d) += ml.force[d] / ml.mass;
    }
}

template std::vector<SolidMooring<2>> readSolidMoorings<2>(const Dictionary&, const Vec<2>&);
template std::vector<SolidMooring<3>> readSolidMoorings<3>(const Dictionary&, const Vec<3>&);
template void attachSolidMoorings<2>(const std::vector<SolidMooring<2>>&, ParticleSet<2>&);
template void attachSolidMoorings<3>(const std::vector<SolidMooring<3>>&, ParticleSet<3>&);
template void evaluateSolidMoorings<2>(std::vector<SolidMooring<2>>&, const ParticleSet<2>&);
template void evaluateSolidMoorings<3>(std::vector<SolidMooring<3>>&, const ParticleSet<3>&);
template void applySolidMoorings<2>(std::vector<SolidMooring<2>>&, ParticleSet<2>&);
template void applySolidMoorings<3>(std::vector<SolidMooring<3>>&, ParticleSet<3>&);

}  // namespace op
