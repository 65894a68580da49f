// The lecture's first method (exercise 7.1) for two frictionless balls.
#pragma once

#include "body.hpp"
#include "trace.hpp"

namespace impulse {

// In the local frame (n, p): momentum along n, Newton's restitution along n, and the p
// components unchanged (no force acts across the line of action):
//   m1 v1n + m2 v2n = m1 v1n' + m2 v2n',   v1n' - v2n' = -e (v1n - v2n),   vkp' = vkp.
// A static body keeps its velocity. The result is then rotated back to the world frame.
LocalFrameSolution solveLocalFrame(const Body& b1, const Body& b2, const Vec2& n, double e);

}  // namespace impulse
