#include "vortex/summation/VelocitySummation.hpp"

#include "vortex/case/VortexKeys.hpp"

namespace op::vortex {

std::vector<KeyDescription> summationKeys() {
    return {
        {.name = "summation", .type = "dictionary", .meaning = "how the blobs' velocities are summed"},
        {.name = "summation/type",
         .type = "word",
         .example = "fastMultipole",
         .choices = {"direct", "treecode", "fastMultipole"},
         .meaning = "direct: every pair, O(N^2); treecode: multipole expansions on a quadtree, O(N log N); "
                    "fastMultipole: with local expansions, O(N)"},
        {.name = "summation/theta",
         .type = "scalar",
         .fallback = "0.5",
         .range = Range{0.0, 1.0, false, false},
         .units = "-",
         .meaning = "the opening ratio: a cell of radius r seen from R is expanded when r < theta R",
         .onlyWith = "treecode fastMultipole"},
        {.name = "summation/order",
         .type = "integer",
         .fallback = "12",
         .range = between(0, 60),
         .units = "-",
         .meaning = "the expansions' order p: each source errs by about theta^(p+1)",
         .onlyWith = "treecode fastMultipole"},
        {.name = "summation/leafSize",
         .type = "integer",
         .fallback = "32",
         .range = atLeast(1),
         .units = "-",
         .meaning = "the most blobs in a leaf cell, summed directly",
         .onlyWith = "treecode fastMultipole"},
    };
}

std::unique_ptr<VelocitySummation> selectVelocitySummation(const Dictionary& dict) {
    return VelocitySummationRegistry::select(dict, "type", dict);
}

}  // namespace op::vortex
