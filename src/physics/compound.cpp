#include "compound.hpp"

#include <cmath>

#include "collide.hpp"

namespace impulse {

Body partBody(const Body& compound, int k) {
    const Part& p = std::get<Compound>(compound.shape).parts.at(k);
    Body b = compound;
    b.shape = p.shape;
    b.position = compound.position + rotate(p.offset, compound.angle);
    b.angle = compound.angle + p.angle;
    b.velocity = compound.pointVelocity(b.position);
    b.mass = compound.isStatic ? INFINITY : p.mass;
    b.invMass = compound.isStatic ? 0.0 : 1.0 / p.mass;
    b.inertia = compound.isStatic ? INFINITY : p.inertia;
    b.invInertia = compound.isStatic || p.inertia == 0 ? 0.0 : 1.0 / p.inertia;
    b.pin.reset();
    b.rope.reset();
    b.chain.reset();
    b.chainMember = -1;
    return b;
}

std::vector<std::pair<int, Body>> partsOf(const Body& body) {
    std::vector<std::pair<int, Body>> out;
    if (const auto* c = std::get_if<Compound>(&body.shape)) {
        for (int k = 0; k < int(c->parts.size()); ++k) out.emplace_back(k, partBody(body, k));
    } else {
        out.emplace_back(-1, body);
    }
    return out;
}

namespace {

Manifold tagged(Manifold m, int partA, int partB) {
    m.part1 = partA;
    m.part2 = partB;
    return m;
}

}  // namespace

Manifold collideCompound(const Body& a, const Body& b, double tolerance) {
    Manifold best;
    best.separation = INFINITY;
    bool found = false;
    for (const auto& [ka, pa] : partsOf(a))
        for (const auto& [kb, pb] : partsOf(b)) {
            const Manifold m = collide(pa, pb, tolerance);
            if (!found || m.separation < best.separation) best = tagged(m, ka, kb), found = true;
        }
    return best;
}

std::vector<Manifold> touchingPartManifolds(const Body& a, const Body& b, double tolerance) {
    std::vector<Manifold> out;
    for (const auto& [ka, pa] : partsOf(a))
        for (const auto& [kb, pb] : partsOf(b)) {
            const Manifold m = collide(pa, pb, tolerance);
            if (m.pointCount > 0 && m.separation <= tolerance) out.push_back(tagged(m, ka, kb));
        }
    return out;
}

}  // namespace impulse
