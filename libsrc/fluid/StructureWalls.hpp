#pragma once
// Wall particles that follow a deforming structure (fsiCoupled). Each is the fluid's image of one wetted solid
// particle: the int field solidPartner holds that particle's id (-1 on every other particle of the fluid's set).
// The fluid sees the images as Adami walls moving with the solid; over a fluid step from t0 they sit at
//   x = x0 + tau u0 + tau^2/2 a0,  u = u0 + tau a0,  a = a0      (tau = t - t0)
// with x0, u0 the solid particle's state at t0 and a0 zero, or (useAcceleration) its mean acceleration over the
// previous coupled step, (u(t0) - u(t0 - dt)) / dt. The mean, not the solid's own particle acceleration: that
// swings with the solid's elastic waves, hundreds of times within one fluid step, and would put their noise into
// Adami's wall pressure.
// The images keep the solid particle's volume; their pressure and viscous velocity come from Adami's extrapolation
// like every wall's, and the force on each is minus the sum over its fluid neighbours of m_i times the wall pair
// term (WallPairAcceleration.hpp): what the fluid receives the structure gets back, so momentum is exchanged exactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fluid/FluidFields.hpp"
#include "fluid/WallPairAcceleration.hpp"
#include "particles/neighbours/CellList.hpp"

namespace op {

template <int Dim>
class StructureWalls {
public:
    StructureWalls() = default;
    // Finds the images in `fluid` (int field solidPartner) and their partners in `solid`; the solid's state now is
    // the start of the step at t0, the images' acceleration field (zero at a first start, as written on a restart)
    // its a0.
    StructureWalls(const ParticleSet<Dim>& fluid, const ParticleSet<Dim>& solid, double t0);

    // Appends to `fluid` one wall particle at each solid particle listed in `wetted` (solid indices), with its
    // volume, region and velocity, ids after every id of either set; adds solidPartner (-1 for the others).
    static void addImages(ParticleSet<Dim>& fluid, const ParticleSet<Dim>& solid,
                          const std::vector<std::size_t>& wetted);

    bool empty() const { return ids_.empty(); }
    std::size_t size() const { return ids_.size(); }

    // The solid's state at the start of a coupled step (t0): x0, u0; a0 stays.
    void start(const ParticleSet<Dim>& solid, double t0);
    // After the solid has advanced to t1 = t0 + dt: a0 = (u(t1) - u0) / dt (or 0, see below), then the start state
    // moves to t1.
    void finish(const ParticleSet<Dim>& solid, double t1);
    // false: a0 = 0, so the images' wall pressure sees no acceleration and they move linearly over a step. The
    // mean acceleration in Adami's pressure is an explicit added-mass feedback: it overshoots, and rings or
    // diverges, once the fluid the structure moves outweighs it (a floating block of density 500).
    void useAcceleration(bool use) { useAcceleration_ = use; }
    // Places every image at time t.
    void place(FluidFields<Dim>& f, const ParticleSet<Dim>& ps, double t) const;
    // The fluid's force on each image at the current state (its last call's is what force() returns).
    template <class Kernel>
    void computeForces(const FluidFields<Dim>& f, const ParticleSet<Dim>& ps, const CellList<Dim>& cells,
                       const FluidParameters& par);
    // The fluid's force on the solid particle of this id (zero for a particle that has no image).
    Vec<Dim> force(std::int64_t solidId) const {
        const int s = slot(solidId);
        return s < 0 ? Vec<Dim>::Zero() : force_[static_cast<std::size_t>(s)];
    }
    // The fastest image over a step of dt (for the neighbour list's skin): max |u0| + dt |a0|, from the state
    // alone, so that a restart re-sorts when the run did.
    double maxSpeed(double dt) const {
        double v = 0;
        for (std::size_t s = 0; s < ids_.size(); ++s) v = std::max(v, u0_[s].norm() + dt * a0_[s].norm());
        return v;
    }

private:
    int slot(std::int64_t solidId) const {
        const std::int64_t k = solidId - idMin_;
        return k < 0 || k >= static_cast<std::int64_t>(slotOfId_.size()) ? -1 : slotOfId_[static_cast<std::size_t>(k)];
    }
    void readSolid(const ParticleSet<Dim>& solid);

    std::vector<std::int64_t> ids_;  // the partner ids, by slot
    std::int64_t idMin_ = 0;
    std::vector<int> slotOfId_;      // solid id - idMin_ -> slot, -1 for particles without an image
    std::vector<Vec<Dim>> x0_, u0_, a0_, force_;
    double t0_ = 0;
    bool useAcceleration_ = false;
};

template <int Dim>
template <class Kernel>
void StructureWalls<Dim>::computeForces(const FluidFields<Dim>& f, const ParticleSet<Dim>& ps,
                                        const CellList<Dim>& cells, const FluidParameters& par) {
    if (empty()) return;
    const auto& partner = ps.intField("solidPartner").values;
    const PairCoefficients vc(par);
    const double h = par.h;
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.wallBegin), e = static_cast<std::ptrdiff_t>(f.wallEnd);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t kk = b; kk < e; ++kk) {
        const std::size_t k = static_cast<std::size_t>(kk);
        if (partner[k] < 0) continue;
        Vec<Dim> Fk = Vec<Dim>::Zero();
        cells.forEachNeighbour(k, ParticleKind::fluid, [&](std::size_t i, const Vec<Dim>& rki, double r2) {
            const double F = Kernel::gradFactor(std::sqrt(r2), h);
            Fk -= f.m[i] * wallPairAcceleration(f, vc, i, k, Vec<Dim>(-rki), r2, F);
        });
        force_[static_cast<std::size_t>(slot(partner[k]))] = Fk;
    }
}

extern template class StructureWalls<2>;
extern template class StructureWalls<3>;

}  // namespace op
