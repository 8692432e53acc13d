#pragma once
// Fast multipole method for the 2D Biot-Savart sum in complex form, u - i w = (1 / 2 pi i) sum Gamma_k / (zeta -
// zeta_k), by a dual tree traversal (Dehnen 2002): a quadtree over the blobs carries multipole expansions about
// each node's centre (built leaves up, M2M), a quadtree over the targets collects local (Taylor) expansions.
// A target node T and a source node S of radii r_T, r_S at distance R interact by their expansions when
//   r_T + r_S < theta R   and   R - r_T - r_S > c sigma_max(S)   (the cores negligible: exp(-c^2) = theta^(p+1)),
// by whichever of M2L, M2P or P2L costs least; otherwise the larger node is split, and two leaves are summed
// directly with the Gaussian kernel. The local expansions are then shifted down the target tree (L2L) and evaluated
// at the targets (L2P). The work is O(N) against the treecode's O(N log N) (every target walks the tree there), at
// the same kind of error, theta^(p+1) relative to the sum of |Gamma| / r. The trees and expansions stay allocated
// between calls: one object must not evaluate from two threads at once.
#include <memory>

#include "vortex/summation/VelocitySummation.hpp"

namespace op::vortex {

class FastMultipole : public VelocitySummation {
public:
    explicit FastMultipole(const Dictionary& dict);
    FastMultipole(double theta, int order, int leafSize = 32);
    ~FastMultipole() override;
    void velocities(const VortexBlobs& blobs, const std::vector<Vec2>& targets,
                    std::vector<Vec2>& velocity) const override;

    double theta() const { return theta_; }
    int order() const { return order_; }

private:
    class Workspace;
    double theta_;
    int order_, leafSize_;
    std::unique_ptr<Workspace> workspace_;
};

}  // namespace op::vortex
