#include "hinged_chain.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace impulse {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// RK4 steps are at most this long (s), as on a single pin (pinned_motion.hpp).
constexpr double kMaxStep = 1e-4;

// The chain's coordinates, in member order: (x, y, theta) and (vx, vy, w).
struct ChainState {
    VectorXd q, v;
};

ChainState stateOf(const HingedChain& c) {
    const int n = int(c.members.size());
    ChainState s{VectorXd(3 * n), VectorXd(3 * n)};
    for (int i = 0; i < n; ++i) {
        const Body& b = c.members[i];
        s.q.segment<3>(3 * i) << b.position.x(), b.position.y(), b.angle;
        s.v.segment<3>(3 * i) << b.velocity.x(), b.velocity.y(), b.angularVelocity;
    }
    return s;
}

void setState(HingedChain& c, const ChainState& s) {
    for (int i = 0; i < int(c.members.size()); ++i) {
        Body& b = c.members[i];
        b.position = Vec2(s.q[3 * i], s.q[3 * i + 1]);
        b.angle = s.q[3 * i + 2];
        b.velocity = Vec2(s.v[3 * i], s.v[3 * i + 1]);
        b.angularVelocity = s.v[3 * i + 2];
    }
}

VectorXd inverseMass(const HingedChain& c) {
    const int n = int(c.members.size());
    VectorXd w(3 * n);
    for (int i = 0; i < n; ++i) w.segment<3>(3 * i) << c.members[i].invMass, c.members[i].invMass, c.members[i].invInertia;
    return w;
}

// The pins' arms at pose q, their velocity rows G (2 per pin) and their gaps phi.
struct PinRows {
    MatrixXd G;
    VectorXd phi;
    std::vector<Vec2> ra, rb;
};

PinRows pinRows(const HingedChain& c, const VectorXd& q) {
    const int p = int(c.pins.size()), n = int(c.members.size());
    PinRows r{MatrixXd::Zero(2 * p, 3 * n), VectorXd(2 * p), {}, {}};
    for (int k = 0; k < p; ++k) {
        const ChainPin& pin = c.pins[k];
        const Vec2 xa(q[3 * pin.a], q[3 * pin.a + 1]);
        const Vec2 ra = rotate(pin.localA, q[3 * pin.a + 2]);
        r.G.block<2, 2>(2 * k, 3 * pin.a) = Eigen::Matrix2d::Identity();
        r.G.block<2, 1>(2 * k, 3 * pin.a + 2) = perp(ra);
        Vec2 other = pin.world, rb = Vec2::Zero();
        if (pin.b != kWorld) {
            const Vec2 xb(q[3 * pin.b], q[3 * pin.b + 1]);
            rb = rotate(pin.localB, q[3 * pin.b + 2]);
            other = xb + rb;
            r.G.block<2, 2>(2 * k, 3 * pin.b) = -Eigen::Matrix2d::Identity();
            r.G.block<2, 1>(2 * k, 3 * pin.b + 2) = -perp(rb);
        }
        r.phi.segment<2>(2 * k) = xa + ra - other;
        r.ra.push_back(ra);
        r.rb.push_back(rb);
    }
    return r;
}

// (G W G^T)^+ y for the inverse masses W, by complete orthogonal decomposition: the minimum-norm
// least-squares solution, so that a locked chain's redundant pins share their reaction.
VectorXd solvePins(const MatrixXd& G, const VectorXd& W, const VectorXd& y) {
    const MatrixXd A = G * W.asDiagonal() * G.transpose();
    return A.completeOrthogonalDecomposition().solve(y);
}

// dv/dt at (q, v): M^-1 (F + G^T lambda).
VectorXd acceleration(const HingedChain& c, const VectorXd& W, const VectorXd& q, const VectorXd& v) {
    const int n = int(c.members.size());
    VectorXd F = VectorXd::Zero(3 * n);
    for (int i = 0; i < n; ++i) F.segment<2>(3 * i) = c.members[i].mass * c.gravity;
    const VectorXd a0 = W.cwiseProduct(F);
    if (c.pins.empty()) return a0;
    const PinRows r = pinRows(c, q);
    VectorXd gamma(2 * c.pins.size());
    for (size_t k = 0; k < c.pins.size(); ++k) {
        const ChainPin& pin = c.pins[k];
        const double wa = v[3 * pin.a + 2], wb = pin.b == kWorld ? 0.0 : v[3 * pin.b + 2];
        gamma.segment<2>(2 * k) = wa * wa * r.ra[k] - wb * wb * r.rb[k];
    }
    const VectorXd lambda = solvePins(r.G, W, gamma - r.G * a0);
    return a0 + W.cwiseProduct(r.G.transpose() * lambda);
}

// Back onto the pins: positions by Gauss-Newton on the gaps (M-weighted, the smallest move),
// then the velocities onto G v = 0.
void project(const HingedChain& c, const VectorXd& W, ChainState& s) {
    if (c.pins.empty()) return;
    for (int it = 0; it < 3; ++it) {
        const PinRows r = pinRows(c, s.q);
        if (r.phi.lpNorm<Eigen::Infinity>() == 0) break;
        s.q -= W.cwiseProduct(r.G.transpose() * solvePins(r.G, W, r.phi));
    }
    const PinRows r = pinRows(c, s.q);
    s.v -= W.cwiseProduct(r.G.transpose() * solvePins(r.G, W, r.G * s.v));
}

double scaleOf(const HingedChain& c) {
    double s = 1e-300;
    for (const Body& b : c.members) s = std::max(s, b.position.norm() + boundingRadius(b.shape));
    return s;
}

// The members' columns J_x = [I, perp(x - c_m)] of an impulse at x on member m (2 x 3n).
MatrixXd pointRows(const HingedChain& c, int m, const Vec2& x) {
    MatrixXd J = MatrixXd::Zero(2, 3 * c.members.size());
    J.block<2, 2>(0, 3 * m) = Eigen::Matrix2d::Identity();
    J.block<2, 1>(0, 3 * m + 2) = perp(x - c.members[m].position);
    return J;
}

// Per pin, each member's largest distance from its centre to its pins or its outline: the chain
// lies within the sum of their diameters of any of its points.
double chainDiameterBound(const HingedChain& c) {
    std::vector<double> e(c.members.size());
    for (size_t i = 0; i < c.members.size(); ++i) e[i] = boundingRadius(c.members[i].shape);
    for (const ChainPin& p : c.pins) {
        e[p.a] = std::max(e[p.a], p.localA.norm());
        if (p.b != kWorld) e[p.b] = std::max(e[p.b], p.localB.norm());
    }
    double d = 0;
    for (double x : e) d += 2 * x;
    return d;
}

}  // namespace

bool HingedChain::pinnedToWorld() const {
    return std::any_of(pins.begin(), pins.end(), [](const ChainPin& p) { return p.b == kWorld; });
}

Vec2 HingedChain::pinPoint(int k) const { return members[pins[k].a].toWorld(pins[k].localA); }

double HingedChain::largestGap() const {
    double g = 0;
    for (size_t k = 0; k < pins.size(); ++k) {
        const ChainPin& p = pins[k];
        const Vec2 other = p.b == kWorld ? p.world : members[p.b].toWorld(p.localB);
        g = std::max(g, (pinPoint(int(k)) - other).norm());
    }
    return g;
}

double HingedChain::kineticEnergy() const {
    double t = 0;
    for (const Body& b : members) t += 0.5 * b.mass * b.velocity.squaredNorm() + 0.5 * b.inertia * b.angularVelocity * b.angularVelocity;
    return t;
}

double HingedChain::potentialEnergy() const {
    double v = 0;
    for (const Body& b : members) v -= b.mass * gravity.dot(b.position);
    return v;
}

HingedChain makeHingedChain(std::vector<Body> members, const std::vector<ChainPin>& worldPins, const Vec2& gravity) {
    HingedChain c;
    c.members = std::move(members);
    c.gravity = gravity;
    for (const ChainPin& w : worldPins) {
        // worldPins carry the pin's world point in `world` for both sides; to member frames.
        ChainPin p = w;
        const Body& a = c.members[p.a];
        p.localA = rotate(w.world - a.position, -a.angle);
        if (p.b != kWorld) {
            const Body& b = c.members[p.b];
            p.localB = rotate(w.world - b.position, -b.angle);
        }
        c.pins.push_back(p);
    }
    ChainState s = stateOf(c);
    const VectorXd W = inverseMass(c);
    const PinRows r = pinRows(c, s.q);
    s.v -= W.cwiseProduct(r.G.transpose() * solvePins(r.G, W, r.G * s.v));
    setState(c, s);
    return c;
}

HingedChain advancedChain(const HingedChain& chain, double dt) {
    HingedChain c = chain;
    if (!(dt > 0)) return c;
    const int steps = std::max(1, int(std::ceil(dt / kMaxStep)));
    const double h = dt / steps;
    const VectorXd W = inverseMass(c);
    ChainState s = stateOf(c);
    for (int k = 0; k < steps; ++k) {
        const VectorXd& q = s.q;
        const VectorXd& v = s.v;
        const VectorXd a1 = acceleration(c, W, q, v);
        const VectorXd q2 = q + 0.5 * h * v, v2 = v + 0.5 * h * a1;
        const VectorXd a2 = acceleration(c, W, q2, v2);
        const VectorXd q3 = q + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
        const VectorXd a3 = acceleration(c, W, q3, v3);
        const VectorXd q4 = q + h * v3, v4 = v + h * a3;
        const VectorXd a4 = acceleration(c, W, q4, v4);
        ChainState next{q + (h / 6) * (v + 2 * v2 + 2 * v3 + v4), v + (h / 6) * (a1 + 2 * a2 + 2 * a3 + a4)};
        project(c, W, next);
        s = std::move(next);
    }
    setState(c, s);
    return c;
}

Eigen::Matrix2d chainInverseMass(const HingedChain& c, int m, const Vec2& x) {
    const VectorXd W = inverseMass(c);
    const MatrixXd J = pointRows(c, m, x);
    const MatrixXd WJt = W.asDiagonal() * J.transpose();  // 3n x 2
    Eigen::Matrix2d K = J * WJt;
    if (!c.pins.empty()) {
        const PinRows r = pinRows(c, stateOf(c).q);
        const MatrixXd A = r.G * W.asDiagonal() * r.G.transpose();
        const MatrixXd GWJt = r.G * WJt;
        K -= GWJt.transpose() * A.completeOrthogonalDecomposition().solve(GWJt);
    }
    return 0.5 * (K + K.transpose());  // symmetric to the last bit
}

ChainImpulse applyChainImpulse(const HingedChain& chain, int m, const Vec2& x, const Vec2& P) {
    HingedChain c = chain;
    const VectorXd W = inverseMass(c);
    const VectorXd f = pointRows(c, m, x).transpose() * P;  // generalised impulse
    VectorXd dv = W.cwiseProduct(f);
    ChainImpulse out;
    if (!c.pins.empty()) {
        const PinRows r = pinRows(c, stateOf(c).q);
        const VectorXd lambda = -solvePins(r.G, W, r.G * dv);
        dv += W.cwiseProduct(r.G.transpose() * lambda);
        for (size_t k = 0; k < c.pins.size(); ++k) out.pinImpulses.push_back(lambda.segment<2>(2 * k));
    }
    ChainState s = stateOf(c);
    s.v += dv;
    setState(c, s);
    out.members = std::move(c.members);
    return out;
}

ChainBounds chainBounds(const HingedChain& c, int m) {
    ChainBounds b;
    b.reach = chainDiameterBound(c);
    const Body& me = c.members[m];
    const double rho = boundingRadius(me.shape);
    const double g = c.gravity.norm();
    double T = c.kineticEnergy();
    if (c.pinnedToWorld()) {
        const auto it = std::find_if(c.pins.begin(), c.pins.end(), [](const ChainPin& p) { return p.b == kWorld; });
        b.anchor = it->world;
        // Every centre stays within `reach` of the pin: its potential energy cannot fall below
        // -m g . O - m |g| reach, so the kinetic energy cannot rise above T + what that frees.
        for (const Body& x : c.members) T += x.mass * (c.gravity.dot(b.anchor - x.position) + g * b.reach);
        T = std::max(T, 0.0);
        b.speed0 = std::sqrt(2 * T * me.invMass) + std::sqrt(2 * T * me.invInertia) * rho;
        b.growth = 0;
        return b;
    }
    // Free: the centre of mass flies (uniform gravity leaves the motion about it alone).
    double M = 0;
    Vec2 P = Vec2::Zero(), mc = Vec2::Zero();
    for (const Body& x : c.members) M += x.mass, P += x.mass * x.velocity, mc += x.mass * x.position;
    const Vec2 V = P / M;
    const double Trel = std::max(0.0, T - 0.5 * M * V.squaredNorm());
    b.anchor = mc / M;
    b.anchorVelocity = V;
    b.anchorMoves = true;
    b.speed0 = V.norm() + std::sqrt(2 * Trel * me.invMass) + std::sqrt(2 * Trel * me.invInertia) * rho;
    b.growth = g;
    return b;
}

}  // namespace impulse
