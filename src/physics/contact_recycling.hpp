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

#include <array>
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
    bool valid = false;            // false: nothing kept (a pair that is not two polygons, or new)
    std::uint64_t id = 0;          // the keeper's number for it (0: none), to tell copies of it apart
    bool normalOnBody2 = false;    // the normal is a face normal of body 2 (else of body 1)
    Vec2 normal = Vec2(1, 0);      // in that body's frame
    std::array<Vec2, 2> anchor1{}, anchor2{};  // each point in body 1's and in body 2's frame
    std::array<double, 2> separation{};        // each point's, as found
    double manifoldSeparation = 0;             // the manifold's smallest separation, as found
    int pointCount = 0;
    std::array<ContactFeature, 2> feature{};   // which corners meet, as found
    bool faceNormalOfBody1 = false, faceNormalOfBody2 = false;
    Vec2 relativePosition = Vec2::Zero();      // body 2's centre in body 1's frame, then
    double relativeAngle = 0;                  // body 2's angle less body 1's, then (rad)
};

// Keeps m, found with the bodies at these poses.
KeptManifold keepManifold(const Manifold& m, const Pose& body1, const Pose& body2);

// The kept manifold carried on to the bodies' poses now, into `out`; false (out untouched) when
// body 2 has moved relative to body 1, since the manifold was found, by `limit` or more (m): the
// distance its centre moved in body 1's frame plus `extent` (m, the larger moving body's bounding
// radius) times the relative turn, a bound on how far any point of it moved, as in Box2D v3.
bool recycleManifold(const KeptManifold& kept, const Pose& body1, const Pose& body2, double extent, double limit,
                     Manifold& out);

}  // namespace impulse
