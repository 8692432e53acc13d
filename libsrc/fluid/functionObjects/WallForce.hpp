#pragma once
// type wallForce;   optional: region ((xmin ymin) (xmax ymax));
// The pressure force the fluid exerts on the wall particles (all of them, or those inside the box `region`),
// the reaction to the fluid-wall pair term of the momentum equation
//   rho_f Du_f/Dt = -sum_j (p_f + p_j) grad_f W_fj V_j + ...,
// so on wall particle w:  F_w = sum_f (p_f + p_w) grad_f W_fw V_f V_w,  V_f = m_f/rho_f, V_w its volume field,
// grad_f W_fw = (dW/dr)/r (x_f - x_w). Still water of depth H on a floor of length L gives F_y = -rho g H L (per
// unit depth in 2D). The viscous (artificial viscosity) part of the wall force is not included.
// postProcessing/<name>/<startTime>/force.dat: Time Fx Fy [Fz]
#include <optional>
#include <string>

#include "fluid/FluidScene.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"

namespace op {

template <int Dim>
class WallForce : public FunctionObject<FluidScene<Dim>> {
public:
    WallForce(const std::string& name, const Dictionary& dict, const Time& time);

    void execute(const Time& time, const FluidScene<Dim>& scene) override;

    Vec<Dim> force(const FluidScene<Dim>& scene) const;

private:
    std::optional<Vec<Dim>> lower_, upper_;
    std::optional<OutputFile> file_;
};

}  // namespace op
