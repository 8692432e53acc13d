#pragma once
// type wallPenetration;  tolerance 0.1;  stop false;
// How far fluid particles have got into the walls. A wall particle stands for the box of side V^(1/Dim) around it
// (genParticles' lattice: the union of the boxes of a wall's layers is the wall, its edge the wall's face), so a
// fluid particle's depth past the face is the half-width of the largest box about it that lies inside the union
// (Chebyshev distance to the wall's outside; found by bisection to 1e-3 dx, up to 2 dx). Boxes stay aligned with
// the axes, so on a floating body that has rotated the depth is approximate.
//   tolerance   deepest allowed depth, as a fraction of dx (default 0.1, the walls issue's check)
//   stop        true: a particle deeper than tolerance stops the run with its id, position and depth
// The log prints a line when a particle is past the tolerance; postProcessing/<name>/<startTime>/wallPenetration.dat:
//   Time inside beyond maxDepth/dx maxDepthId   (inside: particles past the face at all; beyond: past tolerance)
#include <cstdint>
#include <optional>
#include <string>

#include "fluid/FluidScene.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"

namespace op {

struct PenetrationSummary {
    std::size_t inside = 0, beyond = 0;
    double maxDepth = 0;        // [m]
    std::int64_t deepestId = -1;  // -1: none inside
    std::size_t deepestIndex = 0;
};

template <int Dim>
class WallPenetration : public FunctionObject<FluidScene<Dim>> {
public:
    WallPenetration(const std::string& name, const Dictionary& dict, const Time& time);

    void execute(const Time& time, const FluidScene<Dim>& scene) override;

    // The depth of every fluid particle past the wall faces; tolerance as a fraction of dx.
    static PenetrationSummary measure(const FluidScene<Dim>& scene, double tolerance);

private:
    double tolerance_;
    bool stop_;
    std::optional<OutputFile> file_;
};

}  // namespace op
