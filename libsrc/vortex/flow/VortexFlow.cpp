#include "vortex/flow/VortexFlow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "vortex/flow/SurfaceSlip.hpp"
#include "vortex/forces/BernoulliPressure.hpp"
#include "vortex/forces/InteriorVorticity.hpp"
#include "vortex/panels/CirculationSheet.hpp"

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
      time_(startTime) {
    // The section's area and polar moment about its centre by the panels' midpoint rule, as the bound sheet's
    // integrals are taken: A = (1/2) sum (r . n) ds, J_c = (1/4) sum |r|^2 (r . n) ds (divergence theorem), so
    // that a turning circle's sheet, interior and own angular momentum cancel exactly.
    for (const Panel& p : solver_.contour().panels) {
        const Vec2 r = p.midpoint();
        rotationArea_ += 0.5 * r.dot(p.normal()) * p.length();
        polarMoment_ += 0.25 * r.squaredNorm() * r.dot(p.normal()) * p.length();
    }
    motion_->setAddedMass(solver_.addedMass(parameters_.rho));  // a free body takes the reaction on its left side
}

void VortexFlow::setFreeSurface(std::unique_ptr<FreeSurface> freeSurface) {
    if (freeSurface && freeSurface->bodyAtMeanPosition() && motion_->rotates())
        throw InputError(
            "freeSurface bodyPosition mean is the linear radiation problem of a translating body; a "
            "rolling body needs bodyPosition moving");
    if (freeSurface && freeSurface->bodyAtMeanPosition() && creation_->releases())
        throw InputError(
            "freeSurface bodyPosition mean is the linear radiation problem (the body's panels stay at its mean "
            "position): it needs vorticityCreation none; use bodyPosition moving with vorticity");
    freeSurface_ = std::move(freeSurface);
    surface_ = freeSurface_ ? freeSurface_->still() : SurfaceState{};
    tank_.reset();
    // a free body takes the tank's added mass out of its force: the body's at its mean position with the surface
    // held at Phi = 0 (the infinite-frequency limit, the part of the force that follows the acceleration at once)
    if (freeSurface_ && motion_->responds()) motion_->setAddedMass(tankAddedMass());
}

BodyContour rotated(const BodyContour& contour, double angle) {
    const Eigen::Rotation2Dd R(angle);
    BodyContour c = contour;
    for (Panel& p : c.panels) {
        p.start = R * p.start;
        p.end = R * p.end;
    }
    for (Corner& k : c.corners) {
        k.point = R * k.point;
        k.outward = R * k.outward;
    }
    return c;
}

const BodyContour& VortexFlow::bodyContour(double t) const {
    const double angle = motion_->angle(t);
    if (angle == 0.0) return solver_.contour();
    if (!posed_ || posedAngle_ != angle) {
        posed_ = std::make_unique<BodyContour>(rotated(solver_.contour(), angle));
        posedAngle_ = angle;
    }
    return *posed_;
}

std::vector<Vec2> VortexFlow::panelVelocities(double t, const BodyContour& contour) const {
    const Vec2 Ub = motion_->velocity(t);
    std::vector<Vec2> u(contour.panels.size(), Ub);
    const double Omega = motion_->angularVelocity(t);
    if (Omega != 0.0)
        for (std::size_t j = 0; j < u.size(); ++j) {
            const Vec2 r = contour.panels[j].midpoint();
            u[j] += Omega * Vec2(-r.y(), r.x());
        }
    return u;
}

VortexFlowState VortexFlow::state() const {
    VortexFlowState s;
    s.time = time_;
    s.blobs = blobs_;
    s.surface = surface_;
    s.haveImpulse = haveImpulse_;
    s.impulse = impulse_;
    s.impulseTime = impulseTime_;
    s.force = force_;
    s.forceTime = forceTime_;
    s.sheetCirculation = sheetCirculation_;
    s.lastCreation = lastCreation_;
    s.diffusionSteps = diffusion_->steps();
    s.angularImpulse = angularImpulse_;
    s.moment = moment_;
    s.pressureForceAtStart = bernoulliAtStart_;
    s.pressureForce = bernoulliForce_;
    s.pressureForceSamples = bernoulliSamples_;
    s.bodySegment = motion_->segment();
    return s;
}

void VortexFlow::restoreState(VortexFlowState state) {
    const long panels = freeSurface_ ? freeSurface_->surfacePanels() : 0;
    if (state.surface.eta.size() != panels || state.surface.potential.size() != panels)
        throw FatalError("internal: a restored surface state has " + std::to_string(state.surface.eta.size()) +
                         " eta and " + std::to_string(state.surface.potential.size()) + " Phi values for " +
                         std::to_string(panels) + " free-surface panels");
    const std::size_t n = state.blobs.position.size();
    if (state.blobs.circulation.size() != n || state.blobs.core.size() != n)
        throw FatalError("internal: a restored blob set has arrays of different lengths");
    time_ = state.time;
    blobs_ = std::move(state.blobs);
    surface_ = std::move(state.surface);
    haveImpulse_ = state.haveImpulse;
    impulse_ = state.impulse;
    impulseTime_ = state.impulseTime;
    force_ = state.force;
    forceTime_ = state.forceTime;
    sheetCirculation_ = state.sheetCirculation;
    lastCreation_ = state.lastCreation;
    diffusion_->setSteps(state.diffusionSteps);
    angularImpulse_ = state.angularImpulse;
    moment_ = state.moment;
    bernoulliAtStart_ = state.pressureForceAtStart;
    bernoulliForce_ = state.pressureForce;
    bernoulliSamples_ = state.pressureForceSamples;
    if (motion_->responds()) motion_->restoreSegment(state.bodySegment);
    boundary_ = BoundaryState{};
}

std::shared_ptr<const MixedPotentialSolver> VortexFlow::tankSolver(const Vec2& origin, double angle,
                                                                   const SurfaceState& s) const {
    const bool nonlinear = freeSurface_->nonlinear();
    if (tank_ && origin == tankOrigin_ && angle == tankAngle_ && (!nonlinear || tankEta_ == s.eta)) return tank_;
    const std::vector<Panel> body = angle == 0.0 ? solver_.contour().panels : rotated(solver_.contour(), angle).panels;
    const Tank& tank = freeSurface_->tank();
    std::vector<Panel> panels;
    std::vector<bool> dirichlet;
    for (const Panel& p : body) {
        panels.push_back({origin + p.start, origin + p.end});
        dirichlet.push_back(false);
        if (panels.back().start.y() >= 0.0 || panels.back().end.y() >= 0.0 ||
            std::abs(panels.back().start.x()) >= 0.5 * tank.length || panels.back().start.y() <= -tank.depth)
            throw FatalError("vortexPlate: the body is not inside the tank below the still-water line at (" +
                             std::to_string(origin.x()) + ", " + std::to_string(origin.y()) +
                             "): reduce motion/amplitude or increase motion/submergence (constant/bodyProperties)");
    }
    const std::vector<Panel> tankPanels = freeSurface_->panels(s);
    for (int j = 0; j < static_cast<int>(tankPanels.size()); ++j) {
        panels.push_back(tankPanels[j]);
        dirichlet.push_back(j < tank.surfacePanels);
    }
    tank_ = std::make_shared<const MixedPotentialSolver>(std::move(panels), std::move(dirichlet));
    tankOrigin_ = origin;
    tankAngle_ = angle;
    if (nonlinear) tankEta_ = s.eta;
    return tank_;
}

BoundaryState VortexFlow::solveBoundary(double t, const VortexBlobs& blobs, const SurfaceState& surface) const {
    const BodyContour& contour = bodyContour(t);
    const auto& panels = contour.panels;
    const int nb = solver_.size();
    const std::vector<Vec2> Ubj = panelVelocities(t, contour);  // U_b + Omega x r at the panel midpoints
    BoundaryState b;
    if (!freeSurface_) {
        const Vec2 xb = motion_->position(t);
        std::vector<Vec2> midpoints(panels.size()), uw;
        for (std::size_t j = 0; j < panels.size(); ++j) midpoints[j] = xb + panels[j].midpoint();
        summation_->velocities(blobs, midpoints, uw);
        if (carriesCirculation()) {
            b.circulation = -blobs.totalCirculation();
            addCirculationSheet(contour, xb, b.circulation, midpoints, uw);
        }
        b.q.resize(nb);
        for (int j = 0; j < nb; ++j) b.q[j] = (Ubj[j] - uw[j]).dot(panels[j].normal());
        b.phi = solver_.potential(b.q);
        b.slip = surfaceSlip(contour, b.phi, uw, Ubj);
        b.blobTangential.resize(nb);
        for (int j = 0; j < nb; ++j) b.blobTangential[j] = uw[j].dot(panels[j].tangent());
        b.panelOrigin = xb;
        return b;
    }
    // Tank: body panels, then the free surface, walls and bottom; u_omega at their midpoints and at the surface
    // panels' end points (for phi_omega along the surface).
    const Vec2 origin = freeSurface_->bodyAtMeanPosition() ? motion_->meanPosition() : motion_->position(t);
    b.tank = tankSolver(origin, motion_->angle(t), surface);
    const MixedPotentialSolver& solver = *b.tank;
    const int n = solver.size(), ns = freeSurface_->surfacePanels();
    std::vector<Vec2> targets(n + ns + 1), uw;
    for (int j = 0; j < n; ++j) targets[j] = solver.panels()[j].midpoint();
    for (int i = 0; i < ns; ++i) targets[n + i] = solver.panels()[nb + i].start;
    targets[n + ns] = solver.panels()[nb + ns - 1].end;
    if (blobs.size() > 0)
        summation_->velocities(blobs, targets, uw);
    else
        uw.assign(targets.size(), Vec2::Zero());
    if (carriesCirculation()) {
        b.circulation = -blobs.totalCirculation();
        addCirculationSheet(contour, origin, b.circulation, targets, uw);
    }
    // phi_omega along the surface (up to a constant, which shifts phi by a constant only): the integral of
    // u_omega . t, quadratic on each panel through its end points and midpoint.
    Eigen::VectorXd known(n);
    double phiOmega = 0.0;
    for (int i = 0; i < ns; ++i) {
        const Panel& p = solver.panels()[nb + i];
        const double ell = p.length();
        const Vec2 t = p.tangent();
        const double ua = uw[n + i].dot(t), um = uw[nb + i].dot(t), ub = uw[n + i + 1].dot(t);
        known[nb + i] = surface.potential[i] - (phiOmega + ell * (5 * ua + 8 * um - ub) / 24);
        phiOmega += ell * (ua + 4 * um + ub) / 6;
    }
    double bodyFlux = 0.0, perimeter = 0.0;
    for (int j = 0; j < n; ++j) {
        if (j >= nb && j < nb + ns) continue;
        const Vec2 normal = solver.panels()[j].normal();
        known[j] = (j < nb ? Vec2(Ubj[j] - uw[j]) : Vec2(-uw[j])).dot(normal);
        if (j < nb) {
            bodyFlux += known[j] * solver.panels()[j].length();
            perimeter += solver.panels()[j].length();
        }
    }
    // The body is closed and u_omega divergence-free, so int (U_b - u_omega) . n ds = 0 exactly; sampled at the
    // midpoints of panels a blob sits next to it is not, and in the closed tank that spurious source would have to
    // leave through the free surface (its volume would drift). The sampling error is removed evenly.
    for (int j = 0; j < nb; ++j) known[j] -= bodyFlux / perimeter;
    solver.solve(known, b.allPhi, b.allQ);
    b.phi = b.allPhi.head(nb);
    b.q = b.allQ.head(nb);
    const std::vector<Vec2> uwBody(uw.begin(), uw.begin() + nb);
    b.slip = surfaceSlip(contour, b.phi, uwBody, Ubj);
    b.blobTangential.resize(nb);
    for (int j = 0; j < nb; ++j) b.blobTangential[j] = uw[j].dot(panels[j].tangent());
    b.dphidz = -b.allQ.segment(nb, ns);  // the surface panels' normal is -z
    b.wOmega.resize(ns);
    // the panel mean of w_omega (Simpson), as q is the panel mean of dphi/dn: eta_i is then the panel's mean
    // elevation and the surface volume changes by the flux through the panels, not by a midpoint sample of it
    for (int i = 0; i < ns; ++i) b.wOmega[i] = (uw[n + i].y() + 4 * uw[nb + i].y() + uw[n + i + 1].y()) / 6;
    if (freeSurface_->nonlinear()) {
        // out of the water: -(q + u_omega . n) with n the panel's normal into the water, both panel means
        b.surfaceNormalVelocity.resize(ns);
        for (int i = 0; i < ns; ++i) {
            const Vec2 normal = solver.panels()[nb + i].normal();
            b.surfaceNormalVelocity[i] =
                -(b.allQ[nb + i] + (uw[n + i] + 4 * uw[nb + i] + uw[n + i + 1]).dot(normal) / 6);
        }
    }
    b.panelOrigin = origin;
    return b;
}

void VortexFlow::addCirculationSheet(const BodyContour& contour, const Vec2& origin, double circulation,
                                     const std::vector<Vec2>& targets, std::vector<Vec2>& u) const {
    // on the panels themselves the sheet's own jump is taken on the fluid side; the other targets by the panel sum
    const std::size_t nb = contour.panels.size();
    const std::vector<Vec2> sheet = circulationSheetAtPanels(contour, circulation);
    for (std::size_t j = 0; j < nb; ++j) u[j] += sheet[j];
    if (targets.size() == nb) return;
    const std::vector<Vec2> offBody(targets.begin() + static_cast<long>(nb), targets.end());
    std::vector<Vec2> sheetOff(offBody.size(), Vec2::Zero());
    addCirculationSheetVelocity(contour, origin, circulation, offBody, sheetOff);
    for (std::size_t k = 0; k < sheetOff.size(); ++k) u[nb + k] += sheetOff[k];
}

void VortexFlow::velocities(const std::vector<Vec2>& points, double t, const BoundaryState& b,
                            std::vector<Vec2>& u) const {
    summation_->velocities(blobs_, points, u);
    if (b.circulation != 0.0)
        addCirculationSheetVelocity(bodyContour(t), motion_->position(t), b.circulation, points, u);
    if (freeSurface_) {
        b.tank->addVelocities(points, b.allPhi, b.allQ, u);
        return;
    }
    const double angle = motion_->angle(t);
    if (angle == 0.0) {
        solver_.addVelocities(points, motion_->position(t), b.q, b.phi, u);
        return;
    }
    // the panel sum is in the body's frame: turn the points into it and the velocities back
    const Eigen::Rotation2Dd R(angle);
    const Vec2 xb = motion_->position(t);
    std::vector<Vec2> local(points.size()), ub(points.size(), Vec2::Zero());
    for (std::size_t k = 0; k < points.size(); ++k) local[k] = R.inverse() * (points[k] - xb);
    solver_.addVelocities(local, Vec2::Zero(), b.q, b.phi, ub);
    for (std::size_t k = 0; k < points.size(); ++k) u[k] += R * ub[k];
}

Eigen::Matrix2d VortexFlow::tankAddedMass() const {
    const MixedPotentialSolver& solver = *tankSolver(motion_->meanPosition(), 0.0, freeSurface_->still());
    const int nb = solver_.size();
    Eigen::Matrix2d m;
    for (int dir = 0; dir < 2; ++dir) {
        Eigen::VectorXd known = Eigen::VectorXd::Zero(solver.size()), psi, dpsidn;
        for (int j = 0; j < nb; ++j) known[j] = solver.panels()[j].normal()[dir];
        solver.solve(known, psi, dpsidn);
        for (int i = 0; i < 2; ++i) {
            double integral = 0.0;
            for (int j = 0; j < nb; ++j) integral += psi[j] * solver.panels()[j].length() * solver.panels()[j].normal()[i];
            m(i, dir) = -parameters_.rho * integral;
        }
    }
    return m;
}

Vec2 VortexFlow::pressureForce(double t) const {
    // the acceleration potential psi = dphi/dt (no vorticity: the mean-position radiation problem)
    const MixedPotentialSolver& solver = *tankSolver(motion_->meanPosition(), 0.0, surface_);
    const int nb = solver_.size(), ns = freeSurface_->surfacePanels();
    const Vec2 a = motion_->acceleration(t);
    Eigen::VectorXd known = Eigen::VectorXd::Zero(solver.size());
    for (int j = 0; j < nb; ++j) known[j] = a.dot(solver.panels()[j].normal());
    known.segment(nb, ns) = freeSurface_->potentialRate(surface_);
    Eigen::VectorXd psi, dpsidn;
    solver.solve(known, psi, dpsidn);
    Vec2 F = Vec2::Zero();
    for (int j = 0; j < nb; ++j) F += psi[j] * solver.panels()[j].length() * solver.panels()[j].normal();
    return parameters_.rho * F;
}

void VortexFlow::updateBernoulliForce(double t, const BoundaryState& b, const std::vector<Vec2>& blobVelocity) {
    if (!parameters_.pressureForce || motion_->angle(t) != 0.0 || motion_->angularVelocity(t) != 0.0) {
        bernoulliSamples_ = 0;
        bernoulliPanel_.resize(0);
        return;
    }
    BodyPressure pressure = bernoulliPressure(solver_, motion_->position(t), motion_->velocity(t),
                                              motion_->acceleration(t), b.slip, blobs_, blobVelocity, parameters_.rho);
    const Vec2 F = pressure.force;
    bernoulliPanel_ = parameters_.rho * pressure.kinematic;
    bernoulliPanelTime_ = t;
    // the impulse force belongs to the middle of the last step: so does the mean of this one at its two ends
    bernoulliForce_ = 0.5 * (bernoulliAtStart_ + F);
    bernoulliAtStart_ = F;
    ++bernoulliSamples_;
}

VortexFlow::Impulse VortexFlow::totalImpulse(double t, const BoundaryState& b) const {
    Vec2 p = Vec2::Zero();
    double angular = 0.0;  // (1/2) int |x|^2 omega dA over the blobs, the bound sheet and the body's interior
    double counted = blobs_.totalCirculation();  // the vorticity these integrals count, zero by Kelvin
    for (std::size_t k = 0; k < blobs_.size(); ++k) {
        p += blobs_.circulation[k] * Vec2(blobs_.position[k].y(), -blobs_.position[k].x());
        angular += 0.5 * blobs_.circulation[k] * blobs_.position[k].squaredNorm();
    }
    if (parameters_.excludeInteriorVorticity) {
        const InteriorImpulse inside = interiorImpulse(bodyContour(t), motion_->position(t), blobs_);
        p -= inside.linear;
        angular -= inside.angular;
        counted -= inside.circulation;
    }
    // The bound sheet gamma = dphi/ds + (u_omega - U_b) . t, its dphi/ds part summed by parts,
    //   int dphi/ds (z, -x) ds = -int phi n ds  (Lamb's impulse: no difference across the edge singularity),
    //   int dphi/ds |x|^2 ds / 2 = -int phi (x . t) ds.
    const BodyContour& contour = bodyContour(t);
    const Vec2 xb = motion_->position(t), Ub = motion_->velocity(t);
    const std::vector<Vec2> Ubj = panelVelocities(t, contour);
    const auto& panels = contour.panels;
    for (std::size_t j = 0; j < panels.size(); ++j) {
        const Vec2 x = xb + panels[j].midpoint();
        const double ell = panels[j].length();
        const double sheet = b.blobTangential[j] - Ubj[j].dot(panels[j].tangent());
        p -= b.phi[j] * ell * panels[j].normal();
        p += sheet * ell * Vec2(x.y(), -x.x());
        angular += -b.phi[j] * ell * x.dot(panels[j].tangent()) + 0.5 * sheet * ell * x.squaredNorm();
        counted += sheet * ell;
    }
    // The body as fluid turning with it: vorticity 2 Omega inside (its impulse 2 Omega A (z_c, -x_c) and moment
    // Omega J_0, J_0 = J_c + A |x_c|^2), plus the body's own angular momentum A x_c x U + Omega J_c, whose rate the
    // moment also carries (the linear counterpart, A U, enters the force in step()).
    const double Omega = motion_->angularVelocity(t), A = rotationArea_;
    if (Omega != 0.0) p += 2.0 * Omega * A * Vec2(xb.y(), -xb.x());
    angular +=
        Omega * (polarMoment_ + A * xb.squaredNorm()) + A * (xb.x() * Ub.y() - xb.y() * Ub.x()) + Omega * polarMoment_;
    // A turning body's layer is of one sign, and the midpoint rule's sheet circulation misses the part of the
    // blobs' tails behind the wall by a fraction of it: the integrals then count a net vorticity, and an impulse of
    // nonzero total depends on the origin (a circle turning 1 m from it felt a force as large as its moment). The
    // net is taken off the sheet, spread along the contour as the sheet is.
    if (carriesCirculation()) {
        const double net = counted + 2.0 * Omega * A;
        double perimeter = 0.0, meanSquare = 0.0;
        Vec2 mean = Vec2::Zero();
        for (const Panel& panel : panels) {
            const Vec2 x = xb + panel.midpoint();
            perimeter += panel.length();
            mean += panel.length() * x;
            meanSquare += panel.length() * x.squaredNorm();
        }
        mean /= perimeter;
        p -= net * Vec2(mean.y(), -mean.x());
        angular -= 0.5 * net * meanSquare / perimeter;
    }
    return {parameters_.rho * p, parameters_.rho * angular};
}

void VortexFlow::updateForce(double t) {
    boundary_ = solveBoundary(t, blobs_);
    sheetCirculation_ = 0.0;
    for (int j = 0; j < solver_.size(); ++j)
        sheetCirculation_ += boundary_.slip[j] * solver_.contour().panels[j].length();
    if (freeSurface_ && freeSurface_->bodyAtMeanPosition()) {
        force_ = pressureForce(t);
        forceTime_ = t;
        return;
    }
    const Impulse impulse = totalImpulse(t, boundary_);
    if (haveImpulse_) {
        const double h = t - impulseTime_;
        const double area = solver_.contour().area;
        force_ = -(impulse.linear - impulse_) / h +
                 parameters_.rho * area * (motion_->velocity(t) - motion_->velocity(impulseTime_)) / h;
        forceTime_ = 0.5 * (t + impulseTime_);
        // about the origin, then about the body's centre at the force's time
        const Vec2 xc = motion_->position(forceTime_);
        moment_ = (impulse.angular - angularImpulse_) / h - (xc.x() * force_.y() - xc.y() * force_.x());
    }
    impulse_ = impulse.linear;
    angularImpulse_ = impulse.angular;
    impulseTime_ = t;
    haveImpulse_ = true;
}

void VortexFlow::evaluateForceAtEnd() {
    updateForce(time_);
    if (freeSurface_) return;  // the pressure integration is the unbounded fluid's
    // the pressure force's value at the end, without the blobs the next step would release
    std::vector<Vec2> u;
    if (blobs_.size() > 0) velocities(blobs_.position, time_, boundary_, u);
    updateBernoulliForce(time_, boundary_, u);
}

void VortexFlow::step(double dt) {
    if (!(dt > 0.0)) throw FatalError("vortexPlate: time step must be positive");
    const double t = time_;
    // 1. the bound sheet at t, and the force from the change of impulse over the last step, which moves a free
    //    body over this one
    updateForce(t);
    if (motion_->responds()) {
        motion_->startStep(t, dt, force_);
        // the linear pressure force belongs to t itself: with the acceleration the body now has there, so that the
        // force reported and the motion reported agree (the split took out exactly the part that changes)
        if (freeSurface_ && freeSurface_->bodyAtMeanPosition()) force_ = pressureForce(t);
    }
    if (freeSurface_ && freeSurface_->bodyAtMeanPosition()) {
        stepWithFreeSurface(t, dt);
        return;
    }

    // 2. vorticity creation
    const CreationContext context{bodyContour(t),   motion_->position(t),      boundary_.slip,  dt,
                                  parameters_.core, parameters_.releaseHeight, bodyVorticity(t)};
    const std::size_t firstNew = blobs_.size();
    lastCreation_ = creation_->create(context, blobs_);
    if (carriesCirculation() && parameters_.excludeInteriorVorticity) balanceInteriorCirculation(t, firstNew);
    if (freeSurface_) {
        stepWithFreeSurface(t, dt);
        return;
    }
    if (blobs_.size() == 0) {
        updateBernoulliForce(t, boundary_, {});
        time_ = t + dt;
        return;
    }

    // 3. Heun convection
    const BoundaryState b1 = creation_->releases() ? solveBoundary(t, blobs_) : boundary_;
    std::vector<Vec2> k1, k2;
    velocities(blobs_.position, t, b1, k1);
    updateBernoulliForce(t, b1, k1);
    const VortexBlobs start = blobs_;
    for (std::size_t k = 0; k < blobs_.size(); ++k) blobs_.position[k] = start.position[k] + dt * k1[k];
    const BoundaryState b2 = solveBoundary(t + dt, blobs_);
    velocities(blobs_.position, t + dt, b2, k2);
    for (std::size_t k = 0; k < blobs_.size(); ++k) blobs_.position[k] = start.position[k] + 0.5 * dt * (k1[k] + k2[k]);

    // 4. diffusion and the no-entry condition (pushOutOfBody also moves out the lattice points a remesh put inside)
    diffusion_->diffuse(blobs_, parameters_.nu, dt);
    time_ = t + dt;
    if (merging_) lastMerged_ = merging_->merge(blobs_, motion_->position(time_));
    pushOutOfBody(time_);
    for (const Vec2& x : blobs_.position)
        if (!std::isfinite(x.x()) || !std::isfinite(x.y()))
            throw FatalError("vortexPlate: a vortex element's position is not finite at time " + std::to_string(time_) +
                             "; reduce deltaT or enlarge the nascent core");
}

void VortexFlow::balanceInteriorCirculation(double t, std::size_t firstNew) {
    // A turning body's wall layer has one sign all round, so its Gaussians' tails behind the wall (inside the
    // body, InteriorVorticity.hpp) add up instead of cancelling, and the slip the release cancels is the flow's
    // outside them. Kelvin's theorem is for the water's vorticity: counting the tails would take their
    // circulation from every release and leave that much slip on the wall (a cylinder spun up: torque rms error
    // 0.66 counting them, 0.38 not; RotatingCylinderSpinUpTest). The new blobs make up the difference, each by the
    // same amount; the part of it that falls behind
    // the wall is their own interior fraction, so one linear solve settles it.
    const std::size_t n = blobs_.size();
    if (n == firstNew) return;
    const BodyContour& contour = bodyContour(t);
    const Vec2 xb = motion_->position(t);
    const double count = static_cast<double>(n - firstNew);
    double outsideFraction = 0.0;
    for (std::size_t k = firstNew; k < n; ++k)
        outsideFraction += 1.0 - interiorMoments(contour, xb, blobs_.position[k], blobs_.core[k]).m0;
    const double inside = interiorImpulse(contour, xb, blobs_).circulation;
    const double excess = blobs_.totalCirculation() - inside + lastCreation_.bodyVorticity;
    const double share = -excess / outsideFraction;
    for (std::size_t k = firstNew; k < n; ++k) blobs_.circulation[k] += share;
    lastCreation_.released += share * count;
    lastCreation_.kelvinCorrection -= share * count;
    lastCreation_.interiorCirculation = inside + share * (count - outsideFraction);
}

void VortexFlow::stepWithFreeSurface(double t, double dt) {
    // classical Runge-Kutta over (blob positions, eta, Phi); each stage solves the tank at its own time
    if (dt > freeSurface_->maxTimeStep())
        throw FatalError("vortexPlate: deltaT " + std::to_string(dt) +
                         " s exceeds the free surface's stability limit " +
                         std::to_string(freeSurface_->maxTimeStep()) +
                         " s (RK4 on the shortest surface wave, two panels long); reduce deltaT or enlarge "
                         "freeSurface/spacing");
    const std::vector<Vec2> x0 = blobs_.position;
    const SurfaceState s0 = surface_;
    std::vector<Vec2> kx[4];
    SurfaceState ks[4];
    const double stageTime[4] = {t, t + 0.5 * dt, t + 0.5 * dt, t + dt};
    const double stageStep[4] = {0.0, 0.5 * dt, 0.5 * dt, dt};
    for (int s = 0; s < 4; ++s) {
        SurfaceState state = s0;
        if (s > 0) {
            for (std::size_t k = 0; k < x0.size(); ++k) blobs_.position[k] = x0[k] + stageStep[s] * kx[s - 1][k];
            state.eta += stageStep[s] * ks[s - 1].eta;
            state.potential += stageStep[s] * ks[s - 1].potential;
        }
        const BoundaryState b =
            (s == 0 && !creation_->releases()) ? boundary_ : solveBoundary(stageTime[s], blobs_, state);
        if (!x0.empty()) velocities(blobs_.position, stageTime[s], b, kx[s]);
        if (freeSurface_->nonlinear()) {
            ks[s] = freeSurface_->nonlinearRates(state, b.surfaceNormalVelocity);
        } else {
            ks[s] = freeSurface_->rates(state, b.dphidz, b.wOmega);
        }
    }
    for (std::size_t k = 0; k < x0.size(); ++k)
        blobs_.position[k] = x0[k] + dt / 6.0 * (kx[0][k] + 2.0 * kx[1][k] + 2.0 * kx[2][k] + kx[3][k]);
    surface_.eta = s0.eta + dt / 6.0 * (ks[0].eta + 2.0 * ks[1].eta + 2.0 * ks[2].eta + ks[3].eta);
    surface_.potential =
        s0.potential + dt / 6.0 * (ks[0].potential + 2.0 * ks[1].potential + 2.0 * ks[2].potential + ks[3].potential);
    ++surface_.steps;
    if (freeSurface_->nonlinear() && freeSurface_->smoothingInterval() > 0 &&
        surface_.steps % freeSurface_->smoothingInterval() == 0)
        freeSurface_->smooth(surface_);

    // a surface steeper than a wave gets before it breaks is beyond linear theory: stop, with the state of the
    // last write time still on disk
    if (const FreeSurface::Steepest s = freeSurface_->steepest(surface_); !(s.slope <= freeSurface_->breakingSlope()))
        throw FatalError(
            std::string("vortexPlate: the ") + (freeSurface_->nonlinear() ? "nonlinear" : "linear") +
            " free surface breaks down at t = " + std::to_string(t + dt) + " s: its slope reaches " +
            std::to_string(s.slope) + " at x = " + std::to_string(s.x) + " m, steeper than freeSurface/breakingSlope " +
            std::to_string(freeSurface_->breakingSlope()) +
            " (Stokes' steepest wave; beyond it the surface breaks or " +
            (freeSurface_->nonlinear() ? "overturns, which a surface of vertically moving nodes cannot follow"
                                       : "overturns, which linear theory cannot follow") +
            "). The last written time folder holds the last good state. A smaller amplitude or a deeper submergence "
            "keeps the surface from breaking" +
            (freeSurface_->nonlinear() ? "" : "; freeSurface { type nonlinear; } follows steeper waves"));

    // then pushOutOfBody and keepInWater move out the lattice points a remesh put in the body or out of the water
    diffusion_->diffuse(blobs_, parameters_.nu, dt);
    time_ = t + dt;
    if (merging_) lastMerged_ = merging_->merge(blobs_, motion_->position(time_));
    if (blobs_.size() == 0) return;
    pushOutOfBody(time_);
    keepInWater();
    for (const Vec2& x : blobs_.position)
        if (!std::isfinite(x.x()) || !std::isfinite(x.y()))
            throw FatalError("vortexPlate: a vortex element's position is not finite at time " + std::to_string(time_) +
                             "; reduce deltaT or enlarge the nascent core");
}

void VortexFlow::keepInWater() {
    // linear theory: the water is z < 0; an element that comes nearer the still-water line than the surface's
    // vortexClearance, or nearer a wall than releaseHeight, is put back there (its circulation is kept, so
    // Kelvin's theorem still holds)
    const Tank& tank = freeSurface_->tank();
    const double margin = parameters_.releaseHeight, a = 0.5 * tank.length - margin;
    const double top = -std::max(margin, freeSurface_->vortexClearance());
    const bool nonlinear = freeSurface_->nonlinear();
    for (Vec2& x : blobs_.position) {
        x.x() = std::clamp(x.x(), -a, a);
        // nonlinear: the clearance below the surface where it is
        const double ceiling = top + (nonlinear ? freeSurface_->elevationAt(surface_, x.x()) : 0.0);
        x.y() = std::clamp(x.y(), -tank.depth + margin, ceiling);
    }
}

void VortexFlow::pushOutOfBody(double t) {
    const Vec2 xb = motion_->position(t);
    const auto& panels = bodyContour(t).panels;
    // A point on the contour, to round-off, counts as inside: a remeshing lattice point can fall exactly on a
    // panel's end (a circle's vertex at a half period), where the panels' velocity is infinite. (A margin of 1e-6
    // of the release height already moved blobs in the KC sweep and changed its C_D by round-off's chaos.)
    const double onContour = 1e-12 * parameters_.releaseHeight;
    for (Vec2& x : blobs_.position) {
        // inside a convex contour: behind every panel; leave through the panel it is least deep behind
        double least = -std::numeric_limits<double>::infinity();
        int exit = -1;
        for (std::size_t j = 0; j < panels.size(); ++j) {
            const double depth = (x - xb - panels[j].midpoint()).dot(panels[j].normal());
            if (depth > onContour) {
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
