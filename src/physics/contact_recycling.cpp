#include "contact_recycling.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {

KeptManifold keepManifold(const Manifold& m, const Pose& body1, const Pose& body2) {
    KeptManifold k;
    k.valid = m.pointCount > 0;
    // A face normal turns with its face: kept in the frame of the body whose face it is.
    k.normalOnBody2 = !m.faceNormalOfBody1 && m.faceNormalOfBody2;
    k.normal = (k.normalOnBody2 ? body2.turn : body1.turn).applyInverse(m.normal);
    k.pointCount = m.pointCount;
    for (int i = 0; i < m.pointCount; ++i) {
        const ContactPoint& p = m.points[i];
        k.anchor1[i] = body1.turn.applyInverse(Vec2(p.point - body1.position));
        k.anchor2[i] = body2.turn.applyInverse(Vec2(p.point - body2.position));
        k.separation[i] = p.separation;
        k.feature[i] = p.feature;
    }
    k.manifoldSeparation = m.separation;
    k.faceNormalOfBody1 = m.faceNormalOfBody1;
    k.faceNormalOfBody2 = m.faceNormalOfBody2;
    k.relativePosition = body1.turn.applyInverse(Vec2(body2.position - body1.position));
    k.relativeAngle = body2.angle - body1.angle;
    return k;
}

bool recycleManifold(const KeptManifold& k, const Pose& body1, const Pose& body2, double extent, double limit,
                     Manifold& m) {
    if (!k.valid) return false;
    // moved < limit, without a square root: the turn's share first, then the centre's distance.
    const double turned = extent * std::abs(body2.angle - body1.angle - k.relativeAngle);
    if (!(turned < limit)) return false;  // NaN included
    const Vec2 shift = body1.turn.applyInverse(Vec2(body2.position - body1.position)) - k.relativePosition;
    if (!(shift.squaredNorm() < (limit - turned) * (limit - turned))) return false;
    m.normal = (k.normalOnBody2 ? body2.turn : body1.turn).apply(k.normal);
    m.pointCount = k.pointCount;
    m.faceNormalOfBody1 = k.faceNormalOfBody1;
    m.faceNormalOfBody2 = k.faceNormalOfBody2;
    m.part1 = m.part2 = -1;
    double change = INFINITY;  // the least change of a point's separation
    for (int i = 0; i < k.pointCount; ++i) {
        // The point's two anchors, found at one place, now apart by how the bodies moved.
        const Vec2 on1 = body1.position + body1.turn.apply(k.anchor1[i]);
        const Vec2 on2 = body2.position + body2.turn.apply(k.anchor2[i]);
        const Vec2 apart = on2 - on1;
        ContactPoint& p = m.points[i];
        p.point = on1 + 0.5 * apart;
        p.separation = k.separation[i] + apart.dot(m.normal);
        p.feature = k.feature[i];
        change = std::min(change, p.separation - k.separation[i]);
    }
    m.separation = k.manifoldSeparation + change;
    return true;
}

}  // namespace impulse
