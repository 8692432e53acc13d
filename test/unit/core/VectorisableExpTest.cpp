#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/math/VectorisableExp.hpp"

TEST_CASE("vectorisableExp agrees with std::exp to 2 ulp on [-708, 0]", "[math]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> wide(-708.0, 0.0), kernel(-9.0, 0.0);
    double worst = 0;
    auto check = [&](double x) {
        const double exact = std::exp(x);
        worst = std::max(worst, std::abs(op::vectorisableExp(x) - exact) / exact);
    };
    for (int k = 0; k < 200000; ++k) check(kernel(rng));  // the range of the Gaussian kernel, -q^2 >= -9
    for (int k = 0; k < 200000; ++k) check(wide(rng));
    for (double x : {0.0, -1e-300, -0.5 * std::log(2.0), -std::log(2.0), -9.0, -708.0}) check(x);
    INFO("largest relative error " << worst);
    CHECK(worst <= 2 * std::numeric_limits<double>::epsilon());
    CHECK(op::vectorisableExp(0.0) == 1.0);
    CHECK(op::vectorisableExp(-1000.0) == op::vectorisableExp(-708.0));
}
