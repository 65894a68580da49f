// A ball going over a corner of a static body (the edge of a table): frictionless, under gravity.
//
// Why: a ball that slides off the end of a face slower than sqrt(g r) does not fly off at once;
// its centre follows a circle of radius r about the corner until the contact force reaches zero.
// Treated as free flight it would dig into the corner again and again. Like the pivot phase this
// has no closed form in time (it is a pendulum), so it is integrated with RK4 until lift-off.
#pragma once

#include "body.hpp"

namespace impulse {

struct CornerContact {
    Vec2 corner = Vec2::Zero();  // the static corner, world
    double radius = 1;           // the ball's radius: its centre stays this far from the corner
};

// Contact force per unit mass, along the outward direction e_r = (x - corner) / r:
//   -r phidot^2 e_r = g + f e_r   =>   f = -r phidot^2 - g . e_r   (< 0: it would pull, lift-off).
double cornerForce(const Body& ball, const CornerContact& c, const Vec2& gravity);

// The ball after dt on the corner (RK4 on the angle about the corner, equal steps of at most
// 1e-4 s); its spin is unchanged (no friction). The same (ball, dt) always gives the same bits.
Body advancedOverCorner(const Body& ball, const CornerContact& c, const Vec2& gravity, double dt);

// The centre's acceleration now (for interpolation between keyframes).
Vec2 cornerAcceleration(const Body& ball, const CornerContact& c, const Vec2& gravity);

// When, within `horizon`, the contact force reaches zero (bracketed and bisected below 1e-13 s;
// the instant just after, where the force is gone); `horizon` itself if it does not.
double cornerLiftOffTime(const Body& ball, const CornerContact& c, const Vec2& gravity, double horizon);

}  // namespace impulse
