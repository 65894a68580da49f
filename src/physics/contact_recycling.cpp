#include "contact_recycling.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {

KeptManifold keepManifold(const Manifold& m, const Pose& body1, const Pose& body2) {
    KeptManifold k;
    k.pointCount = m.pointCount;
    k.faceNormalOfBody1 = m.faceNormalOfBody1;
    k.faceNormalOfBody2 = m.faceNormalOfBody2;
    // A face normal turns with its face: kept in the frame of the body whose face it is.
    k.normal = (k.normalOnBody2() ? body2.turn : body1.turn).applyInverse(m.normal);
    for (int i = 0; i < m.pointCount; ++i) {
        const ContactPoint& p = m.points[i];
        k.anchor1[i] = body1.turn.applyInverse(Vec2(p.point - body1.position));
        k.anchor2[i] = body2.turn.applyInverse(Vec2(p.point - body2.position));
        k.separation[i] = p.separation;
        k.feature[i] = p.feature;
    }
    k.manifoldSeparation = m.separation;
    k.relativePosition = body1.turn.applyInverse(Vec2(body2.position - body1.position));
    k.relativeAngle = body2.angle - body1.angle;
    return k;
}

}  // namespace impulse
