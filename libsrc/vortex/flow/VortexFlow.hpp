#pragma once
// The flow around a rigid body moving in unbounded fluid, by the vortex method: u = grad(phi) + u_omega, with
// phi from the panel method (no penetration) and u_omega from the blobs. One step from t to t + dt:
//   1. solve phi at t; the slip on the panels is the bound vortex sheet;
//   2. the creation model releases (part of) the sheet as blobs, keeping the total circulation zero;
//   3. convect the blobs by Heun's method (phi re-solved at each stage, the body moving as prescribed);
//   4. diffuse; push any blob that entered the body back out through the nearest panel.
// The force comes from the impulse of all vorticity, wake blobs and bound sheet (unbounded fluid only):
//   P = rho sum Gamma (z, -x),  F = -dP/dt + rho A_body dU_b/dt,
// (the surface vorticity's part summed by parts into Lamb's -rho int phi n ds),
// differenced over each step (F at the step's mid time).
#include <memory>

#include "vortex/creation/VorticityCreation.hpp"
#include "vortex/diffusion/Diffusion.hpp"
#include "vortex/motion/BodyMotion.hpp"
#include "vortex/panels/PotentialSolver.hpp"
#include "vortex/summation/VelocitySummation.hpp"

namespace op::vortex {

struct VortexFlowParameters {
    double rho = 1000.0;
    double nu = 1e-6;
    double core = 0.01;           // nascent blob core sigma_0
    double releaseHeight = 0.01;  // height above the panel at which sheet blobs are released
};

struct BoundaryState {
    Eigen::VectorXd q, phi, slip;
    Eigen::VectorXd blobTangential;  // u_omega . t at the panels
};

class VortexFlow {
public:
    VortexFlow(BodyContour contour, std::unique_ptr<BodyMotion> motion, std::unique_ptr<VelocitySummation> summation,
               std::unique_ptr<VorticityCreation> creation, std::unique_ptr<Diffusion> diffusion,
               VortexFlowParameters parameters, double startTime = 0.0);

    void step(double dt);

    double time() const { return time_; }
    const VortexBlobs& blobs() const { return blobs_; }
    VortexBlobs& blobs() { return blobs_; }
    const PotentialSolver& potential() const { return solver_; }
    const BodyMotion& motion() const { return *motion_; }
    const VortexFlowParameters& parameters() const { return parameters_; }
    Vec2 bodyPosition() const { return motion_->position(time_); }
    // Boundary solution at the start of the last step (slip = the bound sheet before release).
    const BoundaryState& boundary() const { return boundary_; }
    const CreationReport& lastCreation() const { return lastCreation_; }
    // Force per unit span on the body and the time it belongs to (valid after the first step).
    Vec2 force() const { return force_; }
    double forceTime() const { return forceTime_; }
    // Impulse of all vorticity at the start of the last step, and the bound sheet's circulation then.
    Vec2 impulse() const { return impulse_; }
    double sheetCirculation() const { return sheetCirculation_; }
    // Velocity of the fluid at points (both parts), for output and tests.
    void velocities(const std::vector<Vec2>& points, double t, const BoundaryState& b, std::vector<Vec2>& u) const;
    BoundaryState solveBoundary(double t, const VortexBlobs& blobs) const;

private:
    Vec2 totalImpulse(double t, const BoundaryState& b) const;
    void pushOutOfBody(double t);

    PotentialSolver solver_;
    std::unique_ptr<BodyMotion> motion_;
    std::unique_ptr<VelocitySummation> summation_;
    std::unique_ptr<VorticityCreation> creation_;
    std::unique_ptr<Diffusion> diffusion_;
    VortexFlowParameters parameters_;
    double time_;
    VortexBlobs blobs_;
    BoundaryState boundary_;
    CreationReport lastCreation_;
    Vec2 force_ = Vec2::Zero(), impulse_ = Vec2::Zero();
    double forceTime_ = 0.0, impulseTime_ = 0.0, sheetCirculation_ = 0.0;
    bool haveImpulse_ = false;
};

}  // namespace op::vortex
