#pragma once
// A still tank for the ghost-node wall tests (unit and validation): water 0.5 m deep in a tank 1 m long at dx = 0.02,
// four wall layers, the renormalised Gaussian, alpha 0.02, Antuono's delta 0.1, c0 = 10 sqrt(g d).
#include <cmath>
#include <string>

#include "TutorialFluidParameters.hpp"
#include "fluid/DeltaSphSolver.hpp"
#include "particles/generation/ParticleGenerator.hpp"

namespace ghostNodeTank {

inline constexpr double dx = 0.02, depth = 0.5, g = 9.81;

inline op::FluidScene<2> tank(op::WallModel model) {
    const std::string dict = "dimension 2; spacing " + std::to_string(dx) +
                             "; wallLayers 4; regions { walls { type tank; kind wall; min (0 0); max (1 0.8); }"
                             " water { type box; kind fluid; min (0 0); max (1 " +
                             std::to_string(depth) + "); } }";
    auto gen = op::generateParticles<2>(op::Dictionary::fromString(dict, "genParticlesDict"), ".");
    op::FluidScene<2> scene;
    scene.particles = std::move(gen.particles);
    scene.gravity = op::Vec2(0, -g);
    auto& p = scene.parameters;
    p = tutorialFluidParameters(dx, 10 * std::sqrt(g * depth));
    p.wallModel = model;
    return scene;
}

}  // namespace ghostNodeTank
