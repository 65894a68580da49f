// Broad phase: which pairs of bodies could touch within the coming step.
#pragma once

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
// order the sweep met them in. Pairs of two static bodies are left out (`isStatic[i]`).
//
// Sort and sweep (Baraff 1992): sort the boxes by their lower edge along the axis on which the
// centres spread most, then sweep, keeping the boxes whose interval is still open. Cost
// O(n log n + k) for k overlapping intervals; from one step to the next the order barely
// changes, so it is kept and repaired by insertion sort, O(n) when nearly sorted (the result is
// the same as a full sort: ties are broken by index, so the order is unique). Below
// `allPairsBelow` bodies every pair is tested directly (faster than sorting for a handful).
class BroadPhase {
public:
    void findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
                   std::vector<std::pair<int, int>>& pairs);

private:
    std::vector<int> order_;  // body indices by lower edge along axis_
    int axis_ = -1;
    std::vector<int> open_;
};

// The same without keeping the order between calls.
void findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
               std::vector<std::pair<int, int>>& pairs);

}  // namespace impulse
