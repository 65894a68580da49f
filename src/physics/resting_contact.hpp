// A body resting on a flat face of a static body, pressed on by gravity: how it slides.
//
// The face carries the normal part of gravity. Along the face (tangent T = perp(n)) the body
// moves under the tangential part of gravity, less Coulomb friction when the lesson has it:
//  - a box slides while its bottom slips (friction mu m gN against the slip), and stops and is
//    held when |gT| <= mu gN;
//  - a ball slides until its contact point stops slipping (friction also spins it up), then
//    rolls: a = gT / (1 + I / (m r^2)) along the face, alpha = a / r, which needs a friction
//    force within mu m gN or it slides again.
// Each phase has constant accelerations, so the motion stays closed-form; the switch from
// sliding to sticking or rolling is an event (slipStopTime).
#pragma once

#include "body.hpp"
#include "motion.hpp"

namespace impulse {

// Tangential velocity of the contact point along T = perp(n) (n: out of the face, to the body).
double restingSlip(const Body& body, const Vec2& n);

// The accelerations while resting; slips smaller than slipTolerance count as none.
Acceleration restingAcceleration(const Body& body, const Vec2& n, const Vec2& gravity, double mu,
                                 double slipTolerance);

// When the slip reaches zero under `accel` (+inf if it does not).
double slipStopTime(const Body& body, const Vec2& n, const Acceleration& accel);

// The body with a slip below slipTolerance made exactly zero (held box, rolling ball), so that
// round-off does not creep; unchanged if it slips faster.
Body withoutResidualSlip(const Body& body, const Vec2& n, const Vec2& gravity, double mu, double slipTolerance);

}  // namespace impulse
