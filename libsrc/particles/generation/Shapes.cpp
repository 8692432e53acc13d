// Registers every shape by name and builds a region's shape with its `subtract` list.
#include <vector>

#include "particles/generation/Box.hpp"
#include "particles/generation/Cylinder.hpp"
#include "particles/generation/Polygon.hpp"
#include "particles/generation/Sphere.hpp"
#include "particles/generation/Tank.hpp"

namespace op {

namespace {

// A shape with holes: inside the base and outside every subtracted shape.
template <int Dim>
class Difference : public Shape<Dim> {
public:
    Difference(std::unique_ptr<Shape<Dim>> base, std::vector<std::unique_ptr<Shape<Dim>>> holes)
        : base_(std::move(base)), holes_(std::move(holes)) {}
    bool contains(const Vec<Dim>& p) const override {
        if (!base_->contains(p)) return false;
        for (const auto& h : holes_)
            if (h->contains(p)) return false;
        return true;
    }
    void bounds(Vec<Dim>& lo, Vec<Dim>& hi) const override { base_->bounds(lo, hi); }

private:
    std::unique_ptr<Shape<Dim>> base_;
    std::vector<std::unique_ptr<Shape<Dim>>> holes_;
};

template <class S, int Dim>
std::unique_ptr<Shape<Dim>> construct(const Dictionary& d, const ShapeContext& c) {
    return std::make_unique<S>(d, c);
}

const bool registered2 = ShapeRegistry<2>::add("box", construct<Box<2>, 2>) &&
                         ShapeRegistry<2>::add("tank", construct<Tank<2>, 2>) &&
                         ShapeRegistry<2>::add("circle", construct<Sphere<2>, 2>) &&
                         ShapeRegistry<2>::add("polygon", construct<Polygon, 2>);
const bool registered3 = ShapeRegistry<3>::add("box", construct<Box<3>, 3>) &&
                         ShapeRegistry<3>::add("tank", construct<Tank<3>, 3>) &&
                         ShapeRegistry<3>::add("sphere", construct<Sphere<3>, 3>) &&
                         ShapeRegistry<3>::add("cylinder", construct<Cylinder, 3>) &&
                         ShapeRegistry<3>::add("extrudedPolygon", construct<ExtrudedPolygon, 3>);

}  // namespace

template <int Dim>
Vec<Dim> readPoint(const Dictionary& dict, const std::string& key) {
    if constexpr (Dim == 2) return dict.get<Vec2>(key);
    else return dict.get<Vec3>(key);
}

template <int Dim>
std::unique_ptr<Shape<Dim>> makeShape(const Dictionary& dict, const ShapeContext& ctx) {
    (void)registered2, (void)registered3;
    auto base = ShapeRegistry<Dim>::select(dict, "type", dict, ctx);
    const Dictionary* sub = dict.subDictPtr("subtract");
    if (!sub) return base;
    std::vector<std::unique_ptr<Shape<Dim>>> holes;
    for (const auto& e : sub->entries()) {
        if (!e.isDict()) sub->failAt(e.keyword(), "each entry of subtract must be a shape dictionary { type ...; }");
        sub->markUsed(e.keyword());
        holes.push_back(makeShape<Dim>(e.dict(), ctx));
        e.dict().checkUnused();
    }
    return std::make_unique<Difference<Dim>>(std::move(base), std::move(holes));
}

template Vec<2> readPoint<2>(const Dictionary&, const std::string&);
template Vec<3> readPoint<3>(const Dictionary&, const std::string&);
template std::unique_ptr<Shape<2>> makeShape<2>(const Dictionary&, const ShapeContext&);
template std::unique_ptr<Shape<3>> makeShape<3>(const Dictionary&, const ShapeContext&);

}  // namespace op
