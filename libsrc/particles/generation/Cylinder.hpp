#pragma once
// type cylinder; point1 (..); point2 (..); radius r;   -- 3D, the axis from point1 to point2.
#include "particles/generation/Shape.hpp"

namespace op {

class Cylinder : public Shape<3> {
public:
    Cylinder(const Dictionary& d, const ShapeContext&)
        : p1_(readPoint<3>(d, "point1")), p2_(readPoint<3>(d, "point2")), radius_(d.get<double>("radius", greaterThan(0))) {
        axis_ = p2_ - p1_;
        length_ = axis_.norm();
        if (length_ <= 0) d.failAt("point2", "point2 must differ from point1");
        axis_ /= length_;
    }
    bool contains(const Vec3& p) const override {
        const Vec3 r = p - p1_;
        const double s = r.dot(axis_);
        return s >= 0 && s < length_ && (r - s * axis_).squaredNorm() < radius_ * radius_;
    }
    void bounds(Vec3& lo, Vec3& hi) const override {
        lo = p1_.cwiseMin(p2_).array() - radius_;
        hi = p1_.cwiseMax(p2_).array() + radius_;
    }

private:
    Vec3 p1_, p2_, axis_;
    double length_ = 0, radius_;
};

}  // namespace op
