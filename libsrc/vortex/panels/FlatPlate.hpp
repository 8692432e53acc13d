#pragma once
// A flat plate as a closed thin rectangle (width x thickness), centred at the origin, faces horizontal. Face panels
// are cosine-clustered toward the edges, where the potential-flow velocity is singular like r^(-1/2).
#include "vortex/panels/BodyContour.hpp"

namespace op::vortex {

class FlatPlate : public BodyShape {
public:
    explicit FlatPlate(const Dictionary& dict);
    FlatPlate(double width, double thickness, int facePanels, int endPanels);
    BodyContour contour() const override;

private:
    double width_, thickness_;
    int facePanels_, endPanels_;
};

}  // namespace op::vortex
