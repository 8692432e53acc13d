#include "vortex/forces/BernoulliPressure.hpp"

#include <cmath>
#include <numbers>

#include "vortex/blobs/BlobKernel.hpp"

namespace op::vortex {

namespace {

struct LambPotential {
    double value = 0.0;       // chi
    double normalRate = 0.0;  // dchi/dn
};

// chi and dchi/dn at x (normal n) from all blobs. With s = r^2, chi_k = Gamma g(s) (d . v) and
// grad chi_k = Gamma (g(s) v + 2 g'(s) (d . v) d), g(s) = (1 - E) / (2 pi s), E = exp(-s / sigma^2).
LambPotential lambPotential(const Vec2& x, const Vec2& n, const VortexBlobs& blobs, const std::vector<Vec2>& v) {
    LambPotential sum;
    for (std::size_t k = 0; k < blobs.size(); ++k) {
        const Vec2 d = x - blobs.position[k];
        const double s = d.squaredNorm(), sigma2 = blobs.core[k] * blobs.core[k], x2 = s / sigma2;
        double g, dg;
        if (x2 < 1e-4) {  // the series about the centre: 1 - E = x2 - x2^2 / 2 + ...
            g = (1.0 - 0.5 * x2) / (2.0 * std::numbers::pi * sigma2);
            dg = -1.0 / (4.0 * std::numbers::pi * sigma2 * sigma2);
        } else {
            const double oneMinusE = gaussianCoreFactor(x2), E = 1.0 - oneMinusE;
            g = oneMinusE / (2.0 * std::numbers::pi * s);
            dg = (E * x2 - oneMinusE) / (2.0 * std::numbers::pi * s * s);
        }
        const double dv = d.dot(v[k]), gamma = blobs.circulation[k];
        sum.value += gamma * g * dv;
        sum.normalRate += gamma * (g * v[k].dot(n) + 2.0 * dg * dv * d.dot(n));
    }
    return sum;
}

}  // namespace

BodyPressure bernoulliPressure(const PotentialSolver& solver, const Vec2& bodyPosition, const Vec2& bodyVelocity,
                               const Vec2& bodyAcceleration, const Eigen::VectorXd& slip, const VortexBlobs& blobs,
                               const std::vector<Vec2>& blobVelocity, double rho) {
    const auto& panels = solver.contour().panels;
    const int n = solver.size();
    // the blobs' Lamb vector direction v = w x e (w the velocity relative to the body, e out of the (x, z) plane)
    std::vector<Vec2> v(blobs.size());
    for (std::size_t k = 0; k < blobs.size(); ++k) {
        const Vec2 w = blobVelocity[k] - bodyVelocity;
        v[k] = Vec2(w.y(), -w.x());
    }
    Eigen::VectorXd chi(n), q(n);
    double flux = 0.0, perimeter = 0.0;
#pragma omp parallel for schedule(static)
    for (int j = 0; j < n; ++j) {
        const Vec2 normal = panels[j].normal();
        const LambPotential c = lambPotential(bodyPosition + panels[j].midpoint(), normal, blobs, v);
        chi[j] = c.value;
        q[j] = -bodyAcceleration.dot(normal) - c.normalRate;
    }
    for (int j = 0; j < n; ++j) {
        flux += q[j] * panels[j].length();
        perimeter += panels[j].length();
    }
    // Cores overlapping the body put a little of div(w x omega) inside it, a net source the exterior Neumann
    // problem cannot carry (Psi would grow like log r): it is removed evenly.
    q.array() -= flux / perimeter;
    const Eigen::VectorXd psi = solver.potential(q);
    BodyPressure result;
    result.kinematic = psi + chi - 0.5 * slip.cwiseAbs2();
    for (int j = 0; j < n; ++j) result.force -= rho * result.kinematic[j] * panels[j].length() * panels[j].normal();
    return result;
}

}  // namespace op::vortex
