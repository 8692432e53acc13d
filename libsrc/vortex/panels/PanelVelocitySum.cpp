#include "vortex/panels/PanelVelocitySum.hpp"

#include <cmath>
#include <numbers>

#include "vortex/panels/PanelInfluence.hpp"

namespace op::vortex {

PanelVelocitySum::PanelVelocitySum(std::vector<Panel> panels) : panels_(std::move(panels)) {
    for (const Panel& p : panels_) {
        midX_.push_back(p.midpoint().x());
        midY_.push_back(p.midpoint().y());
        tanX_.push_back(p.tangent().x());
        tanY_.push_back(p.tangent().y());
        length_.push_back(p.length());
    }
}

void PanelVelocitySum::add(const std::vector<Vec2>& points, const Vec2& origin, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& phi, std::vector<Vec2>& u) const {
    constexpr double inv2Pi = 0.5 / std::numbers::pi;
    const double gauss = 1.0 / std::sqrt(3.0);  // the Gauss points at +-1/sqrt(3) of the half-length
    const int n = static_cast<int>(panels_.size());
    const double *mx = midX_.data(), *my = midY_.data(), *tx = tanX_.data(), *ty = tanY_.data(), *len = length_.data(),
                 *qs = q.data(), *ph = phi.data();
    const long m = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < m; ++i) {
        const double x = points[i].x() - origin.x(), y = points[i].y() - origin.y();
        double ux = 0.0, uy = 0.0;
#pragma omp simd reduction(+ : ux, uy)
        for (int j = 0; j < n; ++j) {
            const double rx = x - mx[j], ry = y - my[j];
            const double hx = 0.5 * len[j] * tx[j], hy = 0.5 * len[j] * ty[j];
            // source, far: two-point Gauss quadrature of the point-source velocity r / (2 pi r^2)
            const bool far = rx * rx + ry * ry > 16.0 * len[j] * len[j];
            const double ax = rx + gauss * hx, ay = ry + gauss * hy, bx = rx - gauss * hx, by = ry - gauss * hy;
            const double a2 = far ? ax * ax + ay * ay : 1.0, b2 = far ? bx * bx + by * by : 1.0;
            const double source = far ? 0.5 * inv2Pi * qs[j] * len[j] : 0.0;
            ux += source * (ax / a2 + bx / b2);
            uy += source * (ay / a2 + by / b2);
            // doublet: u1, u2 the ends along the tangent from the point's foot, h the height above the panel
            const double nx = ty[j], ny = -tx[j];
            const double d1x = -hx - rx, d1y = -hy - ry, d2x = hx - rx, d2y = hy - ry;
            const double u1 = d1x * tx[j] + d1y * ty[j], u2 = d2x * tx[j] + d2y * ty[j];
            const double h = -(d1x * nx + d1y * ny);
            const double r1sq = u1 * u1 + h * h, r2sq = u2 * u2 + h * h;
            const double along = -h / r2sq + h / r1sq, normal = -u2 / r2sq + u1 / r1sq;
            const double c = ph[j] * inv2Pi;
            ux += c * (along * tx[j] + normal * nx);
            uy += c * (along * ty[j] + normal * ny);
        }
        Vec2 near = Vec2::Zero();
        const Vec2 local(x, y);
        for (int j = 0; j < n; ++j) {
            const double rx = x - mx[j], ry = y - my[j];
            if (rx * rx + ry * ry <= 16.0 * len[j] * len[j]) near += qs[j] * sourceVelocity(panels_[j], local);
        }
        u[i] += Vec2(ux, uy) + near;
    }
}

}  // namespace op::vortex
