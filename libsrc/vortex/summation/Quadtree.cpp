#include "vortex/summation/Quadtree.hpp"

#include <algorithm>
#include <cmath>

namespace op::vortex {

namespace {

// Subtrees with more points than this are built as parallel tasks; smaller ones serially.
constexpr int parallelGrain = 16384;

}  // namespace

Quadtree::Quadtree(const std::vector<Vec2>& points, int leafSize, int maxDepth) {
    rebuild(points, leafSize, maxDepth);
}

void Quadtree::rebuild(const std::vector<Vec2>& points, int leafSize, int maxDepth) {
    leafSize_ = leafSize;
    maxDepth_ = maxDepth;
    nodes_.clear();
    const int n = static_cast<int>(points.size());
    entries_.resize(n);
    for (int k = 0; k < n; ++k) entries_[k] = {points[k], k};
    if (n > 0) {
        if (n <= parallelGrain) {
            build(0, n, 0, nodes_);
        } else {
#pragma omp parallel
#pragma omp single
            nodes_ = buildInParallel(0, n, 0);
        }
    }
    index_.resize(n);
    sorted_.resize(n);
    for (int i = 0; i < n; ++i) {
        index_[i] = entries_[i].index;
        sorted_[i] = entries_[i].position;
    }
}

QuadtreeNode Quadtree::makeNode(int begin, int end, std::array<int, 5>& bounds, int depth) {
    Vec2 lo = entries_[begin].position, hi = lo;
    for (int i = begin; i < end; ++i) {
        lo = lo.cwiseMin(entries_[i].position);
        hi = hi.cwiseMax(entries_[i].position);
    }
    QuadtreeNode node;
    node.centre = 0.5 * (lo + hi);
    node.begin = begin;
    node.end = end;
    double radius2 = 0.0;
    for (int i = begin; i < end; ++i) radius2 = std::max(radius2, (entries_[i].position - node.centre).squaredNorm());
    node.radius = std::sqrt(radius2);
    bounds = {begin, begin, begin, begin, begin};
    if (end - begin > leafSize_ && depth < maxDepth_ && node.radius > 0.0) {
        // partition into the four quadrants about the box centre
        const Vec2 mid = node.centre;
        auto quadrant = [&](const Entry& e) {
            return (e.position.x() > mid.x() ? 1 : 0) + (e.position.y() > mid.y() ? 2 : 0);
        };
        Entry* first = entries_.data() + begin;
        Entry* last = entries_.data() + end;
        Entry* split2 = std::partition(first, last, [&](const Entry& e) { return quadrant(e) < 2; });
        Entry* split1 = std::partition(first, split2, [&](const Entry& e) { return quadrant(e) == 0; });
        Entry* split3 = std::partition(split2, last, [&](const Entry& e) { return quadrant(e) == 2; });
        bounds[1] = static_cast<int>(split1 - entries_.data());
        bounds[2] = static_cast<int>(split2 - entries_.data());
        bounds[3] = static_cast<int>(split3 - entries_.data());
        bounds[4] = end;
    }
    return node;
}

int Quadtree::build(int begin, int end, int depth, std::vector<QuadtreeNode>& nodes) {
    const int id = static_cast<int>(nodes.size());
    nodes.emplace_back();
    std::array<int, 5> bounds;
    QuadtreeNode node = makeNode(begin, end, bounds, depth);
    for (int q = 0; q < 4; ++q)
        if (bounds[q + 1] > bounds[q]) node.child[q] = build(bounds[q], bounds[q + 1], depth + 1, nodes);
    nodes[id] = node;
    return id;
}

// The same tree as build(), its four quadrants built as tasks into their own node lists and then appended in
// quadrant order with their child indices shifted: the node order is the serial build's pre-order.
std::vector<QuadtreeNode> Quadtree::buildInParallel(int begin, int end, int depth) {
    std::array<int, 5> bounds;
    QuadtreeNode node = makeNode(begin, end, bounds, depth);
    std::array<std::vector<QuadtreeNode>, 4> quadrants;
    for (int q = 0; q < 4; ++q) {
        if (bounds[q + 1] == bounds[q]) continue;
#pragma omp task default(shared) firstprivate(q)
        {
            if (bounds[q + 1] - bounds[q] > parallelGrain)
                quadrants[q] = buildInParallel(bounds[q], bounds[q + 1], depth + 1);
            else
                build(bounds[q], bounds[q + 1], depth + 1, quadrants[q]);
        }
    }
#pragma omp taskwait
    std::vector<QuadtreeNode> nodes{node};
    for (int q = 0; q < 4; ++q) {
        if (quadrants[q].empty()) continue;
        const int offset = static_cast<int>(nodes.size());
        nodes[0].child[q] = offset;
        for (QuadtreeNode& child : quadrants[q]) {
            for (int& c : child.child)
                if (c >= 0) c += offset;
            nodes.push_back(child);
        }
    }
    return nodes;
}

}  // namespace op::vortex
