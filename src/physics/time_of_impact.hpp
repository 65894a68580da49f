// Exact time of impact of two bodies in free (ballistic, spinning) motion.
#pragma once

#include <optional>

#include "body.hpp"
#include "motion.hpp"

namespace impulse {

struct ToiSettings {
    double tolerance = 1e-9;   // m: separations within this count as touching
    int maxIterations = 200000;
};

// The first time t in (0, horizon] at which bodies a and b, moving as in advanced() with
// accelerations accA and accB, come into contact; nullopt if they do not.
//
// Method: conservative advancement (Mirtich 1996): no pair of points approaches faster than
//   B(t, dt) <= |v_rel(t)| + |a_rel| dt + |w_a| rho_a + |w_b| rho_b
// (rho: bounding radius), so a step that closes at most the current separation d can never
// jump a contact. Once within the touching tolerance, a forward probe brackets the root and
// the Illinois variant of regula falsi narrows the bracket to below 1e-13 s (relative 1e-15
// for late times). The returned time is the last instant found still not overlapping.
//
// If the bodies touch at t = 0 (just after a collision, or sliding), the search first moves
// to where they are apart again.
std::optional<double> timeOfImpact(const Body& a, const Acceleration& accA, const Body& b, const Acceleration& accB,
                                   double horizon, const ToiSettings& settings);
inline std::optional<double> timeOfImpact(const Body& a, const Vec2& accA, const Body& b, const Vec2& accB,
                                          double horizon, const ToiSettings& settings) {
    return timeOfImpact(a, Acceleration{accA, 0}, b, Acceleration{accB, 0}, horizon, settings);
}

// A time after which the two bounding circles can never overlap again (relative motion
// x(t) = x0 + v t + a t^2/2), or +inf when that is not known (bodies that only spin near each
// other: their relative orientations need not repeat), leaving the horizon to the duration.
double escapeTime(const Body& a, const Vec2& accA, const Body& b, const Vec2& accB);

}  // namespace impulse
