#pragma once
// An adaptive quadtree over a set of points, shared by the treecode and the fast multipole method. A node's box
// is the bounding box of its points, split into four quadrants about its centre until a node holds at most
// leafSize points. Nodes are stored in pre-order (a parent before its children), so a reverse sweep visits
// children before parents (upward passes) and a forward sweep parents before children (downward passes).
#include <array>
#include <vector>

#include "core/Vector.hpp"

namespace op::vortex {

struct QuadtreeNode {
    Vec2 centre = Vec2::Zero();  // centre of the points' bounding box
    double radius = 0.0;         // largest distance from the centre to a point of the node
    int begin = 0, end = 0;      // the node's points are Quadtree::order()[begin, end)
    std::array<int, 4> child{-1, -1, -1, -1};
    bool leaf() const { return child[0] < 0 && child[1] < 0 && child[2] < 0 && child[3] < 0; }
    int size() const { return end - begin; }
};

class Quadtree {
public:
    Quadtree() = default;
    Quadtree(const std::vector<Vec2>& points, int leafSize, int maxDepth = 48);
    // A new tree over `points`, in the memory of the old one (fresh pages are slow to fault in on some machines).
    void rebuild(const std::vector<Vec2>& points, int leafSize, int maxDepth = 48);

    const std::vector<QuadtreeNode>& nodes() const { return nodes_; }
    // The point indices in tree order: a node's points are contiguous, and neighbouring nodes are near.
    const std::vector<int>& order() const { return index_; }
    // The points in tree order: sortedPoints()[i] = points[order()[i]].
    const std::vector<Vec2>& sortedPoints() const { return sorted_; }
    bool empty() const { return nodes_.empty(); }

private:
    struct Entry {
        Vec2 position;
        int index;
    };
    // A node over entries_[begin, end), partitioning that range into its quadrants [bounds[q], bounds[q+1]).
    QuadtreeNode makeNode(int begin, int end, std::array<int, 5>& bounds, int depth);
    int build(int begin, int end, int depth, std::vector<QuadtreeNode>& nodes);
    std::vector<QuadtreeNode> buildInParallel(int begin, int end, int depth);

    int leafSize_ = 1, maxDepth_ = 48;
    std::vector<Entry> entries_;  // points and their indices, partitioned in place while building
    std::vector<int> index_;
    std::vector<Vec2> sorted_;
    std::vector<QuadtreeNode> nodes_;
};

}  // namespace op::vortex
