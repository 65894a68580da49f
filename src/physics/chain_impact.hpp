// An impact on a member of a hinged chain (hinged_chain.hpp), in the terms of the impact solve.
//
// The solve (collision_response.hpp) works on two bodies, each with 1/m and 1/I. A chain member
// struck at x answers like a body whose inverse mass at x is the chain's K (2x2, symmetric,
// positive semi-definite), and every such K is a body's: with eigenvalues k1 <= k2 and the
// eigenvector u of k2, a body of inverse mass k1 and inverse inertia 1 with its centre at x - r,
// perp(r) = sqrt(k2 - k1) u, has exactly K = k1 I + (k2 - k1) u u^T at x. That stand-in, moving
// with the member's point velocity at x, gives the lecture's formula (and friction's 2x2 solve)
// the chain's answer unchanged: j = -(1 + e) vn / (n . K1 n + n . K2 n). The impulse found then
// acts on the chain (applyChainImpulse), which moves every member and loads every pin.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "hinged_chain.hpp"
#include "trace.hpp"

namespace impulse {

Body chainImpactProxy(const Body& member, const Eigen::Matrix2d& K, const Vec2& x);

// What the record keeps of the chain's side: every member before and after (with what it
// received), every pin's reaction, K at x, and the angular momentum about the world pin (or x).
// memberBody: the lesson body of each member.
ChainTrace chainTrace(const HingedChain& before, const ChainImpulse& after, int struck, const Eigen::Matrix2d& K,
                      const Vec2& x, const Vec2& n, const std::vector<int>& memberBody);

}  // namespace impulse
