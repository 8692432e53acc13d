#pragma once
// type rigidBodies;
// The state of every floating body (constant/rigidBodies) after each step, one file per body:
// postProcessing/<name>/<startTime>/<body>.dat
//   2D: Time x y ux uy angle omega Ffluid_x Ffluid_y Tfluid Fmooring_x Fmooring_y T_<line>...
//   3D: Time x y z ux uy uz rx ry rz (rotation vector) wx wy wz Ffluid_x.. Tfluid_x.. Fmooring_x.. T_<line>...
#include <map>
#include <string>

#include "fluid/FluidScene.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"

namespace op {

template <int Dim>
class RigidBodies : public FunctionObject<FluidScene<Dim>> {
public:
    RigidBodies(const std::string& name, const Dictionary& dict, const Time& time)
        : FunctionObject<FluidScene<Dim>>(name, dict, time) {}
    void execute(const Time& time, const FluidScene<Dim>& scene) override;

private:
    std::map<std::string, OutputFile> files_;
};

}  // namespace op
