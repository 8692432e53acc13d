#pragma once
// Exact integrals of the 2D free-space Green function G = ln(r) / (2 pi) over one straight panel, for
// constant-strength source and normal-doublet distributions (the two terms of Green's identity):
//   source  S(x) = int_panel G(x, xi) ds,           doublet  D(x) = int_panel dG/dn_xi (x, xi) ds,
// with n the panel normal. Both are closed forms (no quadrature), so thin bodies whose opposite faces are much
// closer than a panel length are integrated exactly. D is zero on the panel itself (principal value); the jump
// of -1/2 across it is added by the caller.
#include "core/Vector.hpp"
#include "vortex/panels/Panel.hpp"

namespace op::vortex {

double sourcePotential(const Panel& panel, const Vec2& x);
double doubletPotential(const Panel& panel, const Vec2& x);
// Gradients with respect to the field point x (velocities induced by unit strengths); singular at the ends.
Vec2 sourceVelocity(const Panel& panel, const Vec2& x);
Vec2 doubletVelocity(const Panel& panel, const Vec2& x);

}  // namespace op::vortex
