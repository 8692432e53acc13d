#pragma once
// One mooring line as a dictionary describes it, for a rigid body (constant/rigidBodies) or a solid
// (constant/solidProperties): the one reader of the line's keys.
//
//   <name> { type linearSpring; anchor (0.2 0); fairlead (0.45 0.3); stiffness 10000; restLength 0.35;
//            damping 0; tensionOnly yes; }                                        // MooringSpring.hpp
//   <name> { type catenary; anchor (2 0); fairlead (0.65 0.3); length 1.6; weight 20; EA 1e6; seabed yes; }
//                                                                                // CatenaryLine.hpp
// The keys are described once, in mooringLineKeys below (deltaSphFluid -doc rigidBodies, sphSolidFoam -doc
// solidProperties), and read through that description.
// The caller reads its own keys of the same dictionary and calls checkUnused.
#include "core/Error.hpp"
#include "core/dictionary/KeyReference.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "fluid/rigid/CatenaryLine.hpp"
#include "fluid/rigid/MooringSpring.hpp"

namespace op {

template <int Dim>
struct MooringLine {
    bool catenary = false;
    MooringSpring<Dim> spring;      // when !catenary
    CatenaryLine<Dim> hangingLine;  // when catenary
    Vec<Dim> fairlead = Vec<Dim>::Zero();  // world, at the start

    // The force on the fairlead's holder with the fairlead at x moving at u, and the line's tension there.
    Vec<Dim> forceAt(const Vec<Dim>& x, const Vec<Dim>& u, double* tension = nullptr) const {
        if (catenary) return hangingLine.forceAt(x, tension);
        if (tension) *tension = spring.tensionAt(x, u);
        return spring.forceAt(x, u);
    }
};

// The line's keys as a key reference describes them, under `prefix` ("moorings/<line>/"); readMooringLine reads
// them through that reference.
inline std::vector<KeyDescription> mooringLineKeys(const std::string& prefix) {
    const std::string spring = "linearSpring", catenary = "catenary";
    return {
        {.name = prefix + "type",
         .type = "word",
         .fallback = "linearSpring",
         .choices = {"catenary", "linearSpring"},
         .meaning = "linearSpring: a spring from anchor to fairlead; catenary: a quasi-static hanging line "
                    "(needs gravity)"},
        {.name = prefix + "anchor", .type = "vector", .example = "(-2 0)", .units = "m", .meaning = "the anchor"},
        {.name = prefix + "fairlead",
         .type = "vector",
         .example = "(-0.25 0.45)",
         .units = "m",
         .meaning = "where the line holds the body, at the start"},
        {.name = prefix + "stiffness",
         .type = "scalar",
         .example = "50",
         .range = greaterThan(0),
         .units = "N/m",
         .meaning = "k (2D: per metre of span)",
         .onlyWith = spring},
        {.name = prefix + "restLength",
         .type = "scalar",
         .example = "1.8",
         .range = atLeast(0),
         .units = "m",
         .meaning = "L0 (default: the start length |fairlead - anchor|)",
         .optional = true,
         .onlyWith = spring},
        {.name = prefix + "damping",
         .type = "scalar",
         .fallback = "0",
         .range = atLeast(0),
         .units = "N s/m",
         .meaning = "c along the line",
         .onlyWith = spring},
        {.name = prefix + "tensionOnly",
         .type = "switch",
         .fallback = "yes",
         .meaning = "the line goes slack instead of pushing",
         .onlyWith = spring},
        {.name = prefix + "length",
         .type = "scalar",
         .example = "2.4",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "the unstretched length",
         .onlyWith = catenary},
        {.name = prefix + "weight",
         .type = "scalar",
         .example = "2",
         .range = greaterThan(0),
         .units = "N/m",
         .meaning = "the submerged weight per metre (2D: per metre of span too)",
         .onlyWith = catenary},
        {.name = prefix + "EA",
         .type = "scalar",
         .example = "1e5",
         .range = greaterThan(0),
         .units = "N",
         .meaning = "the axial stiffness (2D: per metre of span)",
         .onlyWith = catenary},
        {.name = prefix + "seabed",
         .type = "switch",
         .fallback = "yes",
         .meaning = "the anchor lies on a seabed the line can rest on",
         .onlyWith = catenary},
    };
}

// Reads a line's keys through `keys`, which describes them under `prefix` (mooringLineKeys(prefix)).
template <int Dim>
MooringLine<Dim> readMooringLine(const Dictionary& md, const Vec<Dim>& gravity, const KeyReference& keys,
                                 const std::string& prefix) {
    MooringLine<Dim> line;
    line.catenary = keys.choice(md, prefix + "type") == "catenary";
    const Vec<Dim> anchor = keys.get<Vec<Dim>>(md, prefix + "anchor");
    line.fairlead = keys.get<Vec<Dim>>(md, prefix + "fairlead");
    if (line.catenary) {
        if (gravity.norm() == 0)
            md.failAt("type", "a catenary line hangs under gravity, and there is none here (constant/g is zero, or "
                              "the solver has no gravity: sphSolidFoam); use type linearSpring");
        CatenaryLine<Dim>& c = line.hangingLine;
        c.anchor = anchor;
        c.fairlead = line.fairlead;
        c.length = keys.get<double>(md, prefix + "length");
        c.weight = keys.get<double>(md, prefix + "weight");
        c.EA = keys.get<double>(md, prefix + "EA");
        c.seabed = keys.get<bool>(md, prefix + "seabed");
        c.up = -gravity.normalized();
    } else {
        MooringSpring<Dim>& s = line.spring;
        s.anchor = anchor;
        s.fairlead = line.fairlead;
        s.stiffness = keys.get<double>(md, prefix + "stiffness");
        s.restLength = md.found("restLength") ? keys.require<double>(md, prefix + "restLength", atLeast(0))
                                              : (line.fairlead - anchor).norm();
        s.damping = keys.get<double>(md, prefix + "damping");
        s.tensionOnly = keys.get<bool>(md, prefix + "tensionOnly");
    }
    return line;
}

}  // namespace op
