#include "coincident_arrows.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {

int separateCoincidentArrows(Drawing& d, double gap) {
    std::vector<DrawItem>& items = d.mutableItems();
    std::vector<size_t> arrows;
    for (size_t k = 0; k < items.size(); ++k)
        if (std::holds_alternative<ArrowShape>(items[k])) arrows.push_back(k);
    int moved = 0;
    const double cosLimit = std::cos(4 * M_PI / 180);
    for (size_t j = 1; j < arrows.size(); ++j) {
        ArrowShape& later = std::get<ArrowShape>(items[arrows[j]]);
        const Vec2 u = (later.b - later.a).normalized();
        const Vec2 side(-u.y(), u.x());
        double shift = 0;
        for (size_t i = 0; i < j; ++i) {
            const ArrowShape& earlier = std::get<ArrowShape>(items[arrows[i]]);
            const Vec2 e = earlier.b - earlier.a;
            const double wide = std::max(earlier.width, later.width), narrow = std::min(earlier.width, later.width);
            if ((earlier.a - later.a).norm() > 1.5 || u.dot(e.normalized()) < cosLimit) continue;
            if (wide >= kMergedWidthRatio * narrow) continue;  // merged: the narrow one shows on the wide one
            shift = std::max(shift, 0.5 * (earlier.width + later.width) + gap);
        }
        if (shift > 0) {
            later.a += shift * side, later.b += shift * side;
            ++moved;
        }
    }
    return moved;
}

}  // namespace impulse
