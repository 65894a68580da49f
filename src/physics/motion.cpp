#include "motion.hpp"

namespace impulse {

Body advanced(const Body& body, const Vec2& accel, double dt) {
    Body b = body;
    if (b.isStatic) return b;
    b.position = body.position + body.velocity * dt + 0.5 * accel * dt * dt;
    b.velocity = body.velocity + accel * dt;
    b.angle = body.angle + body.angularVelocity * dt;
    return b;
}

}  // namespace impulse
