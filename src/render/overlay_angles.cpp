#include "overlay_angles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "impact_window.hpp"
#include "plate_text.hpp"

namespace impulse {

double angleBetweenDegrees(const Vec2& a, const Vec2& b) {
    // atan2 of cross and dot: accurate near 0 and 180 degrees, where acos of the dot is not.
    return std::abs(std::atan2(cross(a, b), a.dot(b))) * 180.0 / M_PI;
}

namespace {

std::string degrees(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f°", d);
    return buf;
}

// An arc at `centre` (px) from screen direction a to screen direction b the short way, with
// both rays drawn from the centre out past the arc, and its value beside the arc's middle.
// Angles below half a degree have no arc to draw.
void angleArc(Drawing& c, const OverlayView& v, const Vec2& centre, const Vec2& a, const Vec2& b,
              double radius, const std::string& name, double valueDegrees, const Rgba& color) {
    if (valueDegrees < 0.5) return;
    const double w = v.px(1.6);
    const double start = std::atan2(a.y(), a.x());
    const double sweep = std::atan2(cross(a, b), a.dot(b));  // signed, -pi to pi
    c.line(centre, centre + 1.35 * radius * a, w, color);
    c.line(centre, centre + 1.35 * radius * b, w, color);
    const int segments = std::max(2, int(std::ceil(std::abs(sweep) / (M_PI / 36))));
    Vec2 prev = centre + radius * a;
    for (int k = 1; k <= segments; ++k) {
        const double angle = start + sweep * k / segments;
        const Vec2 q = centre + radius * Vec2(std::cos(angle), std::sin(angle));
        c.line(prev, q, 1.4 * w, color);
        prev = q;
    }
    const double mid = start + 0.5 * sweep;
    const std::string label = name + " " + degrees(valueDegrees);
    const double size = 0.85 * v.px(v.theme.labelSize);
    const Vec2 m = c.measure(label, size);
    const Vec2 u(std::cos(mid), std::sin(mid));
    // Beyond the arc's middle; the label placer moves it if that is taken (arcs at one point share bisectors).
    const double reach = radius + v.px(6) + 0.5 * std::abs(u.x()) * m.x() + 0.5 * std::abs(u.y()) * m.y();
    plateText(c, centre + reach * u - 0.5 * m, label, size, color, v.theme.background, pointBox(centre + radius * u));
}

// The half of the line of action (n or -n, on screen) at an acute angle to `dir`.
Vec2 acuteHalf(const Vec2& nScreen, const Vec2& dir) { return dir.dot(nScreen) >= 0 ? nScreen : Vec2(-nScreen); }

}  // namespace

void drawAngles(Drawing& c, const OverlayView& v, const std::vector<CollisionRecord>& records, double t, double span) {
    const Rgba& color = v.theme.mutedText;
    const double r0 = v.px(34);
    for (const CollisionRecord& rec : records) {
        if (rec.kind != RecordKind::Collision || !impactShownAt(records, rec, t, span)) continue;
        const PointTrace& pt = rec.points[0];
        const Vec2 P = v.camera.toPixel(rec.impulseCentre);
        const Vec2 n = OverlayView::onScreen(rec.normal).normalized();
        double fastest = 0;
        for (int k = 0; k < 2; ++k)
            fastest = std::max({fastest, rec.before[size_t(k)].velocity.norm(), rec.after[size_t(k)].velocity.norm()});
        const double slow = 1e-3 * fastest;
        const auto moving = [&](int k, const Vec2& vel) { return !staticSide(rec, k) && vel.norm() > slow; };
        // The line of centres, when both sides are free bodies (a pinned side's arm runs from its
        // pin). Between two balls it is n itself: the incidence arcs then say so, and it has none
        // of its own.
        const bool free = !staticSide(rec, 0) && !staticSide(rec, 1) && !rec.sides[0].pin && !rec.sides[1].pin;
        const Vec2 c1 = v.camera.toPixel(pt.point - pt.r1), c2 = v.camera.toPixel(pt.point - pt.r2);
        const double offNormal = free && (c2 - c1).norm() >= 1 ? angleBetweenDegrees(c2 - c1, n) : 0;
        const bool centresOnN = free && std::min(offNormal, 180 - offNormal) < 0.5;
        // Incidence and rebound of each body, at the contact (body 2's a little further out, so
        // that two bodies' arcs at one point do not share a radius).
        for (int k = 0; k < 2; ++k) {
            const Vec2 in = rec.before[size_t(k)].velocity, out = rec.after[size_t(k)].velocity;
            const double r = r0 * (1 + 0.45 * k);
            // Which body, when both move (appended: GCC 12's false -Wrestrict on " " + to_string, PR 105329).
            std::string who;
            if (!staticSide(rec, 1 - k)) who.append(" ").append(std::to_string(k + 1));
            if (moving(k, in)) {
                const Vec2 from = -OverlayView::onScreen(in).normalized();  // towards where it came from
                const Vec2 half = acuteHalf(n, from);
                angleArc(c, v, P, half, from, r, "incidence" + who + (centresOnN ? " (n: line of centres)" : ""), angleBetweenDegrees(half, from), color);
            }
            if (moving(k, out)) {
                const Vec2 to = OverlayView::onScreen(out).normalized();
                const Vec2 half = acuteHalf(n, to);
                angleArc(c, v, P, half, to, r * 1.9, "rebound" + who, angleBetweenDegrees(half, to), color);
            }
        }
        if (free && !centresOnN && (c2 - c1).norm() >= 1) {
            {
                const Vec2 line = (c2 - c1).normalized();
                for (int k = 0; k < 2; ++k) {
                    const Vec2 in = rec.before[size_t(k)].velocity;
                    if (!moving(k, in)) continue;
                    const Vec2 towards = k == 0 ? line : Vec2(-line);
                    angleArc(c, v, k == 0 ? c1 : c2, towards, OverlayView::onScreen(in).normalized(), r0,
                             "line of centres", angleBetweenDegrees(towards, OverlayView::onScreen(in)), color);
                }
            }
        }
        // The angle between the two paths after.
        if (moving(0, rec.after[0].velocity) && moving(1, rec.after[1].velocity)) {
            const Vec2 a = OverlayView::onScreen(rec.after[0].velocity).normalized();
            const Vec2 b = OverlayView::onScreen(rec.after[1].velocity).normalized();
            angleArc(c, v, P, a, b, r0 * 3.2, "paths after", angleBetweenDegrees(a, b), color);
        }
    }
}

}  // namespace impulse
