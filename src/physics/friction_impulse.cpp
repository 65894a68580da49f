#include "friction_impulse.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace impulse {
namespace {

// Effective-mass matrix at world point x: the change of the relative point velocity
// (vp1 - vp2) per unit impulse P on body 1 (and -P on body 2):
//   M = (1/m1 + 1/m2) I + (1/I1) r1perp r1perp^T + (1/I2) r2perp r2perp^T.
Eigen::Matrix2d effectiveMass(const Body& b1, const Body& b2, const Vec2& x) {
    const Vec2 r1p = perp(x - b1.position), r2p = perp(x - b2.position);
    return (b1.invMass + b2.invMass) * Eigen::Matrix2d::Identity() + b1.invInertia * r1p * r1p.transpose() +
           b2.invInertia * r2p * r2p.transpose();
}

}  // namespace

namespace {

// The normal impulse that gives vn' = -e vn when the tangential impulse is Pt (M couples them).
double normalImpulseFor(const Eigen::Matrix2d& Mnp, double vn, double e, double Pt) {
    return (-(1.0 + e) * vn - Mnp(0, 1) * Pt) / Mnp(0, 0);
}

// Kinetic energy change of the two bodies for impulse (Pn, Pt) at the contact, with u the
// relative contact velocity in (n, p): dKE = P . u + P^T M P / 2.
double energyChange(const Eigen::Matrix2d& Mnp, const Eigen::Vector2d& u, const Eigen::Vector2d& P) {
    return P.dot(u) + 0.5 * P.dot(Mnp * P);
}

}  // namespace

FrictionTrace frictionalImpulse(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, double e, double mu) {
    const Vec2 p = perp(n);
    // The effective mass in the contact frame (n, p).
    Eigen::Matrix2d R;
    R.col(0) = n;
    R.col(1) = p;
    const Eigen::Matrix2d Mnp = R.transpose() * effectiveMass(b1, b2, pt.point) * R;
    const Eigen::Vector2d u(pt.vn, pt.vt);
    FrictionTrace ft;
    ft.mu = mu;
    // Sticking: vn' = -e vn and vt' = 0.
    const Eigen::Vector2d stick = Mnp.ldlt().solve(Eigen::Vector2d(-(1.0 + e) * pt.vn, -pt.vt));
    ft.stickingImpulse = stick(1);
    ft.limit = mu * std::abs(stick(0));
    Eigen::Vector2d P = stick;
    ft.sticking = std::abs(stick(1)) <= ft.limit;
    if (!ft.sticking) {
        // Sliding: friction at its limit mu |Pn|, in the direction sticking would need (which,
        // when n and p are coupled, can differ from the initial slip's direction).
        const double s = stick(1) > 0 ? 1.0 : -1.0;
        const double den = Mnp(0, 0) - s * mu * Mnp(0, 1);  // Pt = -s mu Pn with Pn < 0
        if (den > 0) {
            P(0) = -(1.0 + e) * pt.vn / den;
            P(1) = -s * mu * P(0);
        }
        ft.limit = mu * std::abs(P(0));
    }
    // Newton's restitution with friction can create energy when n and p are coupled (Kane's
    // paradox). Keep the largest share of the tangential impulse that gains none, re-solving
    // the normal impulse for each; without friction the impulse never gains energy (e <= 1).
    if (energyChange(Mnp, u, P) > 0) {
        ft.energyCapped = true;
        ft.sticking = false;
        const double Pt = P(1);
        double lo = 0, hi = 1;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            const Eigen::Vector2d Q(normalImpulseFor(Mnp, pt.vn, e, mid * Pt), mid * Pt);
            (energyChange(Mnp, u, Q) <= 0 ? lo : hi) = mid;
        }
        P = Eigen::Vector2d(normalImpulseFor(Mnp, pt.vn, e, lo * Pt), lo * Pt);
    }
    pt.j = P(0);
    pt.jt = P(1);
    pt.denominator = pt.j != 0 ? pt.numerator / pt.j : pt.denominator;
    return ft;
}

FrictionTrace frictionAtCentre(double& jt, const Body& b1, const Body& b2, const Vec2& centre, const Vec2& n,
                               double totalJ, double mu) {
    const Vec2 p = perp(n);
    const Eigen::Matrix2d M = effectiveMass(b1, b2, centre);
    const Vec2 u = b1.pointVelocity(centre) - b2.pointVelocity(centre);
    FrictionTrace ft;
    ft.mu = mu;
    ft.stickingImpulse = -u.dot(p) / p.dot(M * p);
    ft.limit = mu * std::abs(totalJ);
    ft.sticking = std::abs(ft.stickingImpulse) <= ft.limit;
    jt = ft.sticking ? ft.stickingImpulse : std::copysign(ft.limit, ft.stickingImpulse);
    return ft;
}

}  // namespace impulse
