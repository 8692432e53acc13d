#pragma once
// Core spreading: each Gaussian blob's core grows as sigma^2 <- sigma^2 + 4 nu dt, which diffuses an isolated blob
// exactly (a Lamb-Oseen vortex), but alone it does not converge for convection plus diffusion once cores are large.
// Optional splitting (after Rossi 1996) keeps cores small: a blob whose core exceeds maxCore becomes a centre blob
// and four satellites of half its core, each with a fifth of its circulation, on the ring whose radius keeps the
// circulation and the first and second moments of the vorticity exactly.
#include "vortex/diffusion/Diffusion.hpp"

namespace op::vortex {

class CoreSpreading : public Diffusion {
public:
    explicit CoreSpreading(const Dictionary& dict);
    explicit CoreSpreading(double maxCore = 0.0);
    void diffuse(VortexBlobs& blobs, double nu, double dt) override;

private:
    double maxCore_;  // 0: never split
};

class NoDiffusion : public Diffusion {
public:
    NoDiffusion() = default;
    explicit NoDiffusion(const Dictionary&) {}
    void diffuse(VortexBlobs&, double, double) override {}
};

}  // namespace op::vortex
