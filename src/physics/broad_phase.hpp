// Broad phase: which pairs of bodies could touch within the coming step.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "vec.hpp"

namespace impulse {

// An axis-aligned box around a body's swept reach over the step (m, world).
struct Aabb {
    Vec2 lo, hi;
    bool overlaps(const Aabb& o) const {
        return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
    }
};

// Pairs (i < j) whose boxes overlap, sorted by (i, j) so that the result never depends on the
// order they were found in. Pairs of two static bodies are left out (`isStatic[i]`).
//
// A uniform grid: cells as large as the largest moving body's box, each body listed in the cells
// its box covers (at most 2 x 2 for a moving body), the list sorted by cell, and the pairs taken
// within each cell: O(n log n) for bodies of similar size, however they are spread (sort and
// sweep along one axis costs O(n sqrt n) for bodies spread over a square, measured). Bodies
// covering more than 16 cells (walls, floors) are tested against every body directly. Below
// `allPairsBelow` bodies every pair is tested directly (faster than sorting for a handful).
class BroadPhase {
public:
    void findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
                   std::vector<std::pair<int, int>>& pairs);

    // Every body whose box, as the last findPairs() saw it, may overlap `box` (a superset:
    // the bodies listed in the cells `box` covers, and the large ones; every body when the last
    // call tested all pairs or `box` covers more than 64 cells). Sorted, without repeats.
    void query(const Aabb& box, std::vector<int>& out) const;

private:
    int bodies_ = 0;
    bool grid_ = false;
    double cell_ = 1;
    Vec2 origin_ = Vec2::Zero();
    struct Entry {
        std::int64_t x, y;  // cell
        int body;
        bool operator<(const Entry& o) const { return x < o.x || (x == o.x && (y < o.y || (y == o.y && body < o.body))); }
    };
    void sortEntries();
    void sortPairs(std::vector<std::pair<int, int>>& pairs);
    std::vector<Entry> entries_;  // kept between calls: no allocation once grown
    std::vector<Entry> sorted_;
    std::vector<size_t> cellStart_, pairStart_;
    std::vector<std::pair<int, int>> sortedPairs_;
    std::vector<int> large_;
    std::vector<int> largeRank_;  // per body: its index in large_, or -1
    struct Member {  // a body listed in the cell whose pairs are being taken (findPairs)
        Aabb box;
        std::int64_t cellX, cellY;  // its first cell
        int body;
        bool isStatic;
    };
    std::vector<Member> members_;
    std::vector<std::pair<std::int64_t, std::int64_t>> firstCell_;  // per body: the cell of its lower corner
};

// The same without keeping the order between calls.
void findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
               std::vector<std::pair<int, int>>& pairs);

}  // namespace impulse
