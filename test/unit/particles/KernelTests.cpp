// SPH kernels: normalisation, derivative, partition of unity, support, sign and symmetry, in 2D and 3D.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "core/Vector.hpp"
#include "particles/kernels/CubicSpline.hpp"
#include "particles/kernels/RenormalisedGaussian.hpp"
#include "particles/kernels/WendlandC2.hpp"

namespace {

// Sum of f(x_j - x_0) dV over a square/cubic lattice of spacing dx around a lattice point x_0, within `reach`.
template <int Dim, class F>
double latticeSum(double dx, double reach, F&& f) {
    const int m = static_cast<int>(std::ceil(reach / dx)) + 1;
    const double dV = std::pow(dx, Dim);
    double sum = 0.0;
    op::Vec<Dim> r;
    for (int i = -m; i <= m; ++i)
        for (int j = -m; j <= m; ++j)
            for (int k = (Dim == 3 ? -m : 0); k <= (Dim == 3 ? m : 0); ++k) {
                r[0] = i * dx;
                r[1] = j * dx;
                if constexpr (Dim == 3) r[2] = k * dx;
                sum += f(r) * dV;
            }
    return sum;
}

// Tolerance of the partition of unity at h/dx in [1.3, 1.5] for an interior lattice particle (worst case over
// that range, measured independently, rounded up).
template <class K>
double unityTolerance() {
    const std::string n = K::name();
    if (n == "cubicSpline") return 5e-3;
    if (n == "wendlandC2") return 1.2e-2;
    return 1e-4;  // renormalised Gaussian
}

template <class K, int Dim>
void checkKernel() {
    constexpr double h = 0.7;  // not 1, so that a wrong power of h shows
    const double support = K::supportFactor * h;
    INFO(K::name() << " in " << Dim << "D");

    SECTION("integrates to one over its support") {
        const double dx = h / (Dim == 2 ? 40.0 : 12.0);
        const double integral = latticeSum<Dim>(dx, support, [&](const op::Vec<Dim>& r) { return K::W(r.norm(), h); });
        CHECK(integral == Approx(1.0).margin(1e-6));
    }

    SECTION("gradFactor * r is the derivative of W") {
        double maxSlope = 0.0;
        for (int s = 1; s < 400; ++s) maxSlope = std::max(maxSlope, std::abs(K::gradFactor(support * s / 400, h)));
        maxSlope *= support;
        const double e = 1e-5 * h;
        for (int s = 1; s < 200; ++s) {
            const double r = support * s / 200.0;
            if (std::abs(r - support) < 2 * e) continue;
            const double numeric = (K::W(r + e, h) - K::W(r - e, h)) / (2 * e);
            const double analytic = K::gradFactor(r, h) * r;
            INFO("r/h = " << r / h);
            CHECK(std::abs(numeric - analytic) <= 1e-6 * std::abs(analytic) + 1e-9 * maxSlope);
        }
        // Finite at r = 0 and continuous there.
        const double g0 = K::gradFactor(0.0, h);
        CHECK(std::isfinite(g0));
        CHECK(g0 < 0.0);
        CHECK(K::gradFactor(1e-9 * h, h) == Approx(g0).epsilon(1e-7));
    }

    SECTION("gradFactorSquared(r^2) is gradFactor(r) to rounding, zero beyond the support") {
        for (int s = 0; s <= 600; ++s) {
            const double r = 1.5 * support * s / 600.0;
            INFO("r/h = " << r / h);
            const double g = K::gradFactor(r, h), g2 = K::gradFactorSquared(r * r, h);
            if (r >= support * (1 + 1e-12))
                CHECK(g2 == 0.0);
            else if (r < support * (1 - 1e-12))
                CHECK(std::abs(g2 - g) <= 1e-13 * std::abs(K::gradFactor(0.0, h)));
        }
    }

    SECTION("partition of unity on a lattice with h/dx 1.3 to 1.5") {
        for (double ratio : {1.3, 1.33, 1.4, 1.5}) {
            const double dx = h / ratio;
            const double sum = latticeSum<Dim>(dx, support, [&](const op::Vec<Dim>& r) { return K::W(r.norm(), h); });
            INFO("h/dx = " << ratio);
            CHECK(std::abs(sum - 1.0) < unityTolerance<K>());
        }
    }

    SECTION("zero beyond the support, non-negative and non-increasing inside") {
        double previous = K::W(0.0, h);
        CHECK(previous > 0.0);
        for (int s = 1; s <= 3000; ++s) {
            const double r = 1.5 * support * s / 3000.0;
            const double w = K::W(r, h);
            CHECK(w >= 0.0);
            CHECK(w <= previous);
            if (r / h >= K::supportFactor) {  // the kernels test q = r/h
                CHECK(w == 0.0);
                CHECK(K::gradFactor(r, h) == 0.0);
            }
            previous = w;
        }
        CHECK(K::W(support * (1 - 1e-9), h) < 1e-12 * K::W(0.0, h) + 1e-8);
    }

    SECTION("scales as h^-Dim") {
        for (double q : {0.0, 0.3, 1.0, 1.7, 2.5}) {
            CHECK(K::W(q * h, h) == Approx(K::W(q, 1.0) / std::pow(h, Dim)).epsilon(1e-13));
            CHECK(K::gradFactor(q * h, h) == Approx(K::gradFactor(q, 1.0) / std::pow(h, Dim + 2)).epsilon(1e-13));
        }
    }

    SECTION("gradient sum vanishes on a symmetric lattice") {
        const double dx = h / 1.33;
        op::Vec<Dim> sum = op::Vec<Dim>::Zero();
        double scale = 0.0;
        latticeSum<Dim>(dx, support, [&](const op::Vec<Dim>& rij) {
            const op::Vec<Dim> g = rij * K::gradFactor(rij.norm(), h);
            sum += g;
            scale += g.norm();
            return 0.0;
        });
        CHECK(scale > 0.0);
        CHECK(sum.norm() < 1e-13 * scale);
        // and sum_j r_ij (x) grad W_ij dV = -I to the accuracy of the partition of unity
        op::Tensor<Dim> m = op::Tensor<Dim>::Zero();
        latticeSum<Dim>(dx, support, [&](const op::Vec<Dim>& rij) {
            m += rij * (rij * K::gradFactor(rij.norm(), h)).transpose();
            return 0.0;
        });
        m *= std::pow(dx, Dim);
        CHECK((m + op::Tensor<Dim>::Identity()).norm() < 0.05);
    }
}

}  // namespace

TEST_CASE("cubic spline kernel", "[kernel]") {
    checkKernel<op::CubicSpline<2>, 2>();
    checkKernel<op::CubicSpline<3>, 3>();
}

TEST_CASE("Wendland C2 kernel", "[kernel]") {
    checkKernel<op::WendlandC2<2>, 2>();
    checkKernel<op::WendlandC2<3>, 3>();
}

TEST_CASE("renormalised Gaussian kernel", "[kernel]") {
    checkKernel<op::RenormalisedGaussian<2>, 2>();
    checkKernel<op::RenormalisedGaussian<3>, 3>();
}

TEST_CASE("kernel constants", "[kernel]") {
    using std::numbers::pi;
    // Renormalised Gaussian literals against their closed forms.
    const double c0 = std::exp(-9.0);
    CHECK(op::RenormalisedGaussian<2>::c0 == Approx(c0).epsilon(1e-15));
    CHECK(op::RenormalisedGaussian<2>::norm == Approx(pi * (1 - 10 * c0)).epsilon(1e-15));
    CHECK(op::RenormalisedGaussian<3>::norm ==
          Approx(std::pow(pi, 1.5) * (std::erf(3.0) - 42 * c0 / std::sqrt(pi))).epsilon(1e-15));
    // Peak values W(0, h = 1).
    CHECK(op::CubicSpline<2>::W(0, 1) == Approx(10 / (7 * pi)));
    CHECK(op::CubicSpline<3>::W(0, 1) == Approx(1 / pi));
    CHECK(op::WendlandC2<2>::W(0, 1) == Approx(7 / (4 * pi)));
    CHECK(op::WendlandC2<3>::W(0, 1) == Approx(21 / (16 * pi)));
    // The cubic spline is C1 at q = 1: both branches give 1/4 sigma there, slope -3/4 sigma.
    CHECK(op::CubicSpline<2>::W(1 - 1e-12, 1) == Approx(0.25 * 10 / (7 * pi)));
    CHECK(op::CubicSpline<2>::gradFactor(1 - 1e-12, 1) == Approx(op::CubicSpline<2>::gradFactor(1 + 1e-12, 1)));
    CHECK(op::CubicSpline<3>::supportFactor == 2.0);
    CHECK(op::WendlandC2<3>::supportFactor == 2.0);
    CHECK(op::RenormalisedGaussian<3>::supportFactor == 3.0);
}
