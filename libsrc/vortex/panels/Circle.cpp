#include "vortex/panels/Circle.hpp"

#include "vortex/case/VortexKeys.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace op::vortex {

static const bool registered = BodyShapeRegistry::add<Circle>("circle");

Circle::Circle(const Dictionary& dict)
    : Circle(bodyPropertiesKeys().get<double>(dict, "body/radius"),
             bodyPropertiesKeys().get<int>(dict, "body/panels")) {}

std::vector<KeyDescription> circleKeys() {
    return {
        {.name = "body/radius",
         .type = "scalar",
         .example = "0.5",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "the cylinder's radius",
         .onlyWith = "circle"},
        {.name = "body/panels",
         .type = "integer",
         .example = "64",
         .range = atLeast(8),
         .meaning = "panels round it",
         .onlyWith = "circle"},
    };
}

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
