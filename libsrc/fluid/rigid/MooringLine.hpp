#pragma once
// One mooring line as a dictionary describes it, for a rigid body (constant/rigidBodies) or a solid
// (constant/solidProperties): the one reader of the line's keys.
//
//   <name> { type linearSpring; anchor (0.2 0); fairlead (0.45 0.3); stiffness 10000; restLength 0.35;
//            damping 0; tensionOnly yes; }                                        // MooringSpring.hpp
//   <name> { type catenary; anchor (2 0); fairlead (0.65 0.3); length 1.6; weight 20; EA 1e6; seabed yes; }
//                                                                                // CatenaryLine.hpp
//   type        linearSpring (default) or catenary
//   anchor      world point [m]
//   fairlead    world point at the start [m]: where the line holds the body
//   stiffness   k [N/m; 2D: N/m per metre of span] (linearSpring)
//   restLength  L0 [m], default the start length |fairlead - anchor| (linearSpring)
//   damping     c [N s/m] along the line, default 0 (linearSpring)
//   tensionOnly yes (default): the line goes slack instead of pushing (linearSpring)
//   length      unstretched length L [m] (catenary)
//   weight      submerged weight per metre w [N/m; 2D per metre of span too] (catenary; needs constant/g)
//   EA          axial stiffness [N; 2D per metre of span] (catenary)
//   seabed      yes (default): the anchor lies on a seabed the line can rest on (catenary)
// The caller reads its own keys of the same dictionary and calls checkUnused.
#include "core/Error.hpp"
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

template <int Dim>
MooringLine<Dim> readMooringLine(const Dictionary& md, const Vec<Dim>& gravity) {
    MooringLine<Dim> line;
    line.catenary = md.getChoice("type", {"linearSpring", "catenary"}, "linearSpring") == "catenary";
    const Vec<Dim> anchor = md.get<Vec<Dim>>("anchor");
    line.fairlead = md.get<Vec<Dim>>("fairlead");
    if (line.catenary) {
        if (gravity.norm() == 0)
            md.failAt("type", "a catenary line hangs under gravity, and there is none here (constant/g is zero, or "
                              "the solver has no gravity: sphSolidFoam); use type linearSpring");
        CatenaryLine<Dim>& c = line.hangingLine;
        c.anchor = anchor;
        c.fairlead = line.fairlead;
        c.length = md.get<double>("length", greaterThan(0));
        c.weight = md.get<double>("weight", greaterThan(0));
        c.EA = md.get<double>("EA", greaterThan(0));
        c.seabed = md.getOrDefault<bool>("seabed", true);
        c.up = -gravity.normalized();
    } else {
        MooringSpring<Dim>& s = line.spring;
        s.anchor = anchor;
        s.fairlead = line.fairlead;
        s.stiffness = md.get<double>("stiffness", greaterThan(0));
        s.restLength = md.getOrDefault<double>("restLength", (line.fairlead - anchor).norm(), atLeast(0));
        s.damping = md.getOrDefault<double>("damping", 0.0, atLeast(0));
        s.tensionOnly = md.getOrDefault<bool>("tensionOnly", true);
    }
    return line;
}

}  // namespace op
