#pragma once
// type stressStrain;  gauges (x0 x1);   optional axis x | y | z (default x)
// The engineering stress-strain curve of a bar loaded along `axis`, measured between two gauge cross-sections at
// (initial) coordinates x0 < x1: strain = (mean displacement at x1 - mean displacement at x0) / (x1 - x0), from the
// particles whose initial coordinate lies within half a spacing of each gauge; stress = the mean axial Cauchy stress,
// von Mises stress and equivalent plastic strain of the particles between the gauges.
// postProcessing/<name>/<startTime>/stressStrain.dat: Time strain stress vonMises plasticStrain
#include <optional>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class StressStrain : public FunctionObject<SolidScene<Dim>> {
public:
    StressStrain(const std::string& name, const Dictionary& dict, const Time& time);
    void execute(const Time& time, const SolidScene<Dim>& scene) override;

    struct Sample {
        double strain = 0, stress = 0, vonMises = 0, plasticStrain = 0;
    };
    Sample sample(const SolidScene<Dim>& scene) const;

private:
    int axis_ = 0;
    double x0_ = 0, x1_ = 0;
    std::optional<OutputFile> file_;
};

}  // namespace op
