#pragma once
// The pressure on a translating body in unbounded fluid with vorticity, by an acceleration-potential solve
// extended to rotational flow (the Bernoulli-function equation of Uhlman 1992, used by Kamemoto, written in the
// body's frame). With w = u - U_b the velocity relative to the body and H' = p / rho + |u|^2 / 2 - U_b . u,
// the Navier-Stokes equations give
//   laplacian(H') = div(w x omega) in the fluid,   dH'/dn = -a_b . n on the body (no-slip wall),
// H' -> 0 far away; the viscous wall term nu n . curl(omega), of relative order Re^(-1/2), is left out. Split
// H' = chi + Psi with chi the volume potential of the blobs' Lamb vector (each blob's w taken at its centre,
// its Gaussian core smoothing the kernel exactly as it smooths the velocity),
//   chi(x) = sum_k Gamma_k g(|x - x_k|) (x - x_k) . (w_k x e_y),  g(r) = (1 - exp(-r^2 / sigma^2)) / (2 pi r^2),
// and Psi harmonic outside the body with dPsi/dn = -a_b . n - dchi/dn: one back-substitution with the panel
// method's factorised matrix, as for phi. The bound sheet (the slip the panels carry between releases) is a
// vortex layer at the wall whose Lamb vector integrates across it to a pressure jump -|slip|^2 / 2, so on the
// body p / rho = Psi + chi - slip^2 / 2 (+ a constant), and F = -int p n ds. Without vorticity this is the
// body-frame Bernoulli equation with the acceleration potential: F = -m_a a_b exactly (the panel added mass).
// No finite difference in time enters: the force belongs to the instant of the blobs and the slip it is given.
#include <vector>

#include <Eigen/Dense>

#include "vortex/blobs/VortexBlobs.hpp"
#include "vortex/panels/PotentialSolver.hpp"

namespace op::vortex {

struct BodyPressure {
    Eigen::VectorXd kinematic;  // p / rho on each panel, up to a constant
    Vec2 force = Vec2::Zero();  // per unit span
};

// blobVelocity: the total velocity u at each blob; bodyPosition, bodyVelocity, bodyAcceleration: the body's
// translation (the contour of `solver` does not turn); slip: (u - U_b) . t outside the bound sheet on each panel.
BodyPressure bernoulliPressure(const PotentialSolver& solver, const Vec2& bodyPosition, const Vec2& bodyVelocity,
                               const Vec2& bodyAcceleration, const Eigen::VectorXd& slip, const VortexBlobs& blobs,
                               const std::vector<Vec2>& blobVelocity, double rho);

}  // namespace op::vortex
