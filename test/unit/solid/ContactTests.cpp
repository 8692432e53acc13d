// Penalty contact between two SPH bodies: two elastic blocks (2D plane strain) thrown at each other touch through the
// contact layer only. Contact forces are equal and opposite (momentum is kept to round-off), the blocks never come
// closer than the contact distance allows, and they separate having lost energy only to the contact's damping and
// the artificial viscosity, which the energy totals account for.
#include <catch2/catch.hpp>
#include <cmath>

#include "solid/SolidSolver.hpp"
#include "solid/constitutive/LinearElastic.hpp"
#include "solid/functionObjects/EnergyBudget.hpp"

using namespace op;

namespace {

constexpr double dx = 0.002, rho0 = 2710.0, speed = 5.0;
constexpr int n = 10;  // particles along each side of a block

SolidScene<2> collidingBlocks() {
    SolidScene<2> scene;
    scene.numerics = {"cubicSpline", dx, 1.2 * dx, 1.0, 0.0, SolidIntegrator::symplectic, false};
    scene.materials.push_back(
        {"aluminium", rho0, std::make_shared<LinearElastic>(ElasticConstants::fromYoungAndShear(68e9, 26.2e9))});
    scene.bodyNames = {"left", "right"};
    scene.contact.enabled = true;
    scene.contact.distance = dx;
    auto& p = scene.particles;
    std::int64_t id = 0;
    for (int b = 0; b < 2; ++b)
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                // The right block starts one spacing (the contact distance) plus a small gap from the left one.
                const double x0 = b == 0 ? 0.0 : n * dx + 0.25 * dx;
                p.append(Vec<2>(x0 + (i + 0.5) * dx, (j + 0.5) * dx), ParticleKind::solid, id++);
            }
    p.addField("volume", FieldType::scalar, dx * dx);
    p.addField("velocity", FieldType::vector);
    p.addIntField("material", 0);
    p.addIntField("body", 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const int b = i < std::size_t(n * n) ? 0 : 1;
        p.intField("body").values[i] = b;
        p.field("velocity")(i, 0) = b == 0 ? speed : -speed;
    }
    return scene;
}

Vec<2> momentum(const SolidScene<2>& s) {
    Vec<2> P = Vec<2>::Zero();
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        for (int d = 0; d < 2; ++d) P[d] += s.particles.field("mass")(i) * s.particles.field("velocity")(i, d);
    return P;
}

}  // namespace

TEST_CASE("penalty contact: colliding blocks keep momentum, stay apart, separate, and the energy is accounted for",
          "[solid][contact]") {
    SolidSolver<2> solver(collidingBlocks());
    const auto& scene = solver.scene();
    const double kinetic0 = EnergyBudget<2>::kineticEnergy(scene);
    const double dt = solver.stableDeltaT(0.3);
    // The blocks meet after 0.25 dx / (2 v); the contact lasts about two wave transits 2 n dx / c (c = 5800 m/s).
    const double tEnd = 0.25 * dx / (2 * speed) + 6 * n * dx / 5800.0;
    double t = 0, closest = 1e9;
    const auto& body = scene.particles.intField("body").values;
    while (t < tEnd) {
        solver.step(dt, t);
        t += dt;
        const auto& p = scene.particles;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (body[i] != 0 || p.x(0)[i] < (n - 1.5) * dx) continue;
            for (std::size_t j = 0; j < p.size(); ++j)
                if (body[j] == 1 && p.x(0)[j] < (n + 2.5) * dx)
                    closest = std::min(closest, std::hypot(p.x(0)[i] - p.x(0)[j], p.x(1)[i] - p.x(1)[j]));
        }
    }
    const Vec<2> P = momentum(scene);
    const double scale = rho0 * 2 * n * n * dx * dx * speed;
    CHECK(std::abs(P[0]) < 1e-12 * scale);
    CHECK(std::abs(P[1]) < 1e-12 * scale);
    CHECK(closest > 0.9 * dx);
    // Separated: the left block moves left again, the right block right.
    double uLeft = 0, uRight = 0;
    for (std::size_t i = 0; i < scene.particles.size(); ++i)
        (body[i] == 0 ? uLeft : uRight) += scene.particles.field("velocity")(i, 0) / (n * n);
    CHECK(uLeft < 0);
    CHECK(uRight > 0);
    // Energy: no external work; kinetic + elastic + the work taken by contact and viscosity = the initial kinetic.
    const double kinetic = EnergyBudget<2>::kineticEnergy(scene), elastic = EnergyBudget<2>::elasticEnergy(scene);
    const auto& e = scene.energy;
    CHECK(e.external == 0);
    CHECK(e.contact + e.viscous > 0);
    CHECK(kinetic < kinetic0);
    CHECK(kinetic + elastic + e.contact + e.viscous == Approx(kinetic0).epsilon(0.01));
}
