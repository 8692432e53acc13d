#pragma once
// type peakStress;   (no keys)
// Where a structure is loaded hardest: at each execution the largest von Mises stress of any solid particle and
// where that particle started (its material point, position - displacement, so that "the keel's middle" stays the
// same point however the body moves).
// postProcessing/<name>/<startTime>/peakStress.dat: Time[s] vonMises[Pa] X[m] Y[m] [Z[m]] (X, Y, Z: the particle's
// initial position).
#include <optional>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class PeakStress : public FunctionObject<SolidScene<Dim>> {
public:
    using FunctionObject<SolidScene<Dim>>::FunctionObject;
    void execute(const Time& time, const SolidScene<Dim>& scene) override;

private:
    std::optional<OutputFile> file_;
};

extern template class PeakStress<2>;
extern template class PeakStress<3>;

}  // namespace op
