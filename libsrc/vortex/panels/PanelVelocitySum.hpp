#pragma once
// grad(phi) of constant-strength source and doublet panels at many points,
//   u(x) = sum_j q_j grad S_j(x) - phi_j grad D_j(x)   (PanelInfluence.hpp),
// in a loop over the panels that vectorises: the doublet's velocity is rational, and a source panel farther than
// four of its lengths is summed by two-point Gauss quadrature (relative error about (length / distance)^4 / 180,
// under 2e-5 of that panel's part); the few nearer source panels are then integrated exactly (log and atan2).
#include <vector>

#include <Eigen/Dense>

#include "vortex/panels/Panel.hpp"

namespace op::vortex {

class PanelVelocitySum {
public:
    explicit PanelVelocitySum(std::vector<Panel> panels);

    // u[i] += grad(phi) at points[i] - origin (the panels' frame), for the strengths q and phi.
    void add(const std::vector<Vec2>& points, const Vec2& origin, const Eigen::VectorXd& q, const Eigen::VectorXd& phi,
             std::vector<Vec2>& u) const;

private:
    std::vector<Panel> panels_;
    std::vector<double> midX_, midY_, tanX_, tanY_, length_;
};

}  // namespace op::vortex
