// GCC 12 reports a false maybe-uninitialized inside its AVX-512 intrinsics when Eigen's dense LU is inlined with
// -march=native; the pragma must precede the first include to cover those headers.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "vortex/panels/MixedPotentialSolver.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/Error.hpp"
#include "vortex/panels/PanelInfluence.hpp"

namespace op::vortex {

MixedPotentialSolver::MixedPotentialSolver(std::vector<Panel> panels, std::vector<bool> dirichlet)
    : panels_(std::move(panels)), dirichlet_(std::move(dirichlet)), velocitySum_(panels_) {
    const int n = size();
    if (static_cast<int>(dirichlet_.size()) != n)
        throw FatalError("MixedPotentialSolver: " + std::to_string(dirichlet_.size()) + " boundary flags for " +
                         std::to_string(n) + " panels");
    source_.resize(n, n);
    doublet_.resize(n, n);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
        const Vec2 xi = panels_[i].midpoint();
        for (int j = 0; j < n; ++j) {
            source_(i, j) = sourcePotential(panels_[j], xi);
            doublet_(i, j) = i == j ? 0.5 : doubletPotential(panels_[j], xi);
        }
    }
    // unknown phi_j (Neumann panel): column D_.j; unknown q_j (Dirichlet panel): column -S_.j
    Eigen::MatrixXd a(n, n);
    for (int j = 0; j < n; ++j) a.col(j) = dirichlet_[j] ? Eigen::VectorXd(-source_.col(j)) : doublet_.col(j);
    lu_.compute(a);
}

void MixedPotentialSolver::solve(const Eigen::VectorXd& known, Eigen::VectorXd& phi, Eigen::VectorXd& q) const {
    const int n = size();
    // move the known columns to the right-hand side: -sum_known (D phi) + sum_known (S q)
    Eigen::VectorXd knownPhi = Eigen::VectorXd::Zero(n), knownQ = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < n; ++j) (dirichlet_[j] ? knownPhi : knownQ)[j] = known[j];
    const Eigen::VectorXd rhs = source_ * knownQ - doublet_ * knownPhi;
    const Eigen::VectorXd unknown = lu_.solve(rhs);
    phi.resize(n);
    q.resize(n);
    for (int j = 0; j < n; ++j) {
        phi[j] = dirichlet_[j] ? known[j] : unknown[j];
        q[j] = dirichlet_[j] ? unknown[j] : known[j];
    }
}

void MixedPotentialSolver::addVelocities(const std::vector<Vec2>& x, const Eigen::VectorXd& phi,
                                         const Eigen::VectorXd& q, std::vector<Vec2>& u) const {
    velocitySum_.add(x, Vec2::Zero(), q, phi, u);
}

double MixedPotentialSolver::potentialAt(const Vec2& x, const Eigen::VectorXd& phi, const Eigen::VectorXd& q) const {
    double value = 0.0;
    for (int j = 0; j < size(); ++j)
        value += q[j] * sourcePotential(panels_[j], x) - phi[j] * doubletPotential(panels_[j], x);
    return value;
}

Vec2 MixedPotentialSolver::velocityAt(const Vec2& x, const Eigen::VectorXd& phi, const Eigen::VectorXd& q) const {
    // A source panel farther than four of its lengths is summed by two-point Gauss quadrature (relative error
    // about (length / distance)^4 / 180 < 2e-5 of that panel's part); the doublet's velocity is rational already.
    constexpr double inv2Pi = 0.5 / std::numbers::pi;
    const double gauss = 0.5 / std::sqrt(3.0);
    Vec2 u = Vec2::Zero();
    for (int j = 0; j < size(); ++j) {
        const Panel& p = panels_[j];
        const Vec2 d = p.end - p.start;
        const Vec2 r = x - p.midpoint();
        if (r.squaredNorm() > 16.0 * d.squaredNorm()) {
            const Vec2 r1 = r + gauss * d, r2 = r - gauss * d;
            u += (0.5 * inv2Pi * q[j] * d.norm()) * (r1 / r1.squaredNorm() + r2 / r2.squaredNorm());
        } else {
            u += q[j] * sourceVelocity(p, x);
        }
        u -= phi[j] * doubletVelocity(p, x);
    }
    return u;
}

}  // namespace op::vortex
