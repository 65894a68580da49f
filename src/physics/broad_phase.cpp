#include "broad_phase.hpp"

#include <algorithm>
#include <numeric>

namespace impulse {

void BroadPhase::findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
                           std::vector<std::pair<int, int>>& pairs) {
    pairs.clear();
    const int n = int(boxes.size());
    auto consider = [&](int i, int j) {
        if (i > j) std::swap(i, j);
        if ((isStatic[i] && isStatic[j]) || !boxes[i].overlaps(boxes[j])) return;
        pairs.emplace_back(i, j);
    };
    if (n <= allPairsBelow) {
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) consider(i, j);
        return;  // already in (i, j) order
    }

    // Sweep along the axis of largest spread of the centres: fewest false overlaps.
    Vec2 mean = Vec2::Zero(), meanSq = Vec2::Zero();
    for (const Aabb& b : boxes) {
        const Vec2 c = 0.5 * (b.lo + b.hi);
        mean += c;
        meanSq += c.cwiseProduct(c);
    }
    const Vec2 variance = meanSq / n - (mean / n).cwiseProduct(mean / n);
    const int axis = variance.y() > variance.x() ? 1 : 0;

    auto before = [&](int a, int b) {
        const double la = boxes[a].lo[axis], lb = boxes[b].lo[axis];
        return la < lb || (la == lb && a < b);
    };
    if (axis != axis_ || int(order_.size()) != n) {
        order_.resize(n);
        std::iota(order_.begin(), order_.end(), 0);
        std::sort(order_.begin(), order_.end(), before);
        axis_ = axis;
    } else {
        for (int k = 1; k < n; ++k) {  // insertion sort: nearly sorted since the last step
            const int moving = order_[k];
            int j = k - 1;
            for (; j >= 0 && before(moving, order_[j]); --j) order_[j + 1] = order_[j];
            order_[j + 1] = moving;
        }
    }
    // Sweep: every box whose interval began before this one's lower edge and has not ended.
    open_.clear();
    for (int i : order_) {
        const double lo = boxes[i].lo[axis];
        size_t kept = 0;
        for (int j : open_) {
            if (boxes[j].hi[axis] < lo) continue;  // closed: drop it from the open list
            open_[kept++] = j;
            consider(i, j);
        }
        open_.resize(kept);
        open_.push_back(i);
    }
    std::sort(pairs.begin(), pairs.end());
}

void findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
               std::vector<std::pair<int, int>>& pairs) {
    BroadPhase().findPairs(boxes, isStatic, allPairsBelow, pairs);
}

}  // namespace impulse
