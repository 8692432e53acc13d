#pragma once
// type polygon; points ((x y) (x y) ...);                      -- 2D, any simple polygon (even-odd rule)
// type extrudedPolygon; points (...); zMin a; zMax b;          -- 3D, the polygon in x-y extruded along z
#include <vector>

#include "particles/generation/Shape.hpp"

namespace op {

class PolygonArea {
public:
    PolygonArea() = default;
    explicit PolygonArea(const Dictionary& d) : vertices_(d.get<std::vector<Vec2>>("points")) {
        if (vertices_.size() < 3) d.failAt("points", "a polygon needs at least 3 points");
    }
    bool contains(double x, double y) const {
        bool inside = false;
        for (std::size_t i = 0, j = vertices_.size() - 1; i < vertices_.size(); j = i++) {
            const Vec2& a = vertices_[i];
            const Vec2& b = vertices_[j];
            if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) inside = !inside;
        }
        return inside;
    }
    void bounds(Vec2& lo, Vec2& hi) const {
        lo = hi = vertices_.front();
        for (const auto& v : vertices_) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    }

private:
    std::vector<Vec2> vertices_;
};

class Polygon : public Shape<2> {
public:
    Polygon(const Dictionary& d, const ShapeContext&) : area_(d) {}
    bool contains(const Vec2& p) const override { return area_.contains(p.x(), p.y()); }
    void bounds(Vec2& lo, Vec2& hi) const override { area_.bounds(lo, hi); }

private:
    PolygonArea area_;
};

class ExtrudedPolygon : public Shape<3> {
public:
    ExtrudedPolygon(const Dictionary& d, const ShapeContext&)
        : area_(d), zMin_(d.get<double>("zMin")), zMax_(d.get<double>("zMax")) {
        if (!(zMax_ > zMin_)) d.failAt("zMax", "zMax must exceed zMin");
    }
    bool contains(const Vec3& p) const override { return p.z() >= zMin_ && p.z() < zMax_ && area_.contains(p.x(), p.y()); }
    void bounds(Vec3& lo, Vec3& hi) const override {
        Vec2 l, h;
        area_.bounds(l, h);
        lo = Vec3(l.x(), l.y(), zMin_);
        hi = Vec3(h.x(), h.y(), zMax_);
    }

private:
    PolygonArea area_;
    double zMin_, zMax_;
};

}  // namespace op
