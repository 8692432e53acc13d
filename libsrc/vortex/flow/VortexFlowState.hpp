#pragma once
// Everything a VortexFlow carries from one step to the next, so that a restart continues the run bit for bit:
// the blobs in their order (the velocity and Kelvin sums run in it), the free-surface state, and the impulse at
// the start of the last step (the force is the difference of impulses over a step). The last step's reported
// values (force, sheet circulation, creation report) are recomputed by the next step but kept, so the state read
// back equals the state written, and the diffusion model's step count (particleStrengthExchange remeshes every
// remeshInterval of its steps), and a free body's motion over the last step. Not kept: the boundary solution,
// solved anew at every step, and the tank's factorised matrix, a cache rebuilt from the geometry.
#include "vortex/blobs/VortexBlobs.hpp"
#include "vortex/creation/VorticityCreation.hpp"
#include "vortex/freeSurface/FreeSurface.hpp"
#include "vortex/motion/BodyMotion.hpp"

namespace op::vortex {

struct VortexFlowState {
    double time = 0.0;
    VortexBlobs blobs;
    SurfaceState surface;  // empty in unbounded fluid
    bool haveImpulse = false;
    Vec2 impulse = Vec2::Zero();
    double impulseTime = 0.0;
    Vec2 force = Vec2::Zero();
    double forceTime = 0.0;
    double sheetCirculation = 0.0;
    CreationReport lastCreation;
    long diffusionSteps = 0;
    double angularImpulse = 0.0;  // at impulseTime, about the origin
    double moment = 0.0;          // at forceTime, about the body's centre
    // the pressure-integration force (unbounded fluid): its value at impulseTime, the mean over the last step, and
    // how many values there have been (the mean needs two)
    Vec2 pressureForceAtStart = Vec2::Zero(), pressureForce = Vec2::Zero();
    int pressureForceSamples = 0;
    MotionSegment bodySegment;  // a free body's motion over the last step (BodyMotion::responds)
};

}  // namespace op::vortex
