#include "broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace impulse {

void BroadPhase::findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
                           std::vector<std::pair<int, int>>& pairs) {
    pairs.clear();
    const int n = int(boxes.size());
    bodies_ = n;
    grid_ = n > allPairsBelow;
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

    // The cell is as large as the largest moving body's box, so a moving body covers at most
    // 2 x 2 cells. Bodies much larger than that (walls, floors) are "large": tested against
    // every other body directly, which costs n per large body instead of filling many cells.
    double cell = 0;
    Vec2 origin = Vec2::Constant(INFINITY);
    for (int i = 0; i < n; ++i) {
        origin = origin.cwiseMin(boxes[i].lo);
        if (!isStatic[i]) cell = std::max(cell, (boxes[i].hi - boxes[i].lo).maxCoeff());
    }
    if (!(cell > 0)) cell = 1;
    cell_ = cell;
    origin_ = origin;
    large_.clear();
    entries_.clear();
    firstCell_.resize(n);
    // Cells are counted from the lower corner of all boxes; a coordinate beyond 2^62 cells from
    // it (a box 1e9 m wide over 1e-9 m bodies) is clamped, which only makes that body "large".
    auto cellOf = [&](double x, double o) {
        return std::int64_t(std::clamp(std::floor((x - o) / cell), -4.6e18, 4.6e18));
    };
    for (int i = 0; i < n; ++i) {
        const std::int64_t x0 = cellOf(boxes[i].lo.x(), origin.x()), x1 = cellOf(boxes[i].hi.x(), origin.x());
        const std::int64_t y0 = cellOf(boxes[i].lo.y(), origin.y()), y1 = cellOf(boxes[i].hi.y(), origin.y());
        firstCell_[i] = {x0, y0};
        // Counted in double: a body a billion cells wide must not overflow the count.
        if (double(x1 - x0 + 1) * double(y1 - y0 + 1) > 16) {
            large_.push_back(i);
            continue;
        }
        for (std::int64_t x = x0; x <= x1; ++x)
            for (std::int64_t y = y0; y <= y1; ++y) entries_.push_back({x, y, i});
    }
    sortEntries();
    // Each large body's place in large_ (-1: not large), for their pairs below.
    largeRank_.assign(n, -1);
    for (size_t k = 0; k < large_.size(); ++k) largeRank_[large_[k]] = int(k);
    // Pairs within each cell. A pair sharing several cells is reported only in the cell that
    // holds the corner (max of the two lower x, max of the two lower y) of their overlap.
    for (size_t begin = 0; begin < entries_.size();) {
        size_t end = begin + 1;
        while (end < entries_.size() && entries_[end].x == entries_[begin].x && entries_[end].y == entries_[begin].y)
            ++end;
        // The cell's bodies side by side (box, first cell, static flag), and each pair's tests
        // combined without branches: the branch per test, taken at random, cost more than the
        // tests (profiled on the pour).
        members_.clear();
        for (size_t a = begin; a < end; ++a) {
            const int i = entries_[a].body;
            members_.push_back({boxes[i], firstCell_[i].first, firstCell_[i].second, i, bool(isStatic[i])});
        }
        const std::int64_t cx = entries_[begin].x, cy = entries_[begin].y;
        for (size_t a = 0; a < members_.size(); ++a)
            for (size_t b = a + 1; b < members_.size(); ++b) {
                const Member &p = members_[a], &q = members_[b];
                // The cell of the overlap's lower corner: cellOf is monotonic, so it is the larger
                // of the two bodies' first cells along each axis.
                const bool keep = !(p.isStatic & q.isStatic) & (p.box.lo.x() <= q.box.hi.x()) &
                                  (q.box.lo.x() <= p.box.hi.x()) & (p.box.lo.y() <= q.box.hi.y()) &
                                  (q.box.lo.y() <= p.box.hi.y()) & (std::max(p.cellX, q.cellX) == cx) &
                                  (std::max(p.cellY, q.cellY) == cy);
                if (keep) pairs.emplace_back(std::min(p.body, q.body), std::max(p.body, q.body));
            }
        begin = end;
    }
    for (size_t k = 0; k < large_.size(); ++k) {
        const int L = large_[k];
        const Aabb& box = boxes[L];
        const bool still = isStatic[L];
        for (int i = 0; i < n; ++i) {
            // Two large bodies: once, from the one listed first among the large. The tests
            // combined without branches, as within a cell.
            const bool keep = (i != L) & !(largeRank_[i] >= 0 && largeRank_[i] < int(k)) & !(still & bool(isStatic[i])) &
                              (box.lo.x() <= boxes[i].hi.x()) & (boxes[i].lo.x() <= box.hi.x()) &
                              (box.lo.y() <= boxes[i].hi.y()) & (boxes[i].lo.y() <= box.hi.y());
            if (keep) pairs.emplace_back(std::min(L, i), std::max(L, i));
        }
    }
    sortPairs(pairs);
}

// The entries in (cell x, cell y, body) order. They were listed body by body, so a stable
// counting sort on the cell alone gives that order in O(n + cells) where std::sort took
// O(n log n) (a tenth of a 1000-ball pour's step, profiled). The cells span a box as large as
// the scene over the largest moving body; when that box holds many more cells than there are
// entries (bodies spread far apart), the comparison sort is cheaper.
void BroadPhase::sortEntries() {
    std::int64_t xMax = 0, yMax = 0;
    for (const Entry& e : entries_) xMax = std::max(xMax, e.x), yMax = std::max(yMax, e.y);
    const double cells = double(xMax + 1) * double(yMax + 1);
    if (cells > 4.0 * double(entries_.size()) + 1024) {
        std::sort(entries_.begin(), entries_.end());
        return;
    }
    const std::int64_t rows = yMax + 1;
    cellStart_.assign(size_t(cells) + 1, 0);
    for (const Entry& e : entries_) ++cellStart_[size_t(e.x * rows + e.y) + 1];
    for (size_t k = 1; k < cellStart_.size(); ++k) cellStart_[k] += cellStart_[k - 1];
    sorted_.resize(entries_.size());
    for (const Entry& e : entries_) sorted_[cellStart_[size_t(e.x * rows + e.y)]++] = e;
    std::swap(entries_, sorted_);
}

// The pairs in (i, j) order: a stable counting sort on i, then each i's few partners sorted
// by insertion (a wall's are already in order: they were found body by body).
void BroadPhase::sortPairs(std::vector<std::pair<int, int>>& pairs) {
    pairStart_.assign(size_t(bodies_) + 1, 0);
    for (const auto& p : pairs) ++pairStart_[size_t(p.first) + 1];
    for (size_t k = 1; k < pairStart_.size(); ++k) pairStart_[k] += pairStart_[k - 1];
    sortedPairs_.resize(pairs.size());
    for (const auto& p : pairs) sortedPairs_[pairStart_[size_t(p.first)]++] = p;
    for (size_t k = 1; k < sortedPairs_.size(); ++k)
        for (size_t m = k; m > 0 && sortedPairs_[m] < sortedPairs_[m - 1]; --m) std::swap(sortedPairs_[m], sortedPairs_[m - 1]);
    std::swap(pairs, sortedPairs_);
}

void BroadPhase::query(const Aabb& box, std::vector<int>& out) const {
    out.clear();
    auto everyone = [&] {
        for (int i = 0; i < bodies_; ++i) out.push_back(i);
    };
    if (!grid_) return everyone();
    auto cellOf = [&](double x, double o) {
        return std::int64_t(std::clamp(std::floor((x - o) / cell_), -4.6e18, 4.6e18));
    };
    const std::int64_t x0 = cellOf(box.lo.x(), origin_.x()), x1 = cellOf(box.hi.x(), origin_.x());
    const std::int64_t y0 = cellOf(box.lo.y(), origin_.y()), y1 = cellOf(box.hi.y(), origin_.y());
    if (double(x1 - x0 + 1) * double(y1 - y0 + 1) > 64) return everyone();
    for (std::int64_t x = x0; x <= x1; ++x)
        for (std::int64_t y = y0; y <= y1; ++y) {
            auto it = std::lower_bound(entries_.begin(), entries_.end(), Entry{x, y, -1});
            for (; it != entries_.end() && it->x == x && it->y == y; ++it) out.push_back(it->body);
        }
    out.insert(out.end(), large_.begin(), large_.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

void findPairs(const std::vector<Aabb>& boxes, const std::vector<bool>& isStatic, int allPairsBelow,
               std::vector<std::pair<int, int>>& pairs) {
    BroadPhase().findPairs(boxes, isStatic, allPairsBelow, pairs);
}

}  // namespace impulse
