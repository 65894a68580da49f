// One frame described once, as plain data: the shapes, arrows and texts a painter draws, in
// pixel coordinates (y down, origin top-left) and in drawing order. The OpenGL canvas draws a
// Drawing (canvas.hpp); the vector writers write it as SVG or PDF (svg_writer.hpp,
// pdf_writer.hpp). Painters draw into a Drawing with the canvas's own method names, so the
// picture cannot drift apart between the back ends: both read the same list.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "font_atlas.hpp"
#include "physics/vec.hpp"

namespace impulse {

struct Rgba {
    float r = 0, g = 0, b = 0, a = 1;  // straight alpha, 0..1
};

// How a box or polygon is painted: filled, as an outline of `weight` px (a box's centred on its
// edge, a polygon's inside it), or hatched (a static body) with stripes every `weight` px.
enum class Fill { Solid, Outline, Hatched };

// Hatching: the stripes are at full colour over half of each period along x + y (in the shape's
// own frame), and at this fraction of the colour's alpha in the other half.
constexpr double kHatchGap = 0.45;

struct DiscShape {
    Vec2 c;
    double radius;
    Rgba color;
};
struct RingShape {  // a circle of `radius`, a line `width` px wide centred on it
    Vec2 c;
    double radius, width;
    Rgba color;
};
struct BoxShape {
    Vec2 c, half;
    double angle;   // radians clockwise on screen
    Fill fill;
    double weight;  // outline width or hatch spacing, px
    Rgba color;
};
struct PolygonShape {  // convex; vertices in px relative to c before the turn by `angle`
    Vec2 c;
    std::vector<Vec2> vertices;
    double angle;
    Fill fill;
    double weight;
    Rgba color;
};
struct LineShape {  // round caps
    Vec2 a, b;
    double width;
    Rgba color;
};
struct ArrowShape {  // shaft from a, head at b
    Vec2 a, b;
    double width;
    Rgba color;
};
struct ArcArrowShape {  // around c from screen angle `start`, sweeping `sweep` (rad), head at the end
    Vec2 c;
    double radius, start, sweep, width;
    Rgba color;
};
struct TriangleShape {  // isosceles: apex at tip, base centred on `base`
    Vec2 tip, base;
    double halfWidth;
    Rgba color;
};
struct TextShape {
    Vec2 topLeft;
    std::string utf8;
    double size;   // px height of the font's em
    Rgba color;
    double angle;  // radians clockwise on screen about topLeft
    Vec2 extent;   // width and height as measured with the font atlas
};

using DrawItem = std::variant<DiscShape, RingShape, BoxShape, PolygonShape, LineShape, ArrowShape, ArcArrowShape,
                              TriangleShape, TextShape>;

// An arrow as drawn: its shaft (a line) and its head (a triangle). `drawn` is false for an
// arrow shorter than a pixel.
struct ArrowParts {
    bool drawn = false;
    LineShape shaft;
    TriangleShape head;
};
ArrowParts arrowParts(const ArrowShape& a);

// An arc arrow as drawn: the arc from `start` over `arcSweep` (short of the full sweep by the
// head's length) and the head. `drawn` is false for a sweep under a milliradian.
struct ArcArrowParts {
    bool drawn = false;
    double arcSweep = 0;
    TriangleShape head;
};
ArcArrowParts arcArrowParts(const ArcArrowShape& a);

// v turned by `angle` (radians clockwise on screen, y down), as the canvas turns a shape.
inline Vec2 turnedOnScreen(const Vec2& v, double angle) {
    return Vec2(std::cos(angle) * v.x() - std::sin(angle) * v.y(), std::sin(angle) * v.x() + std::cos(angle) * v.y());
}

// A screen-aligned rectangle, px.
struct PixelBox {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
    Vec2 centre() const { return Vec2(0.5 * (x0 + x1), 0.5 * (y0 + y1)); }
    bool overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    static PixelBox at(const Vec2& topLeft, const Vec2& size) {
        return {topLeft.x(), topLeft.y(), topLeft.x() + size.x(), topLeft.y() + size.y()};
    }
};

// What an item is in the figure, for what reads the drawing back (the label placer, the tests):
// a body's shape, a placed label (its plate, text and leader line), a readout or inset, or the
// rest (grid, overlays, joints). The back ends draw every role alike.
enum class Role : unsigned char { Plain, Body, Label, Readout };

// A label asked for by a painter and placed once the frame is drawn (label_placer.hpp): lines of
// text centred on each other on a plate of the background, kept off bodies, arrow heads, readouts
// and other labels.
struct LabelLine {
    std::string utf8;
    double size;  // px height of the em
    Rgba color;
};
struct LabelRequest {
    std::vector<LabelLine> lines;
    Vec2 preferred;  // top-left where the painter would put it (drawn there when it is free)
    PixelBox names;  // the point or box it belongs to: positions are tried around it, a leader line runs to it
    Rgba plate;
};

// An item's own screen bounding box (unclipped).
PixelBox itemBounds(const DrawItem& item);

class Drawing {
public:
    // `font` measures text (its glyph advances: no GL needed) and must outlive the drawing.
    Drawing(int width, int height, const FontAtlas& font);

    // The drawing methods of the canvas, with the same meaning (canvas.hpp draws them).
    void clear(const Rgba& background);
    void disc(const Vec2& c, double radius, const Rgba& color);
    void ring(const Vec2& c, double radius, double width, const Rgba& color);
    // angle: radians clockwise on screen (the y axis points down).
    void box(const Vec2& c, const Vec2& half, double angle, const Rgba& color);
    void boxOutline(const Vec2& c, const Vec2& half, double angle, double width, const Rgba& color);
    void hatchedBox(const Vec2& c, const Vec2& half, double angle, double spacing, const Rgba& color);
    // A convex polygon about c: `vertices` in pixels relative to c before the turn by `angle` (either
    // winding). Its outline lies inside the edge, as a box's does.
    void polygon(const Vec2& c, const std::vector<Vec2>& vertices, double angle, const Rgba& color);
    void polygonOutline(const Vec2& c, const std::vector<Vec2>& vertices, double angle, double width, const Rgba& color);
    void hatchedPolygon(const Vec2& c, const std::vector<Vec2>& vertices, double angle, double spacing, const Rgba& color);
    void line(const Vec2& a, const Vec2& b, double width, const Rgba& color);
    // A shaft from a to b with a head at b; nothing if shorter than a pixel.
    void arrow(const Vec2& a, const Vec2& b, double width, const Rgba& color);
    // A circular arc around c from screen angle `start` sweeping `sweep` (rad), with a head at
    // its end (for angular velocity).
    void arcArrow(const Vec2& c, double radius, double start, double sweep, double width, const Rgba& color);
    // A filled isosceles triangle with its apex at `tip` and its base centred on `base` (a pin's
    // support).
    void triangle(const Vec2& tip, const Vec2& base, double halfWidth, const Rgba& color);
    // Text with its top-left at `topLeft` (pixels), `size` = pixel height of the font's em.
    // `angle` turns it about that corner (radians clockwise on screen: -pi/2 reads upwards, for
    // a chart's y label, and `topLeft` is then the bottom-left of the turned text).
    void text(const Vec2& topLeft, const std::string& utf8, double size, const Rgba& color, double angle = 0);
    // A label to place after everything else is drawn (label_placer.hpp); not an item until then.
    void label(LabelRequest request) { labels_.push_back(std::move(request)); }
    // The role of the items drawn from now on (Plain after clear()); returns the previous one.
    Role setRole(Role role) {
        const Role was = role_;
        role_ = role;
        return was;
    }
    // Width and height of text as text() would draw it.
    Vec2 measure(const std::string& utf8, double size) const;
    const FontAtlas& font() const { return font_; }

    int width() const { return width_; }
    int height() const { return height_; }
    const Rgba& background() const { return background_; }
    const std::vector<DrawItem>& items() const { return items_; }
    const std::vector<Role>& roles() const { return roles_; }  // one per item
    std::vector<DrawItem>& mutableItems() { return items_; }     // for passes over the finished frame
    const std::vector<LabelRequest>& labelRequests() const { return labels_; }
    std::vector<LabelRequest> takeLabelRequests() { return std::exchange(labels_, {}); }

    // The screen box around everything drawn (each item's own bounding box), within the frame;
    // an empty box at the centre if nothing is drawn.
    PixelBox bounds() const;

private:
    int width_, height_;
    const FontAtlas& font_;
    Rgba background_;
    std::vector<DrawItem> items_;
    std::vector<Role> roles_;
    Role role_ = Role::Plain;
    std::vector<LabelRequest> labels_;
    template <class Shape> void push(Shape&& s) {
        items_.emplace_back(std::forward<Shape>(s));
        roles_.push_back(role_);
    }
};

}  // namespace impulse
