#include "fluid/functionObjects/SurgeFront.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& surgeFrontKeys() {
    static const KeyReference& reference =
        addFunctionObjectKeys("surgeFront", "The leading edge of a surge along the floor (a dam-break front)",
                              {"deltaSphFluid", "fsiCoupled"},
                              {{.name = "<name>/direction",
                                .type = "vector",
                                .example = "(1 0)",
                                .meaning = "the way the front goes (default: +x)",
                                .optional = true},
                               {.name = "<name>/band",
                                .type = "scalar",
                                .example = "0.03",
                                .range = atLeast(0),
                                .units = "m",
                                .meaning = "the particles within this height of the lowest fluid particle are near "
                                           "the floor (default 2 dx)",
                                .optional = true},
                               {.name = "<name>/maxHeight",
                                .type = "scalar",
                                .example = "0.02",
                                .units = "m",
                                .meaning = "or those at most this high",
                                .alternativeTo = "band"},
                               {.name = "<name>/lengthScale",
                                .type = "scalar",
                                .example = "0.5",
                                .range = greaterThan(0),
                                .units = "m",
                                .meaning = "the front is also written divided by it (Z/a of the dam-break literature)",
                                .optional = true}},
                              constructs<SurgeFront<2>>());
    return reference;
}

}  // namespace

template <int Dim>
SurgeFront<Dim>::SurgeFront(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time),
      direction_(surgeFrontKeys().getOr<Vec<Dim>>(dict, "<name>/direction", Vec<Dim>::Unit(0), {})) {
    if (direction_.norm() == 0) dict.failAt("direction", "the direction must not be zero");
    direction_.normalize();
    // Read even when absent, so that a misspelt key is matched to them.
    const KeyReference& keys = surgeFrontKeys();
    const double band = keys.getOr<double>(dict, "<name>/band", 0.0, atLeast(0));
    const double maxHeight = keys.getOr<double>(dict, "<name>/maxHeight", 0.0, {});
    const double lengthScale = keys.getOr<double>(dict, "<name>/lengthScale", 1.0, greaterThan(0));
    if (dict.found("band") && dict.found("maxHeight"))
        dict.fail("give band (height above the lowest fluid particle) or maxHeight (absolute), not both");
    if (dict.found("band")) band_ = band;
    if (dict.found("maxHeight")) maxHeight_ = maxHeight;
    if (dict.found("lengthScale")) lengthScale_ = lengthScale;
}

template <int Dim>
double SurgeFront<Dim>::front(const FluidScene<Dim>& scene) const {
    constexpr int up = Dim - 1;
    const auto& ps = scene.particles;
    const std::size_t b = scene.fluidBegin(), e = scene.fluidEnd();
    if (e == b) return 0;
    double limit = 0;
    if (maxHeight_)
        limit = *maxHeight_;
    else {
        double lowest = std::numeric_limits<double>::infinity();
        for (std::size_t i = b; i < e; ++i) lowest = std::min(lowest, ps.x(up)[i]);
        limit = lowest + (band_ ? *band_ : 2 * scene.parameters.dx);
    }
    double f = -std::numeric_limits<double>::infinity();
    for (std::size_t i = b; i < e; ++i)
        if (ps.x(up)[i] <= limit) f = std::max(f, direction_.dot(ps.position(i)));
    return std::isfinite(f) ? f : 0.0;
}

template <int Dim>
void SurgeFront<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    const double f = front(scene);
    if (!file_) {
        const std::string head = "Time\tfront" + std::string(lengthScale_ ? "\tfront/a" : "");
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "surgeFront.dat", head);
    }
    if (lengthScale_)
        file_->row(time.value(), f, f / *lengthScale_);
    else
        file_->row(time.value(), f);
}

template class SurgeFront<2>;
template class SurgeFront<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<SurgeFront<2>>("surgeFront") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<SurgeFront<3>>("surgeFront");
const bool described = (surgeFrontKeys(), true);
}

}  // namespace op
