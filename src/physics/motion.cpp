#include "motion.hpp"

#include "hinged_chain.hpp"
#include "pinned_motion.hpp"

namespace impulse {

Body advanced(const Body& body, const Acceleration& accel, double dt) {
    if (body.chain) {
        // The chain as a whole (accel is its gravity, which the chain holds): the member's
        // state after dt, no longer tied to the chain's state at the start.
        Body b = advancedChain(*body.chain, std::max(dt, 0.0)).members.at(size_t(body.chainMember));
        return b;
    }
    if (body.pin) return advancedOnPin(body, accel.linear, dt);  // accel.linear: gravity
    if (body.rope && body.rope->taut) return advancedOnRope(body, accel.linear, dt);
    Body b = body;
    if (b.isStatic) return b;
    b.position = body.position + body.velocity * dt + 0.5 * accel.linear * dt * dt;
    b.velocity = body.velocity + accel.linear * dt;
    b.angle = body.angle + body.angularVelocity * dt + 0.5 * accel.angular * dt * dt;
    b.angularVelocity = body.angularVelocity + accel.angular * dt;
    return b;
}

}  // namespace impulse
