#pragma once
// A circular cylinder of given radius as a regular polygon of equal panels (a smooth body: no corners).
#include "vortex/panels/BodyContour.hpp"

namespace op::vortex {

class Circle : public BodyShape {
public:
    explicit Circle(const Dictionary& dict);
    Circle(double radius, int panels);
    BodyContour contour() const override;

private:
    double radius_;
    int panels_;
};

}  // namespace op::vortex
