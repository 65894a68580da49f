#include "collision_response.hpp"

#include <algorithm>
#include <cmath>

#include "audit.hpp"
#include "friction_impulse.hpp"
#include "local_frame.hpp"
#include "restitution_impulse.hpp"

namespace impulse {

void applyImpulse(Body& b1, Body& b2, const Vec2& P, const Vec2& x, bool rotation) {
    b1.velocity += b1.invMass * P;
    b2.velocity -= b2.invMass * P;
    if (rotation) {
        b1.angularVelocity += b1.invInertia * cross(x - b1.position, P);  // I^-1 (r1 x P)
        b2.angularVelocity -= b2.invInertia * cross(x - b2.position, P);
    }
}

namespace {

void recordState(std::array<BodyState, 2>& states, const Body& b1, const Body& b2) {
    states[0] = {b1.velocity, b1.angularVelocity};
    states[1] = {b2.velocity, b2.angularVelocity};
}

// Phase: contact points with their arms and point velocities before the impact.
void measureContacts(CollisionRecord& rec, const Body& b1, const Body& b2, const Manifold& m) {
    rec.pointCount = m.pointCount;
    for (int k = 0; k < m.pointCount; ++k) {
        rec.points[k].point = m.points[k].point;
        rec.points[k].feature = m.points[k].feature;
        measurePoint(rec.points[k], b1, b2, rec.normal, rec.models.rotation);
    }
}

// Phase: the normal impulse(s) from the restitution law (and friction, when modelled).
void solveImpulses(CollisionRecord& rec, const Body& b1, const Body& b2, const ResponseSettings& s) {
    const double e = rec.restitution;
    if (rec.pointCount == 1) {
        PointTrace& pt = rec.points[0];
        restitutionImpulse(pt, b1, b2, rec.normal, e, rec.models.rotation);
        if (rec.models.friction) rec.friction = frictionalImpulse(pt, b1, b2, rec.normal, e, s.friction);
    } else {
        rec.joint = solveTwoPoints(rec.points, b1, b2, rec.normal, e, rec.models.rotation);
        if (rec.models.friction) rec.friction = frictionTwoPoints(rec.points, b1, b2, rec.normal, e, s.friction);
    }
}

// Phase: apply the impulses found.
void applyImpulses(CollisionRecord& rec, Body& b1, Body& b2) {
    for (int k = 0; k < rec.pointCount; ++k) {
        const PointTrace& pt = rec.points[k];
        applyImpulse(b1, b2, pt.j * rec.normal + pt.jt * rec.tangent, pt.point, rec.models.rotation);
    }
}

// Phase: what the contact points do after, and the measured coefficient of restitution.
void measureAfter(CollisionRecord& rec, const Body& b1, const Body& b2) {
    for (int k = 0; k < rec.pointCount; ++k) {
        PointTrace after = rec.points[k];
        measurePoint(after, b1, b2, rec.normal, rec.models.rotation);
        PointTrace& pt = rec.points[k];
        pt.vnAfter = after.vn;
        pt.vtAfter = after.vt;
        pt.measuredRestitution = pt.vn != 0 ? -pt.vnAfter / pt.vn : 0.0;
    }
    rec.impulse = 0;
    for (int k = 0; k < rec.pointCount; ++k) rec.impulse += rec.points[k].j;
    rec.impulseCentre = rec.points[0].point;
    if (rec.pointCount == 2 && rec.impulse != 0)
        rec.impulseCentre = (rec.points[0].j * rec.points[0].point + rec.points[1].j * rec.points[1].point) / rec.impulse;
}

}  // namespace

CollisionRecord resolveCollision(Body& b1, Body& b2, const Manifold& m, const ResponseSettings& s) {
    CollisionRecord rec;
    rec.models = s.models;
    rec.normal = m.normal;
    rec.tangent = perp(m.normal);
    rec.restingContact = s.restingContact;
    rec.restitution = s.restingContact ? 0.0 : s.restitution;
    const Body b1Before = b1, b2Before = b2;
    recordState(rec.before, b1, b2);

    measureContacts(rec, b1, b2, m);
    solveImpulses(rec, b1, b2, s);
    applyImpulses(rec, b1, b2);
    measureAfter(rec, b1, b2);

    recordState(rec.after, b1, b2);
    rec.audit = auditCollision(b1Before, b2Before, b1, b2, rec);
    const bool twoBalls = isCircle(b1.shape) && isCircle(b2.shape);
    if (twoBalls && !s.models.friction) {
        rec.localFrame = solveLocalFrame(b1Before, b2Before, rec.normal, rec.restitution);
        rec.localFrame->maxDifference = std::max((rec.localFrame->v1After - b1.velocity).cwiseAbs().maxCoeff(),
                                                 (rec.localFrame->v2After - b2.velocity).cwiseAbs().maxCoeff());
    }
    return rec;
}

}  // namespace impulse
