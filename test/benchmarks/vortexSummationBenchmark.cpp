// Velocity evaluation of N vortex blobs at their own positions: treecode against direct summation.
// Direct summation is timed on a sample of targets and scaled, which also gives the treecode's error there.
// Usage: vortexSummationBenchmark [maxN=1000000] [method=fastMultipole|treecode] [theta=0.5] [order=12] [leafSize]
// Threads: OMP_NUM_THREADS.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "vortex/summation/DirectSummation.hpp"
#include "vortex/summation/FastMultipole.hpp"
#include "vortex/summation/Treecode.hpp"

using namespace op::vortex;
using op::Vec2;

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    const long maxN = argc > 1 ? std::stol(argv[1]) : 1000000;
    const std::string method = argc > 2 ? argv[2] : "fastMultipole";
    const double theta = argc > 3 ? std::stod(argv[3]) : 0.5;
    const int order = argc > 4 ? std::stoi(argv[4]) : 12;
    const int leafSize = argc > 5 ? std::stoi(argv[5]) : 32;
    if (method != "treecode" && method != "fastMultipole") {
        std::fprintf(stderr, "unknown method '%s': fastMultipole or treecode\n", method.c_str());
        return 1;
    }
    std::printf("%s theta %g order %d leafSize %d\n", method.c_str(), theta, order, leafSize);
    std::printf("%9s %10s %10s %14s %14s %12s\n", "N", "first [s]", "again [s]", "el/s (again)", "direct el/s",
                "rel. error");
    for (long n = 1000; n <= maxN; n *= 10) {
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        VortexBlobs blobs;
        // a wake-like band, cores overlapping as in a vortex method (sigma = 1.5 x the mean spacing)
        const double spacing = std::sqrt(2.0 * 0.4 / double(n));
        for (long k = 0; k < n; ++k) blobs.add(Vec2(u(rng), 0.2 * u(rng)), u(rng) / double(n), 1.5 * spacing);
        std::vector<Vec2> uTree, uDirect;
        std::unique_ptr<VelocitySummation> summation;
        if (method == "treecode")
            summation = std::make_unique<Treecode>(theta, order, leafSize);
        else
            summation = std::make_unique<FastMultipole>(theta, order, leafSize);
        // the first evaluation allocates; a solver's later ones reuse the memory, as the second here does
        auto t0 = std::chrono::steady_clock::now();
        summation->velocities(blobs, blobs.position, uTree);
        const double first = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        t0 = std::chrono::steady_clock::now();
        summation->velocities(blobs, blobs.position, uTree);
        const double tree = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::vector<Vec2> sample;
        std::vector<std::size_t> sampleIndex;
        for (long k = 0; k < n; k += std::max(1L, n / 1000)) {
            sample.push_back(blobs.position[k]);
            sampleIndex.push_back(k);
        }
        const auto t1 = std::chrono::steady_clock::now();
        DirectSummation().velocities(blobs, sample, uDirect);
        const double direct = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        double errSq = 0.0, refSq = 0.0;
        for (std::size_t i = 0; i < sample.size(); ++i) {
            errSq += (uTree[sampleIndex[i]] - uDirect[i]).squaredNorm();
            refSq += uDirect[i].squaredNorm();
        }
        std::printf("%9ld %10.3f %10.3f %14.3e %14.3e %12.2e\n", n, first, tree, n / tree, sample.size() / direct * 1.0,
                    std::sqrt(errSq / refSq));
    }
}
