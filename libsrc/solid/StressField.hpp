#pragma once
// The stress of particle i as a 3x3 tensor, from the symmTensor field "stress" (2D: xx xy yy, plus the plane-strain
// "stressZZ"; 3D: xx xy xz yy yz zz) and back.
#include <Eigen/Dense>

#include "particles/ParticleSet.hpp"

namespace op {

template <int Dim>
struct StressField {
    Field* stress = nullptr;
    Field* stressZZ = nullptr;  // 2D only

    static StressField bind(ParticleSet<Dim>& p) {
        StressField s;
        s.stress = &p.field("stress");
        if constexpr (Dim == 2) s.stressZZ = &p.field("stressZZ");
        return s;
    }

    Eigen::Matrix3d get(std::size_t i) const {
        Eigen::Matrix3d t = Eigen::Matrix3d::Zero();
        const Field& f = *stress;
        if constexpr (Dim == 2) {
            t(0, 0) = f(i, 0);
            t(0, 1) = t(1, 0) = f(i, 1);
            t(1, 1) = f(i, 2);
            t(2, 2) = (*stressZZ)(i);
        } else {
            t(0, 0) = f(i, 0);
            t(0, 1) = t(1, 0) = f(i, 1);
            t(0, 2) = t(2, 0) = f(i, 2);
            t(1, 1) = f(i, 3);
            t(1, 2) = t(2, 1) = f(i, 4);
            t(2, 2) = f(i, 5);
        }
        return t;
    }

    void set(std::size_t i, const Eigen::Matrix3d& t) const {
        Field& f = *stress;
        if constexpr (Dim == 2) {
            f(i, 0) = t(0, 0);
            f(i, 1) = 0.5 * (t(0, 1) + t(1, 0));
            f(i, 2) = t(1, 1);
            (*stressZZ)(i) = t(2, 2);
        } else {
            f(i, 0) = t(0, 0);
            f(i, 1) = 0.5 * (t(0, 1) + t(1, 0));
            f(i, 2) = 0.5 * (t(0, 2) + t(2, 0));
            f(i, 3) = t(1, 1);
            f(i, 4) = 0.5 * (t(1, 2) + t(2, 1));
            f(i, 5) = t(2, 2);
        }
    }
};

}  // namespace op
