#pragma once
// The potential phi in a bounded region (a tank: free surface, walls, bottom, and a body inside it) by the direct
// boundary element method with constant panels. Every panel's normal points into the fluid; on each panel either
// phi is given (Dirichlet: the free surface) or q = dphi/dn (Neumann: the body, the walls, the bottom). Green's
// identity at the panel midpoints,
//   phi_i / 2 + sum_j phi_j D_ij - sum_j q_j S_ij = 0,
// is solved for the unknown half of (phi, q). The matrix depends only on the geometry and on which panels are
// Dirichlet, so it is factorised once per geometry and every later solve (the potential, the acceleration
// potential, the stages of a step) is a back-substitution.
#include <vector>

#include <Eigen/Dense>

#include "vortex/panels/Panel.hpp"
#include "vortex/panels/PanelVelocitySum.hpp"

namespace op::vortex {

class MixedPotentialSolver {
public:
    MixedPotentialSolver(std::vector<Panel> panels, std::vector<bool> dirichlet);

    int size() const { return static_cast<int>(panels_.size()); }
    const std::vector<Panel>& panels() const { return panels_; }
    bool dirichlet(int j) const { return dirichlet_[j]; }

    // `known` holds phi on the Dirichlet panels and q on the others; returns phi and q on every panel.
    void solve(const Eigen::VectorXd& known, Eigen::VectorXd& phi, Eigen::VectorXd& q) const;
    // phi and grad(phi) at a point of the fluid from the boundary data.
    double potentialAt(const Vec2& x, const Eigen::VectorXd& phi, const Eigen::VectorXd& q) const;
    Vec2 velocityAt(const Vec2& x, const Eigen::VectorXd& phi, const Eigen::VectorXd& q) const;
    // Adds grad(phi) at many points to u (the sums of velocityAt, vectorised: PanelVelocitySum.hpp).
    void addVelocities(const std::vector<Vec2>& x, const Eigen::VectorXd& phi, const Eigen::VectorXd& q,
                       std::vector<Vec2>& u) const;

private:
    std::vector<Panel> panels_;
    std::vector<bool> dirichlet_;
    Eigen::MatrixXd source_, doublet_;  // S_ij and D_ij + delta_ij / 2
    Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
    PanelVelocitySum velocitySum_;
};

}  // namespace op::vortex
