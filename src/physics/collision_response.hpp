// Collision response: the lecture's impulse formula with restitution, for any pair of shapes.
#pragma once

#include "body.hpp"
#include "manifold.hpp"
#include "trace.hpp"

namespace impulse {

struct ResponseSettings {
    double restitution = 1.0;     // e in [0, 1]
    double friction = 0.0;        // Coulomb mu (used only when models.friction)
    Models models;                // which terms to compute: rotation, friction
    bool restingContact = false;  // the rebound would be below the touching tolerance: e -> 0
};

// Applies the collision impulse(s) at the manifold's contact points to b1 and b2 and returns
// the full record of what was computed. The manifold's normal points from b1 to b2.
CollisionRecord resolveCollision(Body& b1, Body& b2, const Manifold& manifold, const ResponseSettings& settings);

// Adds impulse P (on body 1; body 2 receives -P) at world point x.
void applyImpulse(Body& b1, Body& b2, const Vec2& P, const Vec2& x, bool rotation);

}  // namespace impulse
