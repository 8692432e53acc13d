#include "fluid/functionObjects/WallPenetration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& wallPenetrationKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "wallPenetration", "How far fluid particles have got past the wall faces", {"deltaSphFluid", "fsiCoupled"},
        {{.name = "<name>/tolerance",
          .type = "scalar",
          .fallback = "0.1",
          .range = between(0, 2),
          .units = "dx",
          .meaning = "the deepest allowed depth past a face, in particle spacings (the walls "
                     "issue's check)"},
         {.name = "<name>/stop",
          .type = "switch",
          .fallback = "no",
          .meaning = "yes: a particle deeper than tolerance stops the run with its id, position "
                     "and depth"}},
        constructs<WallPenetration<2>>());
    return reference;
}

}  // namespace

namespace {

// Wall boxes hashed by the dx cell of their centre; a box is no wider than 2 dx for the look-up to find it.
template <int Dim>
class WallBoxes {
public:
    WallBoxes(const FluidScene<Dim>& scene) : ps_(scene.particles), dx_(scene.parameters.dx) {
        const auto& V = ps_.field("volume");
        for (std::size_t w = scene.wallBegin(); w < scene.wallEnd(); ++w) {
            halfSide_.push_back(0.5 * (V(w) > 0 ? std::pow(V(w), 1.0 / Dim) : dx_));
            cells_[key(ps_.position(w))].push_back(w);
        }
        wallBegin_ = scene.wallBegin();
    }

    bool covered(const Vec<Dim>& s) const {
        std::array<std::int64_t, Dim> c;
        for (int d = 0; d < Dim; ++d) c[d] = static_cast<std::int64_t>(std::floor(s[d] / dx_));
        constexpr int n = Dim == 2 ? 25 : 125;  // offsets -2..2 per axis
        for (int o = 0; o < n; ++o) {
            std::array<std::int64_t, Dim> k = c;
            int rest = o;
            for (int d = 0; d < Dim; ++d) k[d] += rest % 5 - 2, rest /= 5;
            const auto it = cells_.find(pack(k));
            if (it == cells_.end()) continue;
            for (std::size_t w : it->second) {
                const double half = halfSide_[w - wallBegin_];
                bool in = true;
                for (int d = 0; d < Dim && in; ++d) in = std::abs(s[d] - ps_.x(d)[w]) < half;
                if (in) return true;
            }
        }
        return false;
    }

    // Is the box of half-width delta about x inside the walls? Sampled at spacing <= dx/2, which touches every
    // box of the lattice the box overlaps.
    bool boxCovered(const Vec<Dim>& x, double delta) const {
        const int m = std::max(1, static_cast<int>(std::ceil(2 * delta / (0.5 * dx_))));
        std::array<int, Dim> idx{};
        while (true) {
            Vec<Dim> s;
            for (int d = 0; d < Dim; ++d) s[d] = x[d] - delta + 2 * delta * idx[d] / m;
            if (!covered(s)) return false;
            int d = 0;
            while (d < Dim && ++idx[d] > m) idx[d++] = 0;
            if (d == Dim) return true;
        }
    }

private:
    static std::int64_t pack(const std::array<std::int64_t, Dim>& k) {
        std::int64_t h = 0;
        for (int d = 0; d < Dim; ++d) h = h * 2097152 + (k[d] + 1048576);  // 21 bits per axis
        return h;
    }
    std::int64_t key(const Vec<Dim>& x) const {
        std::array<std::int64_t, Dim> k;
        for (int d = 0; d < Dim; ++d) k[d] = static_cast<std::int64_t>(std::floor(x[d] / dx_));
        return pack(k);
    }

    const ParticleSet<Dim>& ps_;
    double dx_;
    std::size_t wallBegin_ = 0;
    std::vector<double> halfSide_;
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

template <int Dim>
WallPenetration<Dim>::WallPenetration(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time),
      tolerance_(wallPenetrationKeys().get<double>(dict, "<name>/tolerance")),
      stop_(wallPenetrationKeys().get<bool>(dict, "<name>/stop")) {}

template <int Dim>
PenetrationSummary WallPenetration<Dim>::measure(const FluidScene<Dim>& scene, double tolerance) {
    PenetrationSummary s;
    if (scene.wallEnd() == scene.wallBegin()) return s;
    const WallBoxes<Dim> walls(scene);
    const double dx = scene.parameters.dx, deepest = 2 * dx;
    const auto& ps = scene.particles;
    for (std::size_t i = scene.fluidBegin(); i < scene.fluidEnd(); ++i) {
        const Vec<Dim> x = ps.position(i);
        if (!walls.covered(x)) continue;
        double lo = 0, hi = deepest;
        if (walls.boxCovered(x, hi))
            lo = hi;
        else
            while (hi - lo > 1e-3 * dx) {
                const double mid = 0.5 * (lo + hi);
                (walls.boxCovered(x, mid) ? lo : hi) = mid;
            }
        ++s.inside;
        if (lo > tolerance * dx) ++s.beyond;
        if (s.deepestId < 0 || lo > s.maxDepth) s.maxDepth = lo, s.deepestId = ps.ids()[i], s.deepestIndex = i;
    }
    return s;
}

template <int Dim>
void WallPenetration<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    const PenetrationSummary s = measure(scene, tolerance_);
    const double dx = scene.parameters.dx;
    if (!file_)
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "wallPenetration.dat",
                      "Time\tinside\tbeyond\tmaxDepth/dx\tmaxDepthId");
    file_->row(time.value(), static_cast<double>(s.inside), static_cast<double>(s.beyond), s.maxDepth / dx,
               static_cast<double>(s.deepestId));
    if (s.beyond == 0) return;
    std::ostringstream os;
    os << this->name() << ": " << s.beyond << " fluid particle" << (s.beyond > 1 ? "s" : "") << " more than "
       << tolerance_ << " dx past a wall face at time " << time.value() << "; the deepest, particle " << s.deepestId
       << " at (";
    for (int d = 0; d < Dim; ++d) os << (d ? " " : "") << scene.particles.x(d)[s.deepestIndex];
    os << "), " << s.maxDepth / dx << " dx";
    if (stop_)
        throw FatalError(os.str() + " (stop true). The last time folder written is intact; the walls do not hold "
                                    "this particle: try the wall repulsion (system/sphSchemes boundary "
                                    "{ repulsionRange 0.75; }) or a smaller maxCo.");
    std::cout << os.str() << "\n";
}

template class WallPenetration<2>;
template class WallPenetration<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<WallPenetration<2>>("wallPenetration") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<WallPenetration<3>>("wallPenetration");
const bool described = (wallPenetrationKeys(), true);
}

}  // namespace op
