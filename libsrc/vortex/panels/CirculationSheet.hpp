#pragma once
// A circulation Gamma about a closed body, carried by the potential part of the flow. A single-valued potential
// (the panel solution) has none, yet a body that turns and sheds needs one: Kelvin's theorem keeps the flow's total
// vorticity zero with the body's own 2 Omega A counted, so the blobs hold -2 Omega A after a release and the flow
// about the body must carry Gamma = -(the blobs' sum). It is put on the contour as a vortex sheet of uniform
// strength Gamma / P (P the perimeter; Hess and Smith's choice), whose normal velocity on the body the panel
// solution then cancels as it does the blobs'. A constant-strength vortex panel induces its source panel's
// velocity turned by +90 degrees, so the exact source integrals serve (PanelInfluence.hpp).
#include <vector>

#include "core/Vector.hpp"
#include "vortex/panels/BodyContour.hpp"

namespace op::vortex {

// The sheet's velocity at the contour's own panel midpoints, on the fluid side (its jump, +gamma/2 along each
// panel's counter-clockwise tangent, included). The contour in the orientation the body has, about its centre.
std::vector<Vec2> circulationSheetAtPanels(const BodyContour& contour, double circulation);

// Adds the sheet's velocity at points off the contour (world frame; the contour's centre at origin).
void addCirculationSheetVelocity(const BodyContour& contour, const Vec2& origin, double circulation,
                                 const std::vector<Vec2>& points, std::vector<Vec2>& u);

}  // namespace op::vortex
