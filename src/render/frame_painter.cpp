#include "frame_painter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coincident_arrows.hpp"
#include "energy_chart.hpp"
#include "impact_window.hpp"
#include "overlay_angles.hpp"
#include "overlay_arms.hpp"
#include "overlay_friction.hpp"
#include "overlay_incoming.hpp"
#include "label_placer.hpp"
#include "plate_text.hpp"
#include "readout_corner.hpp"
#include "render_error.hpp"
#include "physics/energy.hpp"

namespace impulse {

namespace {

std::string fixed(double x, int decimals) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(x) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : x);
    return buf;
}

// 3 significant figures without exponent for everyday magnitudes.
std::string sig3(double x) {
    const double a = std::abs(x);
    if (a < 5e-4) return "0";
    const int decimals = a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3;
    return fixed(x, decimals);
}

}  // namespace

FramePainter::FramePainter(const Lesson& lesson, const SimulationResult& result, const Theme& theme,
                           const Camera& camera, const RenderSettings& settings)
    : lesson_(lesson), result_(result), theme_(theme), camera_(camera), settings_(settings),
      joints_(lesson, result, theme, camera, settings) {
    // Arrow scales fixed for the whole animation, so lengths compare across frames: the fastest
    // body's arrow is a fifth of the frame height.
    double vmax = 0, pmax = 0, jmax = 0, wmax = 0;
    for (const Keyframe& k : result.keyframes)
        for (const Body& b : k.bodies)
            if (!b.isStatic) {
                vmax = std::max(vmax, b.velocity.norm());
                pmax = std::max(pmax, b.mass * b.velocity.norm());
                wmax = std::max(wmax, std::abs(b.angularVelocity));
            }
    for (const CollisionRecord& c : result.collisions)
        if (c.kind == RecordKind::Collision) jmax = std::max(jmax, std::abs(c.impulse));
    jmax = std::max(jmax, joints_.largestImpulse());  // blows and pin reactions: one scale for every impulse
    const double arrowLength = 0.2 * camera.height;
    velocityScale_ = vmax > 0 ? arrowLength / vmax : 0;
    momentumScale_ = pmax > 0 ? arrowLength / pmax : 0;
    impulseScale_ = jmax > 0 ? 0.16 * camera.height / jmax : 0;
    maxSpin_ = wmax > 0 ? wmax : 1;
    if (settings.overlays.energyPlot) {
        // Sampled once for the whole range, so the inset's axes stay put from frame to frame.
        const double from = settings.from.value_or(0), to = std::max(settings.to.value_or(from), from + 1e-9);
        const std::vector<double> times = energyHistoryTimes(result, from, to, 400);
        std::vector<std::vector<Body>> states;
        for (double t : times) states.push_back(stateAt(result, t));
        energyHistory_ = energyMomentumSeries(times, states, result.models.rotation);
        // Overlay colours, not body colours: the energy line must not look like a body's.
        energyHistory_[0].color = theme.spin, energyHistory_[1].color = theme.velocity;
        energyHistory_[2].color = theme.tangent;
        energyHistory_[0].name = "KE (J)", energyHistory_[1].name = "px (kg m/s)", energyHistory_[2].name = "py (kg m/s)";
        if (settings.overlays.potential && hasGravity()) {
            std::vector<ChartSeries> pe = potentialEnergySeries(times, states, lesson.settings.gravity, result.models.rotation);
            pe[0].color = theme.momentum, pe[1].color = theme.text;
            pe[0].name = "PE (J)", pe[1].name = "E = KE + PE (J)";
            energyHistory_.insert(energyHistory_.begin() + 1, pe.begin(), pe.end());
        }
        for (ChartSeries& s : energyHistory_) s.points = false;
    }
    if (settings.overlays.trail)
        trails_ = Trails(result, settings.from.value_or(0), std::max(settings.to.value_or(0), settings.from.value_or(0)));
    // A body smaller across than the legible minimum is drawn enlarged about its centre; the frame says so.
    const double minPx = px(settings.minBodyPx);
    for (const Body& b : lesson.bodies) {
        const double across = 2 * camera.toPixels(boundingRadius(b.shape));
        enlarged_.push_back(across > 0 && across < minPx ? minPx / across : 1.0);
    }
    // An animation's readouts stay in one corner: one its moving bodies never reach, if there is one.
    if (!settings.still) {
        const double from = settings.from.value_or(0), to = std::max(settings.to.value_or(from), from);
        constexpr int kSamples = 64;
        for (int k = 0; k <= kSamples; ++k) {
            const std::vector<Body> state = stateAt(result, from + (to - from) * k / kSamples);
            for (size_t i = 0; i < state.size(); ++i)
                if (!state[i].isStatic) sweptBodies_.push_back(bodyBox(state[i], int(i)));
        }
    }
}

PixelBox FramePainter::bodyBox(const Body& b, int i) const {
    // The shape's extent on screen: its reach along world +-x and +-y (the directions turned into
    // its own frame), as drawn.
    const double c = std::cos(b.angle), sn = std::sin(b.angle);
    const auto reach = [&](double x, double y) { return reachAlong(b.shape, Vec2(c * x + sn * y, -sn * x + c * y)); };
    const double k = camera_.scale * drawnScale(i);
    const Vec2 p = camera_.toPixel(b.position);
    return {p.x() - k * reach(-1, 0), p.y() - k * reach(0, 1), p.x() + k * reach(1, 0), p.y() + k * reach(0, -1)};
}

std::vector<PixelBox> FramePainter::bodyBoxes(const std::vector<Body>& state) const {
    std::vector<PixelBox> out;
    for (size_t i = 0; i < state.size(); ++i)
        if (!state[i].isStatic) out.push_back(bodyBox(state[i], int(i)));
    return out;
}

bool FramePainter::hasGravity() const { return lesson_.settings.gravity.norm() > 0; }

Rgba FramePainter::bodyColor(int i) const { return movingBodyColor(theme_, lesson_.bodies, i); }

void FramePainter::paint(Drawing& c, double t, bool slow) const {
    c.clear(theme_.background);
    const std::vector<Body> state = stateAt(result_, t);
    const Overlays& o = settings_.overlays;
    const OverlayView view{camera_, theme_};
    const double span = animationSpan(settings_, t);
    if (!settings_.print) grid(c);  // print: the bodies' own outlines are figure enough
    if (o.trail) trails_.draw(c, view, lesson_.bodies, state, t, settings_.still);
    joints_.underBodies(c, t, state);
    bodies(c, state);
    joints_.overBodies(c, t, state);
    if (o.incoming) drawIncoming(c, view, result_.collisions, t, span, state, velocityScale_);
    motionOverlays(c, state);
    if (o.angles) drawAngles(c, view, result_.collisions, t, span);
    if (o.arms) drawArms(c, view, result_.collisions, t, span);
    impactOverlays(c, t);
    if (o.friction) drawFriction(c, view, result_.collisions, t, span, impulseScale_);
    joints_.impactArrows(c, t, state, impulseScale_);
    separateCoincidentArrows(c, px(2));
    readouts(c, t, slow, state);
    labels(c, state);
    placeLabels(c, LabelPlacement{settings_.placeLabels, px(1)});  // last: they keep off everything drawn
}

void FramePainter::grid(Drawing& c) const {
    // The finest of 1, 2, 5 x 10^k m with at least 40 px (at 720 lines) between lines.
    const double minStep = px(40) / camera_.scale;
    double step = std::pow(10.0, std::floor(std::log10(minStep)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * step >= minStep) {
            step *= m;
            break;
        }
    const double halfW = 0.5 * camera_.width / camera_.scale, halfH = 0.5 * camera_.height / camera_.scale;
    const double x0 = std::floor((camera_.centre.x() - halfW) / step), x1 = std::ceil((camera_.centre.x() + halfW) / step);
    const double y0 = std::floor((camera_.centre.y() - halfH) / step), y1 = std::ceil((camera_.centre.y() + halfH) / step);
    const double w = px(theme_.gridWidth);
    for (double k = x0; k <= x1; ++k) {
        const double x = camera_.toPixel(Vec2(k * step, 0)).x();
        const bool major = std::fmod(std::abs(k), 5.0) == 0;
        c.line(Vec2(x, 0), Vec2(x, camera_.height), w, major ? theme_.gridMajor : theme_.grid);
    }
    for (double k = y0; k <= y1; ++k) {
        const double y = camera_.toPixel(Vec2(0, k * step)).y();
        const bool major = std::fmod(std::abs(k), 5.0) == 0;
        c.line(Vec2(0, y), Vec2(camera_.width, y), w, major ? theme_.gridMajor : theme_.grid);
    }
    // A scale bar, bottom right: one grid step, labelled.
    const double len = step * camera_.scale;
    const Vec2 end(camera_.width - px(24), camera_.height - px(28));
    const Vec2 start = end - Vec2(len, 0);
    const Role was = c.setRole(Role::Readout);
    c.line(start, end, px(3), theme_.text);
    c.line(start - Vec2(0, px(6)), start + Vec2(0, px(6)), px(2), theme_.text);
    c.line(end - Vec2(0, px(6)), end + Vec2(0, px(6)), px(2), theme_.text);
    char label[32];
    std::snprintf(label, sizeof label, step >= 1 ? "%.0f m" : step >= 0.01 ? "%.0f cm" : "%.0f mm",
                  step >= 1 ? step : step >= 0.01 ? step * 100 : step * 1000);
    const Vec2 size = c.measure(label, px(theme_.labelSize));
    c.text(Vec2(0.5 * (start.x() + end.x()) - 0.5 * size.x(), end.y() - px(8) - size.y()), label, px(theme_.labelSize),
           theme_.text);
    c.setRole(was);
}

void FramePainter::bodies(Drawing& c, const std::vector<Body>& state) const {
    const double outline = px(theme_.outlineWidth);
    const Role was = c.setRole(Role::Body);
    for (size_t i = 0; i < state.size(); ++i) {
        const Body& b = state[i];
        const Vec2 centre = camera_.toPixel(b.position);
        const double screenAngle = -b.angle;  // y points down on screen
        const double scale = camera_.scale * drawnScale(int(i));  // px per m of the body as drawn
        if (const auto* circle = std::get_if<Circle>(&b.shape)) {
            const double r = scale * circle->radius;
            c.disc(centre, r, b.isStatic ? theme_.staticBody : bodyColor(int(i)));
            c.ring(centre, r - 0.5 * outline, outline, theme_.outline);
            // A spoke, so that spin is visible.
            const Vec2 tip = centre + (r - outline) * Vec2(std::cos(screenAngle), std::sin(screenAngle));
            c.line(centre, tip, outline, theme_.outline);
        } else if (const auto* poly = std::get_if<Polygon>(&b.shape)) {
            // The body's frame has y up, the screen's y down: flip each vertex (the winding flips too).
            std::vector<Vec2> v;
            for (const Vec2& local : poly->vertices()) v.push_back(Vec2(local.x(), -local.y()) * scale);
            if (b.isStatic) c.hatchedPolygon(centre, v, screenAngle, px(12), theme_.staticBody);
            else c.polygon(centre, v, screenAngle, bodyColor(int(i)));
            c.polygonOutline(centre, v, screenAngle, outline, theme_.outline);
            if (!b.isStatic) {
                // As for a box: a marker from the centroid toward the local +x side, so rotation is
                // visible; 0.6 of the way to where that ray leaves the polygon (edge k at n_k . x = n_k . v_k).
                double exit = INFINITY;
                for (int k = 0; k < poly->count(); ++k)
                    if (poly->normals()[k].x() > 0)
                        exit = std::min(exit, poly->normals()[k].dot(poly->vertices()[k]) / poly->normals()[k].x());
                const Vec2 tip = centre + 0.6 * exit * scale * Vec2(std::cos(screenAngle), std::sin(screenAngle));
                c.line(centre, tip, outline, theme_.outline);
                c.disc(centre, 1.6 * outline, theme_.outline);
            }
        } else {
            const Vec2 half = std::get<Box>(b.shape).halfExtents() * scale;
            if (b.isStatic) c.hatchedBox(centre, half, screenAngle, px(12), theme_.staticBody);
            else c.box(centre, half, screenAngle, bodyColor(int(i)));
            c.boxOutline(centre, half - Vec2(0.5 * outline, 0.5 * outline), screenAngle, outline, theme_.outline);
            if (!b.isStatic) {
                // A marker from the centre toward the local +x face, so rotation is visible.
                const Vec2 tip = centre + 0.6 * half.x() * Vec2(std::cos(screenAngle), std::sin(screenAngle));
                c.line(centre, tip, outline, theme_.outline);
                c.disc(centre, 1.6 * outline, theme_.outline);
            }
        }
    }
    c.setRole(was);
}

void FramePainter::motionOverlays(Drawing& c, const std::vector<Body>& state) const {
    const Overlays& o = settings_.overlays;
    const double w = px(theme_.arrowWidth);
    for (const Body& b : state) {
        if (b.isStatic) continue;
        const Vec2 centre = camera_.toPixel(b.position);
        const Vec2 flipY(1, -1);
        // Momentum is drawn wider, under the velocity arrow, so it shows even where the two coincide.
        if (o.momentum)
            c.arrow(centre, centre + (b.mass * b.velocity).cwiseProduct(flipY) * momentumScale_, 2.2 * w, theme_.momentum);
        if (o.velocity) c.arrow(centre, centre + b.velocity.cwiseProduct(flipY) * velocityScale_, w, theme_.velocity);
        if (o.spin && std::abs(b.angularVelocity) > 1e-9) {
            const double r = camera_.toPixels(boundingRadius(b.shape)) + px(12);
            // Counter-clockwise in the world is counter-clockwise on screen: a negative screen sweep.
            const double sweep = -std::copysign(0.4 * M_PI + 1.1 * M_PI * std::abs(b.angularVelocity) / maxSpin_,
                                                b.angularVelocity);
            c.arcArrow(centre, r, -0.5 * M_PI - 0.5 * sweep, sweep, 0.8 * w, theme_.spin);
        }
    }
    if (o.centreOfMass) {
        double m = 0;
        Vec2 sum = Vec2::Zero();
        for (const Body& b : state)
            if (!b.isStatic) m += b.mass, sum += b.mass * b.position;
        if (m > 0) {
            const Vec2 p = camera_.toPixel(sum / m);
            c.ring(p, px(7), px(2), theme_.centreOfMass);
            c.line(p - Vec2(px(11), 0), p + Vec2(px(11), 0), px(2), theme_.centreOfMass);
            c.line(p - Vec2(0, px(11)), p + Vec2(0, px(11)), px(2), theme_.centreOfMass);
        }
    }
}

void FramePainter::impactOverlays(Drawing& c, double t) const {
    const Overlays& o = settings_.overlays;
    if (!o.contact && !o.normal && !o.impulse) return;
    const double span = animationSpan(settings_, t);
    const double w = px(theme_.arrowWidth);
    const Vec2 flipY(1, -1);
    const auto& all = result_.collisions;
    for (size_t k = 0; k < all.size(); ++k) {
        const CollisionRecord& rec = all[k];
        if (rec.kind == RecordKind::Blow) continue;  // drawn as J by the joint painter
        if (t < rec.time || t >= impactShownUntil(all, rec.time, rec.body1, rec.body2, span)) continue;
        const Vec2 point = rec.impulseCentre;
        const Vec2 p = camera_.toPixel(point);
        const double axis = px(52);
        const double labelSize = px(theme_.labelSize);
        if (o.impulse && impulseScale_ > 0) {
            // Body 1 receives j n, body 2 -j n: equal and opposite, drawn from the contact point.
            const Vec2 J = (rec.impulse * rec.normal).cwiseProduct(flipY) * impulseScale_;
            Rgba faint = theme_.impulse;
            faint.a *= 0.6f;  // under n and p, which are drawn on top
            c.arrow(p, p + J, 1.3 * w, faint);
            c.arrow(p, p - J, 1.3 * w, faint);
            plateText(c, p + J + Vec2(px(6), px(2)), "j n", labelSize, theme_.impulse, theme_.background, pointBox(p + J));
            plateText(c, p - J + Vec2(px(6), px(2)), "−j n", labelSize, theme_.impulse, theme_.background, pointBox(p - J));
        }
        if (o.normal) {
            const Vec2 n = rec.normal.cwiseProduct(flipY), tan = rec.tangent.cwiseProduct(flipY);
            c.line(p - axis * n, p + axis * n, px(1.5), theme_.normal);
            c.arrow(p, p + axis * n, 0.7 * w, theme_.normal);
            c.arrow(p, p + axis * tan, 0.7 * w, theme_.tangent);
            plateText(c, p + (axis + px(8)) * n - Vec2(0.3 * labelSize, 0.6 * labelSize), "n", labelSize, theme_.normal,
                      theme_.background, pointBox(p + axis * n));
            plateText(c, p + (axis + px(8)) * tan - Vec2(0.3 * labelSize, 0.6 * labelSize), "p", labelSize,
                      theme_.tangent, theme_.background, pointBox(p + axis * tan));
        }
        if (o.contact) {
            for (int k = 0; k < rec.pointCount; ++k) {
                const Vec2 q = camera_.toPixel(rec.points[k].point);
                c.disc(q, px(5.5), theme_.background);
                c.disc(q, px(4), theme_.contact);
            }
        }
    }
}

void FramePainter::labels(Drawing& c, const std::vector<Body>& state) const {
    if (!settings_.overlays.labels) return;
    const double size = px(theme_.labelSize);
    const PixelBox frame{0, 0, double(camera_.width), double(camera_.height)};
    for (size_t i = 0; i < state.size(); ++i) {
        const Body& b = state[i];
        LabelLine name{lesson_.names[i], size, theme_.text}, data{"", 0.85 * size, theme_.mutedText};
        if (!b.isStatic) {
            data.utf8 = "m = " + sig3(b.mass) + " kg   |v| = " + sig3(b.velocity.norm()) + " m/s";
            if (result_.models.rotation) data.utf8 += "   ω = " + sig3(b.angularVelocity) + " rad/s";
        }
        LabelRequest r{{name}, Vec2::Zero(), bodyBox(b, int(i)), theme_.background};
        if (!r.names.overlaps(frame)) continue;  // out of view: a label pulled into the frame would name nothing there
        if (!data.utf8.empty()) r.lines.push_back(data);
        const Vec2 s1 = c.measure(name.utf8, size), s2 = data.utf8.empty() ? Vec2(0, 0) : c.measure(data.utf8, data.size);
        const Vec2 block(std::max(s1.x(), s2.x()), s1.y() + s2.y());
        if (b.isStatic) {
            // Named on the part of it in view (a long floor's centre may be far off screen).
            r.names = {std::max(r.names.x0, frame.x0), std::max(r.names.y0, frame.y0), std::min(r.names.x1, frame.x1),
                       std::min(r.names.y1, frame.y1)};
            r.preferred = r.names.centre() - 0.5 * block;
        } else {
            // Above the body, clear of it and of its supports and spin arrow: the label never covers what it names.
            const double reach = camera_.toPixels(boundingRadius(b.shape)) * drawnScale(int(i));
            const double top = std::min(camera_.toPixel(b.position).y() - reach, joints_.supportTop(int(i))) - px(8);
            r.preferred = Vec2(r.names.centre().x() - 0.5 * block.x(), top - block.y() - (settings_.overlays.spin ? px(14) : 0));
        }
        c.label(std::move(r));
    }
}

void FramePainter::readouts(Drawing& c, double t, bool slow, const std::vector<Body>& state) const {
    const double size = px(theme_.readoutSize);
    const double margin = px(18);
    const Role was = c.setRole(Role::Readout);
    std::vector<PixelBox> taken;  // the scale bar (drawn with the grid), the title, each readout placed
    for (size_t k = 0; k < c.items().size(); ++k)
        if (c.roles()[k] == Role::Readout) taken.push_back(itemBounds(c.items()[k]));
    double y = px(10);
    if (!settings_.print) {  // a printed figure has the sheet's title above it
        const Vec2 title = c.measure(lesson_.title, px(theme_.titleSize));
        c.text(Vec2(0.5 * (camera_.width - title.x()), y), lesson_.title, px(theme_.titleSize), theme_.text);
        taken.push_back(PixelBox::at(Vec2(0.5 * (camera_.width - title.x()), y), title));
        y += title.y();
    }
    // The legend of what is not to scale: bodies drawn larger than they are, so that they can be seen.
    std::string enlarged;
    for (size_t i = 0; i < state.size(); ++i)
        if (drawnScale(int(i)) > 1)
            enlarged.append(enlarged.empty() ? "not to scale: " : ", ").append(lesson_.names[i]).append(" drawn ").append(
                sig3(drawnScale(int(i)))).append("× its size");
    if (!enlarged.empty()) {
        const double noteSize = 0.8 * size;
        const Vec2 m = c.measure(enlarged, noteSize);
        c.text(Vec2(0.5 * (camera_.width - m.x()), y), enlarged, noteSize, theme_.mutedText);
        taken.push_back(PixelBox::at(Vec2(0.5 * (camera_.width - m.x()), y), m));
    }
    // Each readout in the first corner of its own that no body reaches: over the whole range in an
    // animation (so it stays put), else in this frame; where it covers least if none is free.
    const std::vector<PixelBox> now = bodyBoxes(state);
    const auto free = [&](std::initializer_list<Corner> order, const Vec2& box, const CornerMargins& m) {
        std::optional<PixelBox> b;
        if (!settings_.still) b = freeCorner(order, box, camera_.width, camera_.height, m, sweptBodies_, taken);
        if (!b) b = freeCorner(order, box, camera_.width, camera_.height, m, now, taken);
        return b;
    };
    const auto place = [&](std::initializer_list<Corner> order, const Vec2& box, const CornerMargins& m) {
        std::optional<PixelBox> b = free(order, box, m);
        if (!b) b = leastCoveredCorner(order, box, camera_.width, camera_.height, m, now, taken);
        taken.push_back(*b);
        return Vec2(b->x0, b->y0);
    };
    const CornerMargins corner{margin, px(10), margin};
    if (settings_.overlays.time) {
        // Slowed K times, frames are 1/(fps K) apart: a decimal more per factor of ten, so the
        // readout still moves from frame to frame.
        const double k = slow ? settings_.slowMotion.value_or(1) : 1;
        std::string s = "t = " + fixed(t, 3 + std::min(3, int(std::ceil(std::log10(k) - 1e-9)))) + " s";
        if (slow) s += "   (slow motion ×1/" + (k == std::round(k) ? fixed(k, 0) : sig3(k)) + ")";
        c.text(place({Corner::TopLeft, Corner::TopRight}, c.measure(s, size), corner), s, size, theme_.text);
    }
    if (settings_.overlays.energy) {
        double ke = 0;
        Vec2 p = Vec2::Zero();
        for (const Body& b : state) ke += kineticEnergy(b, result_.models.rotation), p += momentum(b);
        std::string s = "KE = " + sig3(ke) + " J";
        if (settings_.overlays.potential && hasGravity()) {
            double pe = 0;
            for (const Body& b : state) pe += potentialEnergy(b, lesson_.settings.gravity);
            s += "   PE = m g h = " + sig3(pe) + " J   E = " + sig3(ke + pe) + " J";
        }
        s += "     p = (" + sig3(p.x()) + ", " + sig3(p.y()) + ") kg·m/s";
        c.text(place({Corner::BottomLeft, Corner::BottomRight}, c.measure(s, size), corner), s, size, theme_.text);
    }
    if (settings_.overlays.energyPlot) {
        // The inset in a free corner, shrunk to fit one if it must; else full size where it covers least.
        const auto corners = {Corner::TopRight, Corner::TopLeft, Corner::BottomRight, Corner::BottomLeft};
        const CornerMargins m{px(12), px(40), px(40)};
        bool drawn = false;
        for (double shrink : {1.0, 0.85, 0.7}) {
            const auto inset = insetLayout(c.font(), shrink);
            if (!inset) continue;
            if (const auto b = free(corners, Vec2(inset->first.width, inset->first.height), m)) {
                energyPlot(c, t, Vec2(b->x0, b->y0), inset->first, inset->second);
                drawn = true;
                break;
            }
        }
        if (const auto inset = drawn ? std::nullopt : insetLayout(c.font(), 1.0))
            energyPlot(c, t, place(corners, Vec2(inset->first.width, inset->first.height), m), inset->first, inset->second);
    }
    c.setRole(was);
}

std::optional<std::pair<ChartSettings, ChartLayout>> FramePainter::insetLayout(const FontAtlas& font, double shrink) const {
    // The chart's tick labels (15 px at text scale 1) never below 8 px: a small frame gives the
    // inset more of itself, then drops the title, then the x label, rather than fail or blur.
    const double textScale = std::max(0.8 * px(1), 8.0 / 15.0);
    for (double grow : {1.0, 1.3, 1.6})
        for (int drop = 0; drop < 3; ++drop) {
            ChartSettings cs;
            cs.width = int(shrink * std::min(0.36 * grow, 0.56) * camera_.width);
            cs.height = int(shrink * std::min(0.34 * grow, 0.54) * camera_.height);
            if (drop == 0) cs.title = energyHistory_.size() > 3 ? "energy and momentum" : "kinetic energy and momentum";  // with PE and E
            if (drop < 2) cs.xLabel = "t (s)";
            cs.textScale = textScale;
            try {
                return std::pair{cs, layoutChart(cs, energyHistory_, font)};
            } catch (const RenderError&) {
                // too small for this much: try with less, then larger
            }
        }
    return std::nullopt;  // a frame too small for any inset: none
}

void FramePainter::energyPlot(Drawing& c, double t, const Vec2& origin, const ChartSettings& cs,
                              const ChartLayout& layout) const {
    // On a plate of the background, so bodies behind it do not confuse the curves.
    Rgba plate = theme_.background;
    plate.a = 0.88f;
    c.box(origin + 0.5 * Vec2(cs.width, cs.height), 0.5 * Vec2(cs.width, cs.height), 0, plate);
    std::vector<ChartSeries> sofar = energyHistory_;
    for (ChartSeries& s : sofar) {
        const size_t n = size_t(std::upper_bound(s.x.begin(), s.x.end(), t) - s.x.begin());
        s.x.resize(n), s.y.resize(n);
    }
    drawChart(c, origin, layout, cs, sofar, theme_);
}

}  // namespace impulse
