#pragma once
// type displacementProbes;  points ((0.5 -0.025) ...);  radius 0.00625;   (radius optional: half a spacing)
// The displacement of a solid at material points: for each point, the mean displacement of the particles whose
// initial position (position - displacement) lies within `radius` of it (chosen once, at the start; a point with
// no particle there stops the run with its coordinates).
// postProcessing/<name>/<startTime>/displacement.dat: Time[s], then per point its components [m]
// (p0_ux[m] p0_uy[m] [p0_uz[m]] p1_ux[m] ...).
#include <cstdint>
#include <optional>
#include <vector>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class DisplacementProbes : public FunctionObject<SolidScene<Dim>> {
public:
    DisplacementProbes(const std::string& name, const Dictionary& dict, const Time& time);
    void start(const Time& time, const SolidScene<Dim>& scene) override;
    void execute(const Time& time, const SolidScene<Dim>& scene) override;
    // The mean displacement at each point now.
    std::vector<Vec<Dim>> sample(const SolidScene<Dim>& scene) const;

private:
    std::string fileName_;
    std::vector<Vec<Dim>> points_;
    double radius_ = 0;  // 0: half the particle spacing
    std::vector<std::int64_t> ids_;  // sorted
    std::vector<int> pointOf_;       // by position in ids_
    std::optional<OutputFile> file_;
};

extern template class DisplacementProbes<2>;
extern template class DisplacementProbes<3>;

}  // namespace op
