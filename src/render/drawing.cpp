#include "drawing.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {

ArrowParts arrowParts(const ArrowShape& a) {
    ArrowParts out;
    const Vec2 d = a.b - a.a;
    const double len = d.norm();
    if (len < 1.0) return out;
    const Vec2 u = d / len;
    // The head: about 4.5 line widths long, but never more than 40% of the arrow.
    const double head = std::min(4.5 * a.width + 4.0, 0.4 * len), halfWidth = 0.45 * head;
    const Vec2 base = a.b - head * u;
    out.drawn = true;
    out.shaft = {a.a, base + 0.5 * a.width * u, a.width, a.color};  // into the head, so no gap shows
    out.head = {a.b, base, halfWidth, a.color};
    return out;
}

ArcArrowParts arcArrowParts(const ArcArrowShape& a) {
    ArcArrowParts out;
    if (std::abs(a.sweep) < 1e-3) return out;
    // Leave room for the head at the end of the sweep.
    const double head = 4.5 * a.width + 4.0;
    const double headAngle = std::min(std::abs(a.sweep) * 0.5, head / a.radius) * (a.sweep > 0 ? 1 : -1);
    const double endAngle = a.start + a.sweep, baseAngle = endAngle - headAngle;
    const Vec2 tip = a.c + a.radius * Vec2(std::cos(endAngle), std::sin(endAngle));
    const Vec2 base = a.c + a.radius * Vec2(std::cos(baseAngle), std::sin(baseAngle));
    out.drawn = true;
    out.arcSweep = a.sweep - headAngle;
    out.head = {tip, base, 0.45 * (tip - base).norm(), a.color};
    return out;
}

Drawing::Drawing(int width, int height, const FontAtlas& font) : width_(width), height_(height), font_(font) {}

void Drawing::clear(const Rgba& background) {
    background_ = background;
    items_.clear();
    roles_.clear();
    labels_.clear();
    role_ = Role::Plain;
}

void Drawing::disc(const Vec2& c, double r, const Rgba& color) { push(DiscShape{c, r, color}); }

void Drawing::ring(const Vec2& c, double r, double w, const Rgba& color) { push(RingShape{c, r, w, color}); }

void Drawing::box(const Vec2& c, const Vec2& half, double angle, const Rgba& color) {
    push(BoxShape{c, half, angle, Fill::Solid, 0, color});
}

void Drawing::boxOutline(const Vec2& c, const Vec2& half, double angle, double w, const Rgba& color) {
    push(BoxShape{c, half, angle, Fill::Outline, w, color});
}

void Drawing::hatchedBox(const Vec2& c, const Vec2& half, double angle, double spacing, const Rgba& color) {
    push(BoxShape{c, half, angle, Fill::Hatched, spacing, color});
}

void Drawing::polygon(const Vec2& c, const std::vector<Vec2>& v, double angle, const Rgba& color) {
    push(PolygonShape{c, v, angle, Fill::Solid, 0, color});
}

void Drawing::polygonOutline(const Vec2& c, const std::vector<Vec2>& v, double angle, double w, const Rgba& color) {
    push(PolygonShape{c, v, angle, Fill::Outline, w, color});
}

void Drawing::hatchedPolygon(const Vec2& c, const std::vector<Vec2>& v, double angle, double spacing,
                             const Rgba& color) {
    push(PolygonShape{c, v, angle, Fill::Hatched, spacing, color});
}

void Drawing::line(const Vec2& a, const Vec2& b, double w, const Rgba& color) {
    push(LineShape{a, b, w, color});
}

void Drawing::arrow(const Vec2& a, const Vec2& b, double w, const Rgba& color) {
    if ((b - a).norm() < 1.0) return;
    push(ArrowShape{a, b, w, color});
}

void Drawing::arcArrow(const Vec2& c, double r, double start, double sweep, double w, const Rgba& color) {
    if (std::abs(sweep) < 1e-3) return;
    push(ArcArrowShape{c, r, start, sweep, w, color});
}

void Drawing::triangle(const Vec2& tip, const Vec2& base, double halfWidth, const Rgba& color) {
    if ((tip - base).norm() < 1e-9) return;
    push(TriangleShape{tip, base, halfWidth, color});
}

Vec2 Drawing::measure(const std::string& utf8, double size) const {
    const double scale = size / font_.bakeSize();
    double w = 0;
    for (char32_t cp : decodeUtf8(utf8)) w += font_.glyph(cp).advance * scale;
    return Vec2(w, font_.lineHeight() * scale);
}

void Drawing::text(const Vec2& topLeft, const std::string& utf8, double size, const Rgba& color, double angle) {
    push(TextShape{topLeft, utf8, size, color, angle, measure(utf8, size)});
}

namespace {

struct Extent {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    void add(const Vec2& p, double grow = 0) {
        x0 = std::min(x0, p.x() - grow), y0 = std::min(y0, p.y() - grow);
        x1 = std::max(x1, p.x() + grow), y1 = std::max(y1, p.y() + grow);
    }
};

void addItem(Extent& e, const DrawItem& item) {
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, DiscShape>) e.add(s.c, s.radius);
            else if constexpr (std::is_same_v<T, RingShape>) e.add(s.c, s.radius + 0.5 * s.width);
            else if constexpr (std::is_same_v<T, BoxShape>) {
                const double grow = s.fill == Fill::Outline ? 0.5 * s.weight : 0;
                for (double sx : {-1.0, 1.0})
                    for (double sy : {-1.0, 1.0}) e.add(s.c + turnedOnScreen(Vec2(sx * s.half.x(), sy * s.half.y()), s.angle), grow);
            } else if constexpr (std::is_same_v<T, PolygonShape>) {
                for (const Vec2& v : s.vertices) e.add(s.c + turnedOnScreen(v, s.angle));
            } else if constexpr (std::is_same_v<T, LineShape> || std::is_same_v<T, ArrowShape>) {
                e.add(s.a, 0.5 * s.width), e.add(s.b, 0.5 * s.width);
            } else if constexpr (std::is_same_v<T, ArcArrowShape>) {
                e.add(s.c, s.radius + s.width);  // the whole circle: a little generous, never short
            } else if constexpr (std::is_same_v<T, TriangleShape>) {
                const Vec2 d = s.tip - s.base;
                const Vec2 across = d.norm() > 0 ? Vec2(-d.y(), d.x()) / d.norm() : Vec2(0, 0);
                e.add(s.tip), e.add(s.base + s.halfWidth * across), e.add(s.base - s.halfWidth * across);
            } else {
                for (double fx : {0.0, 1.0})
                    for (double fy : {0.0, 1.0})
                        e.add(s.topLeft + turnedOnScreen(Vec2(fx * s.extent.x(), fy * s.extent.y()), s.angle));
            }
        },
        item);
}

}  // namespace

PixelBox itemBounds(const DrawItem& item) {
    Extent e;
    addItem(e, item);
    return {e.x0, e.y0, e.x1, e.y1};
}

PixelBox Drawing::bounds() const {
    Extent e;
    for (const DrawItem& item : items_) addItem(e, item);
    if (!(e.x1 >= e.x0)) return {0.5 * width_, 0.5 * height_, 0.5 * width_, 0.5 * height_};
    return {std::max(0.0, e.x0), std::max(0.0, e.y0), std::min(double(width_), e.x1), std::min(double(height_), e.y1)};
}

}  // namespace impulse
