// The guard that keeps NaN and infinity inside the solver from spreading: one non-finite number
// in a body reaches every body it touches through the next impulse (Box2D's setters check
// nothing, and a NaN spin spreads to its neighbours within two steps; FACTS.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "body.hpp"
#include "trace.hpp"

namespace impulse {

// Where the first non-finite number was found.
struct NonFiniteValue {
    int body = -1;          // index into the scene's bodies
    double time = 0;        // s: the instant at which the guard found it
    std::string quantity;   // what it is, e.g. "velocity", "kinetic energy", "impulse"
    double value = 0;       // the offending number (nan, inf or -inf)
};

// The first body (in order) with a non-finite pose, velocity, spin or mass property, or a finite
// state whose momentum, angular momentum or kinetic energy overflows (a 1e200 m/s body of
// 1e10 kg: every number the audit and the solution print must be finite too).
std::optional<NonFiniteValue> firstNonFinite(const std::vector<Body>& bodies, double time);

// The first non-finite number a collision record carries (impulse, velocities after, audit),
// named as in firstNonFinite, for body1 of the record.
std::optional<NonFiniteValue> firstNonFinite(const CollisionRecord& record);

// "the velocity of body 2 is inf at t = 0.5 s": the physics layer knows bodies by index only.
std::string describe(const NonFiniteValue& v);

}  // namespace impulse
