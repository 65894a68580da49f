#include "overlay_arms.hpp"

#include "impact_window.hpp"
#include "plate_text.hpp"

namespace impulse {

namespace {

// One arm from `origin` to `point` (world), its label beside its middle, on the arm's left on
// screen: r1 and r2 run into the point from opposite sides, so their labels fall on opposite
// sides of the line between the centres.
// The dot marks a centre of mass; a pin's own hinge symbol marks a pin (drawn by JointPainter).
void arm(Drawing& c, const OverlayView& v, const Vec2& origin, const Vec2& point, const std::string& label, bool dot) {
    const Vec2 a = v.camera.toPixel(origin), b = v.camera.toPixel(point);
    const Vec2 d = b - a;
    if (d.norm() < 1) return;
    c.line(a, b, v.px(2.5), v.theme.arm);
    if (dot) c.disc(a, v.px(4.5), v.theme.arm);
    const double size = v.px(v.theme.labelSize);
    const Vec2 side = Vec2(-d.y(), d.x()).normalized();
    const Vec2 m = c.measure(label, size);
    // The label's centre a little off the middle of the arm, perpendicular to it.
    const Vec2 centre = 0.5 * (a + b) + (v.px(8) + 0.5 * m.norm()) * side;
    plateText(c, centre - 0.5 * m, label, size, v.theme.arm, v.theme.background, pointBox(0.5 * (a + b)));
}

}  // namespace

void drawArms(Drawing& c, const OverlayView& v, const std::vector<CollisionRecord>& records, double t, double span) {
    for (const CollisionRecord& rec : records) {
        if (rec.kind != RecordKind::Collision || !impactShownAt(records, rec, t, span)) continue;
        for (int k = 0; k < rec.pointCount; ++k) {
            const PointTrace& pt = rec.points[size_t(k)];
            const std::string tag = rec.pointCount == 2 ? (k == 0 ? "a" : "b") : "";
            if (!staticSide(rec, 0)) arm(c, v, pt.point - pt.r1, pt.point, "r1" + tag, !rec.sides[0].pin);
            if (!staticSide(rec, 1)) arm(c, v, pt.point - pt.r2, pt.point, "r2" + tag, !rec.sides[1].pin);
        }
    }
}

}  // namespace impulse
