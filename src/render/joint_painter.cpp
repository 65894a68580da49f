#include "joint_painter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "hanging_rope.hpp"
#include "impact_window.hpp"
#include "plate_text.hpp"
#include "weld_seam.hpp"

namespace impulse {

namespace {

// A support sits on the side of its pin away from the body (a ceiling above a hanging
// pendulum, a wall beside a horizontal rod, a floor under a wheel on an axle), along the nearer
// axis, as textbooks draw them: `away` is the world direction from the body to the pin.
// Returns the screen direction (y down) from the pin to the support.
Vec2 supportDirection(const Vec2& away, double scale) {
    if (away.norm() < 1e-9 * scale) return Vec2(0, 1);  // a pin at the centre: a floor below
    if (std::abs(away.x()) > std::abs(away.y())) return Vec2(away.x() > 0 ? 1 : -1, 0);
    return Vec2(0, away.y() > 0 ? -1 : 1);
}

// The point `world` in the frame of body b (as posed in `b`).
Vec2 localPoint(const Body& b, const Vec2& world) { return rotate(world - b.position, -b.angle); }

bool validBody(const Lesson& lesson, int i) { return i >= 0 && size_t(i) < lesson.bodies.size(); }

bool involves(const CollisionRecord& r, int i) { return r.body1 == i || r.body2 == i; }

void polyline(Drawing& c, const std::vector<Vec2>& points, double width, const Rgba& color) {
    for (size_t k = 1; k < points.size(); ++k) c.line(points[k - 1], points[k], width, color);
}

// Dashes `dash` px long every `dash + gap` px along a polyline, starting with a dash. Each dash
// is one stroke from its start to its end (bent only at sharp corners of the polyline), so a
// translucent dash is evenly translucent; the strokes' round caps add half the width at each
// end, so the stroke's centre line is shorter by a width.
void dashedPolyline(Drawing& c, const std::vector<Vec2>& points, double dash, double gap, double width,
                    const Rgba& color) {
    if (points.size() < 2) return;
    std::vector<double> s(points.size(), 0.0);  // arc length at each point
    for (size_t k = 1; k < points.size(); ++k) s[k] = s[k - 1] + (points[k] - points[k - 1]).norm();
    const auto pointAt = [&](size_t k, double at) -> Vec2 {  // on the piece from points[k - 1] to points[k]
        const double len = s[k] - s[k - 1];
        return len > 0 ? Vec2(points[k - 1] + ((at - s[k - 1]) / len) * (points[k] - points[k - 1])) : points[k];
    };
    const auto sharp = [&](size_t k) {  // the polyline turns by more than 20 degrees at points[k]
        const Vec2 a = points[k] - points[k - 1], b = points[k + 1] - points[k];
        return a.norm() > 0 && b.norm() > 0 && a.dot(b) < std::cos(M_PI / 9) * a.norm() * b.norm();
    };
    const double cap = 0.5 * std::min(width, dash);
    size_t k = 1;
    for (double start = 0; start < s.back(); start += dash + gap) {
        const double lo = start + cap, hi = std::min(start + dash - cap, s.back());
        if (hi <= lo) continue;
        while (k + 1 < points.size() && s[k] < lo) ++k;
        Vec2 from = pointAt(k, lo);
        for (; k + 1 < points.size() && s[k] < hi; ++k)
            if (sharp(k)) c.line(from, points[k], width, color), from = points[k];
        c.line(from, pointAt(k, hi), width, color);
    }
}

}  // namespace

JointPainter::JointPainter(const Lesson& lesson, const SimulationResult& result, const Theme& theme,
                           const Camera& camera, const RenderSettings& settings)
    : lesson_(lesson), result_(result), theme_(theme), camera_(camera), settings_(settings) {
    // Points fixed in a body are found from its pose at t = 0, where the lesson gives them.
    const std::vector<Body>& start = lesson.bodies;
    for (const Joint& j : lesson.settings.joints) {
        if (!validBody(lesson, j.body1) || (j.body2 != kWorld && !validBody(lesson, j.body2))) continue;
        const Body& b1 = start[size_t(j.body1)];
        if (j.type == JointType::Weld) {
            if (j.body2 != kWorld) welds_.push_back({j.body1, j.body2, -std::numeric_limits<double>::infinity()});
        } else if (j.type == JointType::Pin) {
            Pin p{j.body1, j.body2, localPoint(b1, j.at), j.at, Vec2(0, 1)};
            p.support = supportDirection(j.at - b1.position, result.sceneSize);
            pins_.push_back(p);
        } else {
            Rope r{j.body1, j.body2, localPoint(b1, j.at), j.anchor, j.length, Vec2(0, -1)};
            if (j.body2 != kWorld) r.anchor = localPoint(start[size_t(j.body2)], j.anchor);
            if (!(r.length > 0)) r.length = (j.anchor - j.at).norm();  // the default: taut at t = 0
            // Under gravity a rope hangs from a ceiling (or holds down to a floor): vertical.
            const Vec2 away = j.anchor - j.at;
            const bool hangs = lesson.settings.gravity.norm() > 0 && std::abs(away.y()) > 1e-9 * result.sceneSize;
            r.support = supportDirection(hangs ? Vec2(0, away.y()) : away, result.sceneSize);
            ropes_.push_back(r);
        }
    }
    // A pair that sticks at an impact is one welded body from then on.
    for (const CollisionRecord& rec : result.collisions)
        if (rec.stick && !rec.stick->stopsDead && validBody(lesson, rec.body1) && validBody(lesson, rec.body2) &&
            !start[size_t(rec.body1)].isStatic && !start[size_t(rec.body2)].isStatic)
            welds_.push_back({rec.body1, rec.body2, rec.time});

    // Blows as the solver recorded them; the lesson's own where there is no record (yet).
    const auto blowAt = [&](int body, double time, const Vec2& J, const Vec2& at) {
        const std::vector<Body> s = stateAt(result, time);
        if (size_t(body) < s.size()) blows_.push_back({body, time, J, at - s[size_t(body)].position});
    };
    for (const CollisionRecord& rec : result.collisions)
        if (rec.kind == RecordKind::Blow && validBody(lesson, rec.body1))
            blowAt(rec.body1, rec.time, rec.blowImpulse, rec.blowPoint);
    for (const Blow& b : lesson.settings.blows) {
        const bool recorded = std::any_of(result.collisions.begin(), result.collisions.end(), [&](const auto& rec) {
            return rec.kind == RecordKind::Blow && rec.body1 == b.body &&
                   std::abs(rec.time - b.time) <= 1e-9 * std::max(1.0, std::abs(b.time));
        });
        if (!recorded && validBody(lesson, b.body)) blowAt(b.body, b.time, b.impulse, b.at);
    }

    // The swing traced: each pinned or roped body's centre from its first impact to the end.
    std::vector<int> swinging;
    for (const Pin& p : pins_) swinging.push_back(p.body1), swinging.push_back(p.body2);
    for (const Rope& r : ropes_) swinging.push_back(r.body1), swinging.push_back(r.body2);
    std::sort(swinging.begin(), swinging.end());
    swinging.erase(std::unique(swinging.begin(), swinging.end()), swinging.end());
    const double end = std::max(result.keyframes.empty() ? 0.0 : result.keyframes.back().time,
                                settings.to.value_or(-std::numeric_limits<double>::infinity()));
    for (int i : swinging) {
        if (i == kWorld || start[size_t(i)].isStatic) continue;
        const auto first = std::find_if(result.collisions.begin(), result.collisions.end(),
                                        [&](const CollisionRecord& r) { return involves(r, i); });
        if (first == result.collisions.end() || !(end > first->time)) continue;
        Trace tr{i, {}, {}};
        const int samples = 600;  // about one per 2 px of a frame-wide swing at 1280 px
        for (int k = 0; k <= samples; ++k) {
            const double t = first->time + (end - first->time) * k / samples;
            tr.times.push_back(t);
            tr.centres.push_back(stateAt(result, t)[size_t(i)].position);
        }
        traces_.push_back(std::move(tr));
    }
}

std::vector<Vec2> JointPainter::fixedPoints(const Lesson& lesson) {
    std::vector<Vec2> out;
    for (const Joint& j : lesson.settings.joints)
        if (j.body2 == kWorld && j.type != JointType::Weld) out.push_back(j.type == JointType::Pin ? j.at : j.anchor);
    return out;
}

std::vector<Vec2> JointPainter::blowArrowEnds(const Lesson& lesson, const Camera& camera) {
    std::vector<Vec2> out;
    const double reach = (0.16 + 0.06) * camera.height / camera.scale;  // the arrow and its label, m
    for (const Blow& b : lesson.settings.blows)
        if (b.impulse.norm() > 0) out.push_back(b.at - reach * b.impulse.normalized());
    return out;
}

double JointPainter::largestImpulse() const {
    double m = 0;
    for (const BlowMark& b : blows_) m = std::max(m, b.impulse.norm());
    for (const CollisionRecord& rec : result_.collisions)
        for (const SideTrace& side : rec.sides)
            if (side.pin) m = std::max(m, side.pinImpulse.norm());
            else if (side.chain)
                for (const HingeTrace& h : side.chain->hinges) m = std::max(m, h.impulse.norm());
    return m;
}

Vec2 JointPainter::ropeEnd(const Rope& r, const std::vector<Body>& state, bool first) const {
    if (first) return state[size_t(r.body1)].toWorld(r.local1);
    return r.body2 == kWorld ? r.anchor : state[size_t(r.body2)].toWorld(r.anchor);
}

std::vector<std::vector<int>> JointPainter::weldGroups(double t) const {
    // Union-find over the welds in force at t: each group is one rigid body.
    std::vector<int> parent(lesson_.bodies.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int i) {
        while (parent[size_t(i)] != i) i = parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
        return i;
    };
    for (const Weld& w : welds_)
        if (w.since <= t) parent[size_t(root(w.body1))] = root(w.body2);
    std::vector<std::vector<int>> groups(parent.size());
    for (int i = 0; i < int(parent.size()); ++i) groups[size_t(root(i))].push_back(i);
    groups.erase(std::remove_if(groups.begin(), groups.end(), [](const auto& g) { return g.size() < 2; }),
                 groups.end());
    return groups;
}

void JointPainter::underBodies(Drawing& c, double t, const std::vector<Body>& state) const {
    if (!settings_.overlays.joints) return;
    for (const Trace& tr : traces_) {
        if (t <= tr.times.front()) continue;
        std::vector<Vec2> path;
        for (size_t k = 0; k < tr.times.size() && tr.times[k] < t; ++k) path.push_back(camera_.toPixel(tr.centres[k]));
        path.push_back(camera_.toPixel(state[size_t(tr.body)].position));
        Rgba faded = movingBodyColor(theme_, lesson_.bodies, tr.body);
        faded.a = 0.45f;
        dashedPolyline(c, path, px(5), px(4), px(2.2), faded);
    }
    // A slack rope hangs the way gravity pulls (down the frame without gravity, as drawn on paper).
    const Vec2 g = lesson_.settings.gravity;
    const Vec2 down = g.norm() > 0 ? Vec2(g.normalized()) : Vec2(0, -1);
    for (const Rope& r : ropes_) {
        const Vec2 a = ropeEnd(r, state, false), b = ropeEnd(r, state, true);
        // Taut: the rope's length apart (to 1e-6 of it, far below a pixel); slack: closer.
        const bool slack = (b - a).norm() < r.length * (1 - 1e-6);
        std::vector<Vec2> path;
        for (const Vec2& p : slack ? hangingRope(a, b, r.length, down, 64) : std::vector<Vec2>{a, b})
            path.push_back(camera_.toPixel(p));
        polyline(c, path, px(2.4), theme_.rope);
    }
}

void JointPainter::seams(Drawing& c, double t, const std::vector<Body>& state) const {
    const double outline = px(theme_.outlineWidth);
    for (const std::vector<int>& group : weldGroups(t)) {
        const std::vector<SeamRun> runs = weldSeams(state, group, camera_, outline);
        // First every inner outline painted over in its body's colour, then the seams on top.
        for (const SeamRun& r : runs)
            if (r.kind == SeamRun::Cover) polyline(c, r.path, outline + 0.5, movingBodyColor(theme_, lesson_.bodies, r.body));
        for (const SeamRun& r : runs) {
            if (r.kind == SeamRun::Seam) dashedPolyline(c, r.path, px(6), px(4), outline, theme_.outline);
            if (r.kind == SeamRun::Stitch) polyline(c, r.path, outline, theme_.outline);
        }
    }
}

JointPainter::SupportShape JointPainter::supportShape(const Vec2& at, const Vec2& dir, bool withTriangle) const {
    SupportShape s;
    s.across = Vec2(-dir.y(), dir.x());
    s.base = at + (withTriangle ? px(24) : 0.0) * dir;
    s.halfBase = px(13);
    s.halfGround = withTriangle ? px(22) : px(28);
    s.depth = px(12);
    return s;
}

void JointPainter::support(Drawing& c, const Vec2& at, const Vec2& dir, bool withTriangle) const {
    // The engineering symbol: a triangle from the pin to a ground line, hatched behind the line
    // (a rope's anchor: the hatched line alone, a ceiling or wall).
    const SupportShape s = supportShape(at, dir, withTriangle);
    const double w = px(2.2);
    const double angle = std::atan2(s.across.y(), s.across.x());
    c.hatchedBox(s.base + 0.5 * s.depth * dir, Vec2(s.halfGround, 0.5 * s.depth), angle, px(6), theme_.staticBody);
    c.line(s.base - s.halfGround * s.across, s.base + s.halfGround * s.across, w, theme_.joint);
    if (withTriangle) {
        c.triangle(at, s.base, s.halfBase, theme_.background);
        c.line(at, s.base + s.halfBase * s.across, w, theme_.joint);
        c.line(at, s.base - s.halfBase * s.across, w, theme_.joint);
    }
}

double JointPainter::supportTop(int body) const {
    double top = std::numeric_limits<double>::infinity();
    if (!settings_.overlays.joints) return top;
    for (const Pin& p : pins_) {
        if (p.body1 != body || p.body2 != kWorld) continue;
        const Vec2 at = camera_.toPixel(p.world);
        const SupportShape s = supportShape(at, p.support, true);
        top = std::min(top, at.y() - px(8));
        for (double side : {-1.0, 1.0})
            top = std::min(top, (s.base + s.depth * p.support + side * s.halfGround * s.across).y());
    }
    return top;
}

void JointPainter::hinge(Drawing& c, const Vec2& at) const {
    // A small open circle: the pin about which the parts turn freely.
    c.disc(at, px(6), theme_.background);
    c.ring(at, px(6), px(2.4), theme_.joint);
}

void JointPainter::overBodies(Drawing& c, double t, const std::vector<Body>& state) const {
    if (!settings_.overlays.joints) return;
    seams(c, t, state);
    for (const Rope& r : ropes_) {
        const Vec2 anchor = camera_.toPixel(ropeEnd(r, state, false));
        if (r.body2 == kWorld) support(c, anchor, r.support, false);
        c.disc(anchor, px(3.5), theme_.joint);
        c.disc(camera_.toPixel(ropeEnd(r, state, true)), px(3.5), theme_.joint);  // the knot
    }
    for (const Pin& p : pins_) {
        if (p.body2 == kWorld) {
            const Vec2 at = camera_.toPixel(p.world);
            support(c, at, p.support, true);
            hinge(c, at);
        } else {
            // A hinge between two bodies moves with them: fixed in body 1's frame.
            hinge(c, camera_.toPixel(state[size_t(p.body1)].toWorld(p.local)));
        }
    }
}

void JointPainter::arrowLabel(Drawing& c, const Vec2& end, const Vec2& away, const std::string& label,
                              const Rgba& color) const {
    // Beyond the arrow's end, clear of its shaft; a little larger than a body's label.
    const double size = 1.1 * px(theme_.labelSize);
    const Vec2 m = c.measure(label, size);
    const Vec2 centre = end + (px(8) + 0.5 * std::max(m.x(), m.y())) * away;
    plateText(c, centre - 0.5 * m, label, size, color, theme_.background, pointBox(end));
}

void JointPainter::impactArrows(Drawing& c, double t, const std::vector<Body>& state, double impulseScale) const {
    const double span = animationSpan(settings_, t), w = px(theme_.arrowWidth);
    const Vec2 flipY(1, -1);
    // Without a collision to set the scale, the largest impulse is drawn 0.16 of the height long.
    const double largest = largestImpulse();
    const double scale = impulseScale > 0 ? impulseScale : largest > 0 ? 0.16 * camera_.height / largest : 0;
    if (settings_.overlays.blows)
        for (const BlowMark& b : blows_) {
            if (t < b.time || t >= impactShownUntil(result_.collisions, b.time, b.body, -1, span)) continue;
            const Vec2 tip = camera_.toPixel(state[size_t(b.body)].position + b.offset);
            const Vec2 J = b.impulse.cwiseProduct(flipY) * scale;
            if (J.norm() < 1) continue;
            // The blow acts at `at`: the arrow ends there, pointing into the body.
            c.arrow(tip - J, tip, 1.4 * w, theme_.blow);
            arrowLabel(c, tip - J, -J.normalized(), "J", theme_.blow);
        }
    // A pin's impulsive reaction R on a body, drawn from the pin as j n is from the contact.
    const auto reaction = [&](const Vec2& at, const Vec2& R, const char* label) {
        const Vec2 arrow = R.cwiseProduct(flipY) * scale;
        if (arrow.norm() < 1) return;
        Rgba faint = theme_.impulse;
        faint.a *= 0.8f;
        c.arrow(at, at + arrow, 1.3 * w, faint);
        arrowLabel(c, at + arrow, arrow.normalized(), label, theme_.impulse);
    };
    if (settings_.overlays.impulse)
        for (const CollisionRecord& rec : result_.collisions)
            for (const SideTrace& side : rec.sides) {
                if (!side.pin || t < rec.time ||
                    t >= impactShownUntil(result_.collisions, rec.time, rec.body1, rec.body2, span))
                    continue;
                reaction(camera_.toPixel(*side.pin), side.pinImpulse, "J pin");
            }
    // A hinged chain's pins: each reaction on the first body it joins, from the pin's point (a
    // hinge moves with that body after the impact).
    if (settings_.overlays.impulse)
        for (const CollisionRecord& rec : result_.collisions)
            for (const SideTrace& side : rec.sides) {
                if (!side.chain || t < rec.time ||
                    t >= impactShownUntil(result_.collisions, rec.time, rec.body1, rec.body2, span))
                    continue;
                const std::vector<Body> atImpact = stateAt(result_, rec.time);
                for (const HingeTrace& h : side.chain->hinges) {
                    const Body& then = atImpact[size_t(h.body1)];
                    const Body& now = state[size_t(h.body1)];
                    const Vec2 point = h.body2 < 0 ? h.point : now.toWorld(rotate(h.point - then.position, -then.angle));
                    reaction(camera_.toPixel(point), h.impulse, h.body2 < 0 ? "J pin" : "J hinge");
                }
            }
}

}  // namespace impulse
