// The laminar viscosity (Morris, Fox & Zhu 1997) against the Navier-Stokes solutions it must reproduce:
//   - plane Poiseuille flow started from rest by a body force F between no-slip walls a distance L apart,
//       u(y,t) = F/(2 nu) y (L - y) - sum_{n odd} 4 F L^2 / (nu n^3 pi^3) sin(n pi y / L) exp(-n^2 pi^2 nu t / L^2)
//   - plane Couette flow started from rest by the upper wall moving at U0,
//       u(y,t) = U0 y / L + sum_{n >= 1} 2 U0 (-1)^n / (n pi) sin(n pi y / L) exp(-n^2 pi^2 nu t / L^2)
//   (both by separation of variables; Morris et al. 1997 use the same series and L = 1 mm, nu = 1e-6 m^2/s)
//   - the Taylor-Green vortex at Re = 100, whose kinetic energy decays as exp(-16 pi^2 t / Re)
//     (shared/reference/taylor_green_vortex_analytic.csv, copied as test/data/taylor_green_vortex_analytic.csv).
// The Taylor-Green case runs with delta+ shifting (Sun et al. 2017), as delta-SPH's Taylor-Green results do.
// Channel cases: periodic in x, the walls' faces at y = 0 and y = L, the solver's defaults otherwise (renormalised
// Gaussian, Antuono diffusion, symplectic), c0 = 10 u_max so that compressibility stays at Ma^2 = 1 %.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fluid/DeltaSphSolver.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double L = 1e-3, nu = 1e-6;  // the diffusion time L^2 / nu is 1 s

enum class Drive { bodyForce, movingWall };

struct ChannelError {
    std::vector<double> times, errors;  // max |u - u_exact| / u_max at each checkpoint
    double worst = 0;
};

double poiseuille(double y, double t, double F) {
    double u = F / (2 * nu) * y * (L - y);
    for (int n = 1; n < 200; n += 2)
        u -= 4 * F * L * L / (nu * n * n * n * pi * pi * pi) * std::sin(n * pi * y / L) *
             std::exp(-n * n * pi * pi * nu * t / (L * L));
    return u;
}

double couette(double y, double t, double U0) {
    double u = U0 * y / L;
    for (int n = 1; n < 400; ++n)
        u += 2 * U0 * (n % 2 ? -1.0 : 1.0) / (n * pi) * std::sin(n * pi * y / L) *
             std::exp(-n * n * pi * pi * nu * t / (L * L));
    return u;
}

// The solver's default schemes (renormalised Gaussian hdx 1.33, Antuono delta 0.1) with the laminar viscosity.
op::FluidParameters laminarParameters(double rho0, double c0, double dx, double kinematicViscosity) {
    op::FluidParameters p;
    p.rho0 = rho0;
    p.c0 = c0;
    p.dx = dx;
    p.kernel = "renormalisedGaussian";
    p.h = 1.33 * dx;
    p.supportRadius = 3 * p.h;
    p.viscosity = op::ViscosityModel::laminar;
    p.nu = kinematicViscosity;
    p.delta = 0.1;
    p.diffusion = op::DensityDiffusion::antuono;
    p.eos.rho0 = p.rho0;
    p.eos.c0 = p.c0;
    return p;
}

op::FluidScene<2> channel(int nAcross, Drive drive, double uMax, int columns, int wallLayers) {
    const double dx = L / nAcross;
    op::FluidScene<2> scene;
    auto& ps = scene.particles;
    std::int64_t id = 0;
    for (int j = -wallLayers; j < nAcross + wallLayers; ++j)
        for (int i = 0; i < columns; ++i) {
            const bool wall = j < 0 || j >= nAcross;
            ps.append(op::Vec2((i + 0.5) * dx, (j + 0.5) * dx), wall ? op::ParticleKind::wall : op::ParticleKind::fluid,
                      id++);
        }
    ps.sortByKind();
    auto& u = ps.addField("velocity", op::FieldType::vector);
    if (drive == Drive::movingWall)
        for (std::size_t k = ps.kindBegin(op::ParticleKind::wall); k < ps.kindEnd(op::ParticleKind::wall); ++k)
            if (ps.x(1)[k] > L) u(k, 0) = uMax;
    const double F = 8 * nu * uMax / (L * L);
    scene.gravity = drive == Drive::bodyForce ? op::Vec2(F, 0) : op::Vec2(0, 0);
    scene.parameters = laminarParameters(1000, 10 * uMax, dx, nu);
    return scene;
}

ChannelError runChannel(int nAcross, Drive drive) {
    const double uMax = 2.5e-5;  // Morris et al.'s Poiseuille centre-line velocity (F = 2e-4 m/s^2)
    const int columns = 16, wallLayers = 4;
    const double dx = L / nAcross;
    op::FluidNumerics num;
    num.hasDomain = true;
    num.periodic[0] = true;
    num.domainMin = {0, -2 * L, 0};
    num.domainMax = {columns * dx, 3 * L, 0};
    op::DeltaSphSolver<2> solver(channel(nAcross, drive, uMax, columns, wallLayers), num, false);
    const double F = 8 * nu * uMax / (L * L);
    ChannelError result;
    double t = 0;
    for (double checkpoint : {0.02, 0.05, 0.1, 0.2, 0.5}) {
        while (t < checkpoint - 1e-12) {
            const double dt = std::min(solver.stableDeltaT(0.2), checkpoint - t);
            solver.step(dt, t + dt);
            t += dt;
        }
        const auto& ps = solver.scene().particles;
        const auto& u = ps.field("velocity");
        double err = 0;
        for (std::size_t i = ps.kindBegin(op::ParticleKind::fluid); i < ps.kindEnd(op::ParticleKind::fluid); ++i) {
            const double y = ps.x(1)[i];
            const double exact = drive == Drive::bodyForce ? poiseuille(y, t, F) : couette(y, t, uMax);
            err = std::max(err, std::abs(u(i, 0) - exact) / uMax);
        }
        result.times.push_back(t), result.errors.push_back(err);
        result.worst = std::max(result.worst, err);
    }
    return result;
}

void checkChannel(Drive drive, const char* name) {
    std::vector<double> worst;
    for (int n : {20, 40, 80}) {
        const ChannelError e = runChannel(n, drive);
        std::ostringstream os;
        for (std::size_t k = 0; k < e.times.size(); ++k) os << " t=" << e.times[k] << ": " << e.errors[k];
        WARN(name << ", " << n << " particles across: max |u - u_exact| / u_max" << os.str());
        worst.push_back(e.worst);
    }
    for (double w : worst) CHECK(w < 0.02);  // the 2 % at every resolution
    // Converging at least at first order (measured 2026-12-23: Poiseuille 0.65, 0.18, 0.065 %; Couette 0.78, 0.16,
    // 0.054 %: close to second order).
    CHECK(worst[1] < 0.5 * worst[0]);
    CHECK(worst[2] < 0.5 * worst[1]);
}

}  // namespace

TEST_CASE("laminar viscosity: plane Poiseuille flow starts up as the series solution", "[deltaSph][laminar]") {
    checkChannel(Drive::bodyForce, "Poiseuille");
}

TEST_CASE("laminar viscosity: plane Couette flow starts up as the series solution", "[deltaSph][laminar]") {
    checkChannel(Drive::movingWall, "Couette");
}

namespace {

struct Decay {
    double t, keRatio;
};

std::vector<Decay> taylorGreenReference(int Re) {
    std::ifstream in(std::string(OP_TEST_DATA_DIR) + "/taylor_green_vortex_analytic.csv");
    REQUIRE(in);
    std::vector<Decay> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'R') continue;
        std::istringstream s(line);
        char comma;
        int re;
        double t, um, ke;
        s >> re >> comma >> t >> comma >> um >> comma >> ke;
        if (re == Re) rows.push_back({t, ke});
    }
    return rows;
}

double kineticEnergy(const op::FluidScene<2>& scene) {
    const auto& ps = scene.particles;
    const auto& u = ps.field("velocity");
    const auto& m = ps.field("mass");
    double e = 0;
    for (std::size_t i = scene.fluidBegin(); i < scene.fluidEnd(); ++i)
        e += 0.5 * m(i) * (u(i, 0) * u(i, 0) + u(i, 1) * u(i, 1));
    return e;
}

// Largest relative error of the kinetic energy against the analytic decay over the reference's times up to tEnd.
double taylorGreenError(int n, double tEnd) {
    const double U = 1, side = 1, Re = 100, dx = side / n, k = 2 * pi / side;
    op::FluidScene<2> scene;
    auto& ps = scene.particles;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) ps.append(op::Vec2((i + 0.5) * dx, (j + 0.5) * dx), op::ParticleKind::fluid, j * n + i);
    ps.sortByKind();
    scene.parameters = laminarParameters(1, 10 * U, dx, U * side / Re);
    const auto& p = scene.parameters;
    auto& u = ps.addField("velocity", op::FieldType::vector);
    auto& rho = ps.addField("density", op::FieldType::scalar);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const double x = ps.x(0)[i], y = ps.x(1)[i];
        u(i, 0) = -U * std::cos(k * x) * std::sin(k * y);
        u(i, 1) = U * std::sin(k * x) * std::cos(k * y);
        rho(i) = p.eos.density(-p.rho0 * U * U / 4 * (std::cos(2 * k * x) + std::cos(2 * k * y)));
    }
    op::FluidNumerics num;
    num.hasDomain = true;
    num.periodic[0] = num.periodic[1] = true;
    num.shifting.enabled = true;
    num.domainMin = {0, 0, 0};
    num.domainMax = {side, side, 0};
    op::DeltaSphSolver<2> solver(std::move(scene), num, false);
    const double e0 = kineticEnergy(solver.scene());
    double t = 0, worst = 0;
    std::ostringstream os;
    for (const Decay& ref : taylorGreenReference(static_cast<int>(Re))) {
        if (ref.t > tEnd + 1e-9 || ref.t == 0) continue;
        while (t < ref.t - 1e-12) {
            const double dt = std::min(solver.stableDeltaT(0.2), ref.t - t);
            solver.step(dt, t + dt);
            t += dt;
        }
        const double e = kineticEnergy(solver.scene()) / e0;
        worst = std::max(worst, std::abs(e / ref.keRatio - 1));
        os << " t=" << ref.t << ": " << e << " (" << ref.keRatio << ")";
    }
    WARN("Taylor-Green Re 100, " << n << "^2 particles: KE/KE0" << os.str());
    return worst;
}

}  // namespace

TEST_CASE("laminar viscosity: the Taylor-Green vortex at Re 100 decays at the analytic rate", "[deltaSph][laminar]") {
    // 50^2 gives 5.2 %, 100^2 0.63 % (2026-12-23; with Morris' eta^2 softening 5.1 % and 1.9 %). Without shifting
    // the flow goes disordered by t = 0.2 and the energy collapses (0.02 at t = 1 against 0.21).
    const double coarse = taylorGreenError(50, 1.0), fine = taylorGreenError(100, 1.0);
    WARN("largest relative KE error over t <= 1: " << coarse << " (50^2), " << fine << " (100^2)");
    CHECK(fine < 0.05);  // the 5 %
    CHECK(fine < coarse);
}
