#include "carrier.hpp"

#include <cmath>
#include <numeric>

#include "compound.hpp"

namespace impulse {

namespace {

// The parts of a carrier as compound parts in a frame at `centre`, angle 0.
std::vector<Part> partsAbout(const Body& carrier, int plainBody, const Vec2& centre) {
    std::vector<Part> out;
    if (const auto* c = std::get_if<Compound>(&carrier.shape)) {
        for (int k = 0; k < int(c->parts.size()); ++k) {
            const Body pb = partBody(carrier, k);
            Part p = c->parts[k];
            p.offset = pb.position - centre;
            p.angle = pb.angle;
            out.push_back(p);
        }
    } else {
        out.push_back(Part{carrier.shape, carrier.position - centre, carrier.angle, plainBody, carrier.mass, carrier.inertia});
    }
    return out;
}

}  // namespace

Body combinedCarrier(const std::vector<Body>& bodies, const std::vector<int>& plainBody, const std::optional<Vec2>& pin) {
    double M = 0;
    Vec2 mc = Vec2::Zero(), P = Vec2::Zero();
    for (const Body& b : bodies) {
        M += b.mass;
        mc += b.mass * b.position;
        P += b.mass * b.velocity;
    }
    const Vec2 C = mc / M;
    Compound shape;
    double IC = 0;
    double LC = 0;  // angular momentum about C
    for (size_t i = 0; i < bodies.size(); ++i) {
        const Body& b = bodies[i];
        IC += b.inertia + b.mass * (b.position - C).squaredNorm();
        LC += b.inertia * b.angularVelocity + cross(b.position - C, b.mass * b.velocity);
        for (Part& p : partsAbout(b, plainBody[i], C)) shape.parts.push_back(p);
    }
    Body c;
    c.shape = std::move(shape);
    c.position = C;
    c.angle = 0;
    c.mass = M;
    c.invMass = 1.0 / M;
    c.inertia = IC;
    c.invInertia = 1.0 / IC;
    if (pin) {
        const Vec2 O = *pin;
        const double IO = IC + M * (C - O).squaredNorm();
        const double LO = LC + cross(C - O, P);  // about O = about C + (C - O) x P
        c.pin = FixedPin{O, IO};
        c.angularVelocity = LO / IO;
        c.velocity = cross(c.angularVelocity, C - O);
    } else {
        c.velocity = P / M;
        c.angularVelocity = LC / IC;
    }
    return c;
}

CarrierSet buildCarriers(const std::vector<Body>& bodies, const std::vector<Joint>& joints) {
    const int n = int(bodies.size());
    std::vector<int> group(n);
    std::iota(group.begin(), group.end(), 0);
    const auto root = [&](int i) {
        while (group[i] != i) i = group[i];
        return i;
    };
    for (const Joint& jt : joints)
        if (jt.type == JointType::Weld && jt.body2 != kWorld) {
            const int a = root(jt.body1), b = root(jt.body2);
            group[std::max(a, b)] = std::min(a, b);  // the group's root is its first body
        }
    std::vector<std::optional<Vec2>> pinOf(n);
    for (const Joint& jt : joints)
        if (jt.type == JointType::Pin && jt.body2 == kWorld) pinOf[root(jt.body1)] = jt.at;

    CarrierSet set;
    set.bodyCount = n;
    for (int i = 0; i < n; ++i) {
        if (root(i) != i) continue;
        std::vector<Body> members;
        std::vector<int> ids;
        for (int k = i; k < n; ++k)
            if (root(k) == i) members.push_back(bodies[k]), ids.push_back(k);
        if (members.size() == 1 && !pinOf[i]) {
            set.carriers.push_back(bodies[i]);
            set.plainBody.push_back(i);
            continue;
        }
        set.carriers.push_back(combinedCarrier(members, ids, pinOf[i]));
        set.plainBody.push_back(-1);
    }
    return set;
}

bool allPlain(const CarrierSet& set) {
    for (size_t c = 0; c < set.carriers.size(); ++c)
        if (set.plainBody[c] < 0 || set.carriers[c].pin) return false;
    return true;
}

std::vector<Body> expandCarriers(const std::vector<Body>& carriers, const std::vector<int>& plainBody, int bodyCount) {
    std::vector<Body> out(bodyCount);
    for (size_t c = 0; c < carriers.size(); ++c) {
        if (plainBody[c] >= 0) {
            out[plainBody[c]] = carriers[c];
            out[plainBody[c]].pin.reset();
            out[plainBody[c]].rope.reset();
            out[plainBody[c]].chain.reset();
            out[plainBody[c]].chainMember = -1;
            continue;
        }
        const auto& parts = std::get<Compound>(carriers[c].shape).parts;
        for (int k = 0; k < int(parts.size()); ++k) out[parts[k].body] = partBody(carriers[c], k);
    }
    return out;
}

int bodyOfPart(const CarrierSet& set, int c, int part) {
    if (set.plainBody[c] >= 0) return set.plainBody[c];
    const auto& parts = std::get<Compound>(set.carriers[c].shape).parts;
    return parts.at(part < 0 ? 0 : part).body;
}

Body impactProxy(const Body& carrier) {
    if (!carrier.pin) return carrier;
    Body p = carrier;
    p.position = carrier.pin->point;
    p.velocity = Vec2::Zero();
    p.mass = INFINITY;
    p.invMass = 0;
    p.inertia = carrier.pin->inertia;
    p.invInertia = 1.0 / carrier.pin->inertia;
    return p;
}

void takeFromProxy(Body& carrier, const Body& proxy) {
    if (!carrier.pin) {
        carrier.velocity = proxy.velocity;
        carrier.angularVelocity = proxy.angularVelocity;
        return;
    }
    carrier.angularVelocity = proxy.angularVelocity;
    carrier.velocity = cross(carrier.angularVelocity, carrier.position - carrier.pin->point);
}

SideTrace sideTrace(const Body& carrier, int plainBody) {
    SideTrace s;
    s.mass = carrier.mass;
    s.centre = carrier.position;
    s.inertia = carrier.inertia;
    if (plainBody >= 0) {
        s.parts.push_back(PartTrace{plainBody, carrier.mass, carrier.inertia, carrier.position});
    } else {
        const auto& parts = std::get<Compound>(carrier.shape).parts;
        for (int k = 0; k < int(parts.size()); ++k)
            s.parts.push_back(PartTrace{parts[k].body, parts[k].mass, parts[k].inertia, partBody(carrier, k).position});
    }
    if (carrier.pin) {
        s.pin = carrier.pin->point;
        s.pinInertia = carrier.pin->inertia;
    }
    return s;
}

double carrierEnergy(const Body& c) {
    if (c.isStatic) return 0;
    return 0.5 * c.mass * c.velocity.squaredNorm() + 0.5 * c.inertia * c.angularVelocity * c.angularVelocity;
}

double carrierAngularMomentum(const Body& c, const Vec2& O) {
    if (c.isStatic) return 0;
    return c.inertia * c.angularVelocity + cross(c.position - O, c.mass * c.velocity);
}

}  // namespace impulse
