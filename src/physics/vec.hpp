// Planar vector math for the impulse solver.
//
// Conventions of the whole physics core, stated once:
//  - SI units: metres, seconds, kilograms, radians (degrees exist only in lesson files);
//  - angles counter-clockwise, angular velocity about +z (counter-clockwise positive);
//  - a contact normal n points from body 1 to body 2; body 1 receives the impulse +j n,
//    body 2 receives -j n, so j < 0 for approaching bodies (the lecture's sign convention).
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace impulse {

using Vec2 = Eigen::Vector2d;

// z-component of the 3D cross product (a.x, a.y, 0) x (b.x, b.y, 0).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// (0, 0, w) x (r.x, r.y, 0): the velocity of a point at arm r on a body spinning at w.
inline Vec2 cross(double w, const Vec2& r) { return Vec2(-w * r.y(), w * r.x()); }

// The lecture's perpendicular p = n rotated +90 degrees.
inline Vec2 perp(const Vec2& n) { return Vec2(-n.y(), n.x()); }

inline Vec2 rotate(const Vec2& v, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// A rotation whose cosine and sine are computed once, for code that turns many vectors by one
// angle. apply() gives the same bits as rotate(v, angle), applyInverse() as rotate(v, -angle).
struct Rotation {
    double c = 1, s = 0;
    explicit Rotation(double angle) : c(std::cos(angle)), s(std::sin(angle)) {}
    Vec2 apply(const Vec2& v) const { return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y()); }
    Vec2 applyInverse(const Vec2& v) const { return Vec2(c * v.x() + s * v.y(), -s * v.x() + c * v.y()); }
};

}  // namespace impulse
