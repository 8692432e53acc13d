#include "vortex/forces/InteriorVorticity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace op::vortex {

namespace {

// 4-point Gauss-Legendre on [0, 1]
constexpr double gaussPoint[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
constexpr double gaussWeight[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};

// beyond this many cores a Gaussian factor is below exp(-36): nothing in double precision
constexpr double reach = 6.0;

}  // namespace

InteriorMoments interiorMoments(const BodyContour& contour, const Vec2& bodyPosition, const Vec2& x, double sigma) {
    InteriorMoments m;
    const double inverseSqrtPi = 1.0 / std::sqrt(std::numbers::pi);
    for (const Panel& panel : contour.panels) {
        const Vec2 a = bodyPosition + panel.start - x, b = bodyPosition + panel.end - x;  // relative to the blob
        const double dz = b.y() - a.y();
        if (dz == 0.0) continue;  // contour int Q dz: a horizontal panel adds nothing
        if (std::min(a.y(), b.y()) > reach * sigma || std::max(a.y(), b.y()) < -reach * sigma) continue;
        // fine enough for the core: one 4-point rule per core length of the panel
        const int pieces = std::max(1, static_cast<int>(std::ceil(panel.length() / sigma)));
        for (int piece = 0; piece < pieces; ++piece)
            for (int q = 0; q < 4; ++q) {
                const double tau = (piece + gaussPoint[q]) / pieces, w = gaussWeight[q] / pieces * dz;
                const Vec2 s = a + tau * (b - a);
                const double gx = std::exp(-s.x() * s.x() / (sigma * sigma)) * inverseSqrtPi / sigma;
                const double gz = std::exp(-s.y() * s.y() / (sigma * sigma)) * inverseSqrtPi / sigma;
                const double Gx = 0.5 * (1.0 + std::erf(s.x() / sigma));
                m.m0 += w * Gx * gz;
                m.m1.x() += w * (-0.5 * sigma * sigma) * gx * gz;
                m.m1.y() += w * Gx * s.y() * gz;
                m.m2 += w * (0.5 * sigma * sigma * (Gx - s.x() * gx) + Gx * s.y() * s.y()) * gz;
            }
    }
    return m;
}

InteriorImpulse interiorImpulse(const BodyContour& contour, const Vec2& bodyPosition, const VortexBlobs& blobs) {
    // the body's bounding box: blobs farther than `reach` cores from it have nothing inside
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Panel& p : contour.panels) {
        lo = lo.cwiseMin(bodyPosition + p.start);
        hi = hi.cwiseMax(bodyPosition + p.start);
    }
    InteriorImpulse sum;
    for (std::size_t k = 0; k < blobs.size(); ++k) {
        const Vec2& x = blobs.position[k];
        const double margin = reach * blobs.core[k];
        if (x.x() < lo.x() - margin || x.x() > hi.x() + margin || x.y() < lo.y() - margin || x.y() > hi.y() + margin)
            continue;
        const InteriorMoments m = interiorMoments(contour, bodyPosition, x, blobs.core[k]);
        const double gamma = blobs.circulation[k];
        sum.circulation += gamma * m.m0;
        sum.linear += gamma * (m.m0 * Vec2(x.y(), -x.x()) + Vec2(m.m1.y(), -m.m1.x()));
        sum.angular += 0.5 * gamma * (m.m0 * x.squaredNorm() + 2.0 * x.dot(m.m1) + m.m2);
    }
    return sum;
}

}  // namespace op::vortex
