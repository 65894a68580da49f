// A box or convex polygon turned into world coordinates, and the contact of two of them.
//
// collide() builds each body's world polygon (a sine, a cosine and a turn of every vertex and
// normal) for every pair it is asked about; the stepped solver builds each body's once per step
// (worldPolygon) and collides the cached polygons (collidePolygons): the same arithmetic in the
// same order, so the same bits as collide() on the same two bodies.
#pragma once

#include <array>

#include "body.hpp"
#include "manifold.hpp"

namespace impulse {

// A box is its 4-vertex polygon, with the exact axis normals (0, -1), (1, 0), (0, 1), (-1, 0).
struct WorldPolygon {
    std::array<Vec2, Polygon::kMaxVertices> vertex;  // world, counter-clockwise (see collide.hpp)
    std::array<Vec2, Polygon::kMaxVertices> normal;  // world outward normal of edge k (v_k -> v_k+1)
    int count = 0;
    Vec2 centre;
};

// True for the shapes a WorldPolygon describes: a box or a convex polygon (not a compound).
inline bool isConvexPolygon(const Shape& shape) { return isBox(shape) || isPolygon(shape); }

// The body's box or polygon in world coordinates, turned by `turn` (Rotation(body.angle)).
WorldPolygon worldPolygon(const Body& body, const Rotation& turn);
inline WorldPolygon worldPolygon(const Body& body) { return worldPolygon(body, Rotation(body.angle)); }

// Two boxes or convex polygons: SAT for the reference face, the incident edge clipped to its side
// planes (Box2D's b2ClipPolygons), 1 or 2 points; the normal from a to b. `tolerance` as collide's.
Manifold collidePolygons(const WorldPolygon& a, const WorldPolygon& b, double tolerance);

}  // namespace impulse
