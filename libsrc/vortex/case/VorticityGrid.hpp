#pragma once
// The optional output grid of vortexPlate: the vorticity and the velocity sampled on a uniform grid of the (x, z)
// plane, written at each write time as <time>/vorticityGrid.vti. Set in system/vortexSchemes:
//   vorticityGrid { min (x z); max (x z); cells (nx nz); }    // [m], [m], cells per direction
// (nx + 1) x (nz + 1) points, fixed in space. The image has ParaView's x = x and y = z, one point thick, as the
// .vtp files put a 2D point (x, z) at (x, z, 0), so the grid lies under the vortex elements and panels.
#include <cstddef>
#include <vector>

#include "core/dictionary/Dictionary.hpp"
#include "io/vtk/VtiWriter.hpp"
#include "vortex/flow/VortexFlow.hpp"

namespace op::vortex {

class VorticityGrid {
public:
    VorticityGrid(const Vec2& min, const Vec2& max, int nx, int nz);
    // From the vorticityGrid sub-dictionary; a missing key, max <= min or a cell count < 1 is an InputError naming
    // it. The caller's checkUnused reports misspelled keys.
    static VorticityGrid fromDictionary(const Dictionary& dict);

    std::size_t size() const { return (nx_ + 1) * (nz_ + 1); }
    // The point (i, k), i along x in [0, nx], k along z in [0, nz]; index i + (nx + 1) k in the arrays.
    Vec2 point(std::size_t i, std::size_t k) const;
    std::vector<Vec2> points() const;
    ImageGrid image() const;
    std::string description() const;  // one line for the log

    // Sum of the blobs' Gaussian vorticity (blobVorticity), each blob summed out to blobVorticityCutoff cores.
    std::vector<double> vorticity(const VortexBlobs& blobs) const;
    // The velocity the solver moves vortex elements with, potential plus vortical, at the flow's time: the boundary
    // solved for the present blobs (and free surface), then VortexFlow::velocities at every point in one call.
    std::vector<Vec2> velocity(const VortexFlow& flow) const;
    // vorticity (scalar) and velocity ((u_x, u_z, 0)) as .vti arrays.
    std::vector<ImageArray> arrays(const VortexFlow& flow) const;

private:
    Vec2 min_, max_, spacing_;
    std::size_t nx_, nz_;
};

}  // namespace op::vortex
