#include "readout_corner.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {

PixelBox cornerBox(Corner c, const Vec2& size, int width, int height, const CornerMargins& m) {
    const bool left = c == Corner::TopLeft || c == Corner::BottomLeft;
    const bool top = c == Corner::TopLeft || c == Corner::TopRight;
    const Vec2 at(left ? m.side : width - m.side - size.x(), top ? m.top : height - m.bottom - size.y());
    return PixelBox::at(at, size);
}

std::optional<PixelBox> freeCorner(std::initializer_list<Corner> order, const Vec2& size, int width, int height,
                                   const CornerMargins& m, const std::vector<PixelBox>& bodies,
                                   const std::vector<PixelBox>& taken) {
    for (Corner c : order) {
        const PixelBox b = cornerBox(c, size, width, height, m);
        const auto hits = [&](const PixelBox& o) { return o.overlaps(b); };
        if (std::none_of(bodies.begin(), bodies.end(), hits) && std::none_of(taken.begin(), taken.end(), hits)) return b;
    }
    return std::nullopt;
}

PixelBox leastCoveredCorner(std::initializer_list<Corner> order, const Vec2& size, int width, int height,
                            const CornerMargins& m, const std::vector<PixelBox>& bodies,
                            const std::vector<PixelBox>& taken) {
    const auto covered = [](const PixelBox& a, const PixelBox& b) {
        return std::max(0.0, std::min(a.x1, b.x1) - std::max(a.x0, b.x0)) *
               std::max(0.0, std::min(a.y1, b.y1) - std::max(a.y0, b.y0));
    };
    PixelBox best = cornerBox(*order.begin(), size, width, height, m);
    double least = INFINITY;
    for (Corner c : order) {
        const PixelBox b = cornerBox(c, size, width, height, m);
        double area = 0;
        for (const PixelBox& o : bodies) area += covered(o, b);
        for (const PixelBox& o : taken) area += 1e6 * covered(o, b);  // another readout: only if all else is worse
        if (area < least) least = area, best = b;
    }
    return best;
}

}  // namespace impulse
