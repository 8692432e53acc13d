#pragma once
// The fields a region's `fields { }` may set in genParticlesDict: those the solvers take from the start state of
// each kind. Anything else would be written to 0/<kind>.vtp and never read (a misspelt `qelocity`, or `pressure`,
// which the fluid computes from its density), so genParticles refuses it with the nearest valid name.
//   fluid: velocity, density (deltaSphFluid's FluidFields; initialisation hydrostatic sets the density itself)
//   wall:  velocity (a sliding wall's, for the no-slip condition)
//   solid: velocity, density (sphSolidFoam's and fsiCoupled's SolidScene)
//   rigid: none (no solver reads the kind yet: deltaSphFluid refuses it)
#include <string>
#include <vector>

#include "particles/ParticleSet.hpp"

namespace op {

inline std::vector<std::string> initialFieldNames(ParticleKind kind) {
    switch (kind) {
        case ParticleKind::fluid:
        case ParticleKind::solid:
            return {"velocity", "density"};
        case ParticleKind::wall:
            return {"velocity"};
        case ParticleKind::rigid:
            return {};
    }
    return {};
}

}  // namespace op
