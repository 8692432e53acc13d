#include "vortex/diffusion/CoreSpreading.hpp"

#include <cmath>
#include <numbers>

#include "vortex/case/VortexKeys.hpp"

namespace op::vortex {

static const bool registeredSpreading = DiffusionRegistry::add<CoreSpreading>("coreSpreading");
static const bool registeredNone = DiffusionRegistry::add<NoDiffusion>("none");

std::unique_ptr<Diffusion> selectDiffusion(const Dictionary& dict) {
    return DiffusionRegistry::select(dict, "type", dict);
}

std::vector<KeyDescription> diffusionKeys() {
    std::vector<KeyDescription> keys{
        {.name = "diffusion", .type = "dictionary", .meaning = "how the blobs' vorticity diffuses at nu"},
        {.name = "diffusion/type",
         .type = "word",
         .example = "coreSpreading",
         .choices = {"none", "coreSpreading", "particleStrengthExchange"},
         .meaning = "none: inviscid; coreSpreading: each core grows as sigma^2 + 4 nu dt; particleStrengthExchange: "
                    "the blobs exchange circulation on a lattice that they are remeshed onto"},
        {.name = "diffusion/maxCore",
         .type = "scalar",
         .fallback = "0",
         .range = atLeast(0),
         .units = "m",
         .meaning = "a blob whose core grows past this splits into a centre blob and a ring (Rossi 1996; 0: never)",
         .onlyWith = "coreSpreading"},
    };
    for (KeyDescription& k : exchangeKeys()) keys.push_back(std::move(k));
    return keys;
}

CoreSpreading::CoreSpreading(const Dictionary& dict)
    : CoreSpreading(vortexSchemesKeys().get<double>(dict, "diffusion/maxCore")) {}

CoreSpreading::CoreSpreading(double maxCore) : maxCore_(maxCore) {}

void CoreSpreading::diffuse(VortexBlobs& blobs, double nu, double dt) {
    for (double& sigma : blobs.core) sigma = std::sqrt(sigma * sigma + 4.0 * nu * dt);
    if (maxCore_ <= 0.0) return;
    // second moment of a blob: Gamma sigma^2; of the children: Gamma (sigma_c^2 + (4/5) ring^2)
    const std::size_t n = blobs.size();
    constexpr int satellites = 4;
    for (std::size_t i = 0; i < n; ++i) {
        const double sigma = blobs.core[i];
        if (sigma <= maxCore_) continue;
        const double childCore = 0.5 * sigma;
        const double ring = std::sqrt((sigma * sigma - childCore * childCore) * 5.0 / 4.0);
        const double gamma = blobs.circulation[i] / (satellites + 1);
        const Vec2 centre = blobs.position[i];
        blobs.circulation[i] = gamma;
        blobs.core[i] = childCore;
        for (int s = 0; s < satellites; ++s) {
            const double angle = 2.0 * std::numbers::pi * s / satellites;
            blobs.add(centre + ring * Vec2(std::cos(angle), std::sin(angle)), gamma, childCore);
        }
    }
}

}  // namespace op::vortex
