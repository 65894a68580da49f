#include "friction_impulse.hpp"

#include <algorithm>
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

// Adds impulse P on body 1 (and -P on body 2) at world point x, with rotation.
void applyContactImpulse(Body& b1, Body& b2, const Vec2& P, const Vec2& x) {
    b1.velocity += b1.invMass * P;
    b2.velocity -= b2.invMass * P;
    b1.angularVelocity += b1.invInertia * cross(x - b1.position, P);
    b2.angularVelocity -= b2.invInertia * cross(x - b2.position, P);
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

namespace {

struct TwoPointResult {
    double lambda[2], tau[2];  // normal impulse magnitudes (j = -lambda) and friction impulses (along p)
    bool converged;
};

// Gauss-Seidel over the normal and tangential rows of both points; `mu` < 0 means unbounded
// friction (what sticking would need).
TwoPointResult coulombTwoPoints(const std::array<PointTrace, 2>& pts, const Body& b1, const Body& b2, const Vec2& n,
                                double e, double mu) {
    const Vec2 p = perp(n);
    Body a = b1, b = b2;  // working copies: only their velocities change
    TwoPointResult r{{-pts[0].j, -pts[1].j}, {0, 0}, false};
    const double vScale = std::max(std::abs(pts[0].vn), std::abs(pts[1].vn));
    bool allowed[2];
    double knn[2], ktt[2], target[2];
    for (int k = 0; k < 2; ++k) {
        allowed[k] = pts[k].vn > -1e-12 * vScale;
        const Eigen::Matrix2d M = effectiveMass(b1, b2, pts[k].point);
        knn[k] = n.dot(M * n);
        ktt[k] = p.dot(M * p);
        target[k] = pts[k].vn > 0 ? -e * pts[k].vn : 0.0;  // restitution for approaching points
        if (!allowed[k]) r.lambda[k] = 0;
        applyContactImpulse(a, b, -r.lambda[k] * n, pts[k].point);
    }
    double scale = 1e-300;
    for (int k = 0; k < 2; ++k) scale = std::max(scale, std::abs(pts[k].vn) / knn[k] + std::abs(pts[k].vt) / ktt[k]);
    for (int sweep = 0; sweep < 20000; ++sweep) {
        double change = 0;
        for (int step = 0; step < 2; ++step) {
            const int k = (sweep % 2 == 0) ? step : 1 - step;
            if (!allowed[k]) continue;
            const Vec2 x = pts[k].point;
            // Normal row: reach the restitution target, never pull.
            const double vn = (a.pointVelocity(x) - b.pointVelocity(x)).dot(n);
            const double newLambda = std::max(0.0, r.lambda[k] + (vn - target[k]) / knn[k]);
            applyContactImpulse(a, b, -(newLambda - r.lambda[k]) * n, x);
            change = std::max(change, std::abs(newLambda - r.lambda[k]));
            r.lambda[k] = newLambda;
            // Tangential row: stop the slip, within the friction cone of this point.
            const double vt = (a.pointVelocity(x) - b.pointVelocity(x)).dot(p);
            double newTau = r.tau[k] - vt / ktt[k];
            if (mu >= 0) newTau = std::clamp(newTau, -mu * r.lambda[k], mu * r.lambda[k]);
            applyContactImpulse(a, b, (newTau - r.tau[k]) * p, x);
            change = std::max(change, std::abs(newTau - r.tau[k]));
            r.tau[k] = newTau;
        }
        if (change <= 1e-14 * scale) {
            r.converged = true;
            break;
        }
    }
    return r;
}

double energyOf(const Body& b) {
    return b.isStatic ? 0.0 : 0.5 * b.mass * b.velocity.squaredNorm() + 0.5 * b.inertia * b.angularVelocity * b.angularVelocity;
}

double energyChangeTwo(const std::array<PointTrace, 2>& pts, const Body& b1, const Body& b2, const Vec2& n,
                       const TwoPointResult& r) {
    Body a = b1, b = b2;
    for (int k = 0; k < 2; ++k) applyContactImpulse(a, b, -r.lambda[k] * n + r.tau[k] * perp(n), pts[k].point);
    return energyOf(a) + energyOf(b) - energyOf(b1) - energyOf(b2);
}

}  // namespace

FrictionTrace frictionTwoPoints(std::array<PointTrace, 2>& pts, const Body& b1, const Body& b2, const Vec2& n,
                                double e, double mu) {
    FrictionTrace ft;
    ft.mu = mu;
    TwoPointResult r = coulombTwoPoints(pts, b1, b2, n, e, mu);
    const double tolerance = 1e-12 * (energyOf(b1) + energyOf(b2));
    if (energyChangeTwo(pts, b1, b2, n, r) > tolerance) {
        ft.energyCapped = true;
        double lo = 0, hi = mu;
        for (int i = 0; i < 50; ++i) {
            const double mid = 0.5 * (lo + hi);
            (energyChangeTwo(pts, b1, b2, n, coulombTwoPoints(pts, b1, b2, n, e, mid)) <= tolerance ? lo : hi) = mid;
        }
        r = coulombTwoPoints(pts, b1, b2, n, e, lo);
    }
    ft.converged = r.converged;
    const TwoPointResult stick = coulombTwoPoints(pts, b1, b2, n, e, -1.0);
    ft.stickingImpulse = stick.tau[0] + stick.tau[1];
    ft.limit = mu * (r.lambda[0] + r.lambda[1]);
    // Sticking: the friction found is all that stopping the slip needs (how it is split between
    // two corners on one face does not matter: both act at the same lever arm).
    const double total = r.tau[0] + r.tau[1];
    ft.sticking = !ft.energyCapped && std::abs(total - ft.stickingImpulse) <= 1e-9 * std::abs(ft.stickingImpulse) + 1e-300;
    for (int k = 0; k < 2; ++k) {
        pts[k].j = -r.lambda[k];
        pts[k].jt = r.tau[k];
    }
    return ft;
}

}  // namespace impulse
