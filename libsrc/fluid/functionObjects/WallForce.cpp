#include "fluid/functionObjects/WallForce.hpp"

#include <cmath>

#include "fluid/functionObjects/KernelFunction.hpp"
#include "fluid/functionObjects/PointGrid.hpp"
#include "fluid/functionObjects/SceneAccess.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& wallForceKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "wallForce", "The pressure force of the fluid on the wall particles, all or those in a box",
        {"deltaSphFluid", "fsiCoupled"},
        {{.name = "<name>/region",
          .type = "list",
          .example = "((1.5 0) (1.7 0.3))",
          .units = "m",
          .meaning = "a box, ((min) (max)): only the wall particles inside it (default: all)",
          .optional = true}},
        constructs<WallForce<2>>());
    return reference;
}

}  // namespace

template <int Dim>
WallForce<Dim>::WallForce(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time) {
    const auto box = wallForceKeys().getOr<std::vector<Vec<Dim>>>(dict, "<name>/region", {}, {});
    if (!dict.found("region")) return;
    if (box.size() != 2 || (box[0].array() > box[1].array()).any())
        dict.failAt("region", "a box is two corners ((min) (max)) with min <= max in every coordinate");
    lower_ = box[0], upper_ = box[1];
}

template <int Dim>
Vec<Dim> WallForce<Dim>::force(const FluidScene<Dim>& scene) const {
    const auto& ps = scene.particles;
    const Field& p = requireField(ps, "pressure", this->name());
    const Field& m = requireField(ps, "mass", this->name());
    const Field& rho = requireField(ps, "density", this->name());
    const Field& V = requireField(ps, "volume", this->name());
    const KernelFunction k = kernelFunction<Dim>(scene.parameters);
    const PointGrid<Dim> fluid(ps, scene.fluidBegin(), scene.fluidEnd(), k.support);
    Vec<Dim> F = Vec<Dim>::Zero();
    for (std::size_t w = scene.wallBegin(); w < scene.wallEnd(); ++w) {
        const Vec<Dim> xw = ps.position(w);
        if (lower_ && ((xw.array() < lower_->array()).any() || (xw.array() > upper_->array()).any())) continue;
        Vec<Dim> Fw = Vec<Dim>::Zero();
        // r = x_w - x_f, so grad_f W_fw = -gradFactor r.
        fluid.forEachWithin(xw, k.support, [&](std::size_t f, const Vec<Dim>& r, double r2) {
            Fw -= ((p(f) + p(w)) * m(f) / rho(f) * k.gradFactor(std::sqrt(r2), k.h)) * r;
        });
        F += V(w) * Fw;
    }
    return F;
}

template <int Dim>
void WallForce<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    const Vec<Dim> F = force(scene);
    if (!file_)
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "force.dat",
                      Dim == 2 ? "Time\tFx\tFy" : "Time\tFx\tFy\tFz");
    if constexpr (Dim == 2)
        file_->row(time.value(), F[0], F[1]);
    else
        file_->row(time.value(), F[0], F[1], F[2]);
}

template class WallForce<2>;
template class WallForce<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<WallForce<2>>("wallForce") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<WallForce<3>>("wallForce");
const bool described = (wallForceKeys(), true);
}

}  // namespace op
