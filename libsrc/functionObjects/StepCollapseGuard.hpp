#pragma once
// Stops a run whose stable time step collapses: with adjustTimeStep, a solver's stable step below controlDict's
// minDeltaTRatio (default 1e-3; 0: off) of the run's first one means a diverging state or a particle trapped
// against a wall, and the run would otherwise crawl for hours and write a huge log before failing (a solid with
// no artificial viscosity took 330,000 steps, dt from 1e-11 to 3e-15 s, before its error). The message names the
// key; the time folders written so far are kept.
#include <sstream>

#include "core/Error.hpp"

namespace op {

class StepCollapseGuard {
public:
    explicit StepCollapseGuard(double ratio) : ratio_(ratio) {}
    // dt: the solver's stable step for the step starting at t (before the run's own clipping to write times).
    void check(double dt, double t) {
        if (first_ == 0) first_ = dt;
        if (ratio_ > 0 && dt < ratio_ * first_) {
            std::ostringstream os;
            os << "the stable time step fell to " << dt << " s at t = " << t << " s, under minDeltaTRatio " << ratio_
               << " of the run's first step (" << first_
               << " s): the run is diverging, or a particle is trapped against a wall (look at the last written "
                  "time folders); system/controlDict's minDeltaTRatio sets the limit (0 switches the check off)";
            throw FatalError(os.str());
        }
    }

private:
    double ratio_, first_ = 0;
};

}  // namespace op
