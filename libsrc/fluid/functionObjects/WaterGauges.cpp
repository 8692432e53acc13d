#include "fluid/functionObjects/WaterGauges.hpp"

#include <cmath>
#include <sstream>

#include "fluid/functionObjects/KernelFunction.hpp"
#include "fluid/functionObjects/PointGrid.hpp"
#include "fluid/functionObjects/SceneAccess.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& waterGaugesKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "waterGauges", "The free-surface height at vertical lines through gauges", {"deltaSphFluid", "fsiCoupled"},
        {{.name = "<name>/gauges",
          .type = "list",
          .example = "(1.5 2.5)",
          .units = "m",
          .meaning = "the gauges: horizontal positions, (x0 x1 ...) in 2D, ((x y) ...) in 3D"},
         {.name = "<name>/points",
          .type = "list",
          .example = "((1.5 0) (2.5 0))",
          .units = "m",
          .meaning = "full points, the vertical coordinate ignored",
          .alternativeTo = "gauges"}},
        constructs<WaterGauges<2>>());
    return reference;
}

}  // namespace

namespace {

template <int Dim>
std::string horizontal(const Vec<Dim>& x) {
    return formatPoint(x.template head<Dim - 1>());
}

}  // namespace

template <int Dim>
WaterGauges<Dim>::WaterGauges(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time) {
    const bool hasGauges = dict.found("gauges"), hasPoints = dict.found("points");
    if (hasGauges == hasPoints)
        dict.fail("give either gauges (the horizontal positions) or points (full points, height ignored)");
    if (hasPoints) {
        gauges_ = waterGaugesKeys().require<std::vector<Vec<Dim>>>(dict, "<name>/points", {});
        if (gauges_.empty()) dict.failAt("points", "list at least one gauge");
    } else
        gauges_ = readGaugePositions<Dim>(dict);
}

template <int Dim>
std::vector<Vec<Dim>> readGaugePositions(const Dictionary& dict) {
    std::vector<Vec<Dim>> gauges;
    if constexpr (Dim == 2) {
        for (double x : dict.get<std::vector<double>>("gauges")) gauges.push_back(Vec2(x, 0));
    } else {
        for (const Vec2& x : dict.get<std::vector<Vec2>>("gauges")) gauges.push_back(Vec3(x[0], x[1], 0));
    }
    if (gauges.empty()) dict.failAt("gauges", "list at least one gauge");
    return gauges;
}

template <int Dim>
std::vector<double> surfaceHeights(const FluidScene<Dim>& scene, const std::vector<Vec<Dim>>& points,
                                   const std::string& owner) {
    constexpr int up = Dim - 1;
    const auto& ps = scene.particles;
    const Field& m = requireField(ps, "mass", owner);
    const Field& rho = requireField(ps, "density", owner);
    const KernelFunction k = kernelFunction<Dim>(scene.parameters);
    const PointGrid<Dim> grid(ps, scene.fluidBegin(), scene.fluidEnd(), k.support);
    const double dx = scene.parameters.dx > 0 ? scene.parameters.dx : k.h;
    const double step = 0.25 * dx;
    std::vector<double> out(points.size(), 0.0);
    if (grid.empty()) return out;
    const double bottom = grid.lower()[up] - 0.5 * dx;
    const double top = grid.upper()[up] + k.support;
    auto colour = [&](const Vec<Dim>& x) {
        double c = 0;
        grid.forEachWithin(x, k.support, [&](std::size_t j, const Vec<Dim>&, double r2) {
            c += k.W(std::sqrt(r2), k.h) * m(j) / rho(j);
        });
        return c;
    };
    for (std::size_t g = 0; g < points.size(); ++g) {
        Vec<Dim> x = points[g];
        out[g] = bottom;
        double yPrev = top, cPrev = 0;  // above the fluid by a kernel support, the colour is 0
        for (long s = 1;; ++s) {
            const double y = top - static_cast<double>(s) * step;
            if (y < bottom) break;
            x[up] = y;
            const double c = colour(x);
            if (c >= 0.5) {
                out[g] = y + (yPrev - y) * (c - 0.5) / (c - cPrev);
                break;
            }
            yPrev = y, cPrev = c;
        }
    }
    return out;
}

template <int Dim>
void WaterGauges<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    const std::vector<double> h = heights(scene);
    if (!file_) {
        std::ostringstream head;
        head << "Free-surface height (fluid colour 1/2) at each gauge; a dry gauge reads the bottom of the fluid";
        for (std::size_t g = 0; g < gauges_.size(); ++g)
            head << "\n# Gauge " << g << ' ' << horizontal<Dim>(gauges_[g]);
        head << "\n# Time";
        for (std::size_t g = 0; g < gauges_.size(); ++g) head << '\t' << g;
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "surfaceHeight.dat", head.str());
    }
    std::ostream& out = file_->stream();
    out << time.value();
    for (double v : h) out << '\t' << v;
    out << '\n';
    out.flush();
}

template std::vector<double> surfaceHeights<2>(const FluidScene<2>&, const std::vector<Vec2>&, const std::string&);
template std::vector<double> surfaceHeights<3>(const FluidScene<3>&, const std::vector<Vec3>&, const std::string&);
template std::vector<Vec2> readGaugePositions<2>(const Dictionary&);
template std::vector<Vec3> readGaugePositions<3>(const Dictionary&);
template class WaterGauges<2>;
template class WaterGauges<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<WaterGauges<2>>("waterGauges") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<WaterGauges<3>>("waterGauges");
const bool described = (waterGaugesKeys(), true);
}

}  // namespace op
