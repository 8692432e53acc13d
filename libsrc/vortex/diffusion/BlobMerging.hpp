#pragma once
// Merging of vortex blobs away from the body (after Spalart 1988 and Rossi 1996): two blobs of the same sign
// closer than `separation` times their mean core, both farther than `bodyDistance` from the body's reference
// point, become one blob with
//   Gamma = Gamma_1 + Gamma_2,   x = (Gamma_1 x_1 + Gamma_2 x_2) / Gamma,
//   Gamma sigma^2 = Gamma_1 (sigma_1^2 + |x_1 - x|^2) + Gamma_2 (sigma_2^2 + |x_2 - x|^2),
// which keeps the circulation, the linear impulse sum Gamma x and the second moment of the vorticity
// sum Gamma (|x|^2 + sigma^2) exactly (a Gaussian blob's second moment about its centre is Gamma sigma^2). The
// impulse force therefore sees no jump. A wake far from the body costs as much per element as the vorticity
// next to it while it hardly changes the force; merged, the element count stops growing with time.
// `merging { separation 0.5; bodyDistance 1.5; }` in system/vortexSchemes; absent: no merging.
#include <cstddef>

#include "core/dictionary/Dictionary.hpp"
#include "vortex/blobs/VortexBlobs.hpp"

namespace op::vortex {

class BlobMerging {
public:
    explicit BlobMerging(const Dictionary& dict);
    BlobMerging(double separation, double bodyDistance);

    // Merges disjoint pairs (each blob at most once per call, with its nearest partner); returns the number merged.
    std::size_t merge(VortexBlobs& blobs, const Vec2& bodyPoint) const;

    double separation() const { return separation_; }
    double bodyDistance() const { return bodyDistance_; }

private:
    double separation_, bodyDistance_;
};

}  // namespace op::vortex
