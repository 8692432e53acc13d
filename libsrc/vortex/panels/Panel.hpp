#pragma once
// A straight boundary panel of a closed body contour in the (x, z) plane. The contour runs counter-clockwise, so the
// unit normal (tangent rotated by -90 degrees) points out of the body into the fluid.
#include "core/Vector.hpp"

namespace op::vortex {

struct Panel {
    Vec2 start, end;

    Vec2 midpoint() const { return 0.5 * (start + end); }
    double length() const { return (end - start).norm(); }
    Vec2 tangent() const { return (end - start) / length(); }
    Vec2 normal() const {
        const Vec2 t = tangent();
        return {t.y(), -t.x()};
    }
};

}  // namespace op::vortex
