#include "vortex/summation/Treecode.hpp"

#include "vortex/case/VortexKeys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "vortex/blobs/BlobKernel.hpp"
#include "vortex/summation/Quadtree.hpp"

namespace op::vortex {

static const bool registered = VelocitySummationRegistry::add<Treecode>("treecode");

namespace {

using Complex = std::complex<double>;

class Tree {
public:
    // gaussianCutoff: distance, in cores, beyond which a blob is summed as a point vortex
    Tree(const VortexBlobs& blobs, int order, int leafSize, double gaussianCutoff)
        : order_(order), cutoff_(gaussianCutoff), tree_(blobs.position, leafSize) {
        const auto& nodes = tree_.nodes();
        const auto& index = tree_.order();
        coefficients_.assign(nodes.size() * (order_ + 1), 0.0);
        sigmaMax_.assign(nodes.size(), 0.0);
        for (std::size_t id = 0; id < nodes.size(); ++id) {
            const QuadtreeNode& node = nodes[id];
            const Complex centre(node.centre.x(), node.centre.y());
            Complex* a = &coefficients_[id * (order_ + 1)];
            for (int i = node.begin; i < node.end; ++i) {
                const int k = index[i];
                sigmaMax_[id] = std::max(sigmaMax_[id], blobs.core[k]);
                const Complex d = Complex(blobs.position[k].x(), blobs.position[k].y()) - centre;
                Complex power = blobs.circulation[k];
                for (int m = 0; m <= order_; ++m, power *= d) a[m] += power;
            }
        }
        // the blobs in tree order, so that a leaf's blobs are contiguous in memory
        for (int k : index) sorted_.add(blobs.position[k], blobs.circulation[k], blobs.core[k]);
    }

    // The blob indices in tree order: targets visited in this order reuse the cache.
    const std::vector<int>& order() const { return tree_.order(); }

    Vec2 velocityAt(const Vec2& target, double theta) const {
        const auto& nodes = tree_.nodes();
        if (nodes.empty()) return Vec2::Zero();
        const Complex zeta(target.x(), target.y());
        Complex sum = 0.0;  // sum Gamma / (zeta - zeta_k) from expansions
        Vec2 near = Vec2::Zero();
        std::vector<int> stack{0};
        stack.reserve(64);
        while (!stack.empty()) {
            const int id = stack.back();
            const QuadtreeNode& node = nodes[id];
            stack.pop_back();
            const Complex centre(node.centre.x(), node.centre.y());
            const double R = std::abs(zeta - centre);
            if (node.radius < theta * R && R - node.radius > cutoff_ * sigmaMax_[id]) {
                const Complex w = 1.0 / (zeta - centre);
                const Complex* a = &coefficients_[static_cast<std::size_t>(id) * (order_ + 1)];
                Complex horner = a[order_];
                for (int m = order_ - 1; m >= 0; --m) horner = a[m] + w * horner;
                sum += w * horner;
            } else if (node.leaf()) {
                for (int i = node.begin; i < node.end; ++i)
                    near += blobVelocity(target - sorted_.position[i], sorted_.circulation[i], sorted_.core[i]);
            } else {
                for (int c : node.child)
                    if (c >= 0) stack.push_back(c);
            }
        }
        const Complex conjugateVelocity = sum / (2.0 * std::numbers::pi * Complex(0.0, 1.0));  // u - i w
        return near + Vec2(conjugateVelocity.real(), -conjugateVelocity.imag());
    }

private:
    int order_;
    double cutoff_;
    Quadtree tree_;
    VortexBlobs sorted_;
    std::vector<Complex> coefficients_;
    std::vector<double> sigmaMax_;
};

std::vector<int> mortonOrder(const std::vector<Vec2>& points) {
    std::vector<int> order(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    if (points.empty()) return order;
    Vec2 lo = points[0], hi = points[0];
    for (const Vec2& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double span = std::max((hi - lo).maxCoeff(), 1e-300);
    auto spread = [](std::uint64_t v) {  // insert a zero bit between the bits of a 32-bit integer
        v &= 0xffffffffULL;
        v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
        v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
        v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
        v = (v | (v << 2)) & 0x3333333333333333ULL;
        return (v | (v << 1)) & 0x5555555555555555ULL;
    };
    std::vector<std::uint64_t> key(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec2 s = (points[i] - lo) / span * 4294967295.0;
        key[i] = spread(static_cast<std::uint64_t>(s.x())) | (spread(static_cast<std::uint64_t>(s.y())) << 1);
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    return order;
}

}  // namespace

Treecode::Treecode(const Dictionary& dict)
    : Treecode(vortexSchemesKeys().get<double>(dict, "summation/theta"),
                    vortexSchemesKeys().get<int>(dict, "summation/order"),
                    vortexSchemesKeys().get<int>(dict, "summation/leafSize")) {}

Treecode::Treecode(double theta, int order, int leafSize) : theta_(theta), order_(order), leafSize_(leafSize) {}

void Treecode::velocities(const VortexBlobs& blobs, const std::vector<Vec2>& targets,
                          std::vector<Vec2>& velocity) const {
    velocity.assign(targets.size(), Vec2::Zero());
    // Treating a blob as a point vortex at distance d errs by the factor exp(-d^2/sigma^2); matching it to the
    // truncation error theta^(order+1) gives the cutoff, so that the two together stay under twice the bound.
    const double cutoff = std::sqrt((order_ + 1) * std::log(1.0 / theta_));
    const Tree tree(blobs, order_, leafSize_, cutoff);
    // Visit the targets in the sources' tree order when they are the blobs themselves (the usual case), else
    // in a Morton order of their own; neighbouring targets then walk the same nodes.
    std::vector<int> order;
    if (&targets == &blobs.position) {
        order = tree.order();
    } else {
        order = mortonOrder(targets);
    }
    const long n = static_cast<long>(targets.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i) velocity[order[i]] = tree.velocityAt(targets[order[i]], theta_);
}

}  // namespace op::vortex
