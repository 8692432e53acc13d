#pragma once
// Viscous diffusion of the vortex elements, selected by name: `coreSpreading` (default), `particleStrengthExchange`
// (fixed cores, periodic remeshing) or `none` (inviscid). Random walk is deliberately not offered: its noise makes
// the forces on the body unusable.
#include <memory>
#include <string>

#include "core/selection/Registry.hpp"
#include "vortex/blobs/VortexBlobs.hpp"

namespace op::vortex {

class Diffusion {
public:
    virtual ~Diffusion() = default;
    // Not const: a model may count its steps (particleStrengthExchange remeshes every remeshInterval of them).
    virtual void diffuse(VortexBlobs& blobs, double nu, double dt) = 0;
    // The steps diffused so far: a model's only state between steps, kept by a restart (VortexFlowState.hpp).
    // Models that need no count report 0 and ignore setSteps.
    virtual long steps() const { return 0; }
    virtual void setSteps(long) {}
    // A line for the log about what the last step did besides diffusing (a remesh), or empty.
    virtual std::string lastStepReport() const { return {}; }
};

using DiffusionRegistry = Registry<Diffusion, const Dictionary&>;

std::unique_ptr<Diffusion> selectDiffusion(const Dictionary& dict);

}  // namespace op::vortex
