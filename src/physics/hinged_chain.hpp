// A hinged chain: bodies joined to each other by frictionless pins (hinges), and optionally to
// the fixed world (a double pendulum, two rods hinged together, a gate on a post). The exact
// solver moves such a chain as one mechanism; every member keeps its own pose and velocity.
//
// Formulation (maximal coordinates, as Box2D and every multibody text write it): each member has
// q_i = (x_i, y_i, theta_i), mass matrix M = diag(m_i, m_i, I_i); pin k joins the points
// x_a + r_a and x_b + r_b (r = R(theta) s, s the pin in the member's frame), so its velocity rows
// are  G_k v = (v_a + w_a x r_a) - (v_b + w_b x r_b) = 0  (b the world: v_b = w_b = 0, r_b = O).
//
// Motion:  M dv/dt = F + G^T lambda,  G dv/dt = w_a^2 r_a - w_b^2 r_b  (the pins' centripetal
// terms), so  (G M^-1 G^T) lambda = gamma - G M^-1 F. There is no closed form: classical RK4 in
// equal steps of at most 1e-4 s (pinned_motion.hpp's accuracy), each followed by a projection of
// the positions (Gauss-Newton on the pins' gaps, M-weighted) and the velocities (onto G v = 0),
// which keeps the pins joined to round-off. Same chain, same dt: same bits.
//
// Impulse P at a point x of member m (the impact solve):  dv = W J_x^T P  with the chain's
// mobility  W = M^-1 - M^-1 G^T (G M^-1 G^T)^+ G M^-1  and J_x = [I, perp(x - c_m)] in member m's
// columns. K = J_x W J_x^T (2x2) is the chain's inverse mass at x, the pins' reactions are
// lambda = -(G M^-1 G^T)^+ G M^-1 J_x^T P. A chain locked by its pins (two pins to the world on
// one rigid path) has a singular G M^-1 G^T: the pseudo-inverse (complete orthogonal
// decomposition) gives it no mobility along the locked directions.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "body.hpp"
#include "joint.hpp"

namespace impulse {

// A pin of the chain: between members a and b (b = kWorld: to the fixed world point `world`).
struct ChainPin {
    int a = 0, b = kWorld;
    Vec2 localA = Vec2::Zero();  // the pin in member a's frame (from its centre, at angle 0)
    Vec2 localB = Vec2::Zero();  // in member b's frame; unused for the world
    Vec2 world = Vec2::Zero();   // b = kWorld: the fixed point
    int joint = -1;              // index of the lesson's [[joint]]
};

struct HingedChain {
    std::vector<Body> members;  // carriers: no pin, rope or chain of their own
    std::vector<ChainPin> pins;
    Vec2 gravity = Vec2::Zero();

    bool pinnedToWorld() const;
    // World position of pin k on member a's side (and on b's, equal while joined).
    Vec2 pinPoint(int k) const;
    // The largest gap between the two sides of any pin (m): 0 up to round-off.
    double largestGap() const;
    // Kinetic energy, and potential energy -sum m_i g . c_i (J).
    double kineticEnergy() const;
    double potentialEnergy() const;
};

// The chain of these members and pins at the pose given: pins from world points (at the pose) to
// the members' frames, and the velocities projected onto the pins (the members take the one
// motion the pins allow with their momentum, as a weld does; a chain given at rest is unchanged).
HingedChain makeHingedChain(std::vector<Body> members, const std::vector<ChainPin>& worldPins, const Vec2& gravity);

// The chain after dt >= 0.
HingedChain advancedChain(const HingedChain& chain, double dt);

// The chain's inverse mass at world point x of member m (1/kg, 2x2, symmetric, positive
// semi-definite): the velocity change of that material point per unit impulse there.
Eigen::Matrix2d chainInverseMass(const HingedChain& chain, int m, const Vec2& x);

// An impulse P (N s) at world point x of member m: the members' new velocities, and each pin's
// reaction impulse on its member a (member b, if not the world, receives the opposite).
struct ChainImpulse {
    std::vector<Body> members;
    std::vector<Vec2> pinImpulses;
};
ChainImpulse applyChainImpulse(const HingedChain& chain, int m, const Vec2& x, const Vec2& P);

// Bounds for a time of impact: no point of member m moves faster than speed0 + growth t over
// the next t seconds (from the chain's energy: a pinned chain's kinetic energy never exceeds its
// energy less the lowest potential energy its reach allows; a free chain's motion about its
// centre of mass keeps its kinetic energy in uniform gravity). And every point of the chain stays
// within `reach` of `anchor` (a world pin, or the centre of mass, moving with anchorVelocity
// under gravity when the chain is free).
struct ChainBounds {
    double speed0 = 0, growth = 0;
    Vec2 anchor = Vec2::Zero(), anchorVelocity = Vec2::Zero();
    bool anchorMoves = false;
    double reach = 0;
};
ChainBounds chainBounds(const HingedChain& chain, int m);

}  // namespace impulse
