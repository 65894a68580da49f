#include "collide.hpp"

#include <algorithm>
#include <cmath>

#include "compound.hpp"
#include "world_polygon.hpp"

namespace impulse {
namespace {

// Two boxes or convex polygons (world_polygon.hpp).
Manifold collideConvex(const Body& a, const Body& b, double tolerance) {
    return collidePolygons(worldPolygon(a), worldPolygon(b), tolerance);
}

// Circle (body c) against box (body b). The normal returned points from the box to the circle.
Manifold collideCircleBox(const Body& c, const Body& b) {
    const double r = std::get<Circle>(c.shape).radius;
    const Vec2 h = std::get<Box>(b.shape).halfExtents();
    const Rotation turn(b.angle);
    const Vec2 local = turn.applyInverse(c.position - b.position);  // circle centre in the box frame
    const Vec2 q = local.cwiseMax(-h).cwiseMin(h);                  // closest point of the box
    Manifold m;
    m.pointCount = 1;
    ContactPoint& p = m.points[0];
    Vec2 nLocal, surface;
    if (local != q) {
        // Centre outside the box: the closest point is on a face, or a corner when both clamp.
        const Vec2 d = local - q;
        const double dist = d.norm();
        nLocal = d / dist;
        surface = q;
        m.separation = dist - r;
        const bool clampedX = std::abs(local.x()) > h.x(), clampedY = std::abs(local.y()) > h.y();
        p.feature = (clampedX && clampedY) ? ContactFeature::CircleOnCorner : ContactFeature::CircleOnFace;
    } else {
        // Centre inside the box (deep overlap): push out through the nearest face.
        const double dx = h.x() - std::abs(local.x()), dy = h.y() - std::abs(local.y());
        if (dx <= dy) {
            nLocal = Vec2(local.x() >= 0 ? 1.0 : -1.0, 0.0);
            surface = Vec2(nLocal.x() * h.x(), local.y());
            m.separation = -dx - r;
        } else {
            nLocal = Vec2(0.0, local.y() >= 0 ? 1.0 : -1.0);
            surface = Vec2(local.x(), nLocal.y() * h.y());
            m.separation = -dy - r;
        }
        p.feature = ContactFeature::CircleOnFace;
    }
    m.normal = turn.apply(nLocal);
    const Vec2 surfaceWorld = b.position + turn.apply(surface);
    p.point = surfaceWorld + 0.5 * m.separation * m.normal;
    p.separation = m.separation;
    return m;
}

// Circle (body c) against a convex polygon (body p), Box2D's b2CollidePolygonAndCircle: the face
// whose line the centre is farthest outside of holds the nearest point (or one of its two ends is
// it: every other face's separation is at most the larger of those two faces'), so outside the
// polygon the separation is the exact distance less r. The normal points from the polygon to the
// circle.
Manifold collideCirclePolygon(const Body& c, const Body& p) {
    const double r = std::get<Circle>(c.shape).radius;
    const Polygon& poly = std::get<Polygon>(p.shape);
    const auto& v = poly.vertices();
    const auto& normals = poly.normals();
    const int n = poly.count();
    const Rotation turn(p.angle);
    const Vec2 local = turn.applyInverse(c.position - p.position);  // circle centre in the polygon frame
    int face = 0;
    double s = -INFINITY;
    for (int k = 0; k < n; ++k) {
        const double sk = normals[k].dot(local - v[k]);
        if (sk > s) s = sk, face = k;
    }
    const Vec2 v1 = v[face], v2 = v[(face + 1) % n];
    Manifold m;
    m.pointCount = 1;
    ContactPoint& pt = m.points[0];
    Vec2 nLocal, surface;
    auto onCorner = [&](const Vec2& corner) {
        const Vec2 d = local - corner;
        const double dist = d.norm();
        nLocal = d / dist;
        surface = corner;
        m.separation = dist - r;
        pt.feature = ContactFeature::CircleOnCorner;
    };
    if (s > 0 && (local - v1).dot(v2 - v1) < 0) onCorner(v1);
    else if (s > 0 && (local - v2).dot(v1 - v2) < 0) onCorner(v2);
    else {
        // Over the face, or inside the polygon (deep overlap): out through the face.
        nLocal = normals[face];
        surface = local - s * nLocal;
        m.separation = s - r;
        pt.feature = ContactFeature::CircleOnFace;
    }
    m.normal = turn.apply(nLocal);
    pt.point = p.position + turn.apply(surface) + 0.5 * m.separation * m.normal;
    pt.separation = m.separation;
    return m;
}

// A circle against a box or a polygon; the normal points from that body to the circle.
Manifold collideCircleConvex(const Body& c, const Body& other) {
    return isBox(other.shape) ? collideCircleBox(c, other) : collideCirclePolygon(c, other);
}

Manifold collideCircles(const Body& a, const Body& b) {
    const double ra = std::get<Circle>(a.shape).radius, rb = std::get<Circle>(b.shape).radius;
    const Vec2 d = b.position - a.position;
    const double dist = d.norm();
    Manifold m;
    // Coincident centres have no line of centres; +x is a deterministic choice.
    m.normal = dist > 0 ? Vec2(d / dist) : Vec2(1.0, 0.0);
    m.separation = dist - ra - rb;
    m.pointCount = 1;
    m.points[0].point = a.position + m.normal * (ra + 0.5 * m.separation);
    m.points[0].separation = m.separation;
    m.points[0].feature = ContactFeature::CircleCircle;
    return m;
}

}  // namespace

Manifold collide(const Body& a, const Body& b, double tolerance) {
    if (isCompound(a.shape) || isCompound(b.shape)) return collideCompound(a, b, tolerance);
    const bool ca = isCircle(a.shape), cb = isCircle(b.shape);
    if (ca && cb) return collideCircles(a, b);
    if (!ca && !cb) return collideConvex(a, b, tolerance);
    if (ca) {  // circle is body 1: flip the box-to-circle normal so it points from 1 to 2
        Manifold m = collideCircleConvex(a, b);
        m.normal = -m.normal;
        m.faceNormalOfBody2 = m.points[0].feature == ContactFeature::CircleOnFace;
        return m;
    }
    Manifold m = collideCircleConvex(b, a);
    m.faceNormalOfBody1 = m.points[0].feature == ContactFeature::CircleOnFace;
    return m;
}

double separation(const Body& a, const Body& b) { return collide(a, b, 0.0).separation; }

}  // namespace impulse
