#include "overlay_friction.hpp"

#include <cmath>

#include "impact_window.hpp"
#include "plate_text.hpp"

namespace impulse {

namespace {

// A label just beyond an arrow's tip, along the arrow.
void tipLabel(Drawing& c, const OverlayView& v, const Vec2& from, const Vec2& tip, const std::string& s, const Rgba& color) {
    const double size = v.px(v.theme.labelSize);
    const Vec2 m = c.measure(s, size);
    const Vec2 d = tip - from;
    const Vec2 u = d.norm() > 0 ? Vec2(d / d.norm()) : Vec2(1, 0);
    const Vec2 centre = tip + (v.px(6) + 0.5 * std::abs(u.x()) * m.x() + 0.5 * std::abs(u.y()) * m.y()) * u;
    plateText(c, centre - 0.5 * m, s, size, color, v.theme.background, pointBox(tip));
}

}  // namespace

void drawFriction(Drawing& c, const OverlayView& v, const std::vector<CollisionRecord>& records, double t, double span,
                  double impulseScale) {
    if (!(impulseScale > 0)) return;
    const double w = v.px(v.theme.arrowWidth);
    for (const CollisionRecord& rec : records) {
        if (rec.kind != RecordKind::Collision || !impactShownAt(records, rec, t, span)) continue;
        const Vec2 n = rec.normal, p = rec.tangent;
        Vec2 total = Vec2::Zero();  // on body 1, N s
        double jtSum = 0;
        for (int k = 0; k < rec.pointCount; ++k) {
            const PointTrace& pt = rec.points[size_t(k)];
            total += pt.j * n + pt.jt * p;
            jtSum += pt.jt;
            const Vec2 at = v.camera.toPixel(pt.point);
            const Vec2 F = OverlayView::onScreen(pt.jt * p) * impulseScale;
            if (F.norm() < 1) continue;
            c.arrow(at, at + F, 1.1 * w, v.theme.tangent);
            c.arrow(at, at - F, 1.1 * w, v.theme.tangent);
            tipLabel(c, v, at, at + F, "jt p", v.theme.tangent);
            tipLabel(c, v, at, at - F, "−jt p", v.theme.tangent);
        }
        const Vec2 at = v.camera.toPixel(rec.impulseCentre);
        const Vec2 J = OverlayView::onScreen(total) * impulseScale;
        // Narrower than the impulse overlay's j n (drawn wider, faded, under it): where friction is
        // absent the two coincide, and both stay visible.
        c.arrow(at, at + J, 0.8 * w, v.theme.impulse);
        c.arrow(at, at - J, 0.8 * w, v.theme.impulse);
        const bool frictionless = std::abs(jtSum) <= 1e-12 * std::abs(rec.impulse);
        tipLabel(c, v, at, at + J, frictionless ? "J = j n   (jt = 0)" : "J = j n + jt p", v.theme.impulse);
        tipLabel(c, v, at, at - J, "−J", v.theme.impulse);
    }
}

}  // namespace impulse
