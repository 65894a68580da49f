// Motion between collisions: the closed-form (exact) ballistic update.
#pragma once

#include "body.hpp"

namespace impulse {

// The body after time dt of free motion under constant acceleration `accel`
// (gravity, or gravity's component along a supporting face), with constant spin:
//   x(t) = x0 + v0 t + a t^2 / 2,   v(t) = v0 + a t,   theta(t) = theta0 + w t.
// Exact for any dt: no integration error accumulates between events.
Body advanced(const Body& body, const Vec2& accel, double dt);

}  // namespace impulse
