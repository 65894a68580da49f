#include "overlay_incoming.hpp"

#include "impact_window.hpp"
#include "plate_text.hpp"

namespace impulse {

void drawIncoming(Drawing& c, const OverlayView& v, const std::vector<CollisionRecord>& records, double t, double span,
                  const std::vector<Body>& state, double velocityScale) {
    if (!(velocityScale > 0)) return;
    std::vector<bool> drawn(state.size(), false);
    const double w = v.px(v.theme.arrowWidth), size = 0.85 * v.px(v.theme.labelSize);
    for (const CollisionRecord& rec : records) {
        if (!impactShownAt(records, rec, t, span)) continue;
        for (int k = 0; k < 2; ++k) {
            const int body = k == 0 ? rec.body1 : rec.body2;
            if (body < 0 || size_t(body) >= state.size() || drawn[size_t(body)] || state[size_t(body)].isStatic) continue;
            drawn[size_t(body)] = true;
            const Vec2 centre = v.camera.toPixel(state[size_t(body)].position);
            const Vec2 tip = centre + OverlayView::onScreen(rec.before[size_t(k)].velocity) * velocityScale;
            Rgba faded = v.theme.velocity;
            faded.a *= 0.35f;
            c.arrow(centre, tip, 1.8 * w, faded);
            if ((tip - centre).norm() < 1) continue;
            const Vec2 u = (tip - centre).normalized();
            const Vec2 m = c.measure("before", size);
            // Beside the tip, on the arrow's left, clear of the arrow after (which starts at the same centre).
            const Vec2 at = tip + Vec2(u.y(), -u.x()) * (v.px(10) + 0.5 * m.y()) - 0.5 * m;
            Rgba label = v.theme.velocity;
            label.a *= 0.7f;
            plateText(c, at, "before", size, label, v.theme.background, pointBox(tip));
        }
    }
}

}  // namespace impulse
