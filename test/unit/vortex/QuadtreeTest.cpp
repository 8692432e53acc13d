// The quadtree's invariants, for a tree built serially (few points) and one built by parallel tasks (many points):
// children partition their parent's range in quadrant order and come after it (pre-order), every point lies
// within its node's radius and in exactly one leaf, leaves hold at most leafSize points.
#include <catch2/catch.hpp>
#include <random>

#include "vortex/summation/Quadtree.hpp"

using op::Vec2;
using op::vortex::Quadtree;
using op::vortex::QuadtreeNode;

namespace {

void checkInvariants(const std::vector<Vec2>& points, int leafSize) {
    const Quadtree tree(points, leafSize);
    const auto& nodes = tree.nodes();
    REQUIRE(!nodes.empty());
    CHECK(nodes[0].begin == 0);
    CHECK(nodes[0].end == static_cast<int>(points.size()));
    std::vector<int> seen(points.size(), 0);
    int violations = 0;
    for (std::size_t id = 0; id < nodes.size(); ++id) {
        const QuadtreeNode& node = nodes[id];
        for (int i = node.begin; i < node.end; ++i)
            if ((points[tree.order()[i]] - node.centre).norm() > node.radius * (1.0 + 1e-12)) ++violations;
        if (node.leaf()) {
            if (node.size() > leafSize) ++violations;
            for (int i = node.begin; i < node.end; ++i) ++seen[tree.order()[i]];
            continue;
        }
        int next = node.begin;
        for (int q = 0; q < 4; ++q) {
            const int c = node.child[q];
            if (c < 0) continue;
            if (c <= static_cast<int>(id) || nodes[c].begin != next) ++violations;
            // quadrant q: x above the centre for odd q, y above for q >= 2
            for (int i = nodes[c].begin; i < nodes[c].end; ++i) {
                const Vec2& x = points[tree.order()[i]];
                if ((x.x() > node.centre.x()) != (q % 2 == 1) || (x.y() > node.centre.y()) != (q >= 2)) ++violations;
            }
            next = nodes[c].end;
        }
        if (next != node.end) ++violations;
    }
    CHECK(violations == 0);
    CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(points.size()));
}

std::vector<Vec2> bandOfPoints(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::normal_distribution<double> cluster(0.0, 0.01);
    std::vector<Vec2> points;
    for (int k = 0; k < n; ++k)
        points.push_back(k % 3 ? Vec2(u(rng), 0.2 * u(rng)) : Vec2(0.5 + cluster(rng), cluster(rng)));
    points.push_back(points[7]);  // a duplicate point: a node of radius 0 is a leaf whatever its size
    return points;
}

}  // namespace

TEST_CASE("quadtree: built serially", "[vortex][summation]") {
    checkInvariants(bandOfPoints(3000, 1), 16);
}

TEST_CASE("quadtree: built by parallel tasks", "[vortex][summation]") {
    checkInvariants(bandOfPoints(120000, 2), 16);
}
