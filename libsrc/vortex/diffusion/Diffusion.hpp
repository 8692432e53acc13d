#pragma once
// Viscous diffusion of the vortex elements, selected by name: `coreSpreading` (default) or `none` (inviscid).
// Random walk is deliberately not offered: its noise makes the forces on the body unusable.
#include <memory>

#include "core/selection/Registry.hpp"
#include "vortex/blobs/VortexBlobs.hpp"

namespace op::vortex {

class Diffusion {
public:
    virtual ~Diffusion() = default;
    virtual void diffuse(VortexBlobs& blobs, double nu, double dt) const = 0;
};

using DiffusionRegistry = Registry<Diffusion, const Dictionary&>;

std::unique_ptr<Diffusion> selectDiffusion(const Dictionary& dict);

}  // namespace op::vortex
