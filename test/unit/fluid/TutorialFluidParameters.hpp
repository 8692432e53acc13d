#pragma once
// The fluid numerics the tutorials use (the seed's renormalised Gaussian, h = 1.33 dx and 3h support, Antuono's
// diffusion at delta 0.1, artificial viscosity 0.02), for the tests that build a scene by hand.
#include "fluid/FluidScene.hpp"

inline op::FluidParameters tutorialFluidParameters(double dx, double c0) {
    op::FluidParameters p;
    p.rho0 = 1000;
    p.c0 = c0;
    p.dx = dx;
    p.kernel = "renormalisedGaussian";
    p.h = 1.33 * dx;
    p.supportRadius = 3 * p.h;
    p.alpha = 0.02;
    p.delta = 0.1;
    p.eos.rho0 = p.rho0;
    p.eos.c0 = p.c0;
    return p;
}
