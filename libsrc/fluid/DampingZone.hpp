#pragma once
// Damping zones (sponge layers) that absorb waves at the end of a flume: within a zone the fluid's velocity is
// relaxed towards zero at a rate that grows smoothly from its start to its end,
//   u <- u exp(-beta xi^n dt),   xi = (x - start) . e / |end - start| clipped to [0, 1],   e = (end - start)/|..|,
// after every time step; beyond `end` the full rate beta applies. The exponential is the exact solution of
// du/dt = -beta xi^n u over the step, so no strength or step makes it unstable. From constant/fluidProperties:
//
//   damping
//   {
//       farEnd { start (3 0); end (4 0); strength 10; exponent 2; }   // beta [1/s]; n (default 2)
//   }
//
// A zone one or two wavelengths long with beta of a few wave frequencies absorbs most of a regular wave; how much
// is measured, not assumed (issue 17's reflection analysis).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"
#include "fluid/FluidFields.hpp"

namespace op {

struct DampingZone {
    std::string name;
    std::array<double, 3> start{}, end{};
    double strength = 0;  // beta [1/s]
    double exponent = 2;  // n
};

// The keys of fluidProperties' damping { }, described here beside the code that reads them; fluidPropertiesKeys()
// (FluidSetup.cpp) holds them with the file's other keys.
inline std::vector<KeyDescription> dampingZoneKeys() {
    return {
        {.name = "damping",
         .type = "dictionary",
         .meaning = "wave-absorbing zones at the ends of a flume, each a sub-dictionary named as you like",
         .optional = true},
        {.name = "damping/<zone>",
         .type = "dictionary",
         .example = "farEnd",
         .meaning = "the fluid's velocity relaxed towards zero, at a rate growing from start to end"},
        {.name = "damping/<zone>/start",
         .type = "vector",
         .example = "(3 0)",
         .units = "m",
         .meaning = "where the zone begins (rate 0)"},
        {.name = "damping/<zone>/end",
         .type = "vector",
         .example = "(4 0)",
         .units = "m",
         .meaning = "where the full rate is reached (and holds beyond)"},
        {.name = "damping/<zone>/strength",
         .type = "scalar",
         .example = "10",
         .range = atLeast(0),
         .units = "1/s",
         .meaning = "the full rate beta: u <- u exp(-beta xi^n dt)"},
        {.name = "damping/<zone>/exponent",
         .type = "scalar",
         .fallback = "2",
         .range = between(0, 10),
         .units = "-",
         .meaning = "n, how the rate grows along the zone"},
    };
}

const KeyReference& fluidPropertiesKeys();  // FluidSetup.cpp

// The zones of a `damping { }` dictionary (Dim components per point); errors name the file, line and key.
template <int Dim>
std::vector<DampingZone> readDampingZones(const Dictionary& damping) {
    const KeyReference& keys = fluidPropertiesKeys();
    std::vector<DampingZone> zones;
    for (const auto& e : damping.entries()) {
        if (!e.isDict())
            damping.failAt(e.keyword(), "each damping zone is a dictionary { start ...; end ...; strength ...; }");
        damping.markUsed(e.keyword());
        const Dictionary& d = e.dict();
        DampingZone z;
        z.name = e.keyword();
        const Vec<Dim> s = keys.get<Vec<Dim>>(d, "damping/<zone>/start"),
                       t = keys.get<Vec<Dim>>(d, "damping/<zone>/end");
        if ((t - s).norm() == 0) d.failAt("end", "a damping zone's end must differ from its start");
        for (int k = 0; k < Dim; ++k) z.start[k] = s[k], z.end[k] = t[k];
        z.strength = keys.getDimensioned(d, "damping/<zone>/strength", dimFrequency);
        if (!std::isfinite(z.strength)) d.failAt("strength", "the damping rate must be finite [1/s]");
        z.exponent = keys.get<double>(d, "damping/<zone>/exponent");
        d.checkUnused();
        zones.push_back(z);
    }
    return zones;
}

// Relaxes the fluid particles' velocities in every zone over a step dt.
template <int Dim>
void applyDamping(FluidFields<Dim>& f, const std::vector<DampingZone>& zones, double dt) {
    for (const auto& z : zones) {
        Vec<Dim> s, e;
        for (int k = 0; k < Dim; ++k) s[k] = z.start[k], e[k] = z.end[k] - z.start[k];
        const double length = e.norm();
        e /= length;
        const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.fluidBegin), n = static_cast<std::ptrdiff_t>(f.fluidEnd);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = b; i < n; ++i) {
            double along = 0;
            for (int k = 0; k < Dim; ++k) along += (f.x[k][i] - s[k]) * e[k];
            if (along <= 0) continue;
            const double xi = std::min(along / length, 1.0);
            const double factor = std::exp(-z.strength * std::pow(xi, z.exponent) * dt);
            for (int k = 0; k < Dim; ++k) f.u[k][i] *= factor;
        }
    }
}

}  // namespace op
