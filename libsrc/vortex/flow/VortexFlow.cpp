#include "vortex/flow/VortexFlow.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "vortex/flow/SurfaceSlip.hpp"

namespace op::vortex {

VortexFlow::VortexFlow(BodyContour contour, std::unique_ptr<BodyMotion> motion,
                       std::unique_ptr<VelocitySummation> summation, std::unique_ptr<VorticityCreation> creation,
                       std::unique_ptr<Diffusion> diffusion, VortexFlowParameters parameters, double startTime)
    : solver_(std::move(contour)),
      motion_(std::move(motion)),
      summation_(std::move(summation)),
      creation_(std::move(creation)),
      diffusion_(std::move(diffusion)),
      parameters_(parameters),
      time_(startTime) {}

BoundaryState VortexFlow::solveBoundary(double t, const VortexBlobs& blobs) const {
    const auto& panels = solver_.contour().panels;
    const Vec2 xb = motion_->position(t), Ub = motion_->velocity(t);
    std::vector<Vec2> midpoints(panels.size()), uw;
    for (std::size_t j = 0; j < panels.size(); ++j) midpoints[j] = xb + panels[j].midpoint();
    summation_->velocities(blobs, midpoints, uw);
    BoundaryState b;
    b.q.resize(solver_.size());
    for (int j = 0; j < solver_.size(); ++j) b.q[j] = (Ub - uw[j]).dot(panels[j].normal());
    b.phi = solver_.potential(b.q);
    b.slip = surfaceSlip(solver_.contour(), b.phi, uw, Ub);
    b.blobTangential.resize(solver_.size());
    for (int j = 0; j < solver_.size(); ++j) b.blobTangential[j] = uw[j].dot(panels[j].tangent());
    return b;
}

void VortexFlow::velocities(const std::vector<Vec2>& points, double t, const BoundaryState& b,
                            std::vector<Vec2>& u) const {
    summation_->velocities(blobs_, points, u);
    const Vec2 xb = motion_->position(t);
    const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) u[i] += solver_.velocityAt(points[i] - xb, b.q, b.phi);
}

Vec2 VortexFlow::totalImpulse(double t, const BoundaryState& b) const {
    Vec2 p = Vec2::Zero();
    for (std::size_t k = 0; k < blobs_.size(); ++k)
        p += blobs_.circulation[k] * Vec2(blobs_.position[k].y(), -blobs_.position[k].x());
    // The bound sheet gamma = dphi/ds + (u_omega - U_b) . t, its dphi/ds part summed by parts,
    //   int dphi/ds (z, -x) ds = -int phi n ds  (Lamb's impulse: no difference across the edge singularity).
    const Vec2 xb = motion_->position(t), Ub = motion_->velocity(t);
    const auto& panels = solver_.contour().panels;
    for (std::size_t j = 0; j < panels.size(); ++j) {
        const Vec2 x = xb + panels[j].midpoint();
        const double ell = panels[j].length();
        p -= b.phi[j] * ell * panels[j].normal();
        p += (b.blobTangential[j] - Ub.dot(panels[j].tangent())) * ell * Vec2(x.y(), -x.x());
    }
    return parameters_.rho * p;
}

void VortexFlow::step(double dt) {
    if (!(dt > 0.0)) throw FatalError("vortexPlate: time step must be positive");
    const double t = time_;
    // 1. the bound sheet at t, and the force from the change of impulse over the last step
    boundary_ = solveBoundary(t, blobs_);
    sheetCirculation_ = 0.0;
    for (int j = 0; j < solver_.size(); ++j)
        sheetCirculation_ += boundary_.slip[j] * solver_.contour().panels[j].length();
    const Vec2 impulse = totalImpulse(t, boundary_);
    if (haveImpulse_) {
        const double h = t - impulseTime_;
        const double area = solver_.contour().area;
        force_ = -(impulse - impulse_) / h +
                 parameters_.rho * area * (motion_->velocity(t) - motion_->velocity(impulseTime_)) / h;
        forceTime_ = 0.5 * (t + impulseTime_);
    }
    impulse_ = impulse;
    impulseTime_ = t;
    haveImpulse_ = true;

    // 2. vorticity creation
    const CreationContext context{solver_.contour(), motion_->position(t),     boundary_.slip, dt,
                                  parameters_.core,  parameters_.releaseHeight};
    lastCreation_ = creation_->create(context, blobs_);
    if (blobs_.size() == 0) {
        time_ = t + dt;
        return;
    }

    // 3. Heun convection
    const BoundaryState b1 = creation_->releases() ? solveBoundary(t, blobs_) : boundary_;
    std::vector<Vec2> k1, k2;
    velocities(blobs_.position, t, b1, k1);
    const VortexBlobs start = blobs_;
    for (std::size_t k = 0; k < blobs_.size(); ++k) blobs_.position[k] = start.position[k] + dt * k1[k];
    const BoundaryState b2 = solveBoundary(t + dt, blobs_);
    velocities(blobs_.position, t + dt, b2, k2);
    for (std::size_t k = 0; k < blobs_.size(); ++k) blobs_.position[k] = start.position[k] + 0.5 * dt * (k1[k] + k2[k]);

    // 4. diffusion and the no-entry condition
    diffusion_->diffuse(blobs_, parameters_.nu, dt);
    time_ = t + dt;
    pushOutOfBody(time_);
    for (const Vec2& x : blobs_.position)
        if (!std::isfinite(x.x()) || !std::isfinite(x.y()))
            throw FatalError("vortexPlate: a vortex element's position is not finite at time " + std::to_string(time_) +
                             "; reduce deltaT or enlarge the nascent core");
}

void VortexFlow::pushOutOfBody(double t) {
    const Vec2 xb = motion_->position(t);
    const auto& panels = solver_.contour().panels;
    for (Vec2& x : blobs_.position) {
        // inside a convex contour: behind every panel; leave through the panel it is least deep behind
        double least = -std::numeric_limits<double>::infinity();
        int exit = -1;
        for (std::size_t j = 0; j < panels.size(); ++j) {
            const double depth = (x - xb - panels[j].midpoint()).dot(panels[j].normal());
            if (depth >= 0.0) {
                exit = -1;
                break;
            }
            if (depth > least) {
                least = depth;
                exit = static_cast<int>(j);
            }
        }
        if (exit >= 0) x += (parameters_.releaseHeight - least) * panels[exit].normal();
    }
}

}  // namespace op::vortex
