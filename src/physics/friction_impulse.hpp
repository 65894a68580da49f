// Coulomb friction for impulsive contact, with sticking. Used only when a lesson asks for it.
#pragma once

#include "body.hpp"
#include "trace.hpp"

namespace impulse {

// Single contact point: normal and tangential impulse solved together (Brach's algebraic
// method, "Mechanical Impact Dynamics", 1991). First try sticking: the 2x2 effective-mass
// system M P = du with target (vn' = -e vn, vt' = 0). If that needs more than mu |Pn|, the
// contact slides: P = Pn (n + s mu p) with s = sign(vt), and Pn is fixed by the normal target.
// Overwrites pt.j, pt.jt and pt.denominator with the frictional solution.
FrictionTrace frictionalImpulse(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, double e, double mu);

// Two-point manifold: after the normal impulses (total J at the centre of pressure c),
// a tangential impulse at c that stops sliding there, clamped to mu |J|.
// Returns the trace and the impulse (along p, on body 1) to apply at `centre`.
FrictionTrace frictionAtCentre(double& jt, const Body& b1, const Body& b2, const Vec2& centre, const Vec2& n,
                               double totalJ, double mu);

}  // namespace impulse
