#pragma once
// Remeshing of vortex blobs onto the uniform lattice (i h, j h) with Monaghan's M4' kernel in each direction.
// M4' reproduces polynomials up to degree two (sum_m W(u - m) m^k = u^k, k = 0, 1, 2), so the lattice carries the
// blobs' circulation, linear impulse sum Gamma x and second moment sum Gamma |x|^2 exactly (up to round-off).
// Lattice points whose |Gamma| is below dropThreshold times the largest are dropped, and their net circulation is
// given to the kept points in proportion to |Gamma| so that the total circulation (zero behind a body) is kept;
// that redistribution moves the impulse and second moment by the dropped amount times a kept point's moment.
#include <cmath>
#include <cstddef>

#include "vortex/blobs/VortexBlobs.hpp"

namespace op::vortex {

// The M4' interpolation kernel at u lattice spacings from a lattice point (support |u| < 2).
inline double m4Prime(double u) {
    u = std::abs(u);
    if (u < 1.0) return 1.0 - u * u * (2.5 - 1.5 * u);
    if (u < 2.0) return 0.5 * (2.0 - u) * (2.0 - u) * (1.0 - u);
    return 0.0;
}

struct RemeshReport {
    std::size_t before = 0, after = 0;  // blobs before, lattice points kept
    std::size_t dropped = 0;            // lattice points below the threshold
    double discarded = 0.0;             // net circulation of the dropped points, redistributed to the kept ones
    double discardedMagnitude = 0.0;    // sum of |Gamma| of the dropped points
};

// Replaces the blobs by the kept lattice points, of core `core`, in lattice order (x index, then z index).
RemeshReport remeshOntoLattice(VortexBlobs& blobs, double spacing, double core, double dropThreshold);

}  // namespace op::vortex
