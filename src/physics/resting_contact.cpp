#include "resting_contact.hpp"

#include <cmath>
#include <limits>

namespace impulse {

namespace {
double radiusOf(const Body& b) { return std::get<Circle>(b.shape).radius; }
}  // namespace

double restingSlip(const Body& b, const Vec2& n) {
    const Vec2 T = perp(n);
    // Contact point at -r n from a ball's centre: its velocity is v + w x (-r n) = v - r w T.
    return isCircle(b.shape) ? b.velocity.dot(T) - radiusOf(b) * b.angularVelocity : b.velocity.dot(T);
}

Acceleration restingAcceleration(const Body& b, const Vec2& n, const Vec2& g, double mu, double slipTolerance) {
    const Vec2 T = perp(n);
    const double gT = g.dot(T), gN = -g.dot(n);  // gN > 0: pressed onto the face
    if (mu <= 0) return {gT * T, 0.0};
    const double slip = restingSlip(b, n);
    const double limit = mu * gN;  // friction per unit mass at most
    if (!isCircle(b.shape)) {
        if (std::abs(slip) > slipTolerance) return {(gT - limit * std::copysign(1.0, slip)) * T, 0.0};
        if (std::abs(gT) <= limit) return {Vec2::Zero(), 0.0};  // held by static friction
        return {(gT - limit * std::copysign(1.0, gT)) * T, 0.0};
    }
    const double r = radiusOf(b), k = b.inertia / (b.mass * r * r);
    // Friction force per unit mass f along T: torque (-r n) x (m f T) = -r m f, so alpha = -m r f / I.
    auto withFriction = [&](double f) { return Acceleration{(gT + f) * T, -b.mass * r * f / b.inertia}; };
    if (std::abs(slip) > slipTolerance) return withFriction(-limit * std::copysign(1.0, slip));
    // Rolling: a = gT / (1 + k) needs f = a - gT.
    const double f = gT / (1.0 + k) - gT;
    if (std::abs(f) <= limit) return withFriction(f);
    return withFriction(std::copysign(limit, f));
}

double slipStopTime(const Body& b, const Vec2& n, const Acceleration& a) {
    const double slip = restingSlip(b, n);
    const double rate = isCircle(b.shape) ? a.linear.dot(perp(n)) - radiusOf(b) * a.angular : a.linear.dot(perp(n));
    if (slip == 0 || rate == 0 || (slip > 0) == (rate > 0)) return std::numeric_limits<double>::infinity();
    return -slip / rate;
}

Body withoutResidualSlip(const Body& body, const Vec2& n, const Vec2& g, double mu, double slipTolerance) {
    Body b = body;
    if (mu <= 0 || std::abs(restingSlip(b, n)) > slipTolerance) return b;
    const Vec2 T = perp(n);
    if (isCircle(b.shape)) {
        b.angularVelocity = b.velocity.dot(T) / radiusOf(b);  // rolling exactly
    } else if (std::abs(g.dot(T)) <= mu * -g.dot(n)) {
        b.velocity -= b.velocity.dot(T) * T;  // held
    }
    return b;
}

}  // namespace impulse
