#include "restitution_impulse.hpp"

#include <cmath>

namespace impulse {

void measurePoint(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, bool rotation) {
    const Vec2 p = perp(n);
    if (rotation) {
        pt.r1 = pt.point - b1.position;
        pt.r2 = pt.point - b2.position;
        pt.vp1 = b1.velocity + cross(b1.angularVelocity, pt.r1);  // v + w x r
        pt.vp2 = b2.velocity + cross(b2.angularVelocity, pt.r2);
    } else {
        // Without the rotation model (frictionless balls) spin adds nothing along n: vp = v.
        pt.vp1 = b1.velocity;
        pt.vp2 = b2.velocity;
    }
    pt.vn1 = pt.vp1.dot(n);
    pt.vn2 = pt.vp2.dot(n);
    pt.vn = (pt.vp1 - pt.vp2).dot(n);
    pt.vt = (pt.vp1 - pt.vp2).dot(p);
}

namespace {

// [(I^-1 (r x n)) x r] . n, which in the plane is (r x n)^2 / I.
double angularTerm(const Vec2& r, const Vec2& n, double invInertia) {
    const double rn = cross(r, n);
    return invInertia * rn * rn;
}

// Restitution applies to approaching points only; a point already separating just must not
// start to approach (target vn' <= 0), which is what b = vn asks.
double requiredChange(double vn, double e) { return vn > 0 ? (1.0 + e) * vn : vn; }

}  // namespace

void restitutionImpulse(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, double e, bool rotation) {
    pt.numerator = -(1.0 + e) * pt.vn;
    pt.invMass1 = b1.invMass;
    pt.invMass2 = b2.invMass;
    pt.angular1 = rotation ? angularTerm(pt.r1, n, b1.invInertia) : 0.0;
    pt.angular2 = rotation ? angularTerm(pt.r2, n, b2.invInertia) : 0.0;
    pt.denominator = pt.invMass1 + pt.invMass2 + pt.angular1 + pt.angular2;
    pt.j = pt.numerator / pt.denominator;
}

JointSolve solveTwoPoints(std::array<PointTrace, 2>& pts, const Body& b1, const Body& b2, const Vec2& n,
                          double e, bool rotation) {
    JointSolve js;
    for (auto& pt : pts) restitutionImpulse(pt, b1, b2, n, e, rotation);  // per-point terms, for the record
    // K_kl: change of (vp1 - vp2).n at point k per unit impulse magnitude at point l.
    double c1[2], c2[2];
    for (int k = 0; k < 2; ++k) {
        c1[k] = rotation ? cross(pts[k].r1, n) : 0.0;
        c2[k] = rotation ? cross(pts[k].r2, n) : 0.0;
    }
    for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l)
            js.K[k][l] = b1.invMass + b2.invMass + b1.invInertia * c1[k] * c1[l] + b2.invInertia * c2[k] * c2[l];
    for (int k = 0; k < 2; ++k) js.b[k] = requiredChange(pts[k].vn, e);

    const auto& K = js.K;
    const auto& b = js.b;
    double lambda[2] = {0, 0};
    const double det = K[0][0] * K[1][1] - K[0][1] * K[1][0];
    const double scale = K[0][0] * K[1][1];
    // Both points active: K lambda = b.
    bool solved = false;
    if (det > 1e-12 * scale) {
        const double l0 = (b[0] * K[1][1] - b[1] * K[0][1]) / det;
        const double l1 = (b[1] * K[0][0] - b[0] * K[1][0]) / det;
        if (l0 >= 0 && l1 >= 0) lambda[0] = l0, lambda[1] = l1, js.active = {true, true}, solved = true;
    }
    // One point active, the other separating at least as fast as required.
    for (int k = 0; k < 2 && !solved; ++k) {
        const int o = 1 - k;
        const double lk = b[k] / K[k][k];
        if (lk >= 0 && K[o][k] * lk - b[o] >= 0) {
            lambda[k] = lk;
            js.active[k] = true;
            solved = true;
        }
    }
    // A singular K (points that coincide) with both wanting impulse: share it equally, which
    // gives the same velocities as any other split (the rows are identical).
    if (!solved && b[0] > 0 && b[1] > 0) {
        lambda[0] = lambda[1] = 0.5 * std::max(b[0], b[1]) / K[0][0];
        js.active = {true, true};
    }
    for (int k = 0; k < 2; ++k) pts[k].j = -lambda[k];
    return js;
}

}  // namespace impulse
