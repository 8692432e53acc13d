#include "vortex/panels/CirculationSheet.hpp"

#include "vortex/panels/PanelInfluence.hpp"
#include "vortex/panels/PanelVelocitySum.hpp"

namespace op::vortex {
namespace {

double perimeter(const BodyContour& contour) {
    double P = 0.0;
    for (const Panel& p : contour.panels) P += p.length();
    return P;
}

// a vortex's velocity is its source's turned counter-clockwise by 90 degrees
Vec2 turned(const Vec2& v) {
    return {-v.y(), v.x()};
}

}  // namespace

std::vector<Vec2> circulationSheetAtPanels(const BodyContour& contour, double circulation) {
    const auto& panels = contour.panels;
    const double gamma = circulation / perimeter(contour);
    std::vector<Vec2> u(panels.size(), Vec2::Zero());
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const Vec2 x = panels[i].midpoint();
        Vec2 source = Vec2::Zero();
        for (std::size_t j = 0; j < panels.size(); ++j)
            // the panel's own source: no tangential part at its midpoint, +1/2 along the normal on the fluid side
            source += j == i ? Vec2(0.5 * panels[i].normal()) : sourceVelocity(panels[j], x);
        u[i] = gamma * turned(source);
    }
    return u;
}

void addCirculationSheetVelocity(const BodyContour& contour, const Vec2& origin, double circulation,
                                 const std::vector<Vec2>& points, std::vector<Vec2>& u) {
    const long n = static_cast<long>(contour.panels.size());
    const Eigen::VectorXd strength = Eigen::VectorXd::Constant(n, circulation / perimeter(contour));
    std::vector<Vec2> source(points.size(), Vec2::Zero());
    PanelVelocitySum(contour.panels).add(points, origin, strength, Eigen::VectorXd::Zero(n), source);
    for (std::size_t k = 0; k < points.size(); ++k) u[k] += turned(source[k]);
}

}  // namespace op::vortex
