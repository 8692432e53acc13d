#pragma once
// Barnes-Hut treecode for the 2D Biot-Savart sum in complex form, u - i w = (1 / 2 pi i) sum Gamma_k / (zeta - zeta_k).
// A quadtree holds the blobs; each node keeps the multipole coefficients a_m = sum Gamma_k (zeta_k - c)^m,
// m = 0..order. A node of radius r seen from distance R is summed by its expansion when r < theta R and the
// blobs' Gaussian cores are negligible there (R - r > c sigma_max, exp(-c^2) = theta^(order+1)); otherwise it is
// opened, and leaves are summed exactly. Each source's truncation error is |Gamma_k| theta^(order+1) /
// (2 pi |zeta - zeta_k|), and the core error at most as large, so at every target (tested)
//   |error| <= 2 theta^(order+1) * (1/2pi) sum |Gamma_k| / |zeta - zeta_k|.
#include <complex>

#include "vortex/summation/VelocitySummation.hpp"

namespace op::vortex {

class Treecode : public VelocitySummation {
public:
    explicit Treecode(const Dictionary& dict);
    Treecode(double theta, int order, int leafSize = 32);
    void velocities(const VortexBlobs& blobs, const std::vector<Vec2>& targets,
                    std::vector<Vec2>& velocity) const override;

    double theta() const { return theta_; }
    int order() const { return order_; }

private:
    double theta_;
    int order_, leafSize_;
};

}  // namespace op::vortex
