// Motion between collisions: the closed-form (exact) ballistic update.
#pragma once

#include "body.hpp"

namespace impulse {

// Constant accelerations of a body between two events: gravity, or what a supporting face leaves
// of it (its tangential part, less sliding friction), and the angular acceleration friction gives.
struct Acceleration {
    Vec2 linear = Vec2::Zero();  // m/s^2
    double angular = 0;          // rad/s^2
};

// The body after time dt under constant accelerations:
//   x(t) = x0 + v0 t + a t^2 / 2,   v(t) = v0 + a t,
//   theta(t) = theta0 + w0 t + alpha t^2 / 2,   w(t) = w0 + alpha t.
// Exact for any dt: no integration error accumulates between events. A pinned body turns about
// its pin instead (pinned_motion.hpp; accel.linear is then the gravity acting on it), and a
// member of a hinged chain moves with its chain (hinged_chain.hpp).
Body advanced(const Body& body, const Acceleration& accel, double dt);
inline Body advanced(const Body& body, const Vec2& accel, double dt) { return advanced(body, Acceleration{accel, 0}, dt); }

}  // namespace impulse
