#include "corner_roll.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {
namespace {

constexpr double kMaxStep = 1e-4;  // s

// The ball at angle phi about the corner, turning at phidot, with the spin it had.
Body placed(const Body& ball, const CornerContact& c, double phi, double phidot) {
    Body b = ball;
    const Vec2 er(std::cos(phi), std::sin(phi));
    b.position = c.corner + c.radius * er;
    b.velocity = c.radius * phidot * perp(er);
    b.angle = ball.angle;
    return b;
}

// phi'' = g . e_phi / r: the tangential part of gravity; the contact force is radial.
double phiAcceleration(const CornerContact& c, const Vec2& g, double phi) {
    return g.dot(perp(Vec2(std::cos(phi), std::sin(phi)))) / c.radius;
}

}  // namespace

double cornerForce(const Body& ball, const CornerContact& c, const Vec2& g) {
    const Vec2 er = (ball.position - c.corner) / c.radius;
    const double phidot = ball.velocity.dot(perp(er)) / c.radius;
    return -c.radius * phidot * phidot - g.dot(er);
}

Vec2 cornerAcceleration(const Body& ball, const CornerContact& c, const Vec2& g) {
    const Vec2 er = (ball.position - c.corner) / c.radius;
    return g + cornerForce(ball, c, g) * er;
}

Body advancedOverCorner(const Body& ball, const CornerContact& c, const Vec2& g, double dt) {
    const Vec2 er = (ball.position - c.corner) / c.radius;
    double phi = std::atan2(er.y(), er.x());
    double w = ball.velocity.dot(perp(er)) / c.radius;
    const int steps = std::max(1, int(std::ceil(dt / kMaxStep)));
    const double h = dt / steps;
    for (int s = 0; s < steps; ++s) {
        const double k1p = w, k1w = phiAcceleration(c, g, phi);
        const double k2p = w + 0.5 * h * k1w, k2w = phiAcceleration(c, g, phi + 0.5 * h * k1p);
        const double k3p = w + 0.5 * h * k2w, k3w = phiAcceleration(c, g, phi + 0.5 * h * k2p);
        const double k4p = w + h * k3w, k4w = phiAcceleration(c, g, phi + h * k3p);
        phi += h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p);
        w += h / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w);
    }
    Body out = placed(ball, c, phi, w);
    out.angle = ball.angle + ball.angularVelocity * dt;  // frictionless: the spin is carried along
    return out;
}

double cornerLiftOffTime(const Body& ball, const CornerContact& c, const Vec2& g, double horizon) {
    const int probes = std::max(1, int(std::ceil(horizon / kMaxStep)));
    double lo = 0;
    for (int k = 1; k <= probes; ++k) {
        const double t = horizon * k / probes;
        if (cornerForce(advancedOverCorner(ball, c, g, t), c, g) >= 0) {
            lo = t;
            continue;
        }
        double hi = t;
        while (hi - lo > std::max(1e-14, 4e-16 * hi)) {
            const double mid = 0.5 * (lo + hi);
            (cornerForce(advancedOverCorner(ball, c, g, mid), c, g) >= 0 ? lo : hi) = mid;
        }
        return hi;  // the first instant found with the force gone, so the ball is free there
    }
    return horizon;
}

}  // namespace impulse
