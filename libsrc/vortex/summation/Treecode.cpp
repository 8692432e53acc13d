#include "vortex/summation/Treecode.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "vortex/blobs/BlobKernel.hpp"

namespace op::vortex {

static const bool registered = VelocitySummationRegistry::add<Treecode>("treecode");

namespace {

using Complex = std::complex<double>;

struct Node {
    Complex centre;
    double radius = 0.0, sigmaMax = 0.0;
    int begin = 0, end = 0;
    std::array<int, 4> child{-1, -1, -1, -1};
    bool leaf() const { return child[0] < 0 && child[1] < 0 && child[2] < 0 && child[3] < 0; }
};

class Tree {
public:
    // gaussianCutoff: distance, in cores, beyond which a blob is summed as a point vortex
    Tree(const VortexBlobs& blobs, int order, int leafSize, double gaussianCutoff)
        : blobs_(blobs), order_(order), leafSize_(leafSize), cutoff_(gaussianCutoff), index_(blobs.size()) {
        for (std::size_t k = 0; k < index_.size(); ++k) index_[k] = static_cast<int>(k);
        if (index_.empty()) return;
        build(0, static_cast<int>(index_.size()), 0);
        // the blobs in tree order, so that a leaf's blobs are contiguous in memory
        for (int k : index_) sorted_.add(blobs_.position[k], blobs_.circulation[k], blobs_.core[k]);
    }

    // The blob indices in tree order: targets visited in this order reuse the cache.
    const std::vector<int>& order() const { return index_; }

    Vec2 velocityAt(const Vec2& target, double theta) const {
        if (nodes_.empty()) return Vec2::Zero();
        const Complex zeta(target.x(), target.y());
        Complex sum = 0.0;  // sum Gamma / (zeta - zeta_k) from expansions
        Vec2 near = Vec2::Zero();
        std::vector<int> stack{0};
        stack.reserve(64);
        while (!stack.empty()) {
            const Node& node = nodes_[stack.back()];
            const int id = stack.back();
            stack.pop_back();
            const double R = std::abs(zeta - node.centre);
            if (node.radius < theta * R && R - node.radius > cutoff_ * node.sigmaMax) {
                const Complex w = 1.0 / (zeta - node.centre);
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
    int build(int begin, int end, int depth) {
        const int id = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        coefficients_.resize(nodes_.size() * (order_ + 1), 0.0);
        Vec2 lo = blobs_.position[index_[begin]], hi = lo;
        double sigmaMax = 0.0;
        for (int i = begin; i < end; ++i) {
            const int k = index_[i];
            lo = lo.cwiseMin(blobs_.position[k]);
            hi = hi.cwiseMax(blobs_.position[k]);
            sigmaMax = std::max(sigmaMax, blobs_.core[k]);
        }
        const Vec2 mid = 0.5 * (lo + hi);
        Node node;
        node.centre = Complex(mid.x(), mid.y());
        node.begin = begin;
        node.end = end;
        node.sigmaMax = sigmaMax;
        Complex* a = &coefficients_[static_cast<std::size_t>(id) * (order_ + 1)];
        for (int i = begin; i < end; ++i) {
            const int k = index_[i];
            const Complex d = Complex(blobs_.position[k].x(), blobs_.position[k].y()) - node.centre;
            node.radius = std::max(node.radius, std::abs(d));
            Complex power = blobs_.circulation[k];
            for (int m = 0; m <= order_; ++m, power *= d) a[m] += power;
        }
        if (end - begin > leafSize_ && depth < 48 && node.radius > 0.0) {
            // partition into the four quadrants about the box centre
            auto quadrant = [&](int k) {
                const Vec2& x = blobs_.position[k];
                return (x.x() > mid.x() ? 1 : 0) + (x.y() > mid.y() ? 2 : 0);
            };
            std::array<int, 5> bounds{begin, 0, 0, 0, end};
            auto* first = index_.data() + begin;
            auto* last = index_.data() + end;
            auto* split2 = std::partition(first, last, [&](int k) { return quadrant(k) < 2; });
            auto* split1 = std::partition(first, split2, [&](int k) { return quadrant(k) == 0; });
            auto* split3 = std::partition(split2, last, [&](int k) { return quadrant(k) == 2; });
            bounds[1] = static_cast<int>(split1 - index_.data());
            bounds[2] = static_cast<int>(split2 - index_.data());
            bounds[3] = static_cast<int>(split3 - index_.data());
            for (int q = 0; q < 4; ++q)
                if (bounds[q + 1] > bounds[q]) node.child[q] = build(bounds[q], bounds[q + 1], depth + 1);
        }
        nodes_[id] = node;
        return id;
    }

    const VortexBlobs& blobs_;
    int order_, leafSize_;
    double cutoff_;
    std::vector<int> index_;
    VortexBlobs sorted_;
    std::vector<Node> nodes_;
    std::vector<Complex> coefficients_;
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
    : Treecode(dict.getOrDefault<double>("theta", 0.5, Range{0.0, 1.0, false, false}),
               dict.getOrDefault<int>("order", 12, between(0, 60)),
               dict.getOrDefault<int>("leafSize", 32, atLeast(1))) {}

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
