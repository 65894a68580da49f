#include "finite_state.hpp"

#include <cmath>
#include <sstream>

#include "energy.hpp"

namespace impulse {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// The non-finite component of v (x first), for the message.
double badComponent(const Vec2& v) { return std::isfinite(v.x()) ? v.y() : v.x(); }

}  // namespace

std::optional<NonFiniteValue> firstNonFinite(const std::vector<Body>& bodies, double time) {
    for (size_t i = 0; i < bodies.size(); ++i) {
        const Body& b = bodies[i];
        auto bad = [&](const char* what, double value) { return NonFiniteValue{int(i), time, what, value}; };
        if (!finite(b.position)) return bad("position", badComponent(b.position));
        if (!std::isfinite(b.angle)) return bad("angle", b.angle);
        if (b.isStatic) continue;  // infinite mass is what static means; it never moves
        if (!finite(b.velocity)) return bad("velocity", badComponent(b.velocity));
        if (!std::isfinite(b.angularVelocity)) return bad("angular velocity", b.angularVelocity);
        // Zero mass or inertia (a degenerate shape) shows as an infinite inverse.
        if (!std::isfinite(b.mass)) return bad("mass", b.mass);
        if (!std::isfinite(b.invMass)) return bad("inverse mass", b.invMass);
        if (!std::isfinite(b.inertia)) return bad("moment of inertia", b.inertia);
        if (!std::isfinite(b.invInertia)) return bad("inverse moment of inertia", b.invInertia);
        const Vec2 p = momentum(b);
        if (!finite(p)) return bad("momentum", badComponent(p));
        // About the body's own centre and about the origin: the audit takes it about a contact point.
        const double spin = b.inertia * b.angularVelocity;
        if (!std::isfinite(spin)) return bad("angular momentum", spin);
        const double orbital = angularMomentum(b, Vec2::Zero(), true);
        if (!std::isfinite(orbital)) return bad("angular momentum", orbital);
        const double energy = kineticEnergy(b, true);
        if (!std::isfinite(energy)) return bad("kinetic energy", energy);
    }
    return std::nullopt;
}

std::optional<NonFiniteValue> firstNonFinite(const CollisionRecord& r) {
    auto bad = [&](int body, const char* what, double value) {
        return NonFiniteValue{body, r.time, what, value};
    };
    if (!std::isfinite(r.impulse)) return bad(r.body1, "impulse", r.impulse);
    for (int k = 0; k < 2; ++k) {
        const int body = k == 0 ? r.body1 : r.body2;
        if (!finite(r.after[k].velocity)) return bad(body, "velocity", badComponent(r.after[k].velocity));
        if (!std::isfinite(r.after[k].angularVelocity)) return bad(body, "angular velocity", r.after[k].angularVelocity);
    }
    const ConservationAudit& a = r.audit;
    for (double energy : {a.energyBefore, a.energyAfter, a.energyLost})
        if (!std::isfinite(energy)) return bad(r.body1, "kinetic energy of the colliding pair", energy);
    for (const Vec2& p : {a.momentumBefore, a.momentumAfter})
        if (!finite(p)) return bad(r.body1, "momentum of the colliding pair", badComponent(p));
    for (double l : {a.angularMomentumBefore, a.angularMomentumAfter})
        if (!std::isfinite(l)) return bad(r.body1, "angular momentum of the colliding pair", l);
    return std::nullopt;
}

std::string describe(const NonFiniteValue& v) {
    std::ostringstream s;
    s << "the " << v.quantity << " of body " << v.body << " is " << v.value << " at t = " << v.time << " s";
    return s.str();
}

}  // namespace impulse
