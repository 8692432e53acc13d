// Run-time kernel selection by name.
#include <catch2/catch.hpp>
#include <string>
#include <type_traits>

#include "core/Error.hpp"
#include "particles/kernels/KernelSelection.hpp"

TEST_CASE("kernel names are sorted and each dispatches to its type", "[kernel]") {
    const auto names = op::kernelNames();
    REQUIRE(names == std::vector<std::string>{"cubicSpline", "renormalisedGaussian", "wendlandC2"});
    for (const auto& n : names) {
        const std::string got2 = op::withKernel<2>(n, [](auto k) { return std::string(k.name()); });
        const std::string got3 = op::withKernel<3>(n, [](auto k) { return std::string(k.name()); });
        CHECK(got2 == n);
        CHECK(got3 == n);
    }
    const bool isWendland3 =
        op::withKernel<3>("wendlandC2", [](auto k) { return std::is_same_v<decltype(k), op::WendlandC2<3>>; });
    CHECK(isWendland3);
    const double w = op::withKernel<3>("wendlandC2", [](auto k) { return k.W(0.0, 1.0); });
    CHECK(w == op::WendlandC2<3>::W(0.0, 1.0));
    // A void callable works too.
    int calls = 0;
    op::withKernel<2>("cubicSpline", [&](auto) { ++calls; });
    CHECK(calls == 1);

    CHECK(op::kernelInfo("renormalisedGaussian").supportFactor == 3.0);
    CHECK(op::kernelInfo("cubicSpline").supportFactor == 2.0);
    CHECK(op::kernelInfo("wendlandC2").name == "wendlandC2");
}

TEST_CASE("an unknown kernel name lists the valid ones and the nearest", "[kernel]") {
    try {
        op::withKernel<2>("wendlandC4", [](auto) { return 0; });
        FAIL("no error for an unknown kernel");
    } catch (const op::InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("'wendlandC4'") != std::string::npos);
        CHECK(m.find("cubicSpline renormalisedGaussian wendlandC2") != std::string::npos);
        CHECK(m.find("Did you mean 'wendlandC2'") != std::string::npos);
    }
    CHECK_THROWS_AS(op::kernelInfo("gaussian"), op::InputError);
}
