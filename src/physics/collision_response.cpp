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
    }
}

// Phase: apply the impulses. Two-point friction acts at the centre of pressure; its torque can
// tip one point into the face, so the normal rows are solved again (non-penetration only) and
// friction again, alternating until the slip and the normal impulses settle. The friction
// total stays within mu times the normal total throughout.
void applyImpulses(CollisionRecord& rec, Body& b1, Body& b2, const ResponseSettings& s) {
    const bool rot = rec.models.rotation;
    for (int k = 0; k < rec.pointCount; ++k) {
        const PointTrace& pt = rec.points[k];
        applyImpulse(b1, b2, pt.j * rec.normal + pt.jt * rec.tangent, pt.point, rot);
    }
    if (rec.pointCount != 2 || !rec.models.friction) return;
    double jtTotal = 0;
    for (int iter = 0; iter < 100; ++iter) {
        const double J = rec.points[0].j + rec.points[1].j;
        if (J == 0) break;
        const Vec2 c = (rec.points[0].j * rec.points[0].point + rec.points[1].j * rec.points[1].point) / J;
        double stop = 0;  // the tangential impulse that would stop the slip at c now
        FrictionTrace ft = frictionAtCentre(stop, b1, b2, c, rec.normal, J, s.friction);
        const double target = std::clamp(jtTotal + ft.stickingImpulse, -ft.limit, ft.limit);
        const double delta = target - jtTotal;
        jtTotal = target;
        ft.stickingImpulse = jtTotal + (ft.stickingImpulse - delta);  // what sticking needed in all
        ft.sticking = std::abs(ft.stickingImpulse) <= ft.limit;
        rec.friction = ft;
        applyImpulse(b1, b2, delta * rec.tangent, c, rot);
        std::array<PointTrace, 2> again = rec.points;
        for (auto& pt : again) measurePoint(pt, b1, b2, rec.normal, rot);
        double dJ = 0;
        if (again[0].vn > 0 || again[1].vn > 0) {
            solveTwoPoints(again, b1, b2, rec.normal, 0.0, rot);
            for (int k = 0; k < 2; ++k) {
                applyImpulse(b1, b2, again[k].j * rec.normal, again[k].point, rot);
                rec.points[k].j += again[k].j;
                dJ += std::abs(again[k].j);
            }
        }
        if (std::abs(delta) + dJ <= 1e-14 * std::abs(J)) break;
    }
    // Share the friction between the points in proportion to their normal impulses.
    const double J = rec.points[0].j + rec.points[1].j;
    for (auto& pt : rec.points) pt.jt = J != 0 ? jtTotal * pt.j / J : 0.0;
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
    applyImpulses(rec, b1, b2, s);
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
