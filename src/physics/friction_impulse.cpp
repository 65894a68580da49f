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

FrictionTrace frictionalImpulse(PointTrace& pt, const Body& b1, const Body& b2, const Vec2& n, double e, double mu) {
    const Vec2 p = perp(n);
    const Eigen::Matrix2d M = effectiveMass(b1, b2, pt.point);
    FrictionTrace ft;
    ft.mu = mu;
    // Sticking: vn' = -e vn and vt' = 0.
    const Vec2 du = -(1.0 + e) * pt.vn * n - pt.vt * p;
    const Vec2 P = M.ldlt().solve(du);
    const double Pn = P.dot(n), Pt = P.dot(p);
    ft.stickingImpulse = Pt;
    ft.limit = mu * std::abs(Pn);
    const double s = pt.vt > 0 ? 1.0 : -1.0;
    const double slideDen = n.dot(M * (n + s * mu * p));
    if (std::abs(Pt) <= ft.limit || slideDen <= 0) {
        ft.sticking = true;
        pt.j = Pn;
        pt.jt = Pt;
    } else {
        // Sliding throughout the impact: friction opposes vt with magnitude mu |j|.
        ft.sticking = false;
        pt.denominator = slideDen;
        pt.j = pt.numerator / slideDen;
        pt.jt = s * mu * pt.j;
        ft.limit = mu * std::abs(pt.j);
    }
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
