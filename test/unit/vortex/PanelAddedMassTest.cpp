// Potential flow around a body in unbounded fluid: the panel method against exact solutions.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "vortex/panels/Circle.hpp"
#include "vortex/panels/FlatPlate.hpp"
#include "vortex/panels/PotentialSolver.hpp"

using namespace op::vortex;
using op::Vec2;
constexpr double pi = std::numbers::pi;

TEST_CASE("circle: potential and added mass match the exact solution rho pi R^2", "[vortex][panels]") {
    const double R = 0.7, rho = 1025.0;
    double previousError = 1.0;
    for (int n : {32, 64, 128}) {
        PotentialSolver solver(Circle(R, n).contour());
        // unit velocity in x: phi = -R^2 cos(theta) / r, i.e. -R cos(theta) on the surface
        const Eigen::VectorXd q = solver.translationNormalVelocity(Vec2(1, 0));
        const Eigen::VectorXd phi = solver.potential(q);
        double maxPhiError = 0.0;
        for (int j = 0; j < n; ++j) {
            const Vec2 m = solver.contour().panels[j].midpoint();
            const double exact = -R * m.x() / m.norm();
            maxPhiError = std::max(maxPhiError, std::abs(phi[j] - exact) / R);
        }
        const Eigen::Matrix2d ma = solver.addedMass(rho);
        const double exact = rho * pi * R * R;
        const double error = std::abs(ma(1, 1) - exact) / exact;
        CAPTURE(n, maxPhiError, error, ma);
        CHECK(maxPhiError < 20.0 / (n * n));  // second order for a smooth body
        CHECK(std::abs(ma(0, 0) - exact) / exact < 10.0 / (n * n));
        CHECK(error < 10.0 / (n * n));
        CHECK(std::abs(ma(0, 1)) < 1e-10 * exact);
        CHECK(error < previousError);
        previousError = error;
    }
    // The velocity off the body: u = grad(-R^2 x / r^2) at a point in the fluid.
    PotentialSolver solver(Circle(R, 256).contour());
    const Eigen::VectorXd q = solver.translationNormalVelocity(Vec2(1, 0));
    const Eigen::VectorXd phi = solver.potential(q);
    const Vec2 x(1.1 * R, 0.6 * R);
    const double r2 = x.squaredNorm();
    const Vec2 exact(-R * R * (r2 - 2 * x.x() * x.x()) / (r2 * r2), 2 * R * R * x.x() * x.y() / (r2 * r2));
    CHECK((solver.velocityAt(x, q, phi) - exact).norm() < 1e-3);
    CHECK(solver.potentialAt(x, q, phi) == Approx(-R * R * x.x() / r2).epsilon(1e-3));
}

TEST_CASE("thin plate: heave added mass tends to rho pi a^2 within 0.5 %", "[vortex][panels]") {
    // A closed rectangle of width 2a and thickness e. Two errors: the panel error, first order in 1/N because of the
    // r^(-1/2) edge singularity, and a thickness excess (a rectangle carries more fluid than a line) that vanishes
    // with e/a. At e/B = 2.5e-4 the excess is below 1e-3, so the panel error shows: halving with each doubling of N.
    const double width = 1.0, a = 0.5, rho = 1000.0;
    const double exact = rho * pi * a * a;
    std::vector<double> errors;
    for (int n : {100, 200, 400}) {
        PotentialSolver solver(FlatPlate(width, 2.5e-4 * width, n, 2).contour());
        const Eigen::Matrix2d ma = solver.addedMass(rho);
        errors.push_back((ma(1, 1) - exact) / exact);
        std::printf("plate e/B = 2.5e-4, %3d panels per face: a33/(rho pi a^2) - 1 = %+.5f\n", n, errors.back());
        CHECK(std::abs(ma(0, 1)) < 1e-8 * exact);  // symmetric plate: no heave-sway coupling
        CHECK(ma(0, 0) < 0.01 * exact);            // edgewise motion moves almost no fluid
    }
    CHECK(std::abs(errors[2]) < 0.005);                        // the 0.5 % acceptance at N = 400
    CHECK(errors[0] / errors[1] == Approx(2.0).margin(0.15));  // first order in 1/N
    CHECK(errors[1] / errors[2] == Approx(2.0).margin(0.15));
    CHECK(std::abs(2.0 * errors[2] - errors[1]) < 1e-3);  // Richardson: pi to 1e-3
    // Thickness convergence at fixed panels: the excess over the thin-plate value shrinks with e.
    double thicker = 1.0;
    for (double e : {0.02, 0.01, 0.005}) {
        PotentialSolver solver(FlatPlate(width, e * width, 200, 2).contour());
        const double excess = solver.addedMass(rho)(1, 1) / exact - 1.0;
        std::printf("plate e/B = %.3f, 200 panels per face: a33/(rho pi a^2) - 1 = %+.5f\n", e, excess);
        CHECK(excess < thicker);
        thicker = excess;
    }
}
