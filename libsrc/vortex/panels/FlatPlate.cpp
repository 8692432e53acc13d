#include "vortex/panels/FlatPlate.hpp"

#include "vortex/case/VortexKeys.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace op::vortex {

static const bool registered = BodyShapeRegistry::add<FlatPlate>("flatPlate");

std::vector<KeyDescription> flatPlateKeys() {
    return {
        {.name = "body/width",
         .type = "scalar",
         .example = "1",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "the plate's breadth B",
         .onlyWith = "flatPlate"},
        {.name = "body/thickness",
         .type = "scalar",
         .example = "0.02",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "its thickness, below the width (rounded ends)",
         .onlyWith = "flatPlate"},
        {.name = "body/facePanels",
         .type = "integer",
         .example = "25",
         .range = atLeast(4),
         .meaning = "panels on each face",
         .onlyWith = "flatPlate"},
        {.name = "body/endPanels",
         .type = "integer",
         .fallback = "2",
         .range = atLeast(1),
         .meaning = "panels round each end",
         .onlyWith = "flatPlate"},
    };
}

FlatPlate::FlatPlate(const Dictionary& dict)
    : FlatPlate(bodyPropertiesKeys().get<double>(dict, "body/width"),
                bodyPropertiesKeys().get<double>(dict, "body/thickness"),
                bodyPropertiesKeys().get<int>(dict, "body/facePanels"),
                bodyPropertiesKeys().get<int>(dict, "body/endPanels")) {
    if (thickness_ >= width_) dict.failAt("thickness", "must be smaller than the width for a plate");
}

FlatPlate::FlatPlate(double width, double thickness, int facePanels, int endPanels)
    : width_(width), thickness_(thickness), facePanels_(facePanels), endPanels_(endPanels) {}

BodyContour FlatPlate::contour() const {
    const double a = 0.5 * width_, e = 0.5 * thickness_;
    BodyContour c;
    // cosine spacing along a face from xFrom to xTo
    auto addFace = [&](double xFrom, double xTo, double z) {
        for (int k = 0; k < facePanels_; ++k) {
            auto at = [&](int i) {
                const double s = 0.5 * (1.0 - std::cos(std::numbers::pi * i / facePanels_));
                return Vec2(xFrom + (xTo - xFrom) * s, z);
            };
            c.panels.push_back({at(k), at(k + 1)});
            c.roles.push_back(PanelRole::face);
        }
    };
    auto addEnd = [&](double x, double zFrom, double zTo) {
        for (int k = 0; k < endPanels_; ++k) {
            const double s0 = double(k) / endPanels_, s1 = double(k + 1) / endPanels_;
            c.panels.push_back({Vec2(x, zFrom + (zTo - zFrom) * s0), Vec2(x, zFrom + (zTo - zFrom) * s1)});
            c.roles.push_back(PanelRole::end);
        }
    };
    addFace(-a, a, -e);  // bottom, left to right
    addEnd(a, -e, e);    // right end, upward
    addFace(a, -a, e);   // top, right to left
    addEnd(-a, e, -e);   // left end, downward
    const int n = facePanels_, m = endPanels_;
    c.corners = {{Vec2(a, 0.0), Vec2(1.0, 0.0), n - 1, n + m}, {Vec2(-a, 0.0), Vec2(-1.0, 0.0), 2 * n + m - 1, 0}};
    c.area = width_ * thickness_;
    std::ostringstream d;
    d << "flat plate " << width_ << " x " << thickness_ << ", " << c.panels.size() << " panels";
    c.description = d.str();
    return c;
}

}  // namespace op::vortex
