#include "vortex/panels/Circle.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace op::vortex {

static const bool registered = BodyShapeRegistry::add<Circle>("circle");

Circle::Circle(const Dictionary& dict)
    : Circle(dict.get<double>("radius", greaterThan(0.0)), dict.get<int>("panels", atLeast(8))) {}

Circle::Circle(double radius, int panels) : radius_(radius), panels_(panels) {}

BodyContour Circle::contour() const {
    BodyContour c;
    auto node = [&](int k) {
        const double theta = 2.0 * std::numbers::pi * k / panels_;
        return Vec2(radius_ * std::cos(theta), radius_ * std::sin(theta));
    };
    for (int k = 0; k < panels_; ++k) {
        c.panels.push_back({node(k), node(k + 1)});
        c.roles.push_back(PanelRole::curved);
    }
    c.area = std::numbers::pi * radius_ * radius_;
    std::ostringstream d;
    d << "circle of radius " << radius_ << ", " << panels_ << " panels";
    c.description = d.str();
    return c;
}

}  // namespace op::vortex
