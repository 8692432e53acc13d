#pragma once
// type surgeFront; direction (1 0); band 0.03;      or maxHeight 0.02; instead of band
//   optional: lengthScale a;
// The leading edge of a surge along the floor (a dam-break front): the largest projection x . direction over the
// fluid particles that lie near the floor, i.e. whose height (y in 2D, z in 3D) is at most the lowest fluid
// particle's height + band, or at most maxHeight. The default band is 2 dx. The position is the foremost
// particle's centre (no dx/2 added). With lengthScale the front is also written divided by a (Z/a of the
// dam-break literature). If no particle is near the floor the front reads 0.
// postProcessing/<name>/<startTime>/surgeFront.dat: Time front [front/a]
#include <optional>
#include <string>

#include "fluid/FluidScene.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"

namespace op {

template <int Dim>
class SurgeFront : public FunctionObject<FluidScene<Dim>> {
public:
    SurgeFront(const std::string& name, const Dictionary& dict, const Time& time);

    void execute(const Time& time, const FluidScene<Dim>& scene) override;

    double front(const FluidScene<Dim>& scene) const;

private:
    Vec<Dim> direction_;
    std::optional<double> band_, maxHeight_, lengthScale_;
    std::optional<OutputFile> file_;
};

}  // namespace op
