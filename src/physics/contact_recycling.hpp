// Contact recycling (Box2D v3's, in physics_world.c): a resting pair of polygons keeps the
// manifold that the full collision (SAT and clipping) found, carried on with the two bodies, for
// as long as they have moved by less than a set distance relative to each other since then.
//
// The manifold is kept in the bodies' own frames: the normal in the frame of the body whose face
// it is, each point as an anchor on each body. Carried on, the normal turns with its face, the
// points move with the bodies, and each point's separation changes by how far its two anchors
// have moved apart along the normal: the update the sub-steps make within a step (Box2D v3's
// "keep anchors but update separation, same as sub-stepping"), made across steps. What it leaves
// out is how the clipped points would have slid along the faces, which is at most the relative
// motion allowed; the pair gets a full collision again once that is used up.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "manifold.hpp"
#include "vec.hpp"

namespace impulse {

// A body's place at an instant: where its centre is and how it is turned.
struct Pose {
    Vec2 position = Vec2::Zero();
    double angle = 0;  // rad
    Rotation turn{0.0};  // of angle
};

// A manifold from the full collision, kept in the two bodies' frames, with the bodies' relative
// pose it was found at.
struct KeptManifold {
    std::uint64_t id = 0;          // the keeper's number for it (0: none), to tell copies of it apart
    Vec2 normal = Vec2(1, 0);      // in the frame of the body whose face it is (normalOnBody2)
    std::array<Vec2, 2> anchor1{}, anchor2{};  // each point in body 1's and in body 2's frame
    std::array<double, 2> separation{};        // each point's, as found
    double manifoldSeparation = 0;             // the manifold's smallest separation, as found
    int pointCount = 0;                        // 0: nothing kept (a pair that is not two polygons, or new)
    std::array<ContactFeature, 2> feature{};   // which corners meet, as found
    bool faceNormalOfBody1 = false, faceNormalOfBody2 = false;
    // The normal is a face normal of body 2 only (else it turns with body 1).
    bool normalOnBody2() const { return !faceNormalOfBody1 && faceNormalOfBody2; }
    Vec2 relativePosition = Vec2::Zero();      // body 2's centre in body 1's frame, then
    double relativeAngle = 0;                  // body 2's angle less body 1's, then (rad)
};

// Keeps m, found with the bodies at these poses.
KeptManifold keepManifold(const Manifold& m, const Pose& body1, const Pose& body2);

// Whether body 2 has moved relative to body 1, since the manifold was found, by less than
// `limit` (m): the distance its centre moved in body 1's frame plus `extent` (m, the larger
// moving body's bounding radius) times the relative turn, a bound on how far any point of it
// moved, as in Box2D v3. False for NaN and when nothing is kept.
inline bool withinRecycleLimit(const KeptManifold& k, const Pose& body1, const Pose& body2, double extent, double limit) {
    if (k.pointCount == 0) return false;  // nothing kept
    // moved < limit, without a square root: the turn's share first, then the centre's distance.
    const double turned = extent * std::abs(body2.angle - body1.angle - k.relativeAngle);
    if (!(turned < limit)) return false;  // NaN included
    // body1.turn.applyInverse(body2.position - body1.position) - k.relativePosition, and its
    // squared norm, coordinate by coordinate (the same sums: see carriedPoint).
    const double dx = body2.position.x() - body1.position.x(), dy = body2.position.y() - body1.position.y();
    const double shiftX = (body1.turn.c * dx + body1.turn.s * dy) - k.relativePosition.x();
    const double shiftY = (-body1.turn.s * dx + body1.turn.c * dy) - k.relativePosition.y();
    return shiftX * shiftX + shiftY * shiftY < (limit - turned) * (limit - turned);
}

// The kept normal, turned with the face it belongs to.
inline Vec2 carriedNormal(const KeptManifold& k, const Pose& body1, const Pose& body2) {
    return (k.normalOnBody2() ? body2.turn : body1.turn).apply(k.normal);
}

// Kept point i carried on: its two anchors, found at one place, now apart by how the bodies
// moved; the point (x, y) is midway between them, and its separation has changed by how far
// apart they moved along the (carried) normal.
// Written coordinate by coordinate, the same sums as Rotation::apply, Vec2's + and - and dot
// (so the same bits): built as Vec2s from two halves, then read whole, the compiler spilled
// them to the stack and stalled on reading back what it had just written in two (pyramid-20's
// narrow phase went from 21 us to 33 with an unrelated change that moved its registers).
inline void carriedPoint(const KeptManifold& k, int i, const Pose& body1, const Pose& body2, const Vec2& normal,
                         double& x, double& y, double& separation) {
    const double a1x = k.anchor1[i].x(), a1y = k.anchor1[i].y(), a2x = k.anchor2[i].x(), a2y = k.anchor2[i].y();
    const double on1x = body1.position.x() + (body1.turn.c * a1x - body1.turn.s * a1y);
    const double on1y = body1.position.y() + (body1.turn.s * a1x + body1.turn.c * a1y);
    const double on2x = body2.position.x() + (body2.turn.c * a2x - body2.turn.s * a2y);
    const double on2y = body2.position.y() + (body2.turn.s * a2x + body2.turn.c * a2y);
    const double apartX = on2x - on1x, apartY = on2y - on1y;
    x = on1x + 0.5 * apartX;
    y = on1y + 0.5 * apartY;
    separation = k.separation[i] + (apartX * normal.x() + apartY * normal.y());
}

// The kept manifold carried on to the bodies' poses now, into `out`; false (out untouched) when
// it may not be (withinRecycleLimit). (Inline: it runs for every resting pair of every step, and
// its caller's poses are at hand.)
inline bool recycleManifold(const KeptManifold& k, const Pose& body1, const Pose& body2, double extent, double limit,
                            Manifold& m) {
    if (!withinRecycleLimit(k, body1, body2, extent, limit)) return false;
    m.normal = carriedNormal(k, body1, body2);
    m.pointCount = k.pointCount;
    m.faceNormalOfBody1 = k.faceNormalOfBody1;
    m.faceNormalOfBody2 = k.faceNormalOfBody2;
    m.part1 = m.part2 = -1;
    double change = INFINITY;  // the least change of a point's separation
    for (int i = 0; i < k.pointCount; ++i) {
        ContactPoint& p = m.points[i];
        double x, y;
        carriedPoint(k, i, body1, body2, m.normal, x, y, p.separation);
        p.point = Vec2(x, y);
        p.feature = k.feature[i];
        change = std::min(change, p.separation - k.separation[i]);
    }
    m.separation = k.manifoldSeparation + change;
    return true;
}

}  // namespace impulse
