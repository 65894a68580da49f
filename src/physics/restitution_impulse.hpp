// Normal impulses from Newton's restitution law.
#pragma once

#include "body.hpp"
#include "trace.hpp"

namespace impulse {

// Fills the geometry and velocity terms of a contact point: arms r1, r2 (rotation only),
// point velocities, and the normal/tangential components along n and p.
void measurePoint(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, bool rotation);

// The lecture's single-point formula:
//   j = -(1 + e) (vp1 - vp2) . n / (1/m1 + 1/m2 + [(I1^-1 (r1 x n)) x r1 + (I2^-1 (r2 x n)) x r2] . n)
// In the plane the bracket terms reduce to (r x n)^2 / I.
// The point must have been measured; fills numerator, each denominator term, j and nothing else.
void restitutionImpulse(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, double e, bool rotation);

// Two contact points solved together, so the result does not depend on their order:
// find lambda >= 0 (lambda_k = -j_k) with w = K lambda - b >= 0 and lambda . w = 0, where
// w_k is how much faster than required point k separates. The 2x2 linear complementarity
// problem is solved exactly by trying the active sets (K is positive definite, so exactly one
// fits; within round-off, the one that fits best). A point already separating takes no impulse
// (that could add energy); the event loop deals with it if it comes to approach.
JointSolve solveTwoPoints(std::array<PointTrace, 2>& pts, const Body& b1, const Body& b2, const Vec2& n,
                          double e, bool rotation);

}  // namespace impulse
