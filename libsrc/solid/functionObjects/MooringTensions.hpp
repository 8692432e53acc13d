#pragma once
// type mooringTensions;   (no keys)
// The solid's mooring lines (constant/solidProperties moorings { }, SolidMooring.hpp) at each execution:
// postProcessing/<name>/<startTime>/tensions.dat: Time[s], then per line its tension at the fairlead [N; 2D N/m],
// its force on the solid [N] and the fairlead's position (the held particles' mass centre) [m]:
// <line>_T[N] <line>_Fx[N] <line>_Fy[N] [<line>_Fz[N]] <line>_x[m] <line>_y[m] [<line>_z[m]].
// The values are those of the solid's last force evaluation (the last step's end).
#include <optional>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class MooringTensions : public FunctionObject<SolidScene<Dim>> {
public:
    MooringTensions(const std::string& name, const Dictionary& dict, const Time& time);
    void start(const Time& time, const SolidScene<Dim>& scene) override;
    void execute(const Time& time, const SolidScene<Dim>& scene) override;

private:
    std::string fileName_;
    std::optional<OutputFile> file_;
};

extern template class MooringTensions<2>;
extern template class MooringTensions<3>;

}  // namespace op
