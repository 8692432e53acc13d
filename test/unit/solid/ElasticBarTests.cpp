// Sign conventions and wave speed of the SPH solid: an elastic bar in uniaxial strain (periodic across, clamped at
// both ends), pulled into its first mode shape and released, must oscillate about its rest length with the period
// of the continuum, T = 2 L / c_p, c_p = sqrt((K + 4G/3)/rho0). A sign error in the momentum, continuity or stress
// rate makes the mode grow instead. 2D (plane strain) and 3D run from the same template.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "StrainPaths.hpp"
#include "solid/SolidSolver.hpp"
#include "solid/StressField.hpp"
#include "solid/constitutive/LinearElastic.hpp"

using namespace op;

namespace {

constexpr double L = 0.1, rho0 = 2710.0;
constexpr int nAcross = 8, clampLayers = 3;

// periodic: the bar is periodic along its axis too (a standing wave of wavelength L, period L / c_p, no boundary);
// clamped: fixed particles beyond both ends (first mode, wavelength 2L, period 2L / c_p).
enum class Ends { periodic, clamped };
struct BarSetup {
    Ends ends = Ends::periodic;
    int nAlong = 40;
    SolidIntegrator integrator = SolidIntegrator::symplectic;
    double alpha = 0, courant = 0.3;
    bool correction = false;
    double wavelength() const { return ends == Ends::periodic ? L : 2 * L; }
};

struct BarHistory {
    std::vector<double> t, u;  // mean axial displacement of the particles in the middle cross-section
    double amplitude0 = 0;
};

template <int Dim>
SolidScene<Dim> pulledBar(const BarSetup& setup, double amplitude) {
    SolidScene<Dim> scene;
    const int nAlong = setup.nAlong;
    const double dx = L / nAlong;
    const int clamp = setup.ends == Ends::clamped ? clampLayers : 0;
    scene.numerics = {"cubicSpline", dx, 1.3 * dx, setup.alpha, 0.0, setup.integrator, setup.correction};
    if (setup.ends == Ends::periodic) scene.box.setPeriodic(0, 0.0, L);
    const auto elastic = test::aluminium();
    scene.materials.push_back({"aluminium", rho0, std::make_shared<LinearElastic>(elastic)});
    for (int d = 1; d < Dim; ++d) scene.box.setPeriodic(d, 0.0, nAcross * dx);
    auto& p = scene.particles;
    std::int64_t id = 0;
    const int nz = Dim == 3 ? nAcross : 1;
    for (int i = -clamp; i < nAlong + clamp; ++i)
        for (int j = 0; j < nAcross; ++j)
            for (int k = 0; k < nz; ++k) {
                Vec<Dim> x;
                x[0] = (i + 0.5) * dx;
                x[1] = (j + 0.5) * dx;
                if constexpr (Dim == 3) x[2] = (k + 0.5) * dx;
                p.append(x, ParticleKind::solid, id++);
            }
    p.addField("volume", FieldType::scalar, std::pow(dx, Dim));
    p.addIntField("material", 0);
    auto& constraint = p.addIntField("constraint", -1).values;
    // Pulled into the first mode u = A sin(pi X / L): positions, strain A pi/L cos(pi X/L), stress and density to
    // match.
    p.addField("stress", FieldType::symmTensor);
    if constexpr (Dim == 2) p.addField("stressZZ", FieldType::scalar);
    p.addField("density", FieldType::scalar, rho0);
    p.addField("displacement", FieldType::vector);
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    for (std::size_t n = 0; n < p.size(); ++n) {
        const double X = p.x(0)[n];
        if (X < 0 || X > L) {
            constraint[n] = 0;
            continue;
        }
        const double k = 2 * std::numbers::pi / setup.wavelength();
        const double strain = amplitude * k * std::cos(k * X);
        p.x(0)[n] = X + amplitude * std::sin(k * X);
        p.field("displacement")(n, 0) = amplitude * std::sin(k * X);
        Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
        e(0, 0) = strain;
        stress.set(n, elastic.stressIncrement(e));
        p.field("density")(n) = rho0 / (1.0 + strain);
    }
    return scene;
}

template <int Dim>
BarHistory run(const BarSetup& setup, double periods) {
    const double amplitude = 1e-6;  // strain 6e-5 at most: linear
    SolidSolver<Dim> solver(pulledBar<Dim>(setup, amplitude));
    const double c = solver.scene().materials[0].pWaveSpeed();
    const double T = setup.wavelength() / c;
    const double dt = solver.stableDeltaT(setup.courant);
    // The probe: the cross-section of largest displacement (X = wavelength / 4).
    const double probe = 0.25 * setup.wavelength(), dx = L / setup.nAlong;
    BarHistory h;
    double t = 0;
    auto record = [&] {
        const auto& p = solver.scene().particles;
        const Field& disp = p.field("displacement");
        double sum = 0;
        int count = 0;
        for (std::size_t n = 0; n < p.size(); ++n) {
            const double X = p.x(0)[n] - disp(n, 0);
            if (std::abs(X - probe) < 0.6 * dx) {
                sum += disp(n, 0);
                ++count;
            }
        }
        h.t.push_back(t);
        h.u.push_back(sum / count);
    };
    record();
    h.amplitude0 = h.u.front();
    while (t < periods * T) {
        solver.step(dt, t);
        t += dt;
        record();
    }
    return h;
}

// Period from the downward and upward zero crossings (linear interpolation), and the mean over whole periods.
struct Oscillation {
    double period = 0, mean = 0, maxAbs = 0;
    int crossings = 0;
};
Oscillation analyse(const BarHistory& h) {
    Oscillation o;
    std::vector<double> zeros;
    for (std::size_t n = 1; n < h.u.size(); ++n) {
        o.maxAbs = std::max(o.maxAbs, std::abs(h.u[n]));
        if ((h.u[n - 1] > 0) != (h.u[n] > 0))
            zeros.push_back(h.t[n - 1] + (h.t[n] - h.t[n - 1]) * h.u[n - 1] / (h.u[n - 1] - h.u[n]));
    }
    o.crossings = static_cast<int>(zeros.size());
    if (zeros.size() >= 2) o.period = 2 * (zeros.back() - zeros.front()) / static_cast<double>(zeros.size() - 1);
    if (zeros.size() % 2 == 0) zeros.pop_back();  // whole periods between the first and the last crossing
    if (zeros.size() >= 3) {
        double area = 0, span = 0;
        for (std::size_t n = 1; n < h.u.size(); ++n)
            if (h.t[n - 1] >= zeros.front() && h.t[n] <= zeros.back()) {
                area += 0.5 * (h.u[n] + h.u[n - 1]) * (h.t[n] - h.t[n - 1]);
                span += h.t[n] - h.t[n - 1];
            }
        o.mean = area / span;
    }
    return o;
}

template <int Dim>
Oscillation checkBar(const BarSetup& setup, double periodTolerance) {
    const double c = std::sqrt(test::aluminium().pWaveModulus() / rho0);
    const double T = setup.wavelength() / c;
    const Oscillation o = analyse(run<Dim>(setup, 2.0));
    INFO(Dim << "D, " << setup.nAlong << " particles along: period " << o.period << " s, analytic " << T << " s, mean "
             << o.mean << ", max |u| " << o.maxAbs);
    REQUIRE(o.crossings >= 4);
    CHECK(std::abs(o.period / T - 1) < periodTolerance);
    CHECK(std::abs(o.mean) < 0.02 * o.maxAbs);  // about the rest length
    CHECK(o.maxAbs < 1.1e-6);                   // released from 1e-6: no growth (a sign error grows e^(wt))
    CHECK(o.maxAbs > 0.9e-6);
    return o;
}

}  // namespace

TEST_CASE("elastic bar (2D plane strain), symplectic: oscillates about its rest length with T = L/c_p",
          "[solid][sph]") {
    checkBar<2>({Ends::periodic, 40}, 0.01);
}

TEST_CASE("elastic bar (3D), symplectic, Bonet-Lok correction: T = L/c_p within 1 %, without it 1.6 % long",
          "[solid][sph]") {
    // On the cubic spline's lattice at h = 1.3 dx the 3D gradient sum is 0.9935 instead of 1; it enters the
    // stiffness twice (strain rate and momentum), so the plain period is too long. The correction makes it exact.
    BarSetup corrected{Ends::periodic, 40};
    corrected.correction = true;
    const Oscillation withCorrection = checkBar<3>(corrected, 0.01);
    const Oscillation plain = checkBar<3>({Ends::periodic, 40}, 0.02);
    const double T = L / std::sqrt(test::aluminium().pWaveModulus() / rho0);
    CHECK(std::abs(withCorrection.period / T - 1) < std::abs(plain.period / T - 1));
}

TEST_CASE("elastic bar (2D), the seed's forward Euler with artificial viscosity, small dt", "[solid][sph]") {
    checkBar<2>({Ends::periodic, 40, SolidIntegrator::forwardEuler, 1.0, 0.05}, 0.01);
}

TEST_CASE("clamped elastic bar (2D): first mode about the rest length, period error falls with resolution",
          "[solid][sph]") {
    const double c = std::sqrt(test::aluminium().pWaveModulus() / rho0);
    const double T = 2 * L / c;
    const Oscillation coarse = checkBar<2>({Ends::clamped, 20}, 0.2);
    const Oscillation fine = checkBar<2>({Ends::clamped, 40}, 0.2);
    // The clamp's fixed particles smear the node over the kernel support: a boundary error of order h / L.
    const double errCoarse = coarse.period / T - 1, errFine = fine.period / T - 1;
    INFO("period error " << errCoarse << " (20 along), " << errFine << " (40 along)");
    CHECK(errFine < 0.6 * errCoarse);
}
