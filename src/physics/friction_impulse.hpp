// Coulomb friction for impulsive contact, with sticking. Used only when a lesson asks for it.
#pragma once

#include "body.hpp"
#include "trace.hpp"

namespace impulse {

// Single contact point: normal and tangential impulse solved together (Brach's algebraic
// method, "Mechanical Impact Dynamics", 1991). First try sticking: the 2x2 effective-mass
// system M P = du with target (vn' = -e vn, vt' = 0). If that needs more than mu |Pn|, the
// contact slides: friction mu |Pn| in the direction sticking would need, and Pn is fixed by the
// normal target. If the result would gain energy (possible when n and p are coupled), the
// tangential impulse is cut to the largest share that does not.
// Overwrites pt.j, pt.jt and pt.denominator (= numerator / j) with the frictional solution.
FrictionTrace frictionalImpulse(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, double e, double mu);

// Two-point manifold: after the normal impulses (total J at the centre of pressure c),
// a tangential impulse at c that stops sliding there, clamped to mu |J|.
// Returns the trace and the impulse (along p, on body 1) to apply at `centre`.
FrictionTrace frictionAtCentre(double& jt, const Body& b1, const Body& b2, const Vec2& centre, const Vec2& n,
                               double totalJ, double mu);

}  // namespace impulse
