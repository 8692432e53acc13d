// The vectorised panel velocity sum against the exact panel integrals (PanelInfluence.hpp): the doublet part is
// the same closed form, and a source panel summed by two-point Gauss quadrature at distance d errs by about
// (1/2pi) |q| l (l/d)^4 / (180 d) (the quadrature's l^5 f''''/4320 with |f''''| <= 24 / d^5 for f ~ 1/r).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "vortex/panels/Circle.hpp"
#include "vortex/panels/PanelInfluence.hpp"
#include "vortex/panels/PanelVelocitySum.hpp"

using namespace op::vortex;
using op::Vec2;

TEST_CASE("panel velocity sum: the exact integrals near, the quadrature bound far", "[vortex][panels]") {
    const BodyContour circle = Circle(0.5, 64).contour();
    const auto& panels = circle.panels;
    const int n = static_cast<int>(panels.size());
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd q(n), phi(n);
    for (int j = 0; j < n; ++j) {
        q[j] = u(rng);
        phi[j] = u(rng);
    }
    const Vec2 origin(0.3, -1.0);
    std::vector<Vec2> points;
    for (double radius : {0.5001, 0.51, 0.55, 0.7, 1.0, 2.0, 5.0, 20.0})
        for (int k = 0; k < 16; ++k) {
            const double angle = 2.0 * std::numbers::pi * (k + 0.37) / 16;
            points.push_back(origin + radius * Vec2(std::cos(angle), std::sin(angle)));
        }
    std::vector<Vec2> fast(points.size(), Vec2(1.0, 2.0));  // added to what is there
    PanelVelocitySum(panels).add(points, origin, q, phi, fast);
    int checked = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec2 x = points[i] - origin;
        Vec2 exact(1.0, 2.0);
        double bound = 1e-13;
        for (int j = 0; j < n; ++j) {
            exact += q[j] * sourceVelocity(panels[j], x) - phi[j] * doubletVelocity(panels[j], x);
            const double l = panels[j].length(), d = (x - panels[j].midpoint()).norm();
            if (d > 4.0 * l) bound += std::abs(q[j]) * l * std::pow(l / (d - 0.5 * l), 4) / (180.0 * (d - 0.5 * l)) /
                                      (2.0 * std::numbers::pi) * 2.0;  // 2: the kernel is a vector
        }
        CAPTURE(i, x.norm(), (fast[i] - exact).norm(), bound);
        CHECK((fast[i] - exact).norm() <= bound + 1e-12 * exact.norm());
        ++checked;
    }
    CHECK(checked == 128);
}
