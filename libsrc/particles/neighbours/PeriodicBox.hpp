#pragma once
// Which axes of the domain are periodic, and their extent [lo, hi). Non-periodic axes carry no bounds: the
// neighbour search spans the particles there.
#include <array>

namespace op {

struct PeriodicAxis {
    bool periodic = false;
    double lo = 0.0;
    double hi = 0.0;
    double length() const { return hi - lo; }
};

template <int Dim>
struct PeriodicBox {
    std::array<PeriodicAxis, Dim> axes{};

    PeriodicBox& setPeriodic(int d, double lo, double hi) {
        axes[d] = {true, lo, hi};
        return *this;
    }
    bool periodic(int d) const { return axes[d].periodic; }
    bool anyPeriodic() const {
        for (const auto& a : axes)
            if (a.periodic) return true;
        return false;
    }
};

}  // namespace op
