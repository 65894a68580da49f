// A rigid body in the plane: pose, velocity, and mass properties.
#pragma once

#include <memory>
#include <optional>

#include "shape.hpp"
#include "vec.hpp"

namespace impulse {

// A body (or welded body) that turns about a fixed frictionless pin: its only motion is the
// rotation about `point`, with moment of inertia `inertia` about it (I_O = I_C + M |C - O|^2).
struct FixedPin {
    Vec2 point = Vec2::Zero();  // m, world
    double inertia = 0;         // kg m^2, about the pin
};

// A body tied by a rope (inextensible, massless) at its centre of mass to a fixed anchor. While
// taut the centre swings on the circle of radius `length` about the anchor and the rope, which
// pulls through the centre, leaves the body's own spin alone; while slack the body flies free.
struct RopeTie {
    Vec2 anchor = Vec2::Zero();  // m, world
    double length = 0;           // m
    bool taut = false;
    int joint = -1;              // index of the lesson's [[joint]]
    double restitution = 0;      // e of its jerk
};

struct HingedChain;  // hinged_chain.hpp

struct Body {
    Shape shape = Circle{};
    Vec2 position = Vec2::Zero();   // m, centre of mass
    double angle = 0.0;             // rad, counter-clockwise
    Vec2 velocity = Vec2::Zero();   // m/s
    double angularVelocity = 0.0;   // rad/s about +z
    double mass = 1.0;              // kg; +inf for a static body
    double invMass = 1.0;           // 1/kg; 0 for a static body
    double inertia = 0.5;           // kg m^2 about the centre of mass; +inf when static
    double invInertia = 2.0;        // 0 for a static body
    bool isStatic = false;
    std::optional<FixedPin> pin;    // set only by the exact solver, for a pinned body
    std::optional<RopeTie> rope;    // set only by the exact solver, for a roped body
    // Set only by the exact solver, for a member of a hinged chain: the whole chain at this
    // body's instant (shared by its members), and which member this body is. The body moves
    // with the chain (motion.hpp), not on its own.
    std::shared_ptr<const HingedChain> chain;
    int chainMember = -1;

    // World position of a point given in the body's frame.
    Vec2 toWorld(const Vec2& local) const { return position + rotate(local, angle); }
    // Velocity of the material point of this body at world position x: v + w x r.
    Vec2 pointVelocity(const Vec2& x) const { return velocity + cross(angularVelocity, x - position); }
};

// A moving body whose inertia follows from its shape and mass.
Body makeDynamicBody(const Shape& shape, double mass, const Vec2& position, double angle,
                     const Vec2& velocity, double angularVelocity);

// The same body with a given moment of inertia (kg m^2 about the centre of mass, > 0) instead of
// its shape's: a solid sphere, a wheel with a radius of gyration, a slender rod.
Body withInertia(Body body, double inertia);

// A body with infinite mass and inertia that never moves.
Body makeStaticBody(const Shape& shape, const Vec2& position, double angle);

}  // namespace impulse
