// delta+-SPH shifting: no shift on a regular lattice, none across the free surface, and it evens out a disordered
// particle distribution.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "fluid/ParticleShifting.hpp"
#include "particles/generation/ParticleGenerator.hpp"
#include "particles/kernels/WendlandC2.hpp"

namespace {

using K = op::WendlandC2<2>;

struct Block {
    op::ParticleSet<2> ps;
    op::FluidParameters par;
    std::vector<double> volume;
};

Block block(double jitter) {
    Block b;
    b.ps = op::generateParticles<2>(op::Dictionary::fromString(
                                        "dimension 2; spacing 0.02; regions { w { type box; kind fluid; min (0 0); max (1 1); } }",
                                        "genParticlesDict"),
                                    ".")
               .particles;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (std::size_t i = 0; i < b.ps.size(); ++i)
        for (int d = 0; d < 2; ++d) b.ps.x(d)[i] += u(rng) * 0.02;
    b.par.dx = 0.02;
    b.par.h = 1.3 * 0.02;
    b.par.supportRadius = 2 * b.par.h;
    b.volume.assign(b.ps.size(), 0.02 * 0.02);
    return b;
}

double shiftOnce(Block& b, std::array<std::vector<double>, 2>& dr, double dtUmax) {
    op::CellList<2> cells(b.par.supportRadius);
    cells.sortParticles(b.ps);
    auto f = op::FluidFields<2>::bind(b.ps);
    f.Vc = b.volume.data();
    op::ShiftingSettings s;
    s.enabled = true;
    return op::particleShifts<2, K>(f, cells, b.par, s, dtUmax, 1.0, dr);
}

// RMS relative deviation of sum_j W_ij V_j over particles more than 3 dx from the block's sides.
double disorder(Block& b) {
    op::CellList<2> cells(b.par.supportRadius);
    cells.sortParticles(b.ps);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
        const double x = b.ps.x(0)[i], y = b.ps.x(1)[i];
        if (x < 0.06 || x > 0.94 || y < 0.06 || y > 0.94) continue;
        double c = K::W(0, b.par.h) * 4e-4;
        cells.forEachNeighbour(i, [&](std::size_t, const op::Vec2&, double r2) { c += K::W(std::sqrt(r2), b.par.h) * 4e-4; });
        sum += c, sum2 += c * c, ++n;
    }
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
}

}  // namespace

TEST_CASE("no shift on a regular lattice, and none across the free surface", "[shifting]") {
    Block b = block(0.0);
    std::array<std::vector<double>, 2> dr;
    shiftOnce(b, dr, 1e-3);
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
        const double x = b.ps.x(0)[i], y = b.ps.x(1)[i];
        if (x > 0.1 && x < 0.9 && y > 0.1 && y < 0.9) CHECK(std::hypot(dr[0][i], dr[1][i]) < 1e-12);
        if (y > 0.98 && x > 0.1 && x < 0.9) CHECK(std::abs(dr[1][i]) < 1e-12);  // top row: no normal shift
    }
}

TEST_CASE("shifting evens out a disordered distribution", "[shifting]") {
    Block b = block(0.15);
    const double before = disorder(b);
    std::array<std::vector<double>, 2> dr;
    for (int k = 0; k < 20; ++k) {
        shiftOnce(b, dr, 2e-3);
        for (std::size_t i = 0; i < b.ps.size(); ++i)
            for (int d = 0; d < 2; ++d) b.ps.x(d)[i] += dr[d][i];
    }
    const double after = disorder(b);
    INFO("disorder before " << before << ", after " << after);
    CHECK(after < 0.5 * before);
}

TEST_CASE("closed-form smallest eigenvalues", "[shifting]") {
    Eigen::Matrix2d a;
    a << 2, 1, 1, 2;
    CHECK(op::smallestEigenvalue<2>(a) == Approx(1.0));
    Eigen::Matrix3d m;
    m << 4, 1, 0, 1, 3, 1, 0, 1, 2;
    // Eigenvalues of this matrix: 3 - sqrt(3), 3, 3 + sqrt(3).
    CHECK(op::smallestEigenvalue<3>(m) == Approx(3 - std::sqrt(3.0)));
    CHECK(op::smallestEigenvalue<3>(Eigen::Matrix3d::Identity() * 0.5) == Approx(0.5));
}
