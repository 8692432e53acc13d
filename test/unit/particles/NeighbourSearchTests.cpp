// Cell-list neighbour search against brute force (with minimum image), in 2D and 3D, periodic and not.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "core/Error.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/neighbours/CellList.hpp"

namespace {

using Pair = std::pair<std::int64_t, std::int64_t>;  // (id_i, id_j)

std::uint8_t originalKind(std::int64_t index, int nKinds) {
    return static_cast<std::uint8_t>((index * 7 + index / 3) % nKinds);
}

// Positions are given per particle; kinds cycle through `nKinds` in a scrambled pattern (so the set starts
// unsorted by kind); ids are 1000 + creation index; a scalar field "tag" = 3 id + 1 and a vector field check
// that every field travels with its particle.
template <int Dim>
op::ParticleSet<Dim> makeSet(const std::vector<op::Vec<Dim>>& x, int nKinds) {
    op::ParticleSet<Dim> set;
    set.resize(x.size());
    auto& tag = set.addField("tag", op::FieldType::scalar);
    (void)tag;
    set.addField("u", op::FieldType::vector);
    set.addIntField("body");
    for (std::size_t i = 0; i < x.size(); ++i) {
        set.setPosition(i, x[i]);
        set.ids()[i] = 1000 + static_cast<std::int64_t>(i);
        set.kinds()[i] = originalKind(static_cast<std::int64_t>(i), nKinds);
        set.field("tag")(i) = 3.0 * set.ids()[i] + 1.0;
        for (int d = 0; d < Dim; ++d) set.field("u")(i, d) = std::ldexp(x[i][d], d);  // exact round trip
        set.intField("body").values[i] = -set.ids()[i];
    }
    set.updateKindOffsets();
    return set;
}

// Minimum-image separation with the same floating-point operations as the cell list: (x_i - x_j) - shift.
template <int Dim>
op::Vec<Dim> separation(const op::ParticleSet<Dim>& s, std::size_t i, std::size_t j, const op::PeriodicBox<Dim>& box) {
    op::Vec<Dim> r;
    for (int d = 0; d < Dim; ++d) {
        double v = s.x(d)[i] - s.x(d)[j];
        if (box.periodic(d)) {
            const double L = box.axes[d].length();
            if (v > 0.5 * L)
                v = v - L;
            else if (v < -0.5 * L)
                v = v - (-L);
        }
        r[d] = v;
    }
    return r;
}

template <int Dim>
std::set<Pair> bruteForce(const op::ParticleSet<Dim>& s, double rc, const op::PeriodicBox<Dim>& box, int kind = -1) {
    std::set<Pair> pairs;
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = 0; j < s.size(); ++j) {
            if (i == j || (kind >= 0 && s.kinds()[j] != kind)) continue;
            if (op::squaredLength<Dim>(separation(s, i, j, box)) < rc * rc) pairs.insert({s.ids()[i], s.ids()[j]});
        }
    return pairs;
}

// Pairs from the cell list, collected in an OpenMP loop; fails on a pair visited twice or a wrong rij / r2.
template <int Dim>
std::set<Pair> cellListPairs(const op::CellList<Dim>& cells, const op::ParticleSet<Dim>& s,
                             const op::PeriodicBox<Dim>& box, int kind = -1) {
    const std::size_t N = s.size();
    std::vector<std::vector<Pair>> found(N);
    std::vector<int> bad(N, 0);
#pragma omp parallel for schedule(guided)
    for (std::size_t i = 0; i < N; ++i) {
        auto visit = [&](std::size_t j, const op::Vec<Dim>& rij, double r2) {
            const op::Vec<Dim> expected = separation(s, i, j, box);
            if (j == i || rij != expected || r2 != op::squaredLength<Dim>(expected)) bad[i]++;
            if (kind >= 0 && s.kinds()[j] != kind) bad[i]++;
            found[i].push_back({s.ids()[i], s.ids()[j]});
        };
        if (kind >= 0)
            cells.forEachNeighbour(i, static_cast<op::ParticleKind>(kind), visit);
        else
            cells.forEachNeighbour(i, visit);
    }
    std::set<Pair> pairs;
    std::size_t total = 0;
    for (std::size_t i = 0; i < N; ++i) {
        CHECK(bad[i] == 0);
        total += found[i].size();
        pairs.insert(found[i].begin(), found[i].end());
    }
    CHECK(total == pairs.size());  // each neighbour exactly once
    return pairs;
}

// Pairs from the unfiltered candidate ranges, filtered here as a masked pair loop does; each pair once.
template <int Dim>
std::set<Pair> candidateRangePairs(const op::CellList<Dim>& cells, const op::ParticleSet<Dim>& s,
                                   const op::PeriodicBox<Dim>& box, int kind) {
    std::set<Pair> pairs;
    std::size_t total = 0;
    const double rc2 = cells.searchRadius() * cells.searchRadius();
    for (std::size_t i = 0; i < s.size(); ++i)
        cells.forEachCandidateRange(i, static_cast<op::ParticleKind>(kind),
                                    [&](std::size_t b, std::size_t e, const std::array<double, Dim>& shift) {
                                        for (std::size_t j = b; j < e; ++j) {
                                            CHECK(s.kinds()[j] == kind);
                                            op::Vec<Dim> rij;
                                            for (int d = 0; d < Dim; ++d) rij[d] = (s.x(d)[i] - s.x(d)[j]) - shift[d];
                                            if (j == i || op::squaredLength<Dim>(rij) >= rc2) continue;
                                            CHECK(rij == separation(s, i, j, box));
                                            pairs.insert({s.ids()[i], s.ids()[j]});
                                            ++total;
                                        }
                                    });
    CHECK(total == pairs.size());
    return pairs;
}

// Sorting keeps every particle's data together and the ids unique; kinds become contiguous, cells sorted within
// each kind (stable: ids rise within a cell), and the per-kind cell ranges tile the kind ranges.
template <int Dim>
void checkSorted(const op::CellList<Dim>& cells, const op::ParticleSet<Dim>& s, std::size_t n0,
                 const op::PeriodicBox<Dim>& box, int nKinds) {
    REQUIRE(s.size() == n0);
    REQUIRE(s.kindsSorted());
    std::set<std::int64_t> ids(s.ids().begin(), s.ids().end());
    CHECK(ids.size() == n0);
    CHECK(*ids.begin() == 1000);
    CHECK(*ids.rbegin() == 1000 + static_cast<std::int64_t>(n0) - 1);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto id = s.ids()[i];
        CHECK(s.field("tag")(i) == 3.0 * id + 1.0);
        CHECK(s.intField("body").values[i] == -id);
        CHECK(s.kinds()[i] == originalKind(id - 1000, nKinds));
        for (int d = 0; d < Dim; ++d) {
            if (box.periodic(d)) {
                CHECK(s.x(d)[i] >= box.axes[d].lo);
                CHECK(s.x(d)[i] < box.axes[d].hi);
                // the wrapped position differs from the original by whole periods
                const double k = (std::ldexp(s.field("u")(i, d), -d) - s.x(d)[i]) / box.axes[d].length();
                CHECK(std::abs(k - std::round(k)) < 1e-9);
            } else {
                CHECK(s.x(d)[i] == std::ldexp(s.field("u")(i, d), -d));
            }
        }
    }
    for (int k = 0; k < op::nParticleKinds; ++k) {
        const auto kind = static_cast<op::ParticleKind>(k);
        std::size_t next = s.kindBegin(kind);
        for (std::size_t c = 0; c < cells.nCells(); ++c) {
            CHECK(cells.cellBegin(kind, c) == next);
            for (std::size_t i = cells.cellBegin(kind, c); i < cells.cellEnd(kind, c); ++i) {
                CHECK(s.kinds()[i] == k);
                CHECK(cells.cellOf(i) == c);
                if (i > cells.cellBegin(kind, c)) CHECK(s.ids()[i] > s.ids()[i - 1]);
                // the particle lies inside its cell (up to rounding at the faces)
                std::size_t rest = c;
                for (int d = 0; d < Dim; ++d) {
                    const auto n = static_cast<std::size_t>(cells.cellCount(d));
                    const double c0 = cells.cellOrigin(d) + static_cast<double>(rest % n) * cells.cellSize(d);
                    const double tol = 1e-9 * cells.cellSize(d);
                    if (rest % n > 0) CHECK(s.x(d)[i] >= c0 - tol);
                    if (rest % n < n - 1) CHECK(s.x(d)[i] <= c0 + cells.cellSize(d) + tol);
                    rest /= n;
                }
            }
            next = cells.cellEnd(kind, c);
        }
        CHECK(next == s.kindEnd(kind));
    }
    for (int d = 0; d < Dim; ++d) CHECK(cells.cellSize(d) * cells.cellsPerRadius() >= cells.searchRadius());
}

template <int Dim>
void compareWithBruteForceAt(std::vector<op::Vec<Dim>> x, double rc, const op::PeriodicBox<Dim>& box, int nKinds,
                             int cellsPerRadius) {
    auto set = makeSet<Dim>(x, nKinds);
    op::CellList<Dim> cells(rc, box, 0.0, cellsPerRadius);
    cells.sortParticles(set);
    checkSorted(cells, set, x.size(), box, nKinds);
    const auto expected = bruteForce(set, rc, box);
    const auto got = cellListPairs(cells, set, box);
    CHECK(expected.size() > x.size());  // the test has neighbours to find
    CHECK(got == expected);
    for (int k = 0; k < nKinds; ++k) {
        const auto ofKind = bruteForce(set, rc, box, k);
        CHECK(cellListPairs(cells, set, box, k) == ofKind);
        CHECK(candidateRangePairs(cells, set, box, k) == ofKind);
    }
    // Points that are no particle (probes, ghost nodes), some outside the particles' extent: the candidate ranges
    // near each hold every particle within rc of it (minimum image), each once.
    std::mt19937_64 rng(77);
    for (int q = 0; q < 200; ++q) {
        std::array<double, Dim> point;
        for (int d = 0; d < Dim; ++d) {
            const double lo = box.periodic(d) ? box.axes[d].lo : cells.cellOrigin(d);
            const double len = box.periodic(d) ? box.axes[d].length() : cells.cellCount(d) * cells.cellSize(d);
            point[d] = std::uniform_real_distribution<double>(lo - 0.1 * len, lo + 1.1 * len)(rng);
        }
        std::multiset<std::int64_t> found;
        std::set<std::int64_t> inside, reach;  // within rc (1 -+ 1e-12): rounding at rc may go either way
        for (int k = 0; k < nKinds; ++k) {
            cells.forEachCandidateRangeNear(point, static_cast<op::ParticleKind>(k),
                                            [&](std::size_t b, std::size_t e, const std::array<double, Dim>& shift) {
                                                for (std::size_t j = b; j < e; ++j) {
                                                    CHECK(set.kinds()[j] == k);
                                                    double r2 = 0;
                                                    for (int d = 0; d < Dim; ++d) {
                                                        const double r = (point[d] - set.x(d)[j]) - shift[d];
                                                        r2 += r * r;
                                                    }
                                                    if (r2 < rc * rc) found.insert(set.ids()[j]);
                                                }
                                            });
        }
        for (std::size_t j = 0; j < set.size(); ++j) {
            double r2 = 0;
            for (int d = 0; d < Dim; ++d) {
                double r = point[d] - set.x(d)[j];
                if (box.periodic(d)) r -= box.axes[d].length() * std::round(r / box.axes[d].length());
                r2 += r * r;
            }
            if (r2 < rc * rc * (1 - 1e-12)) inside.insert(set.ids()[j]);
            if (r2 < rc * rc * (1 + 1e-12)) reach.insert(set.ids()[j]);
        }
        for (const auto id : inside) CHECK(found.count(id) == 1);
        for (const auto id : found) CHECK((reach.count(id) == 1 && found.count(id) == 1));
    }
}

// With 1, 2 and 3 cells per search radius.
template <int Dim>
void compareWithBruteForce(std::vector<op::Vec<Dim>> x, double rc, const op::PeriodicBox<Dim>& box, int nKinds) {
    for (int k = 1; k <= 3; ++k) {
        INFO("cells per search radius " << k);
        compareWithBruteForceAt<Dim>(x, rc, box, nKinds, k);
    }
}

template <int Dim>
std::vector<op::Vec<Dim>> randomPoints(std::size_t n, double lo, double hi, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<op::Vec<Dim>> x(n);
    for (auto& p : x)
        for (int d = 0; d < Dim; ++d) p[d] = u(rng);
    return x;
}

// A lattice of spacing dx on [0, m dx)^Dim, with every 17th point duplicated (coincident particles).
template <int Dim>
std::vector<op::Vec<Dim>> latticePoints(int m, double dx) {
    std::vector<op::Vec<Dim>> x;
    const int mz = Dim == 3 ? m : 1;
    for (int k = 0; k < mz; ++k)
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i) {
                op::Vec<Dim> p;
                p[0] = i * dx;
                p[1] = j * dx;
                if constexpr (Dim == 3) p[2] = k * dx;
                x.push_back(p);
                if (x.size() % 17 == 0) x.push_back(p);
            }
    return x;
}

template <int Dim>
op::PeriodicBox<Dim> periodicOn(std::initializer_list<int> axes, double lo, double hi) {
    op::PeriodicBox<Dim> box;
    for (int d : axes) box.setPeriodic(d, lo, hi);
    return box;
}

}  // namespace

TEST_CASE("cell list equals brute force on random sets", "[neighbours]") {
    SECTION("2D open") {
        compareWithBruteForce<2>(randomPoints<2>(1500, 0.0, 1.0, 1), 0.061, {}, 3);
    }
    SECTION("2D periodic in x") {
        compareWithBruteForce<2>(randomPoints<2>(1500, -0.5, 1.5, 2), 0.07, periodicOn<2>({0}, 0.0, 1.0), 2);
    }
    SECTION("2D periodic in y") {
        compareWithBruteForce<2>(randomPoints<2>(1500, -0.2, 1.0, 3), 0.07, periodicOn<2>({1}, -0.2, 0.8), 4);
    }
    SECTION("2D periodic on both axes, three cells") {
        compareWithBruteForce<2>(randomPoints<2>(600, 0.0, 1.0, 4), 0.3, periodicOn<2>({0, 1}, 0.0, 1.0), 3);
    }
    SECTION("3D open") {
        compareWithBruteForce<3>(randomPoints<3>(2000, 0.0, 1.0, 5), 0.13, {}, 3);
    }
    SECTION("3D periodic in z") {
        compareWithBruteForce<3>(randomPoints<3>(2000, 0.0, 1.0, 6), 0.15, periodicOn<3>({2}, 0.0, 1.0), 2);
    }
    SECTION("3D periodic on all axes") {
        compareWithBruteForce<3>(randomPoints<3>(2000, -1.0, 2.0, 7), 0.15, periodicOn<3>({0, 1, 2}, 0.0, 1.0), 4);
    }
    SECTION("3D periodic on all axes, three cells each") {
        compareWithBruteForce<3>(randomPoints<3>(800, 0.0, 1.0, 8), 0.33, periodicOn<3>({0, 1, 2}, 0.0, 1.0), 2);
    }
}

TEST_CASE("cell list equals brute force on lattices with coincident particles", "[neighbours]") {
    // dx = 0.1 with rc = 0.2 or 0.3: particles sit on cell boundaries and many pairs are one rc apart.
    SECTION("2D open, rc = 2 dx") {
        compareWithBruteForce<2>(latticePoints<2>(30, 0.1), 0.2, {}, 3);
    }
    SECTION("2D open, rc = 3 dx") {
        compareWithBruteForce<2>(latticePoints<2>(30, 0.1), 0.3, {}, 2);
    }
    SECTION("2D periodic on both axes") {
        compareWithBruteForce<2>(latticePoints<2>(30, 0.1), 0.25, periodicOn<2>({0, 1}, 0.0, 3.0), 3);
    }
    SECTION("2D periodic, box of exactly three search radii") {
        compareWithBruteForce<2>(latticePoints<2>(12, 0.25), 1.0 - 1e-9, periodicOn<2>({0, 1}, 0.0, 3.0), 2);
    }
    SECTION("3D open") {
        compareWithBruteForce<3>(latticePoints<3>(12, 0.1), 0.2, {}, 3);
    }
    SECTION("3D periodic in x") {
        compareWithBruteForce<3>(latticePoints<3>(12, 0.1), 0.3, periodicOn<3>({0}, 0.0, 1.2), 4);
    }
    SECTION("3D periodic on all axes") {
        compareWithBruteForce<3>(latticePoints<3>(12, 0.1), 0.2, periodicOn<3>({0, 1, 2}, 0.0, 1.2), 2);
    }
}

TEST_CASE("cell list with a stray particle far away caps its cells and stays exact", "[neighbours]") {
    auto x = randomPoints<2>(1000, 0.0, 1.0, 9);
    x.push_back(op::Vec2(1e7, -3e6));
    x.push_back(op::Vec2(1e7 + 0.01, -3e6));
    auto set = makeSet<2>(x, 2);
    op::CellList<2> cells(0.05);
    cells.sortParticles(set);
    CHECK(cells.nCells() <= 4 * x.size() + 4096);
    CHECK(cellListPairs(cells, set, {}) == bruteForce(set, 0.05, {}));
}

TEST_CASE("cell list rebuilds after motion and tolerates motion within the skin", "[neighbours]") {
    // The contract: between sorts each particle moves by less than skin / 2 (the solvers re-sort beyond that).
    const double rc = 0.08, skin = 0.02;
    const auto box = periodicOn<2>({0}, 0.0, 1.0);
    for (int k = 1; k <= 3; ++k) {
        INFO("cells per search radius " << k);
        auto set = makeSet<2>(randomPoints<2>(1500, 0.0, 1.0, 10), 2);
        op::CellList<2> cells(rc, box, skin, k);
        cells.sortParticles(set);
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> angle(0.0, 2.0 * std::acos(-1.0));
        std::vector<op::Vec2> x0(set.size());
        for (std::size_t i = 0; i < set.size(); ++i) x0[i] = op::Vec2(set.x(0)[i], set.x(1)[i]);
        // in three steps to 0.99 skin / 2 from where it was sorted, in a random direction
        for (int step = 1; step <= 3; ++step) {
            for (std::size_t i = 0; i < set.size(); ++i) {
                const double a = angle(rng), r = 0.99 * 0.5 * skin * step / 3.0;
                set.x(0)[i] = x0[i][0] + r * std::cos(a);  // some cross the periodic ends, unwrapped
                set.x(1)[i] = x0[i][1] + r * std::sin(a);
            }
            CHECK(cellListPairs(cells, set, box) == bruteForce(set, rc, box));
        }
        std::uniform_real_distribution<double> u(-5 * skin, 5 * skin);
        for (int step = 0; step < 3; ++step) {
            for (std::size_t i = 0; i < set.size(); ++i)
                for (int d = 0; d < 2; ++d) set.x(d)[i] += u(rng);
            cells.sortParticles(set);
            CHECK(cellListPairs(cells, set, box) == bruteForce(set, rc, box));
        }
    }
}

TEST_CASE("cell list input errors", "[neighbours]") {
    CHECK_THROWS_AS(op::CellList<2>(0.0), op::InputError);
    CHECK_THROWS_AS(op::CellList<2>(0.1, {}, -1.0), op::InputError);
    CHECK_THROWS_AS(op::CellList<2>(0.1, periodicOn<2>({1}, 1.0, 1.0)), op::InputError);
    try {
        op::CellList<3> cells(0.4, periodicOn<3>({2}, 0.0, 1.0));
        FAIL("a periodic box of 2.5 support radii was accepted");
    } catch (const op::InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("too small for the kernel support") != std::string::npos);
        CHECK(m.find("along z") != std::string::npos);
    }
    CHECK_NOTHROW(op::CellList<3>(0.33, periodicOn<3>({2}, 0.0, 1.0)));

    auto set = makeSet<2>(randomPoints<2>(10, 0.0, 1.0, 12), 1);
    set.x(1)[4] = std::nan("");
    op::CellList<2> cells(0.1);
    CHECK_THROWS_AS(cells.sortParticles(set), op::FatalError);

    op::ParticleSet<3> empty;
    op::CellList<3> none(0.1, periodicOn<3>({0}, 0.0, 1.0));
    CHECK_NOTHROW(none.sortParticles(empty));
}
