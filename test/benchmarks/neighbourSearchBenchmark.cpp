// Cell-list neighbour search benchmark: rebuild (bin + reorder every field) and one gather loop summing W, on a
// jittered lattice with h = 1.33 dx, for 1e4 .. 1e6 particles in 2D and 3D.
//   neighbourSearchBenchmark [-threads N] [-quick]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "particles/ParticleSet.hpp"
#include "particles/kernels/RenormalisedGaussian.hpp"
#include "particles/kernels/WendlandC2.hpp"
#include "particles/neighbours/CellList.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

constexpr double dx = 1.0;
constexpr double hOverDx = 1.33;

// A lattice of about n particles with +-5% jitter, in random memory order, carrying the fields of a typical
// weakly compressible SPH solver so that the reorder cost is realistic.
template <int Dim>
op::ParticleSet<Dim> makeLattice(std::size_t n, std::mt19937_64& rng) {
    const int m = static_cast<int>(std::lround(std::pow(static_cast<double>(n), 1.0 / Dim)));
    std::size_t total = 1;
    for (int d = 0; d < Dim; ++d) total *= static_cast<std::size_t>(m);
    op::ParticleSet<Dim> set;
    set.resize(total);
    set.addField("velocity", op::FieldType::vector);
    set.addField("rho", op::FieldType::scalar, 1000.0);
    set.addField("p", op::FieldType::scalar);
    set.addField("mass", op::FieldType::scalar, 1.0);
    std::uniform_real_distribution<double> jitter(-0.05 * dx, 0.05 * dx);
    std::vector<std::size_t> slot(total);
    std::iota(slot.begin(), slot.end(), std::size_t{0});
    std::shuffle(slot.begin(), slot.end(), rng);
    for (std::size_t k = 0; k < total; ++k) {
        std::size_t rest = k;
        const std::size_t i = slot[k];
        for (int d = 0; d < Dim; ++d) {
            set.x(d)[i] = (static_cast<double>(rest % m) + jitter(rng)) * dx;
            rest /= m;
        }
        set.ids()[i] = static_cast<std::int64_t>(k);
    }
    return set;
}

template <int Dim, class Kernel>
void run(std::size_t n, std::mt19937_64& rng) {
    auto set = makeLattice<Dim>(n, rng);
    const std::size_t N = set.size();
    const double h = hOverDx * dx;
    const double rc = Kernel::supportFactor * h;
    op::CellList<Dim> cells(rc);

    const auto t0 = Clock::now();
    cells.sortParticles(set);  // from random order
    const double firstSort = seconds(t0, Clock::now());

    // Repeated rebuilds after a small motion, as in a run (some particles change cell each time).
    std::uniform_real_distribution<double> step(-0.02 * dx, 0.02 * dx);
    const int rebuilds = N >= 1000000 ? 3 : 10;
    double rebuild = 0.0;
    for (int r = 0; r < rebuilds; ++r) {
        for (int d = 0; d < Dim; ++d)
            for (std::size_t i = 0; i < N; ++i) set.x(d)[i] += step(rng);
        const auto a = Clock::now();
        cells.sortParticles(set);
        rebuild += seconds(a, Clock::now());
    }
    rebuild /= rebuilds;

    // Gather loop: sum of W over neighbours (plus self) times dV, close to one on a lattice.
    const double dV = std::pow(dx, Dim);
    double pairs = 0.0, sumW = 0.0, loop = 0.0;
    int loops = 0;
    while (loops < 3 || (loop < 1.0 && loops < 50)) {
        double s = 0.0, p = 0.0;
        const auto a = Clock::now();
#pragma omp parallel for schedule(static) reduction(+ : s, p)
        for (std::size_t i = 0; i < N; ++i) {
            double wi = Kernel::W(0.0, h);
            std::size_t count = 0;
            cells.forEachNeighbour(i, op::ParticleKind::fluid, [&](std::size_t, const op::Vec<Dim>&, double r2) {
                wi += Kernel::W(std::sqrt(r2), h);
                ++count;
            });
            s += wi * dV;
            p += static_cast<double>(count);
        }
        loop += seconds(a, Clock::now());
        ++loops;
        pairs = p;
        sumW = s;
    }
    loop /= loops;

    std::printf("%3d  %-20s %9zu  %8.1f  %10.4f  %10.4f  %10.3e  %10.3e  %8.5f\n", Dim, Kernel::name(), N, pairs / N,
                firstSort, rebuild, pairs / loop, N / (rebuild + loop), sumW / N);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "-quick") {
            quick = true;
        } else if (arg == "-threads" && a + 1 < argc) {
            const int t = std::atoi(argv[++a]);
            if (t < 1) {
                std::fprintf(stderr, "-threads needs a positive number\n");
                return 1;
            }
            omp_set_num_threads(t);
        } else {
            std::fprintf(stderr, "usage: %s [-threads N] [-quick]\n", argv[0]);
            return 1;
        }
    }
    std::vector<std::size_t> sizes{10000, 100000};
    if (!quick) sizes.push_back(1000000);

    std::printf("cell-list neighbour search, h/dx = %.2f, %d threads\n", hOverDx, omp_get_max_threads());
    std::printf(
        "first sort: from random order; rebuild: bin + reorder all fields after a small motion;\n"
        "pairs/s: neighbour visits per second of a loop summing W; steps/s: N / (rebuild + loop)\n\n");
    std::printf(
        "dim  kernel                       N  nbrs/prt  firstSort s   rebuild s     pairs/s     steps/s  sum W dV\n");
    std::mt19937_64 rng(2024);
#pragma omp parallel
    {
        volatile int wakeUp = omp_get_thread_num();  // start the thread pool outside the timings
        (void)wakeUp;
    }
    for (std::size_t n : sizes) run<2, op::WendlandC2<2>>(n, rng);
    for (std::size_t n : sizes) run<2, op::RenormalisedGaussian<2>>(n, rng);
    for (std::size_t n : sizes) run<3, op::WendlandC2<3>>(n, rng);
    return 0;
}
