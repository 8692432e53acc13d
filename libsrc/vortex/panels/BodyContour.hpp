#pragma once
// The panelled surface of a rigid body in its own frame (centre at the origin), counter-clockwise, with the role
// of each panel (vorticity is created on flat faces and shed at sharp corners) and the corner points.
#include <memory>
#include <string>
#include <vector>

#include "core/Vector.hpp"
#include "core/selection/Registry.hpp"
#include "vortex/panels/Panel.hpp"

namespace op::vortex {

enum class PanelRole { face, end, curved };

// A sharp edge: where it is, the direction a separating shear layer leaves in, and the face panel that runs into
// it (counter-clockwise) and the one that runs out of it.
struct Corner {
    Vec2 point, outward;
    int arriving = -1, leaving = -1;
};

struct BodyContour {
    std::vector<Panel> panels;
    std::vector<PanelRole> roles;
    std::vector<Corner> corners;  // sharp edges where a shear layer separates (empty for a smooth body)
    double area = 0.0;            // enclosed area (the body's displaced volume per unit span)
    std::string description;
};

// A shape that builds a contour from its dictionary (`body { type flatPlate; width 1; ... }`).
class BodyShape {
public:
    virtual ~BodyShape() = default;
    virtual BodyContour contour() const = 0;
};

using BodyShapeRegistry = Registry<BodyShape, const Dictionary&>;

std::unique_ptr<BodyShape> selectBodyShape(const Dictionary& bodyDict);

}  // namespace op::vortex
