#include "solid/SolidSolver.hpp"

#include <algorithm>
#include <bit>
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
Eigen::Matrix3d embed(const Tensor<Dim>& t) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m.template topLeftCorner<Dim, Dim>() = t;
    return m;
}

// The asked skin (default 0.1 h), but no wider than a short periodic axis allows (the cell list needs three
// cells of 2h + skin along it); 0 means a new list every step.
template <int Dim>
double listSkin(const SolidScene<Dim>& scene) {
    const SolidNumerics& nm = scene.numerics;
    double skin = nm.neighbourSkin > 0 ? nm.neighbourSkin : 0.1 * nm.h;
    const double rc = kernelInfo(nm.kernel).supportFactor * nm.h;
    for (int d = 0; d < Dim; ++d)
        if (scene.box.periodic(d)) skin = std::min(skin, std::max(0.0, scene.box.axes[d].length() / 3.0 - rc) * 0.999);
    return skin;
}

}  // namespace

template <int Dim>
SolidSolver<Dim>::SolidSolver(SolidScene<Dim> scene, bool restart)
    : scene_(std::move(scene)),
      skin_(listSkin(scene_)),
      cells_(kernelInfo(scene_.numerics.kernel).supportFactor * scene_.numerics.h + skin_, scene_.box) {
    initialiseSolidFields(scene_);
    attachSolidMoorings(scene_.moorings, scene_.particles);
    // The lines' state at the start: a restart's first half kick uses the written acceleration, which has their
    // force in it, and its work needs that force.
    evaluateSolidMoorings(scene_.moorings, scene_.particles);
    if constexpr (Dim == 2)
        for (auto& load : scene_.panelLoads) load.attach(scene_.particles, scene_.numerics.dx);
    if (!scene_.panelLoads.empty() && !scene_.particles.findField("externalForce"))
        scene_.particles.addField("externalForce", FieldType::vector);
    if (scene_.contact.enabled && scene_.contact.distance + skin_ > cells_.searchRadius())
        throw InputError("the contact distance " + std::to_string(scene_.contact.distance) +
                         " m exceeds the kernel support");
    if (!scene_.symmetryPlanes.empty() && scene_.box.anyPeriodic())
        throw InputError("symmetry planes and periodic axes together are not supported");
    if (!scene_.symmetryPlanes.empty() && scene_.numerics.artificialStressEpsilon > 0)
        throw InputError("symmetry planes and the artificial stress together are not supported yet");
    // Image codes: 3^d digits of (shift + 1) per axis.
    for (int code = 0; code < 27; ++code) {
        int rest = code;
        for (int d = 0; d < Dim; ++d) {
            const int s = rest % 3 - 1;
            rest /= 3;
            shifts_[static_cast<std::size_t>(code)][d] = scene_.box.periodic(d) ? s * scene_.box.axes[d].length() : 0.0;
        }
    }
    sortParticles();
    // The written acceleration (a field of every solid.vtp, in double precision, as the run had it after its last
    // step) continues the kick-drift-kick exactly; a fresh start computes it at the first step.
    accelerationValid_ = restart;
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
Vec<Dim> SolidSolver<Dim>::position(std::size_t i) const {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = scene_.particles.x(d)[i];
    return x;
}

template <int Dim>
template <bool Periodic>
Vec<Dim> SolidSolver<Dim>::pairVector(const Vec<Dim>& xi, std::size_t j, std::uint8_t shift) const {
    Vec<Dim> r;
    for (int d = 0; d < Dim; ++d) r[d] = xi[d] - scene_.particles.x(d)[j];
    if constexpr (Periodic) r -= shifts_[shift];
    return r;
}

template <int Dim>
void SolidSolver<Dim>::sortParticles() {
    auto& p = scene_.particles;
    cells_.sortParticles(p);
    const std::size_t n = p.size();
    gradU_.assign(n, Tensor<Dim>::Zero());
    correction_.assign(n, Tensor<Dim>::Identity());
    aVisc_.assign(n, Vec<Dim>::Zero());  // recomputed before the next use (the sort reorders the particles)
    aContact_.assign(scene_.contact.enabled ? n : 0, Vec<Dim>::Zero());
    xBuilt_.resize(n * Dim);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < Dim; ++d) xBuilt_[i * Dim + d] = p.x(d)[i];

    const auto& body = p.intField("body").values;
    const double rcContact = scene_.contact.enabled ? scene_.contact.distance + skin_ : 0.0;
    const bool periodic = scene_.box.anyPeriodic();
    // Per-particle lists first (in parallel), then packed.
    std::vector<std::vector<std::uint32_t>> own(n), other(n);
    std::vector<std::vector<std::uint8_t>> ownShift(periodic ? n : 0), otherShift(periodic ? n : 0);
    const auto nn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Vec<Dim> xi = position(i);
        cells_.forEachNeighbour(i, [&](std::size_t j, const Vec<Dim>& rij, double r2) {
            std::uint8_t code = 13;  // no shift
            if (periodic) {
                int c = 0, scale = 1;
                for (int d = 0; d < Dim; ++d, scale *= 3) {
                    const double L = scene_.box.axes[d].length();
                    const int s =
                        scene_.box.periodic(d) ? static_cast<int>(std::lround((xi[d] - p.x(d)[j] - rij[d]) / L)) : 0;
                    c += (s + 1) * scale;
                }
                if constexpr (Dim == 2) c += 9;  // the unused z digit at "no shift"
                code = static_cast<std::uint8_t>(c);
            }
            if (body[j] == body[i]) {
                own[i].push_back(static_cast<std::uint32_t>(j));
                if (periodic) ownShift[i].push_back(code);
            } else if (r2 < rcContact * rcContact) {
                other[i].push_back(static_cast<std::uint32_t>(j));
                if (periodic) otherShift[i].push_back(code);
            }
        });
    }
    auto pack = [&](const auto& lists, const auto& shiftLists, auto& start, auto& flat, auto& flatShift) {
        start.assign(n + 1, 0);
        for (std::size_t i = 0; i < n; ++i) start[i + 1] = start[i] + static_cast<std::uint32_t>(lists[i].size());
        flat.resize(start[n]);
        flatShift.resize(periodic ? start[n] : 0);
        for (std::size_t i = 0; i < n; ++i) {
            std::copy(lists[i].begin(), lists[i].end(), flat.begin() + start[i]);
            if (periodic) std::copy(shiftLists[i].begin(), shiftLists[i].end(), flatShift.begin() + start[i]);
        }
    };
    pack(own, ownShift, start_, nbr_, shift_);
    pack(other, otherShift, contactStart_, contactNbr_, contactShift_);
    gradW_.resize(nbr_.size());
    mu_.assign(nbr_.size(), 0.0);
    constrained_.clear();
    const auto& constraint = p.intField("constraint").values;
    for (std::size_t i = 0; i < n; ++i)
        if (constraint[i] >= 0) constrained_.push_back(i);
    artificialStressW_.resize(scene_.numerics.artificialStressEpsilon > 0 ? nbr_.size() : 0);
    buildMirrorList();
    ++builds_;
}

template <int Dim>
void SolidSolver<Dim>::buildMirrorList() {
    const auto& planes = scene_.symmetryPlanes;
    auto& p = scene_.particles;
    const std::size_t n = p.size();
    mirrorStart_.assign(n + 1, 0);
    mirrorNbr_.clear();
    mirrorMask_.clear();
    onPlane_.assign(planes.empty() ? 0 : n, 0);
    if (planes.empty()) return;
    const double rc = cells_.searchRadius(), rc2 = rc * rc, onPlane = 0.01 * scene_.numerics.dx;
    const auto& body = p.intField("body").values;
    // Which planes each particle lies on, and which it is within reach of.
    std::vector<std::uint8_t> near(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t q = 0; q < planes.size(); ++q) {
            const double d = std::abs(p.x(planes[q].axis)[i] - planes[q].position);
            if (d < rc) near[i] |= std::uint8_t(1u << q);
            if (d < onPlane) onPlane_[i] |= std::uint8_t(1u << q);
        }
    // For every combination of planes (the corner image of two planes too), the pairs (i, image of j) within reach;
    // a particle on a plane of the combination is its own image there and is left out. Brute force over the
    // particles near the planes: the list is rebuilt rarely.
    std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> lists(n);
    const unsigned combinations = 1u << planes.size();
    for (unsigned mask = 1; mask < combinations; ++mask) {
        std::vector<std::size_t> slab;
        for (std::size_t i = 0; i < n; ++i)
            if ((near[i] & mask) == mask) slab.push_back(i);
        for (const std::size_t j : slab) {
            if (onPlane_[j] & mask) continue;
            const Vec<Dim> xj = reflected(position(j), static_cast<std::uint8_t>(mask));
            for (const std::size_t i : slab) {
                if (body[i] != body[j]) continue;
                if ((position(i) - xj).squaredNorm() < rc2)
                    lists[i].emplace_back(static_cast<std::uint32_t>(j), static_cast<std::uint8_t>(mask));
            }
        }
    }
    Field& weight = scene_.particles.field("symmetryWeight");
    for (std::size_t i = 0; i < n; ++i) weight(i) = 1.0 / double(1u << std::popcount(unsigned(onPlane_[i])));
    for (std::size_t i = 0; i < n; ++i) mirrorStart_[i + 1] = mirrorStart_[i] + std::uint32_t(lists[i].size());
    for (const auto& l : lists)
        for (const auto& [j, mask] : l) {
            mirrorNbr_.push_back(j);
            mirrorMask_.push_back(mask);
        }
    mirrorGradW_.resize(mirrorNbr_.size());
    mirrorMu_.assign(mirrorNbr_.size(), 0.0);
}

template <int Dim>
Vec<Dim> SolidSolver<Dim>::reflected(Vec<Dim> x, std::uint8_t mask) const {
    for (std::size_t q = 0; q < scene_.symmetryPlanes.size(); ++q)
        if (mask & (1u << q)) {
            const auto& plane = scene_.symmetryPlanes[q];
            x[plane.axis] = 2.0 * plane.position - x[plane.axis];
        }
    return x;
}

template <int Dim>
Vec<Dim> SolidSolver<Dim>::mirrorSigns(std::uint8_t mask) const {
    Vec<Dim> s = Vec<Dim>::Ones();
    for (std::size_t q = 0; q < scene_.symmetryPlanes.size(); ++q)
        if (mask & (1u << q)) s[scene_.symmetryPlanes[q].axis] = -1.0;
    return s;
}

template <int Dim>
void SolidSolver<Dim>::rebuildIfMoved() {
    const auto& p = scene_.particles;
    const double limit2 = 0.25 * skin_ * skin_;
    double worst = 0;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        double r2 = 0;
        for (int d = 0; d < Dim; ++d) {
            const double dd = p.x(d)[i] - xBuilt_[i * Dim + d];
            r2 += dd * dd;
        }
        worst = std::max(worst, r2);
    }
    if (worst >= limit2) sortParticles();
}

template <int Dim>
template <class Kernel, bool Periodic>
void SolidSolver<Dim>::computeVelocityGradient() {
    // The correction as a compile-time choice: without it the loop keeps 9 accumulators, not 18, in registers.
    if (scene_.numerics.kernelGradientCorrection)
        velocityGradientSum<Kernel, Periodic, true>();
    else
        velocityGradientSum<Kernel, Periodic, false>();
}

template <int Dim>
template <class Kernel, bool Periodic, bool Correct>
void SolidSolver<Dim>::velocityGradientSum() {
    auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    const Field& rho = p.field("density");
    const Field& m = p.field("mass");
    const double h = scene_.numerics.h;
    constexpr bool correct = Correct;
    const bool artificialStress = !artificialStressW_.empty();
    const bool viscosity = scene_.numerics.alpha > 0 || scene_.numerics.beta > 0;
    const double wDx = Kernel::W(scene_.numerics.dx, h);
    const int nExp = scene_.numerics.artificialStressExponent;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    std::vector<double>& V = volume_;
    V.resize(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t j = 0; j < n; ++j) V[j] = m(j) / rho(j);
    // Raw pointers: the stores into the per-pair arrays would otherwise make the compiler reload every field's
    // address on each pair (it cannot tell they do not alias).
    std::array<const double*, Dim> X, U;
    for (int d = 0; d < Dim; ++d) {
        X[d] = p.x(d);
        U[d] = u.data(d);
    }
    const double* __restrict Vp = V.data();
    const std::uint32_t* __restrict nb = nbr_.data();
    const std::uint32_t* __restrict first = start_.data();
    const std::uint8_t* __restrict shift = shift_.data();
    Vec<Dim>* __restrict gw = gradW_.data();
    double* __restrict mu = mu_.data();
    double* __restrict asw = artificialStressW_.data();
    const double h2 = 0.01 * h * h;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        double xi[Dim], ui[Dim], Ld[Dim][Dim] = {}, Ad[Dim][Dim] = {};
        for (int d = 0; d < Dim; ++d) {
            xi[d] = X[d][i];
            ui[d] = U[d][i];
        }
        for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
            const std::size_t j = nb[k];
            double r[Dim], du[Dim], g[Dim], r2 = 0, vr = 0;
            for (int d = 0; d < Dim; ++d) {
                r[d] = xi[d] - X[d][j];
                if constexpr (Periodic) r[d] -= shifts_[shift[k]][d];
                r2 += r[d] * r[d];
            }
            const double rr = std::sqrt(r2);
            const double gf = Kernel::gradFactor(rr, h);  // zero beyond the support
            const double vj = Vp[j];
            for (int d = 0; d < Dim; ++d) {
                g[d] = r[d] * gf;
                gw[k][d] = g[d];
                du[d] = U[d][j] - ui[d];
                vr -= du[d] * r[d];
            }
            for (int a = 0; a < Dim; ++a)
                for (int b = 0; b < Dim; ++b) Ld[a][b] += vj * du[a] * g[b];
            // Monaghan's mu_ij for the viscosity, from the same velocities the momentum sum will see.
            if (viscosity) mu[k] = h * std::min(vr, 0.0) / (r2 + h2);  // 0 for separating pairs, no branch
            if (artificialStress) asw[k] = std::pow(Kernel::W(rr, h) / wDx, nExp);
            if constexpr (correct)
                for (int a = 0; a < Dim; ++a)
                    for (int b = 0; b < Dim; ++b) Ad[a][b] -= vj * r[a] * g[b];
        }
        // Images across symmetry planes: position and velocity reflected.
        for (std::uint32_t k = mirrorStart_[i]; k < mirrorStart_[i + 1]; ++k) {
            const std::size_t j = mirrorNbr_[k];
            const Vec<Dim> sign = mirrorSigns(mirrorMask_[k]);
            const Vec<Dim> xj = reflected(position(j), mirrorMask_[k]);
            double r[Dim], du[Dim], g[Dim], r2 = 0, vr = 0;
            for (int d = 0; d < Dim; ++d) {
                r[d] = xi[d] - xj[d];
                r2 += r[d] * r[d];
            }
            const double gf = Kernel::gradFactor(std::sqrt(r2), h);
            const double vj = Vp[j];
            for (int d = 0; d < Dim; ++d) {
                g[d] = r[d] * gf;
                mirrorGradW_[k][d] = g[d];
                du[d] = sign[d] * U[d][j] - ui[d];
                vr -= du[d] * r[d];
            }
            for (int a = 0; a < Dim; ++a)
                for (int b = 0; b < Dim; ++b) Ld[a][b] += vj * du[a] * g[b];
            if (viscosity) mirrorMu_[k] = h * std::min(vr, 0.0) / (r2 + h2);
            if constexpr (correct)
                for (int a = 0; a < Dim; ++a)
                    for (int b = 0; b < Dim; ++b) Ad[a][b] -= vj * r[a] * g[b];
        }
        Tensor<Dim> L, A;
        for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) {
                L(a, b) = Ld[a][b];
                A(a, b) = Ad[a][b];
            }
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
template <bool Periodic>
void SolidSolver<Dim>::addContactForces() {
    auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    const Field& m = p.field("mass");
    Field& a = p.field("acceleration");
    const auto& material = p.intField("material").values;
    const SolidContact& c = scene_.contact;
    const double d = c.distance, d2 = d * d;
    const double area = Dim == 3 ? d : 1.0;  // k = factor M d^(Dim-2)
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        if (contactStart_[i] == contactStart_[i + 1]) continue;
        const Vec<Dim> xi = position(i);
        const Vec<Dim> ui = vectorAt<Dim>(u, i);
        const double Mi = scene_.materials[static_cast<std::size_t>(material[i])].model->elastic().pWaveModulus();
        Vec<Dim> f = Vec<Dim>::Zero();
        for (std::uint32_t q = contactStart_[i]; q < contactStart_[i + 1]; ++q) {
            const std::size_t j = contactNbr_[q];
            const Vec<Dim> rij = pairVector<Periodic>(xi, j, Periodic ? contactShift_[q] : 13);
            const double r2 = rij.squaredNorm();
            if (r2 >= d2) continue;
            const double r = std::sqrt(r2);
            const Vec<Dim> normal = rij / r;  // from j to i
            const double Mj = scene_.materials[static_cast<std::size_t>(material[j])].model->elastic().pWaveModulus();
            const double k = c.stiffnessFactor * 2.0 * Mi * Mj / (Mi + Mj) * area;
            const double mEff = m(i) * m(j) / (m(i) + m(j));
            const Vec<Dim> vij = ui - vectorAt<Dim>(u, j);
            const double vn = vij.dot(normal);
            // Spring-dashpot that only pushes.
            const double fn = std::max(0.0, k * (d - r) - 2.0 * c.dampingRatio * std::sqrt(k * mEff) * vn);
            f += fn * normal;
            if (c.friction > 0) {
                const Vec<Dim> vt = vij - vn * normal;
                f -= c.friction * fn / std::sqrt(vt.squaredNorm() + c.slipVelocity * c.slipVelocity) * vt;
            }
        }
        aContact_[i] = f / m(i);
        for (int dd = 0; dd < Dim; ++dd) a(i, dd) += aContact_[i][dd];
    }
}

template <int Dim>
template <class Kernel, bool Periodic>
void SolidSolver<Dim>::computeAcceleration() {
    auto& p = scene_.particles;
    const Field& rho = p.field("density");
    const Field& m = p.field("mass");
    Field& a = p.field("acceleration");
    Field& reaction = p.field("constraintForce");
    const auto& material = p.intField("material").values;
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    const double alpha = scene_.numerics.alpha, beta = scene_.numerics.beta;
    const bool viscosity = alpha > 0 || beta > 0;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    // sigma/rho^2 and the sound speed once per particle rather than per pair.
    const double eps = scene_.numerics.artificialStressEpsilon;
    std::vector<Tensor<Dim>>& R = principalR_;
    R.resize(eps > 0 ? p.size() : 0);
    sOverRho2_.resize(p.size());
    c_.resize(p.size());
    std::vector<Tensor<Dim>>& sOverRho2 = sOverRho2_;
    std::vector<double>& c = c_;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Tensor<Dim> sigma = stress.get(i).template topLeftCorner<Dim, Dim>();
        if (eps > 0) {
            Eigen::SelfAdjointEigenSolver<Tensor<Dim>> principal;
            principal.computeDirect(sigma);  // closed form for 2x2 and 3x3
            Vec<Dim> r = Vec<Dim>::Zero();
            for (int d = 0; d < Dim; ++d)
                if (principal.eigenvalues()[d] > 0) r[d] = -eps * principal.eigenvalues()[d] / (rho(i) * rho(i));
            R[i] = principal.eigenvectors() * r.asDiagonal() * principal.eigenvectors().transpose();
        }
        // sigma_i / rho_i^2 times the correction: (sigma_i B_i + sigma_j B_j) grad W stays antisymmetric in i, j.
        sOverRho2[i] = sigma * correction_[i] / (rho(i) * rho(i));
        const auto& mat = scene_.materials[static_cast<std::size_t>(material[i])];
        c[i] = std::sqrt(mat.model->elastic().pWaveModulus() / rho(i));
    }
    const double* __restrict mp = m.data();
    const double* __restrict rhop = rho.data();
    const double* __restrict cp = c.data();
    const std::uint32_t* __restrict nb = nbr_.data();
    const std::uint32_t* __restrict first = start_.data();
    const Vec<Dim>* __restrict gw = gradW_.data();
    const double* __restrict mup = mu_.data();
    const Tensor<Dim>* __restrict S = sOverRho2.data();
    std::array<double*, Dim> Ap;
    for (int d = 0; d < Dim; ++d) Ap[d] = a.data(d);
    Vec<Dim>* __restrict av = aVisc_.data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Tensor<Dim> Si = S[i];
        double ai[Dim] = {}, aVisc[Dim] = {};
        const double ci = cp[i], rhoi = rhop[i];
        for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
            const std::size_t j = nb[k];
            const Vec<Dim>& g = gw[k];
            const Tensor<Dim>& Sj = S[j];
            const double mj = mp[j];
            for (int a2 = 0; a2 < Dim; ++a2) {
                double f = 0;
                for (int b = 0; b < Dim; ++b) f += (Si(a2, b) + Sj(a2, b)) * g[b];
                ai[a2] += mj * f;
            }
            if (eps > 0) {
                const Vec<Dim> f = artificialStressW_[k] * (R[i] + R[j]) * g;
                for (int d = 0; d < Dim; ++d) ai[d] += mj * f[d];
            }
            if (viscosity) {
                const double mu = mup[k];
                const double pi = (-alpha * 0.5 * (ci + cp[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + rhop[j]));
                for (int d = 0; d < Dim; ++d) aVisc[d] -= mj * pi * g[d];
            }
        }
        // Images across symmetry planes: stress reflected, sigma'_ab = s_a s_b sigma_ab.
        for (std::uint32_t k = mirrorStart_[i]; k < mirrorStart_[i + 1]; ++k) {
            const std::size_t j = mirrorNbr_[k];
            const Vec<Dim> sign = mirrorSigns(mirrorMask_[k]);
            const Tensor<Dim> Sj = sign.asDiagonal() * S[j] * sign.asDiagonal();
            const Vec<Dim>& g = mirrorGradW_[k];
            const double mj = mp[j];
            const Vec<Dim> f = (Si + Sj) * g;
            for (int d = 0; d < Dim; ++d) ai[d] += mj * f[d];
            if (viscosity) {
                const double mu = mirrorMu_[k];
                const double pi = (-alpha * 0.5 * (ci + cp[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + rhop[j]));
                for (int d = 0; d < Dim; ++d) aVisc[d] -= mj * pi * g[d];
            }
        }
        // On a plane the normal component vanishes by symmetry; set it exactly so round-off cannot move it off.
        if (!onPlane_.empty() && onPlane_[i])
            for (std::size_t q = 0; q < scene_.symmetryPlanes.size(); ++q)
                if (onPlane_[i] & (1u << q)) {
                    ai[scene_.symmetryPlanes[q].axis] = 0;
                    aVisc[scene_.symmetryPlanes[q].axis] = 0;
                }
        for (int d = 0; d < Dim; ++d) {
            Ap[d][i] = ai[d] + aVisc[d];
            av[i][d] = aVisc[d];
        }
    }
    if (scene_.contact.enabled) {
        std::fill(aContact_.begin(), aContact_.end(), Vec<Dim>::Zero());
        addContactForces<Periodic>();
    }
    // The reaction on constrained particles (the force the rest exerts on them).
    for (const std::size_t i : constrained_) {
        Vec<Dim> ai = vectorAt<Dim>(a, i);
        for (int d = 0; d < Dim; ++d) {
            reaction(i, d) = m(i) * ai[d];
            a(i, d) = 0;  // the constraint holds the velocity; a kick must not move it
        }
    }
    addLoads();
    accelerationValid_ = true;
}

// Gravity and the external loads on the free particles (the constrained ones keep a = 0; their reaction is the
// rest of the body's force alone).
template <int Dim>
void SolidSolver<Dim>::addLoads() {
    auto& p = scene_.particles;
    applySolidMoorings(scene_.moorings, p);
    const Field* load = p.findField("externalForce");
    const Vec<Dim> g = scene_.gravity;
    if (!load && g.isZero()) return;
    Field& a = p.field("acceleration");
    const Field& m = p.field("mass");
    const auto& constraint = p.intField("constraint").values;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        if (constraint[i] >= 0) continue;
        for (int d = 0; d < Dim; ++d) a(i, d) += g[d] + (load ? (*load)(i, d) / m(i) : 0.0);
    }
}

// The recorded loads at time t, in externalForce before the force evaluation that adds it.
template <int Dim>
void SolidSolver<Dim>::applyPanelLoads(double t) {
    if constexpr (Dim == 2) {
        if (scene_.panelLoads.empty()) return;
        Field& load = scene_.particles.field("externalForce");
        for (auto& c : load.comp) std::fill(c.begin(), c.end(), 0.0);
        for (const auto& l : scene_.panelLoads) l.addTo(t, scene_.particles);
    } else {
        (void)t;
    }
}

template <int Dim>
void SolidSolver<Dim>::setExternalForce(std::size_t i, const Vec<Dim>& force) {
    auto& p = scene_.particles;
    if (!p.findField("externalForce")) p.addField("externalForce", FieldType::vector);
    Field& load = p.field("externalForce");
    if (accelerationValid_ && p.intField("constraint").values[i] < 0) {
        Field& a = p.field("acceleration");
        const double m = p.field("mass")(i);
        for (int d = 0; d < Dim; ++d) a(i, d) += (force[d] - load(i, d)) / m;
    }
    for (int d = 0; d < Dim; ++d) load(i, d) = force[d];
}

template <int Dim>
void SolidSolver<Dim>::accumulateWork(double weight) {
    // The work of a force over a step is dt u_mean . f; each force evaluation is paired with the velocities on
    // either side of it, weight dt/2 each (kick-drift-kick: u_{n-1/2} and u_{n+1/2}; forward Euler: u_n and
    // u_{n+1}), which is what makes the sum match the kinetic energy the integrator actually produces.
    const auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    const Field& m = p.field("mass");
    const Field& reaction = p.field("constraintForce");
    const bool contact = scene_.contact.enabled;
    const Field* w = p.findField("symmetryWeight");
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    double viscous = 0, contactPower = 0, external = 0;
#pragma omp parallel for schedule(static) reduction(+ : viscous, contactPower)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        const Vec<Dim> ui = vectorAt<Dim>(u, i);
        const double mw = m(i) * (w ? (*w)(i) : 1.0);
        viscous += mw * aVisc_[i].dot(ui);
        if (contact) contactPower += mw * aContact_[i].dot(ui);
    }
    for (const std::size_t i : constrained_)
        external -= (w ? (*w)(i) : 1.0) * vectorAt<Dim>(reaction, i).dot(vectorAt<Dim>(u, i));
    // The loads' power on the free particles.
    const Field* load = p.findField("externalForce");
    const Vec<Dim> g = scene_.gravity;
    if (load || !g.isZero()) {
        const auto& constraint = p.intField("constraint").values;
        double loadPower = 0, externalForcePower = 0;
#pragma omp parallel for schedule(static) reduction(+ : loadPower, externalForcePower)
        for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
            const auto i = static_cast<std::size_t>(ii);
            if (constraint[i] >= 0) continue;
            const double wi = w ? (*w)(i) : 1.0;
            loadPower += wi * m(i) * g.dot(vectorAt<Dim>(u, i));
            if (load) externalForcePower += wi * vectorAt<Dim>(*load, i).dot(vectorAt<Dim>(u, i));
        }
        external += loadPower + externalForcePower;
        scene_.energy.load += weight * externalForcePower;
    }
    // The lines' power: each line's force, shared by mass, times its particles' mean velocity.
    if (!scene_.moorings.empty()) {
        const auto& line = p.intField("mooringLine").values;
        std::vector<Vec<Dim>> momentum(scene_.moorings.size(), Vec<Dim>::Zero());
        for (std::size_t i = 0; i < p.size(); ++i)
            if (line[i] >= 0) momentum[static_cast<std::size_t>(line[i])] += m(i) * vectorAt<Dim>(u, i);
        for (std::size_t l = 0; l < momentum.size(); ++l) {
            const auto& ml = scene_.moorings[l];
            external += ml.force.dot(momentum[l]) / ml.mass;
        }
    }
    auto& e = scene_.energy;
    e.viscous -= weight * viscous;
    e.contact -= weight * contactPower;
    e.external += weight * external;
}

template <int Dim>
void SolidSolver<Dim>::updateStressAndDensity(double dt) {
    auto& p = scene_.particles;
    Field& rho = p.field("density");
    const Field& m = p.field("mass");
    const auto& material = p.intField("material").values;
    const StressField<Dim> stress = StressField<Dim>::bind(p);
    Field* plasticStrain = p.findField("plasticStrain");
    Field* plasticFraction = p.findField("plasticFraction");
    Field* vonMises = p.findField("vonMises");
    const Field* w = p.findField("symmetryWeight");
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    double plasticWork = 0;
#pragma omp parallel for schedule(static) reduction(+ : plasticWork)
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
            // sigma : d eps_p = sigma_eq d epsbar_p for J2 flow.
            const double vm = vonMisesStress(s.stress);
            plasticWork += (w ? (*w)(i) : 1.0) * m(i) / rho(i) * vm * (s.plasticStrain - (*plasticStrain)(i));
            (*plasticStrain)(i) = s.plasticStrain;
            (*plasticFraction)(i) = s.plasticFraction;
            (*vonMises)(i) = vm;
        }
        rho(i) *= 1.0 - dt * L.trace();
    }
    scene_.energy.plastic += plasticWork;
}

template <int Dim>
void SolidSolver<Dim>::applyConstraints(double t) {
    auto& p = scene_.particles;
    Field& u = p.field("velocity");
    Field& a = p.field("acceleration");
    const Field& m = p.field("mass");
    const auto& constraint = p.intField("constraint").values;
    std::vector<Vec<Dim>> v(scene_.prescribed.size());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = scene_.prescribed[k].at(t);
    const Field* w = p.findField("symmetryWeight");
    // The kinetic energy the prescribed motion gives the constrained particles is work of the loading too.
    double kineticChange = 0;
    for (const std::size_t i : constrained_) {
        const Vec<Dim> ui = constraint[i] == 0 ? Vec<Dim>::Zero() : v[static_cast<std::size_t>(constraint[i] - 1)];
        kineticChange += 0.5 * m(i) * (w ? (*w)(i) : 1.0) * (ui.squaredNorm() - vectorAt<Dim>(u, i).squaredNorm());
        for (int d = 0; d < Dim; ++d) {
            u(i, d) = ui[d];
            a(i, d) = 0;
        }
    }
    scene_.energy.external += kineticChange;
}

template <int Dim>
void SolidSolver<Dim>::drift(double dt) {
    auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    Field& disp = p.field("displacement");
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    for (int d = 0; d < Dim; ++d) {
        double* x = p.x(d);
        const double* ud = u.data(d);
        double* s = disp.data(d);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            x[i] += dt * ud[i];
            s[i] += dt * ud[i];
        }
    }
}

template <int Dim>
void SolidSolver<Dim>::kick(double dt) {
    auto& p = scene_.particles;
    Field& u = p.field("velocity");
    const Field& a = p.field("acceleration");
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    for (int d = 0; d < Dim; ++d) {
        double* ud = u.data(d);
        const double* ad = a.data(d);
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i) ud[i] += dt * ad[i];
    }
}

template <int Dim>
void SolidSolver<Dim>::checkFinite(double t) const {
    const auto& p = scene_.particles;
    const Field& u = p.field("velocity");
    // A cheap parallel test first; the loop that names the particle runs only after a failure.
    bool finite = true;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
    for (int d = 0; d < Dim; ++d) {
        const double* x = p.x(d);
        const double* ud = u.data(d);
        double sum = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum)
        for (std::ptrdiff_t i = 0; i < n; ++i) sum += x[i] * 0.0 + ud[i] * 0.0;
        finite = finite && std::isfinite(sum);
    }
    if (finite) return;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (int d = 0; d < Dim; ++d)
            if (!std::isfinite(u(i, d)) || !std::isfinite(p.x(d)[i])) {
                std::ostringstream msg;
                msg << "the solid diverged at t = " << t << " s (particle " << p.ids()[i]
                    << " has a non-finite velocity or position); reduce maxCo or deltaT, or check the coefficients "
                       "the time step does not limit (contact stiffness and friction in constant/solidProperties, "
                       "the artificial viscosity and stress in system/sphSchemes)";
                throw FatalError(msg.str());
            }
}

template <int Dim>
void SolidSolver<Dim>::step(double dt, double t) {
    withKernel([&](auto kernel) {
        using K = decltype(kernel);
        auto run = [&]<bool Periodic>() {
            if (scene_.numerics.integrator == SolidIntegrator::forwardEuler) {
                // The seed: every rate from the state at t, then rho, u, sigma and x advanced together.
                applyConstraints(t);
                computeVelocityGradient<K, Periodic>();
                applyPanelLoads(t);
                computeAcceleration<K, Periodic>();
                accumulateWork(0.5 * dt);
                updateStressAndDensity(dt);
                drift(dt);
                kick(dt);
                applyConstraints(t + dt);
                accumulateWork(0.5 * dt);
            } else {
                // Kick-drift-kick: the strain rate is evaluated from the mid-step velocity at the new positions,
                // the force from the new stress (the explicit central-difference scheme of FE codes).
                if (!accelerationValid_) {
                    applyConstraints(t);
                    computeVelocityGradient<K, Periodic>();  // the kernel gradients and Bonet-Lok's correction
                    applyPanelLoads(t);
                    computeAcceleration<K, Periodic>();
                }
                kick(0.5 * dt);
                applyConstraints(t + 0.5 * dt);
                accumulateWork(0.5 * dt);
                drift(dt);
                rebuildIfMoved();
                computeVelocityGradient<K, Periodic>();
                updateStressAndDensity(dt);
                applyPanelLoads(t + dt);
                computeAcceleration<K, Periodic>();
                accumulateWork(0.5 * dt);
                kick(0.5 * dt);
                applyConstraints(t + dt);
            }
        };
        if (scene_.box.anyPeriodic())
            run.template operator()<true>();
        else
            run.template operator()<false>();
    });
    if (scene_.numerics.integrator == SolidIntegrator::forwardEuler) rebuildIfMoved();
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
        uMax = std::max(uMax, vectorAt<Dim>(u, i).norm());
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
    os << "  bodies:";
    for (const auto& b : scene_.bodyNames) os << " " << b;
    os << "; neighbour list: " << pairCount() / std::max<std::size_t>(1, particleCount())
       << " pairs per particle, skin " << skin_ << " m\n";
    if (!scene_.symmetryPlanes.empty()) {
        os << "  symmetry planes:";
        for (const auto& plane : scene_.symmetryPlanes) os << " " << char('x' + plane.axis) << " = " << plane.position;
        os << " m; " << mirrorNbr_.size() << " pairs with images\n";
    }
    for (const auto& load : scene_.panelLoads) load.describe(os);
    if (!scene_.moorings.empty()) {
        const auto& line = scene_.particles.intField("mooringLine").values;
        os << "  mooring lines:";
        for (std::size_t l = 0; l < scene_.moorings.size(); ++l) {
            const auto& ml = scene_.moorings[l];
            os << " " << ml.name << " (" << (ml.line.catenary ? "catenary" : "linear spring") << ", holds "
               << std::count(line.begin(), line.end(), static_cast<std::int64_t>(l)) << " particles)";
        }
        os << "\n";
    }
    os << "  passes: velocity gradient, Jaumann rotation + " << (scene_.anyPlastic() ? "plastic" : "elastic")
       << " stress update, continuity, momentum" << (nm.alpha > 0 || nm.beta > 0 ? " with artificial viscosity" : "")
       << (scene_.contact.enabled
               ? ", penalty contact between bodies (distance " + std::to_string(scene_.contact.distance) +
                     " m, friction " + std::to_string(scene_.contact.friction) + ")"
               : std::string(scene_.bodyNames.size() > 1 ? ", no contact" : ""))
       << "; fields: velocity displacement acceleration constraintForce density mass stress"
       << (Dim == 2 ? " stressZZ" : "") << (scene_.anyPlastic() ? " plasticStrain plasticFraction vonMises" : "")
       << (scene_.symmetryPlanes.empty() ? "" : " symmetryWeight") << "\n";
}

template class SolidSolver<2>;
template class SolidSolver<3>;

}  // namespace op
