#include "chain_impact.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace impulse {

Body chainImpactProxy(const Body& member, const Eigen::Matrix2d& K, const Vec2& x) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(K);
    const double k1 = std::max(0.0, eig.eigenvalues()[0]);
    const double k2 = std::max(k1, eig.eigenvalues()[1]);
    const Vec2 u = eig.eigenvectors().col(1);
    const double s = std::sqrt(k2 - k1);
    const Vec2 r(s * u.y(), -s * u.x());  // perp(r) = s u
    Body p = member;
    p.chain.reset();
    p.chainMember = -1;
    p.pin.reset();
    p.rope.reset();
    p.isStatic = false;
    p.invMass = k1;
    p.mass = k1 > 0 ? 1.0 / k1 : INFINITY;
    p.invInertia = 1;
    p.inertia = 1;
    p.position = x - r;
    p.velocity = member.pointVelocity(x);
    p.angularVelocity = 0;
    return p;
}

ChainTrace chainTrace(const HingedChain& before, const ChainImpulse& after, int struck, const Eigen::Matrix2d& K,
                      const Vec2& x, const Vec2& n, const std::vector<int>& memberBody) {
    ChainTrace t;
    t.struck = struck;
    for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) t.inverseMass[i][k] = K(i, k);
    t.normalInverseMass = n.dot(K * n);
    for (size_t i = 0; i < before.members.size(); ++i) {
        const Body& b = before.members[i];
        const Body& a = after.members[i];
        ChainMemberTrace m;
        m.body = memberBody[i];
        m.mass = b.mass;
        m.inertia = b.inertia;
        m.centre = b.position;
        m.before = {b.velocity, b.angularVelocity};
        m.after = {a.velocity, a.angularVelocity};
        m.impulse = b.mass * (a.velocity - b.velocity);
        m.angularImpulse = b.inertia * (a.angularVelocity - b.angularVelocity);
        t.members.push_back(m);
    }
    for (size_t k = 0; k < before.pins.size(); ++k) {
        const ChainPin& p = before.pins[k];
        HingeTrace h;
        h.joint = p.joint;
        h.body1 = memberBody[p.a];
        h.body2 = p.b == kWorld ? -1 : memberBody[p.b];
        h.point = before.pinPoint(int(k));
        h.impulse = after.pinImpulses.at(k);
        t.hinges.push_back(h);
        if (p.b == kWorld && !t.worldPin) t.worldPin = p.world;
    }
    const Vec2 O = t.worldPin.value_or(x);
    for (size_t i = 0; i < before.members.size(); ++i) {
        const Body& b = before.members[i];
        const Body& a = after.members[i];
        t.angularMomentumBefore += b.inertia * b.angularVelocity + cross(b.position - O, b.mass * b.velocity);
        t.angularMomentumAfter += a.inertia * a.angularVelocity + cross(a.position - O, a.mass * a.velocity);
    }
    return t;
}

}  // namespace impulse
