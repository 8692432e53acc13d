#pragma once
// The flow around a rigid body in forced motion by the vortex method: u = grad(phi) + u_omega, with phi from the
// panel method (no penetration) and u_omega from the blobs, in unbounded fluid or (setFreeSurface) in a tank
// under a free surface (linear or nonlinear). One step from t to t + dt:
//   1. solve phi at t; the slip on the panels is the bound vortex sheet;
//   2. the creation model releases (part of) the sheet as blobs, keeping the total circulation zero;
//   3. convect the blobs: Heun's method in unbounded fluid; under a free surface the blobs and the surface state
//      (eta, Phi) together by classical Runge-Kutta 4, since Heun amplifies every surface wave mode by
//      (omega dt)^4 / 8 per step while RK4 is stable for omega dt < 2.8 (phi re-solved at every stage); then the
//      nonlinear surface is smoothed (every smoothingInterval steps), and a surface steeper than breakingSlope
//      stops the run (FatalError);
//   4. diffuse (particleStrengthExchange also remeshes, every remeshInterval steps); push any blob that entered the
//      body, or that a remesh put there, back out through the nearest panel (and keep blobs in the water:
//      vortexClearance below the surface and releaseHeight inside the walls).
// Force, unbounded fluid: from the impulse of all vorticity, wake blobs and bound sheet,
//   P = rho sum Gamma (z, -x) - rho int phi n ds + (bound sheet of u_omega - U_b),  F = -dP/dt + rho A_body dU_b/dt
// (the surface vorticity's part summed by parts into Lamb's -rho int phi n ds), differenced over each step (F at
// the step's mid time), less the part of the blobs' vorticity inside the body (a blob released just above a wall
// has part of its core behind it, where the true flow is the body's rigid motion: counted, it made a cylinder's
// added mass in attached Case 2 flow 1.82 rho pi R^2 instead of 1; left out, 1.22 and 1.11 at cores R/12.5 and
// R/25, converging to 1 with the core). Under a free surface with the body condition at the mean position (the linear
// radiation problem, no vorticity) the force is the pressure integral F = rho int (dphi/dt) n ds of the linearised
// Bernoulli pressure p = -rho dphi/dt (hydrostatic buoyancy left out): dphi/dt is solved as the acceleration
// potential, a second back-substitution with the same factorised matrix, with d(dphi/dt)/dn = a_b . n on the body
// and dphi/dt = -g eta - nu Phi on the surface (the dynamic condition itself), zero normal derivative on the walls.
// It is chosen over differencing phi in time because it is exact at the step's own time, costs one solve, and
// adds no differencing noise to the force. With a moving body under the free surface the impulse formula is kept,
// phi being the tank's: its -rho d(int phi n ds)/dt is the potential part's pressure integral up to a term
// quadratic in the surface velocities, and the blobs' impulse ignores their images in the surface and walls.
// Beside it, with parameters.pressureForce, in unbounded fluid for a body that does not turn: the force by
// pressure integration with the vorticity (BernoulliPressure.hpp: the Bernoulli function from one more
// back-substitution, no time difference), at the start of each Heun step with the blobs just released and their
// first-stage velocities (no extra velocity sum), averaged over the step's two ends to the impulse force's time.
// It is exact where the impulse is (no vorticity; inviscid blobs off the wall) and right on attached flow where
// the impulse is not (a cylinder at KC = 0.06 in Case 2: C_a 1.00 against 1.82), but over-predicts the plate's drag
// 2-3 fold (the wall layer's Lamb vector near the edges): a diagnostic, not the force that validates.
// Moment (about the body's centre): the same from the angular impulse (1/2) rho int |x|^2 omega dA, the bound
// sheet with the body's velocity U_b + Omega x r and the turning interior (vorticity 2 Omega), plus the rate of
// the body's own angular momentum, less x_c x F; with the same approximation under a free surface.
#include <memory>

#include "vortex/creation/VorticityCreation.hpp"
#include "vortex/diffusion/BlobMerging.hpp"
#include "vortex/diffusion/Diffusion.hpp"
#include "vortex/flow/VortexFlowState.hpp"
#include "vortex/freeSurface/FreeSurface.hpp"
#include "vortex/motion/BodyMotion.hpp"
#include "vortex/panels/MixedPotentialSolver.hpp"
#include "vortex/panels/PotentialSolver.hpp"
#include "vortex/summation/VelocitySummation.hpp"

namespace op::vortex {

// The contour turned counter-clockwise by angle about its centre.
BodyContour rotated(const BodyContour& contour, double angle);

struct VortexFlowParameters {
    double rho = 1000.0;
    double nu = 1e-6;
    double core = 0.01;           // nascent blob core sigma_0
    double releaseHeight = 0.01;  // height above the panel at which sheet blobs are released
    bool pressureForce = false;   // also the force by pressure integration (unbounded fluid, no roll)
    // the impulse leaves out the blobs' vorticity that lies behind the wall, inside the body (InteriorVorticity.hpp),
    // and so does Kelvin's theorem for a turning body; false counts it, as builds before 2026-12-17 did
    bool excludeInteriorVorticity = true;
};

struct BoundaryState {
    Eigen::VectorXd q, phi, slip;    // on the body panels
    Eigen::VectorXd blobTangential;  // u_omega . t at the body panels
    // Under a free surface: phi and q on every panel of the tank solve (body panels first), where the body's
    // panels were put (its position, or its mean position), and dphi/dz, w_omega at the free-surface panels.
    Eigen::VectorXd allPhi, allQ, dphidz, wOmega;
    Eigen::VectorXd surfaceNormalVelocity;  // nonlinear: the water's velocity out of the surface, panel means
    Vec2 panelOrigin = Vec2::Zero();
    // the circulation about the body the potential carries (a body that turns and sheds: CirculationSheet.hpp),
    // -(the blobs' sum); its velocity is in q, slip and blobTangential
    double circulation = 0.0;
    std::shared_ptr<const MixedPotentialSolver> tank;  // the tank solve these were found with
};

class VortexFlow {
public:
    VortexFlow(BodyContour contour, std::unique_ptr<BodyMotion> motion, std::unique_ptr<VelocitySummation> summation,
               std::unique_ptr<VorticityCreation> creation, std::unique_ptr<Diffusion> diffusion,
               VortexFlowParameters parameters, double startTime = 0.0);

    // Puts the body in a tank under a free surface (before the first step).
    void setFreeSurface(std::unique_ptr<FreeSurface> freeSurface);
    const FreeSurface* freeSurface() const { return freeSurface_.get(); }
    const SurfaceState& surface() const { return surface_; }
    // Merges blobs far from the body after each step's diffusion (BlobMerging.hpp); none unless set.
    void setMerging(std::unique_ptr<BlobMerging> merging) { merging_ = std::move(merging); }
    const BlobMerging* merging() const { return merging_.get(); }
    std::size_t lastMerged() const { return lastMerged_; }

    void step(double dt);
    // The force, moment and pressure force over the last step, at the end of a run: step() evaluates each step's
    // at the start of the next, so without this a run's record stops one step short. Changes no state that the
    // next step() or a restart reads differently (the next step evaluates the same interval again).
    void evaluateForceAtEnd();

    // The state between steps, for a restart (VortexFlowState.hpp), and its restoration before the next step.
    // restoreState throws FatalError if the surface state does not fit this flow's free surface (or its absence).
    VortexFlowState state() const;
    void restoreState(VortexFlowState state);

    double time() const { return time_; }
    const VortexBlobs& blobs() const { return blobs_; }
    VortexBlobs& blobs() { return blobs_; }
    const PotentialSolver& potential() const { return solver_; }
    const BodyMotion& motion() const { return *motion_; }
    const Diffusion& diffusion() const { return *diffusion_; }
    const VortexFlowParameters& parameters() const { return parameters_; }
    Vec2 bodyPosition() const { return motion_->position(time_); }
    // Boundary solution at the start of the last step (slip = the bound sheet before release).
    const BoundaryState& boundary() const { return boundary_; }
    const CreationReport& lastCreation() const { return lastCreation_; }
    // Force per unit span on the body and the time it belongs to (valid after the first step).
    Vec2 force() const { return force_; }
    // Moment per unit span about the body's centre (counter-clockwise in the (x, z) plane), at forceTime(): from
    // the change of the angular impulse (1/2) rho int |x|^2 omega dA plus the body's own angular momentum.
    double moment() const { return moment_; }
    // The body's contour where it is turned at time t, relative to its centre (the contour itself unless it rolls).
    const BodyContour& bodyContour(double t) const;
    double forceTime() const { return forceTime_; }
    // Impulse of all vorticity at the start of the last step, and the bound sheet's circulation then.
    Vec2 impulse() const { return impulse_; }
    double sheetCirculation() const { return sheetCirculation_; }
    // The flow's total vorticity after the last step, zero by Kelvin's theorem: the blobs' circulation, plus for
    // a turning body its own 2 Omega A less the blobs' part behind its wall, both at the last release.
    double totalCirculation() const {
        return blobs_.totalCirculation() + lastCreation_.bodyVorticity - lastCreation_.interiorCirculation;
    }
    // Velocity of the fluid at points (both parts), for output and tests.
    void velocities(const std::vector<Vec2>& points, double t, const BoundaryState& b, std::vector<Vec2>& u) const;
    void updateForce(double t);  // the bound sheet at t and the force over the step that ends at t
    BoundaryState solveBoundary(double t, const VortexBlobs& blobs) const { return solveBoundary(t, blobs, surface_); }
    BoundaryState solveBoundary(double t, const VortexBlobs& blobs, const SurfaceState& surface) const;
    // The linear pressure force rho int (dphi/dt) n ds at time t (mean-position body under a free surface).
    Vec2 pressureForce(double t) const;
    // Under a free surface: the tank's added mass for the body at its mean position with Phi = 0 on the surface
    // (the infinite-frequency limit: the force's part that follows the body's acceleration at once).
    Eigen::Matrix2d tankAddedMass() const;
    // With parameters().pressureForce, in unbounded fluid, for a body that does not turn: the force by pressure
    // integration with the vorticity (BernoulliPressure.hpp), at forceTime() (the mean of its values at the two
    // ends of the last step), beside the impulse force; hasBernoulliForce() says whether there is one.
    bool hasBernoulliForce() const { return bernoulliSamples_ >= 2; }
    Vec2 bernoulliForce() const { return bernoulliForce_; }
    // The pressure p [Pa] on each panel of the contour (up to a constant) from the last pressure integration, at
    // bernoulliPressureTime() (an instant, not a step's mean); empty before the first one or without it.
    const Eigen::VectorXd& bernoulliPanelPressure() const { return bernoulliPanel_; }
    double bernoulliPressureTime() const { return bernoulliPanelTime_; }

private:
    struct Impulse {
        Vec2 linear;
        double angular;  // about the origin
    };
    Impulse totalImpulse(double t, const BoundaryState& b) const;
    // U_b + Omega x r at the panel midpoints of the posed contour (U_b itself when the body does not turn).
    std::vector<Vec2> panelVelocities(double t, const BodyContour& contour) const;
    // The Bernoulli-pressure force at t (blobs_ as they are, with their velocities and the slip of b).
    void updateBernoulliForce(double t, const BoundaryState& b, const std::vector<Vec2>& blobVelocity);
    void pushOutOfBody(double t);
    void keepInWater();
    void stepWithFreeSurface(double t, double dt);
    // The tank's factorised panel matrix with the body at origin (and, nonlinear, the surface where s puts it).
    std::shared_ptr<const MixedPotentialSolver> tankSolver(const Vec2& origin, double angle,
                                                           const SurfaceState& s) const;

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
    std::unique_ptr<BlobMerging> merging_;
    std::size_t lastMerged_ = 0;
    std::unique_ptr<FreeSurface> freeSurface_;
    SurfaceState surface_;
    mutable std::shared_ptr<const MixedPotentialSolver> tank_;  // factorised for the body at tankOrigin_
    mutable Vec2 tankOrigin_ = Vec2::Zero();
    mutable Eigen::VectorXd tankEta_;  // nonlinear: the surface heights tank_ was built with
    mutable double tankAngle_ = 0.0;
    mutable std::unique_ptr<BodyContour> posed_;  // the contour turned by posedAngle_ (roll)
    mutable double posedAngle_ = 0.0;
    double polarMoment_ = 0.0, rotationArea_ = 0.0;  // J_c = int |x - x_c|^2 dA and A of the section
    // a body that turns and sheds: the potential carries a circulation about it (CirculationSheet.hpp)
    bool carriesCirculation() const { return motion_->rotates() && creation_->releases(); }
    // Kelvin for a turning body, for the blobs' vorticity in the water: the blobs from firstNew on make up their
    // part behind the wall
    void balanceInteriorCirculation(double t, std::size_t firstNew);
    // Adds the circulation sheet's velocity at targets whose first ones are the contour's panel midpoints.
    void addCirculationSheet(const BodyContour& contour, const Vec2& origin, double circulation,
                             const std::vector<Vec2>& targets, std::vector<Vec2>& u) const;
    // the body's rigid turning as vorticity, 2 Omega A (the midpoint rule's A, as the sheet's integrals are taken)
    double bodyVorticity(double t) const { return 2.0 * motion_->angularVelocity(t) * rotationArea_; }
    double moment_ = 0.0, angularImpulse_ = 0.0;
    Vec2 bernoulliForce_ = Vec2::Zero(), bernoulliAtStart_ = Vec2::Zero();
    int bernoulliSamples_ = 0;
    Eigen::VectorXd bernoulliPanel_;  // rho times BodyPressure::kinematic, at bernoulliPanelTime_
    double bernoulliPanelTime_ = 0.0;
};

}  // namespace op::vortex
