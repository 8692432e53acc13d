#include "solid/SolidSolver.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

#include "core/Error.hpp"
#include "particles/kernels/KernelSelection.hpp"
#include "solid/JaumannRate.hpp"
#include "solid/StressField.hpp"

namespace op {

namespace {

template <int Dim>
Vec<Dim> vecAt(const Field& f, std::size_t i) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = f(i, d);
    return v;
}

template <int Dim>
Eigen::Matrix3d embed(const Tensor<Dim>& t) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m.template topLeftCorner<Dim, Dim>() = t;
    return m;
}

}  // namespace

template <int Dim>
SolidSolver<Dim>::SolidSolver(SolidScene<Dim> scene, double /*startTime*/)
    : scene_(std::move(scene)),
      cells_(kernelInfo(scene_.numerics.kernel).supportFactor * scene_.numerics.h, scene_.box) {
    initialiseSolidFields(scene_);
    sortParticles();
}

template <int Dim>
template <class F>
void SolidSolver<Dim>::withKernel(F&& f) {
    op::withKernel<Dim>(scene_.numerics.kernel, [&](auto kernel) {
        f(kernel);
        return 0;
    });
}

template <int Dim>
void SolidSolver<Dim>::sortParticles() {
    cells_.sortParticles(scene_.particles);
    gradU_.assign(scene_.particles.size(), Tensor<Dim>::Zero());
    correction_.assign(scene_.particles.size(), Tensor<Dim>::Identity());
}

template <int Dim>
template <class Kernel>
void SolidSolver<Dim>::computeVelocityGradient() {
    auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    const Field& rho = p.field("density");
    const Field& m = p.field("mass");
    const double h = scene_.numerics.h;
    const bool correct = scene_.numerics.kernelGradientCorrection;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Vec<Dim> ui = vecAt<Dim>(u, i);
        Tensor<Dim> L = Tensor<Dim>::Zero(), A = Tensor<Dim>::Zero();
        cells_.forEachNeighbour(i, [&](std::size_t j, const Vec<Dim>& rij, double r2) {
            const Vec<Dim> gradW = rij * Kernel::gradFactor(std::sqrt(r2), h);
            const double Vj = m(j) / rho(j);
            L += Vj * (vecAt<Dim>(u, j) - ui) * gradW.transpose();
            if (correct) A -= Vj * rij * gradW.transpose();
        });
        // A = I for a full, regular neighbourhood; a particle with too few neighbours keeps the plain gradient.
        if (correct && std::abs(A.determinant()) > 1e-3) {
            const Tensor<Dim> Ainv = A.inverse();
            L = L * Ainv;
            correction_[i] = Ainv.transpose();
        } else {
            correction_[i].setIdentity();
        }
        gradU_[i] = L;
    }
}

template <int Dim>
template <class Kernel>
void SolidSolver<Dim>::computeAcceleration() {
    auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    const Field& rho = p.field("density");
    const Field& m = p.field("mass");
    Field& a = p.field("acceleration");
    Field& reaction = p.field("constraintForce");
    const auto& constraint = p.intField("constraint").values;
    const auto& material = p.intField("material").values;
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    const double h = scene_.numerics.h, alpha = scene_.numerics.alpha, beta = scene_.numerics.beta;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    // sigma/rho^2 and the sound speed once per particle rather than per pair.
    std::vector<Tensor<Dim>> sOverRho2(p.size());
    std::vector<double> c(p.size());
    const double eps = scene_.numerics.artificialStressEpsilon;
    const int nExp = scene_.numerics.artificialStressExponent;
    const double wDx = Kernel::W(scene_.numerics.dx, h);
    std::vector<Tensor<Dim>> R(eps > 0 ? p.size() : 0);
    for (std::size_t i = 0; i < R.size(); ++i) {
        const Tensor<Dim> sigma = stress.get(i).template topLeftCorner<Dim, Dim>();
        Eigen::SelfAdjointEigenSolver<Tensor<Dim>> principal;
        principal.computeDirect(sigma);  // closed form for 2x2 and 3x3
        Vec<Dim> r = Vec<Dim>::Zero();
        for (int d = 0; d < Dim; ++d)
            if (principal.eigenvalues()[d] > 0) r[d] = -eps * principal.eigenvalues()[d] / (rho(i) * rho(i));
        R[i] = principal.eigenvectors() * r.asDiagonal() * principal.eigenvectors().transpose();
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        // sigma_i / rho_i^2 times the correction: (sigma_i B_i + sigma_j B_j) grad W stays antisymmetric in i, j.
        sOverRho2[i] = stress.get(i).template topLeftCorner<Dim, Dim>() * correction_[i] / (rho(i) * rho(i));
        const auto& mat = scene_.materials[static_cast<std::size_t>(material[i])];
        c[i] = std::sqrt(mat.model->elastic().pWaveModulus() / rho(i));
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Vec<Dim> ui = vecAt<Dim>(u, i);
        Vec<Dim> ai = Vec<Dim>::Zero();
        cells_.forEachNeighbour(i, [&](std::size_t j, const Vec<Dim>& rij, double r2) {
            const Vec<Dim> gradW = rij * Kernel::gradFactor(std::sqrt(r2), h);
            Vec<Dim> f = (sOverRho2[i] + sOverRho2[j]) * gradW;
            if (eps > 0) f += std::pow(Kernel::W(std::sqrt(r2), h) / wDx, nExp) * (R[i] + R[j]) * gradW;
            const double vr = (ui - vecAt<Dim>(u, j)).dot(rij);
            if (vr < 0 && (alpha > 0 || beta > 0)) {
                const double mu = h * vr / (r2 + 0.01 * h * h);
                const double pi = (-alpha * 0.5 * (c[i] + c[j]) * mu + beta * mu * mu) / (0.5 * (rho(i) + rho(j)));
                f -= pi * gradW;
            }
            ai += m(j) * f;
        });
        for (int d = 0; d < Dim; ++d) a(i, d) = ai[d];
        if (constraint[i] >= 0)
            for (int d = 0; d < Dim; ++d) reaction(i, d) = m(i) * ai[d];
    }
    accelerationValid_ = true;
}

template <int Dim>
void SolidSolver<Dim>::updateStressAndDensity(double dt) {
    auto& p = scene_.particles;
    Field& rho = p.field("density");
    const auto& material = p.intField("material").values;
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    Field* plasticStrain = p.findField("plasticStrain");
    Field* plasticFraction = p.findField("plasticFraction");
    Field* vonMises = p.findField("vonMises");
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Eigen::Matrix3d L = embed<Dim>(gradU_[i]);
        const Eigen::Matrix3d D = 0.5 * (L + L.transpose());
        const Eigen::Matrix3d W = 0.5 * (L - L.transpose());
        const ConstitutiveModel& model = *scene_.materials[static_cast<std::size_t>(material[i])].model;
        MaterialState s;
        s.stress = jaumannRotated(stress.get(i), W, dt);
        if (model.plastic()) s.plasticStrain = (*plasticStrain)(i);
        model.update(D * dt, dt, s);
        stress.set(i, s.stress);
        if (model.plastic()) {
            (*plasticStrain)(i) = s.plasticStrain;
            (*plasticFraction)(i) = s.plasticFraction;
            (*vonMises)(i) = vonMisesStress(s.stress);
        }
        rho(i) *= 1.0 - dt * L.trace();
    }
}

template <int Dim>
void SolidSolver<Dim>::applyConstraints(double t) {
    auto& p = scene_.particles;
    Field& u = p.field("velocity");
    Field& a = p.field("acceleration");
    const auto& constraint = p.intField("constraint").values;
    std::vector<Vec<Dim>> v(scene_.prescribed.size());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = scene_.prescribed[k].at(t);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (constraint[i] < 0) continue;
        const Vec<Dim> ui = constraint[i] == 0 ? Vec<Dim>::Zero() : v[static_cast<std::size_t>(constraint[i] - 1)];
        for (int d = 0; d < Dim; ++d) {
            u(i, d) = ui[d];
            a(i, d) = 0;
        }
    }
}

template <int Dim>
void SolidSolver<Dim>::drift(double dt) {
    auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    Field& disp = p.field("displacement");
    for (int d = 0; d < Dim; ++d) {
        double* x = p.x(d);
        for (std::size_t i = 0; i < p.size(); ++i) {
            x[i] += dt * u(i, d);
            disp(i, d) += dt * u(i, d);
        }
    }
}

template <int Dim>
void SolidSolver<Dim>::kick(double dt) {
    auto& p = scene_.particles;
    Field& u = p.field("velocity");
    const Field& a = p.field("acceleration");
    for (int d = 0; d < Dim; ++d)
        for (std::size_t i = 0; i < p.size(); ++i) u(i, d) += dt * a(i, d);
}

template <int Dim>
void SolidSolver<Dim>::checkFinite(double t) const {
    const auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    for (std::size_t i = 0; i < p.size(); ++i)
        for (int d = 0; d < Dim; ++d)
            if (!std::isfinite(u(i, d)) || !std::isfinite(p.x(d)[i])) {
                std::ostringstream msg;
                msg << "the solid diverged at t = " << t << " s (particle " << p.ids()[i]
                    << " has a non-finite velocity or position); reduce maxCo or deltaT";
                throw FatalError(msg.str());
            }
}

template <int Dim>
void SolidSolver<Dim>::step(double dt, double t) {
    withKernel([&](auto kernel) {
        using K = decltype(kernel);
        if (scene_.numerics.integrator == SolidIntegrator::forwardEuler) {
            // The seed: every rate from the state at t, then rho, u, sigma and x advanced together.
            applyConstraints(t);
            computeVelocityGradient<K>();
            computeAcceleration<K>();
            updateStressAndDensity(dt);
            drift(dt);
            kick(dt);
            applyConstraints(t + dt);
        } else {
            // Kick-drift-kick: the strain rate is evaluated from the mid-step velocity at the new positions, the
            // force from the new stress (the explicit central-difference scheme of FE codes).
            if (!accelerationValid_) {
                applyConstraints(t);
                computeVelocityGradient<K>();  // for the kernel-gradient correction only
                computeAcceleration<K>();
            }
            kick(0.5 * dt);
            applyConstraints(t + 0.5 * dt);
            drift(dt);
            sortParticles();
            computeVelocityGradient<K>();
            updateStressAndDensity(dt);
            computeAcceleration<K>();
            kick(0.5 * dt);
            applyConstraints(t + dt);
        }
    });
    if (scene_.numerics.integrator == SolidIntegrator::forwardEuler) sortParticles();
    checkFinite(t + dt);
}

template <int Dim>
double SolidSolver<Dim>::stableDeltaT(double courant) const {
    const auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    const Field& rho = p.field("density");
    const auto& material = p.intField("material").values;
    double cMax = 0, uMax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& mat = scene_.materials[static_cast<std::size_t>(material[i])];
        cMax = std::max(cMax, std::sqrt(mat.model->elastic().pWaveModulus() / rho(i)));
        uMax = std::max(uMax, vecAt<Dim>(u, i).norm());
    }
    return courant * scene_.numerics.h / (cMax + uMax);
}

template <int Dim>
void SolidSolver<Dim>::describe(std::ostream& os) const {
    const auto& nm = scene_.numerics;
    os << "Solid: " << particleCount() << " particles, " << Dim << "D" << (Dim == 2 ? " (plane strain)" : "")
       << ", kernel " << nm.kernel << ", h = " << nm.h << " m, artificial viscosity alpha " << nm.alpha << " beta "
       << nm.beta
       << (nm.artificialStressEpsilon > 0 ? ", artificial stress epsilon " + std::to_string(nm.artificialStressEpsilon)
                                          : std::string())
       << (nm.kernelGradientCorrection ? ", Bonet-Lok kernel-gradient correction" : "") << ", integrator "
       << (nm.integrator == SolidIntegrator::symplectic ? "symplectic" : "forwardEuler") << "\n";
    for (const auto& m : scene_.materials)
        os << "  material " << m.name << ": " << m.model->name() << ", rho0 " << m.density << ", E "
           << m.model->elastic().E << ", G " << m.model->elastic().G << ", P-wave speed " << m.pWaveSpeed() << " m/s\n";
    os << "  passes: velocity gradient, Jaumann rotation + " << (scene_.anyPlastic() ? "plastic" : "elastic")
       << " stress update, continuity, momentum" << (nm.alpha > 0 || nm.beta > 0 ? " with artificial viscosity" : "")
       << "; fields: velocity displacement acceleration constraintForce density mass stress"
       << (Dim == 2 ? " stressZZ" : "") << (scene_.anyPlastic() ? " plasticStrain plasticFraction vonMises" : "")
       << "\n";
}

template class SolidSolver<2>;
template class SolidSolver<3>;

}  // namespace op
