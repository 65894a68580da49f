// Coulomb friction for impulsive contact, with sticking. Used only when a lesson asks for it.
#pragma once

#include "body.hpp"
#include "trace.hpp"

#include <array>

namespace impulse {

// Single contact point: normal and tangential impulse solved together (Brach's algebraic
// method, "Mechanical Impact Dynamics", 1991). First try sticking: the 2x2 effective-mass
// system M P = du with target (vn' = -e vn, vt' = 0). If that needs more than mu |Pn|, the
// contact slides: friction mu |Pn| in the direction sticking would need, and Pn is fixed by the
// normal target. If the result would gain energy (possible when n and p are coupled), the
// tangential impulse is cut to the largest share that does not.
// Overwrites pt.j, pt.jt and pt.denominator (= numerator / j) with the frictional solution.
FrictionTrace frictionalImpulse(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, double e, double mu);

// Two contact points (a face on a face): normal and friction impulses of both points solved
// together, each point's friction within mu times its own normal impulse (Coulomb at each
// corner). Projected Gauss-Seidel on the 4 unknowns, alternating the order of the points each
// sweep and run to convergence (1e-14), from the frictionless solution already in pts[k].j.
// Points that separate at the start take no impulse. Overwrites pts[k].j and pts[k].jt. If the
// result would gain energy (Kane's paradox), mu is cut to the largest value that gains none.
FrictionTrace frictionTwoPoints(std::array<PointTrace, 2>& pts, const Body& b1, const Body& b2, const Vec2& n,
                                double e, double mu);

}  // namespace impulse
