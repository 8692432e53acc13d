#pragma once
// type reactionForce;  region <name>;
// The force the body exerts on a clamped or prescribed-velocity region (the sum of the particles' constraintForce):
// the load cell of a test machine. postProcessing/<name>/<startTime>/force.dat: Time Fx Fy [Fz]
#include <optional>

#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "solid/SolidScene.hpp"

namespace op {

template <int Dim>
class ReactionForce : public FunctionObject<SolidScene<Dim>> {
public:
    ReactionForce(const std::string& name, const Dictionary& dict, const Time& time);
    void execute(const Time& time, const SolidScene<Dim>& scene) override;
    Vec<Dim> force(const SolidScene<Dim>& scene) const;

private:
    std::string fileName_;
    std::string region_;
    int regionIndex_ = -1;
    std::optional<OutputFile> file_;
};

}  // namespace op
