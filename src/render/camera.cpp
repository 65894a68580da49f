#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace impulse {

namespace {
struct Bounds {
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
    Vec2 hi = Vec2::Constant(-std::numeric_limits<double>::infinity());
    void add(const Vec2& c, double r) {
        lo = lo.cwiseMin(c - Vec2(r, r));
        hi = hi.cwiseMax(c + Vec2(r, r));
    }
    // A body's own extent: its shape's reach along world +-x and +-y.
    void add(const Body& b) {
        const double c = std::cos(b.angle), s = std::sin(b.angle);
        const auto reach = [&](double x, double y) { return reachAlong(b.shape, Vec2(c * x + s * y, -s * x + c * y)); };
        lo = lo.cwiseMin(b.position - Vec2(reach(-1, 0), reach(0, -1)));
        hi = hi.cwiseMax(b.position + Vec2(reach(1, 0), reach(0, 1)));
    }
    bool empty() const { return !(lo.x() <= hi.x()); }
};
}  // namespace

namespace {
// Keep the top and bottom 10% of the frame for the readouts.
constexpr double kUsableHeight = 0.8;
}  // namespace

Camera frameMotion(const SimulationResult& result, const std::vector<double>& times, int width, int height,
                   const std::optional<std::array<double, 4>>& window, const std::vector<Vec2>& fixedPoints) {
    Camera cam;
    cam.width = width;
    cam.height = height;
    Bounds moving;
    if (window) {
        moving.lo = Vec2((*window)[0], (*window)[1]);
        moving.hi = Vec2((*window)[2], (*window)[3]);
    } else {
        const size_t step = std::max<size_t>(1, times.size() / 400);  // enough samples to see the path
        for (size_t k = 0; k < times.size(); k += step)
            for (const Body& b : stateAt(result, times[k]))
                if (!b.isStatic) moving.add(b.position, boundingRadius(b.shape));
        for (const Body& b : stateAt(result, times.back()))
            if (!b.isStatic) moving.add(b.position, boundingRadius(b.shape));
        for (const Vec2& p : fixedPoints) moving.add(p, 0.0);
        if (moving.empty()) moving.add(Vec2::Zero(), 1.0);
        // Static bodies near the motion (a floor under a ball, a wall it hits) come into view, but
        // only their part close to the motion, so a 100 m floor does not shrink the scene.
        const Vec2 size = moving.hi - moving.lo;
        const double reach = 0.35 * std::max(size.x(), size.y());
        Bounds near = moving;
        for (const Body& b : result.keyframes.front().bodies) {
            if (!b.isStatic) continue;
            const double r = boundingRadius(b.shape);
            const Vec2 lo = (b.position - Vec2(r, r)).cwiseMax(moving.lo - Vec2(reach, reach));
            const Vec2 hi = (b.position + Vec2(r, r)).cwiseMin(moving.hi + Vec2(reach, reach));
            if (lo.x() <= hi.x() && lo.y() <= hi.y()) near.lo = near.lo.cwiseMin(lo), near.hi = near.hi.cwiseMax(hi);
        }
        // A margin for arrows and labels.
        const Vec2 s = near.hi - near.lo;
        const double margin = 0.12 * std::max(s.x(), s.y()) + 1e-9;
        moving.lo = near.lo - Vec2(margin, margin);
        moving.hi = near.hi + Vec2(margin, margin);
    }
    const Vec2 size = moving.hi - moving.lo;
    const double usableHeight = kUsableHeight * height;
    cam.scale = std::min(width / std::max(size.x(), 1e-12), usableHeight / std::max(size.y(), 1e-12));
    cam.centre = 0.5 * (moving.lo + moving.hi);
    return cam;
}

Camera frameImpacts(const SimulationResult& result, const std::vector<size_t>& records, int width, int height) {
    Bounds moving;  // the free bodies in the contacts and the contact points
    std::vector<std::pair<double, int>> statics;  // the static bodies in them: (instant, body)
    for (size_t k : records) {
        const CollisionRecord& rec = result.collisions[k];
        const std::vector<Body> state = stateAt(result, rec.time);
        for (int i = 0; i < rec.pointCount; ++i) moving.add(rec.points[size_t(i)].point, 0.0);
        for (int body : {rec.body1, rec.body2}) {
            if (body < 0 || size_t(body) >= state.size()) continue;
            const Body& b = state[size_t(body)];
            if (b.isStatic) statics.push_back({rec.time, body});
            else moving.add(b);
        }
    }
    if (moving.empty()) moving.add(Vec2::Zero(), 1.0);
    // A static body's part near the moving ones: half as far again as they reach.
    const Vec2 size = moving.hi - moving.lo;
    const double reach = 0.5 * std::max(size.x(), size.y());
    Bounds all = moving;
    for (const auto& [t, body] : statics) {
        Bounds own;
        own.add(stateAt(result, t)[size_t(body)]);
        const Vec2 lo = own.lo.cwiseMax(moving.lo - Vec2(reach, reach));
        const Vec2 hi = own.hi.cwiseMin(moving.hi + Vec2(reach, reach));
        if (lo.x() <= hi.x() && lo.y() <= hi.y()) all.lo = all.lo.cwiseMin(lo), all.hi = all.hi.cwiseMax(hi);
    }
    const Vec2 s = (all.hi - all.lo).cwiseMax(Vec2(1e-12, 1e-12));
    Camera cam;
    cam.width = width, cam.height = height;
    cam.scale = kImpactFill * std::min(width / s.x(), kUsableHeight * height / s.y());
    cam.centre = 0.5 * (all.lo + all.hi);
    return cam;
}

}  // namespace impulse
