#include "label_placer.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {

namespace {

using Polygon2 = std::vector<Vec2>;

// A thick segment: an arrow's shaft or a piece of an arc, `half` px either side of a-b.
struct Segment {
    Vec2 a, b;
    double half;
};

// What a label must not cover (hard) and would rather not cross (soft).
struct Obstacles {
    std::vector<PixelBox> boxes;  // readouts, the inset, labels placed so far
    std::vector<Polygon2> polygons;  // bodies' boxes and polygons, arrow heads
    std::vector<std::pair<Vec2, double>> discs;  // round bodies: centre, radius
    std::vector<Segment> soft;
};

Polygon2 turned(const Vec2& c, const std::vector<Vec2>& local, double angle) {
    Polygon2 out;
    for (const Vec2& v : local) out.push_back(c + turnedOnScreen(v, angle));
    return out;
}

Polygon2 triangleCorners(const TriangleShape& t) {
    const Vec2 d = t.tip - t.base;
    const Vec2 across = d.norm() > 0 ? Vec2(Vec2(-d.y(), d.x()) / d.norm()) : Vec2(0, 0);
    return {t.tip, t.base + t.halfWidth * across, t.base - t.halfWidth * across};
}

// Separating axes (the box's two and the polygon's edge normals): a convex polygon and a
// rectangle overlap unless one of these axes separates their projections.
bool boxHitsPolygon(const PixelBox& b, const Polygon2& p) {
    if (p.empty()) return false;
    double lo = INFINITY, hi = -INFINITY, top = INFINITY, bottom = -INFINITY;
    for (const Vec2& v : p) lo = std::min(lo, v.x()), hi = std::max(hi, v.x()), top = std::min(top, v.y()), bottom = std::max(bottom, v.y());
    if (hi <= b.x0 || lo >= b.x1 || bottom <= b.y0 || top >= b.y1) return false;
    const Vec2 corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
    for (size_t k = 0; k < p.size(); ++k) {
        const Vec2 e = p[(k + 1) % p.size()] - p[k];
        const Vec2 axis(-e.y(), e.x());
        double pMin = INFINITY, pMax = -INFINITY, bMin = INFINITY, bMax = -INFINITY;
        for (const Vec2& v : p) pMin = std::min(pMin, axis.dot(v)), pMax = std::max(pMax, axis.dot(v));
        for (const Vec2& v : corners) bMin = std::min(bMin, axis.dot(v)), bMax = std::max(bMax, axis.dot(v));
        if (pMax <= bMin || bMax <= pMin) return false;
    }
    return true;
}

bool boxHitsDisc(const PixelBox& b, const Vec2& c, double r) {
    const double x = std::clamp(c.x(), b.x0, b.x1), y = std::clamp(c.y(), b.y0, b.y1);
    return (Vec2(x, y) - c).squaredNorm() < r * r;
}

// The segment clipped to the rectangle grown by its half width (Liang-Barsky): any part left
// means the thick segment reaches into the box (its round ends are counted square).
bool boxHitsSegment(const PixelBox& box, const Segment& s) {
    const double x0 = box.x0 - s.half, x1 = box.x1 + s.half, y0 = box.y0 - s.half, y1 = box.y1 + s.half;
    const Vec2 d = s.b - s.a;
    double t0 = 0, t1 = 1;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {s.a.x() - x0, x1 - s.a.x(), s.a.y() - y0, y1 - s.a.y()};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0) {
            if (q[k] < 0) return false;
            continue;
        }
        const double r = q[k] / p[k];
        if (p[k] < 0) t0 = std::max(t0, r);
        else t1 = std::min(t1, r);
        if (t0 > t1) return false;
    }
    return true;
}

Obstacles obstaclesOf(const Drawing& d) {
    Obstacles o;
    const auto& items = d.items();
    const auto& roles = d.roles();
    for (size_t k = 0; k < items.size(); ++k) {
        const DrawItem& item = items[k];
        if (roles[k] == Role::Readout) {
            // A readout's parts inside one already kept (the inset's plate holds its chart) add nothing.
            const PixelBox b = itemBounds(item);
            const bool inside = std::any_of(o.boxes.begin(), o.boxes.end(), [&](const PixelBox& r) {
                return b.x0 >= r.x0 && b.x1 <= r.x1 && b.y0 >= r.y0 && b.y1 <= r.y1;
            });
            if (!inside) o.boxes.push_back(b);
            continue;
        }
        if (roles[k] == Role::Body) {
            if (const auto* s = std::get_if<DiscShape>(&item)) o.discs.push_back({s->c, s->radius});
            else if (const auto* s = std::get_if<RingShape>(&item)) o.discs.push_back({s->c, s->radius + 0.5 * s->width});
            else if (const auto* s = std::get_if<BoxShape>(&item)) {
                const Vec2 h = s->half;
                o.polygons.push_back(turned(s->c, {Vec2(-h.x(), -h.y()), Vec2(h.x(), -h.y()), h, Vec2(-h.x(), h.y())}, s->angle));
            } else if (const auto* s = std::get_if<PolygonShape>(&item)) {
                o.polygons.push_back(turned(s->c, s->vertices, s->angle));
            }
            continue;
        }
        if (const auto* s = std::get_if<ArrowShape>(&item)) {
            const ArrowParts parts = arrowParts(*s);
            if (!parts.drawn) continue;
            o.polygons.push_back(triangleCorners(parts.head));
            o.soft.push_back({parts.shaft.a, parts.shaft.b, 0.5 * parts.shaft.width});
        } else if (const auto* s = std::get_if<ArcArrowShape>(&item)) {
            const ArcArrowParts parts = arcArrowParts(*s);
            if (!parts.drawn) continue;
            o.polygons.push_back(triangleCorners(parts.head));
            const int pieces = std::max(2, int(std::ceil(std::abs(parts.arcSweep) / (M_PI / 12))));
            for (int j = 0; j < pieces; ++j) {
                const double a0 = s->start + parts.arcSweep * j / pieces, a1 = s->start + parts.arcSweep * (j + 1) / pieces;
                o.soft.push_back({s->c + s->radius * Vec2(std::cos(a0), std::sin(a0)),
                                  s->c + s->radius * Vec2(std::cos(a1), std::sin(a1)), 0.5 * s->width});
            }
        }
    }
    return o;
}

struct Cost {
    int hard = 0, soft = 0;
};

Cost costAt(const PixelBox& b, const Obstacles& o, const Drawing& d) {
    Cost c;
    if (b.x0 < 0 || b.y0 < 0 || b.x1 > d.width() || b.y1 > d.height()) ++c.hard;  // off the frame
    for (const PixelBox& r : o.boxes) c.hard += r.overlaps(b);
    for (const Polygon2& p : o.polygons) c.hard += boxHitsPolygon(b, p);
    for (const auto& [centre, r] : o.discs) c.hard += boxHitsDisc(b, centre, r);
    for (const Segment& s : o.soft) c.soft += boxHitsSegment(b, s);
    return c;
}

// The label's block: each line's size, the whole block's width and height.
struct Block {
    std::vector<Vec2> sizes;
    Vec2 size = Vec2::Zero();
};

Block blockOf(const Drawing& d, const LabelRequest& r) {
    Block b;
    for (const LabelLine& l : r.lines) {
        b.sizes.push_back(d.measure(l.utf8, l.size));
        b.size = Vec2(std::max(b.size.x(), b.sizes.back().x()), b.size.y() + b.sizes.back().y());
    }
    return b;
}

// The plate around a block at `topLeft`: 3 px either side, 1 above and below (as plates always were).
PixelBox plateBox(const Vec2& topLeft, const Vec2& size) {
    return {topLeft.x() - 3, topLeft.y() - 1, topLeft.x() + size.x() + 3, topLeft.y() + size.y() + 1};
}

// Where the label's top-left goes to sit beyond `names` in direction u, `gap` px clear of it:
// the ray from the centre leaves the box grown by the label's half size at distance t.
Vec2 besideAlong(const PixelBox& names, const Vec2& size, const Vec2& u, double gap) {
    const Vec2 half = 0.5 * Vec2(names.width() + size.x() + 6, names.height() + size.y() + 2);
    const double tx = std::abs(u.x()) > 1e-9 ? half.x() / std::abs(u.x()) : INFINITY;
    const double ty = std::abs(u.y()) > 1e-9 ? half.y() / std::abs(u.y()) : INFINITY;
    return names.centre() + (std::min(tx, ty) + gap) * u - 0.5 * size;
}

double gapBetween(const PixelBox& a, const PixelBox& b) {
    const double dx = std::max({0.0, a.x0 - b.x1, b.x0 - a.x1}), dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
    return std::hypot(dx, dy);
}

Vec2 nearestIn(const PixelBox& b, const Vec2& p) { return Vec2(std::clamp(p.x(), b.x0, b.x1), std::clamp(p.y(), b.y0, b.y1)); }

Vec2 placeOne(const Drawing& d, const LabelRequest& r, const Block& block, const Obstacles& o, double scale) {
    const Vec2 toward = r.preferred + 0.5 * block.size - r.names.centre();
    const double start = toward.norm() > 1e-9 ? std::atan2(toward.y(), toward.x()) : -0.5 * M_PI;
    constexpr int kDirections = 16, kRings = 24;
    std::vector<Vec2> candidates{r.preferred};
    for (int ring = 0; ring < kRings; ++ring)
        for (int k = 0; k < kDirections; ++k) {
            // The painter's side first, then alternately either side of it.
            const int step = (k + 1) / 2 * (k % 2 ? 1 : -1);
            const double a = start + step * 2 * M_PI / kDirections;
            // Rings further apart the further out: the last is about a frame's height away at 720 lines.
            const double gap = scale * 4 + ring * (1 + ring / 6.0) * std::max(0.6 * block.size.y(), 8 * scale);
            candidates.push_back(besideAlong(r.names, block.size, Vec2(std::cos(a), std::sin(a)), gap));
        }
    Vec2 bestFree = r.preferred, bestAny = r.preferred;
    Cost free{1 << 20, 1 << 20}, any{1 << 20, 1 << 20};
    bool haveFree = false;
    for (const Vec2& c : candidates) {
        const Cost cost = costAt(plateBox(c, block.size), o, d);
        if (cost.hard == 0 && cost.soft == 0) return c;
        if (cost.hard == 0 && (!haveFree || cost.soft < free.soft)) haveFree = true, free = cost, bestFree = c;
        if (cost.hard < any.hard || (cost.hard == any.hard && cost.soft < any.soft)) any = cost, bestAny = c;
    }
    return haveFree ? bestFree : bestAny;
}

}  // namespace

void placeLabels(Drawing& d, const LabelPlacement& settings) {
    const std::vector<LabelRequest> requests = d.takeLabelRequests();
    if (requests.empty()) return;
    Obstacles o = settings.place ? obstaclesOf(d) : Obstacles{};
    const Role was = d.setRole(Role::Label);
    for (const LabelRequest& r : requests) {
        const Block block = blockOf(d, r);
        const Vec2 at = settings.place ? placeOne(d, r, block, o, settings.scale) : r.preferred;
        const PixelBox plate = plateBox(at, block.size);
        // Moved away from what it names: a leader line from the plate's nearest point to it.
        if (settings.place && gapBetween(plate, r.names) > 14 * settings.scale) {
            const Vec2 to = nearestIn(r.names, plate.centre());
            const Vec2 from = nearestIn(plate, to);
            Rgba c = r.lines.front().color;
            c.a *= 0.7f;
            d.line(from, to, 1.2 * settings.scale, c);
        }
        Rgba plateColor = r.plate;
        plateColor.a = 0.78f;
        d.box(plate.centre(), 0.5 * Vec2(plate.width(), plate.height()), 0, plateColor);
        double y = at.y();
        for (size_t k = 0; k < r.lines.size(); ++k) {
            d.text(Vec2(at.x() + 0.5 * (block.size.x() - block.sizes[k].x()), y), r.lines[k].utf8, r.lines[k].size,
                   r.lines[k].color);
            y += block.sizes[k].y();
        }
        // Later labels keep 2 px clear of this one.
        o.boxes.push_back({plate.x0 - 2, plate.y0 - 2, plate.x1 + 2, plate.y1 + 2});
    }
    d.setRole(was);
}

}  // namespace impulse
