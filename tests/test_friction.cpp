// Coulomb friction with sticking (src/physics/friction_impulse.cpp), through simulate() as a
// lesson runs it. Every expected value is a closed form derived by hand in the comment next to
// it, never the solver's own output pasted back.
//
// Conventions (vec.hpp): n points from body 1 to body 2, p = n rotated +90 degrees, body 1
// receives +j n + jt p (body 2 the opposite), j < 0 for approaching bodies,
// vn = (vp1 - vp2) . n > 0 approaching, vt = (vp1 - vp2) . p.
#include <doctest/doctest.h>

#include <random>

#include <cmath>

#include "physics/collide.hpp"
#include "physics/collision_response.hpp"
#include "physics/world.hpp"

using namespace impulse;

namespace {
const double kDeg = M_PI / 180.0;
const double kTight = 1e-9;  // relative: the time of impact places the contact to ~1e-9 m

double kinetic(double m, const Vec2& v, double I, double w) { return 0.5 * m * v.squaredNorm() + 0.5 * I * w * w; }

// ---------------------------------------------------------------------------------------------
// Case 1 scene: a disc (radius r, mass m, I = m r^2 / 2) falls without gravity onto a static
// floor whose top face is y = 0, moving with (vx, vy), vy < 0, and spinning at w (rad/s, CCW).
//
// With the ball as body 1 and the floor as body 2: n = (0, -1) (ball to floor), p = (1, 0).
// Contact point at the bottom of the ball: arm r1 = (0, -r).
//   vp1 = v + w x r1 = (vx - w * (-r), w * 0 + vy) = (vx + w r, vy),   vp2 = 0 (static floor)
//   vn  = vp1 . n = -vy > 0,   vt = u_t = vp1 . p = vx + w r
// (so a CCW spin w > 0 moves the bottom point forward, +x: for a ball moving to +x that is
// backspin; rolling without slipping would be w = -vx / r).
// Effective mass (friction_impulse.cpp): M = (1/m) Id + (1/I) r1p r1p^T, r1p = perp(r1) = (r, 0):
//   M_pp = 1/m + r^2/I = 3/m,   M_nn = 1/m,   M_np = 0  (the normal passes through the centre).
// Sticking (vn' = -e vn, vt' = 0) decouples:
//   Pn = -(1 + e) vn / M_nn = -(1 + e) m vn = (1 + e) m vy,   Pt = -vt / M_pp = -m u_t / 3.
// It holds iff |Pt| <= mu |Pn|, i.e.  mu >= mu* = |u_t| / (3 (1 + e) |vy|).
// Sliding: P = Pn (n + s mu p), s = sign(u_t); n . M (n + s mu p) = 1/m, so again
//   j = -(1 + e) m vn,   jt = s mu j = -sign(u_t) mu |j|.
// Either way, with P = j n + jt p = (jt, -j) on the ball:
//   vx' = vx + jt / m,   vy' = vy - j / m = -e vy,
//   w'  = w + (r1 x P) / I = w + (0 * (-j) - (-r) jt) / I = w + r jt / I = w + 2 jt / (m r).
// Sticking check: vx' + w' r = vx - u_t/3 + w r - 2 u_t/3 = 0.
// ---------------------------------------------------------------------------------------------
struct DiscOnFloor {
    double m = 2.0, r = 0.5;
    double vx = 3.0, vy = -4.0, w = 2.0;
    double e = 0.5;
    double I() const { return 0.5 * m * r * r; }
    double ut() const { return vx + w * r; }
    double muStar() const { return std::abs(ut()) / (3.0 * (1.0 + e) * std::abs(vy)); }
    double j() const { return (1.0 + e) * m * vy; }  // = -(1 + e) m vn
    double jtStick() const { return -m * ut() / 3.0; }
    double jtSlide(double mu) const { return (ut() > 0 ? 1.0 : -1.0) * mu * j(); }

    std::vector<Body> bodies(bool floorFirst) const {
        // Ball 1 m above the floor (gap 1 m), arrives at t = 1 / |vy| with the same v and w.
        const Body ball = makeDynamicBody(Circle{r}, m, Vec2(0, r + 1.0), 0, Vec2(vx, vy), w);
        const Body floor = makeStaticBody(Box{40, 1}, Vec2(0, -0.5), 0);
        if (floorFirst) return {floor, ball};
        return {ball, floor};
    }
};

void checkDiscOnFloor(const DiscOnFloor& s, double mu, bool expectSticking) {
    CAPTURE(s.w);
    CAPTURE(mu);
    WorldSettings ws;
    ws.restitution = s.e;
    ws.friction = mu;
    const SimulationResult res = simulate(s.bodies(false), ws);
    REQUIRE(res.collisions.size() == 1);
    const CollisionRecord& c = res.collisions[0];
    CHECK(c.time == doctest::Approx(1.0 / std::abs(s.vy)).epsilon(kTight));
    CHECK(c.models.friction);
    CHECK(c.models.rotation);
    REQUIRE(c.pointCount == 1);
    CHECK(c.normal.y() == doctest::Approx(-1.0).epsilon(1e-12));
    CHECK(c.tangent.x() == doctest::Approx(1.0).epsilon(1e-12));
    const PointTrace& pt = c.points[0];
    CHECK(pt.vn == doctest::Approx(-s.vy).epsilon(1e-12));
    CHECK(pt.vt == doctest::Approx(s.ut()).epsilon(kTight));

    const double jt = expectSticking ? s.jtStick() : s.jtSlide(mu);
    REQUIRE(c.friction.has_value());
    CHECK(c.friction->mu == mu);
    CHECK(c.friction->sticking == expectSticking);
    CHECK(c.friction->stickingImpulse == doctest::Approx(s.jtStick()).epsilon(kTight));
    CHECK(c.friction->limit == doctest::Approx(mu * std::abs(s.j())).epsilon(kTight));
    CHECK(pt.j == doctest::Approx(s.j()).epsilon(kTight));
    CHECK(c.impulse == doctest::Approx(s.j()).epsilon(kTight));
    CHECK(pt.jt == doctest::Approx(jt).epsilon(kTight));
    CHECK(std::abs(pt.jt) <= c.friction->limit * (1 + 1e-12));

    // After: vx' = vx + jt/m, vy' = -e vy, w' = w + 2 jt / (m r).
    const Vec2 v(s.vx + jt / s.m, -s.e * s.vy);
    const double w = s.w + 2.0 * jt / (s.m * s.r);
    CHECK(c.after[0].velocity.x() == doctest::Approx(v.x()).epsilon(kTight));
    CHECK(c.after[0].velocity.y() == doctest::Approx(v.y()).epsilon(kTight));
    CHECK(c.after[0].angularVelocity == doctest::Approx(w).epsilon(kTight));
    // Contact point after: vn' = -e vn; vt' = vx' + w' r (0 when sticking, same sign as u_t when
    // sliding: the sliding impulse is smaller than the one that would stop it).
    CHECK(pt.vnAfter == doctest::Approx(s.e * s.vy).epsilon(kTight));
    CHECK(pt.measuredRestitution == doctest::Approx(s.e).epsilon(kTight));
    if (expectSticking) {
        CHECK(std::abs(pt.vtAfter) < 1e-9 * std::abs(s.ut()));
    } else {
        CHECK(pt.vtAfter == doctest::Approx(v.x() + w * s.r).epsilon(kTight));
        CHECK(pt.vtAfter * s.ut() > 0);
    }
    // Energy: before and after from the closed forms, never gained.
    CHECK(c.audit.energyBefore == doctest::Approx(kinetic(s.m, Vec2(s.vx, s.vy), s.I(), s.w)).epsilon(1e-12));
    CHECK(c.audit.energyAfter == doctest::Approx(kinetic(s.m, v, s.I(), w)).epsilon(kTight));
    CHECK(c.audit.energyLost > 0);
    CHECK(c.audit.conserved);
    // The ball is body 1: its momentum changes by +(j n + jt p) = (jt, -j), all of it external.
    CHECK(c.audit.externalImpulse.x() == doctest::Approx(jt).epsilon(kTight));
    CHECK(c.audit.externalImpulse.y() == doctest::Approx(-s.j()).epsilon(kTight));
    CHECK(c.audit.momentumError <= 1e-12 * std::abs(s.j()));

    // Same scene with the floor listed first: n = (0, 1), p = (-1, 0), body 1 = floor.
    //   vt = (vp_floor - vp_ball) . p = (-(vx + w r)) (-1) = u_t,  vn = -vy:  the same numbers,
    // and the ball (body 2) receives -(j n + jt p) = (jt, -j): the same state after.
    const SimulationResult swapped = simulate(s.bodies(true), ws);
    REQUIRE(swapped.collisions.size() == 1);
    const CollisionRecord& d = swapped.collisions[0];
    CHECK(d.normal.y() == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(d.points[0].vt == doctest::Approx(s.ut()).epsilon(kTight));
    REQUIRE(d.friction.has_value());
    CHECK(d.friction->sticking == expectSticking);
    CHECK(d.points[0].j == doctest::Approx(s.j()).epsilon(kTight));
    CHECK(d.points[0].jt == doctest::Approx(jt).epsilon(kTight));
    CHECK(d.after[1].velocity.x() == doctest::Approx(v.x()).epsilon(kTight));
    CHECK(d.after[1].velocity.y() == doctest::Approx(v.y()).epsilon(kTight));
    CHECK(d.after[1].angularVelocity == doctest::Approx(w).epsilon(kTight));
    CHECK(d.audit.conserved);
}
}  // namespace

TEST_CASE("friction: spinning disc hits a static floor obliquely, sticking and sliding") {
    // m = 2 kg, r = 0.5 m, I = 0.25 kg m^2, v = (3, -4) m/s, e = 0.5.
    DiscOnFloor s;
    SUBCASE("backspin w = +2 rad/s: u_t = 3 + 1 = +4 m/s") {
        s.w = 2.0;
        // mu* = 4 / (3 * 1.5 * 4) = 2/9.
        CHECK(s.muStar() == doctest::Approx(2.0 / 9.0).epsilon(1e-15));
        SUBCASE("mu = 0.2 < 2/9 slides") {
            // j = 1.5 * 2 * (-4) = -12, jt = -0.2 * 12 = -2.4:
            // v' = (3 - 1.2, 2) = (1.8, 2), w' = 2 + 2 (-2.4) / 1 = -2.8, vt' = 1.8 - 1.4 = 0.4.
            CHECK(s.jtSlide(0.2) == doctest::Approx(-2.4).epsilon(1e-15));
            checkDiscOnFloor(s, 0.2, false);
        }
        SUBCASE("mu = 0.25 > 2/9 sticks") {
            // jt = -2 * 4 / 3 = -8/3: v' = (3 - 4/3, 2) = (5/3, 2), w' = 2 - 16/3 = -10/3.
            CHECK(s.jtStick() == doctest::Approx(-8.0 / 3.0).epsilon(1e-15));
            checkDiscOnFloor(s, 0.25, true);
        }
    }
    SUBCASE("over-spun topspin w = -14 rad/s: u_t = 3 - 7 = -4 m/s") {
        s.w = -14.0;
        CHECK(s.muStar() == doctest::Approx(2.0 / 9.0).epsilon(1e-15));
        SUBCASE("mu = 0.2 slides") {
            // jt = +2.4: v' = (4.2, 2), w' = -14 + 4.8 = -9.2, vt' = 4.2 - 4.6 = -0.4.
            CHECK(s.jtSlide(0.2) == doctest::Approx(2.4).epsilon(1e-15));
            checkDiscOnFloor(s, 0.2, false);
        }
        SUBCASE("mu = 0.25 sticks") {
            // jt = +8/3: v' = (13/3, 2), w' = -14 + 16/3 = -26/3.
            checkDiscOnFloor(s, 0.25, true);
        }
    }
}

TEST_CASE("friction: the disc's regime switches at mu* = |u_t| / (3 (1 + e) |vy|)") {
    DiscOnFloor s;
    s.vx = 1.0;
    s.vy = -2.0;
    s.w = 6.0;   // u_t = 1 + 3 = 4 m/s
    s.e = 0.8;   // mu* = 4 / (3 * 1.8 * 2) = 10/27 = 0.370...
    const double muStar = 10.0 / 27.0;
    CHECK(s.muStar() == doctest::Approx(muStar).epsilon(1e-15));
    SUBCASE("just below: slides") { checkDiscOnFloor(s, muStar * (1 - 1e-6), false); }
    SUBCASE("just above: sticks") { checkDiscOnFloor(s, muStar * (1 + 1e-6), true); }
}

// ---------------------------------------------------------------------------------------------
// Case 2: mu = 0 exactly turns the friction model off. Two balls (r = 0.5 m), m1 = 1 kg at the
// origin moving (4, 0) m/s and spinning at 5 rad/s, m2 = 3 kg at rest at (3, 0.5), e = 0.8.
// Contact when the centres are 1 m apart: ball 1 at (3 - cos 30, 0), so n = (cos 30, sin 30),
// t = (3 - cos 30) / 4. Frictionless closed form (spin plays no part):
//   vn = 4 cos 30,  j = -(1 + e) vn / (1/m1 + 1/m2) = -1.8 * 4 cos 30 * 3/4 = -5.4 cos 30,
//   v1' = v1 + j n / m1 = (4 - 5.4 * 3/4, -5.4 cos 30 / 2) = (-0.05, -2.7 cos 30),
//   v2' = -j n / m2 = 1.8 cos 30 (cos 30, 1/2) = (1.35, 0.9 cos 30),   w1' = w1 = 5.
// ---------------------------------------------------------------------------------------------
TEST_CASE("friction: mu = 0 exactly is the frictionless model, without rotation for two balls") {
    const double c30 = std::cos(30 * kDeg);
    const std::vector<Body> bodies = {makeDynamicBody(Circle{0.5}, 1.0, Vec2(0, 0), 0, Vec2(4, 0), 5.0),
                                      makeDynamicBody(Circle{0.5}, 3.0, Vec2(3, 0.5), 0, Vec2::Zero(), 0)};
    WorldSettings ws;
    ws.restitution = 0.8;
    ws.friction = 0.0;
    const SimulationResult res = simulate(bodies, ws);
    CHECK_FALSE(res.models.friction);
    CHECK_FALSE(res.models.rotation);
    REQUIRE(res.collisions.size() == 1);
    const CollisionRecord& c = res.collisions[0];
    CHECK_FALSE(c.models.friction);
    CHECK_FALSE(c.models.rotation);
    CHECK_FALSE(c.friction.has_value());
    CHECK(c.time == doctest::Approx((3 - c30) / 4).epsilon(kTight));
    CHECK(c.normal.x() == doctest::Approx(c30).epsilon(1e-8));
    CHECK(c.normal.y() == doctest::Approx(0.5).epsilon(1e-8));
    CHECK(c.points[0].jt == 0.0);
    CHECK(c.points[0].angular1 == 0.0);
    CHECK(c.impulse == doctest::Approx(-5.4 * c30).epsilon(1e-8));
    CHECK(c.after[0].velocity.x() == doctest::Approx(-0.05).epsilon(1e-7));
    CHECK(c.after[0].velocity.y() == doctest::Approx(-2.7 * c30).epsilon(1e-8));
    CHECK(c.after[1].velocity.x() == doctest::Approx(1.35).epsilon(1e-8));
    CHECK(c.after[1].velocity.y() == doctest::Approx(0.9 * c30).epsilon(1e-8));
    CHECK(c.after[0].angularVelocity == 5.0);
    CHECK(c.after[1].angularVelocity == 0.0);
    // The frictionless local-frame method ran and agrees.
    REQUIRE(c.localFrame.has_value());
    CHECK(c.localFrame->maxDifference < 1e-12);
    CHECK(c.audit.conserved);
}

// ---------------------------------------------------------------------------------------------
// Case 3: two equal discs (m = 1 kg, r = 0.5 m, I = m r^2 / 2 = 0.125 kg m^2), touching at t = 0.
// Ball 1 at the origin, v1 = (5, 0), w1 = 4 rad/s; ball 2 at 2 r (cos 30, sin 30), at rest,
// w2 = -2 rad/s; e = 0.5. n = (cos 30, sin 30), p = (-1/2, cos 30). Contact c = r n.
// Arms r1 = r n, r2 = -r n:  vp1 = v1 + w1 r p,  vp2 = v2 - w2 r p, so
//   vn = (v1 - v2) . n = 5 cos 30,   vt = (v1 - v2) . p + r (w1 + w2) = -2.5 + 1 = -1.5.
// Effective mass: r1p = r p, r2p = -r p, so M = (2/m) Id + (2 r^2 / I) p p^T:
//   M_nn = 2/m = 2,  M_pp = 2/m + 4/m = 6,  M_np = 0.
//   Sticking: Pn = -(1 + e) vn / 2 = -3.75 cos 30,  Pt = -vt / 6 = 0.25.
//   mu* = |vt| / (3 (1 + e) vn) = 1.5 / (22.5 cos 30) = 0.0770 (|Pt| <= mu |Pn|).
//   Sliding: n . M (n + s mu p) = 2, so j = Pn again and jt = s mu j, s = sign(vt) = -1.
// With P = j n + jt p on ball 1 (and -P on ball 2):
//   v1' = v1 + P/m,  v2' = v2 - P/m,  w1' = w1 + (r n x P)/I = w1 + r jt / I,
//   w2' = w2 - (-r n x P)/I = w2 + r jt / I   (r / I = 4).
// Angular momentum about c: L = I w1 + I w2 + (-r n) x m v1 + (r n) x m v2.
//   Before: 0.125 (4 - 2) - 0.5 (n x (5, 0)) = 0.25 - 0.5 (-2.5) = 1.5 kg m^2/s.
//   Change: spins 2 I (r jt / I) = 2 r jt; orbits -r n x P - r n x P = -2 r jt. Sum 0.
// Momentum (5, 0) kg m/s before and after.
// ---------------------------------------------------------------------------------------------
namespace {
void checkTwoDiscs(double mu, bool expectSticking) {
    CAPTURE(mu);
    const double m = 1.0, r = 0.5, I = 0.125, e = 0.5;
    const double c30 = std::cos(30 * kDeg);
    const Vec2 n(c30, 0.5), p(-0.5, c30);
    const Vec2 v1(5, 0), v2(0, 0);
    const double w1 = 4.0, w2 = -2.0;
    const std::vector<Body> bodies = {makeDynamicBody(Circle{r}, m, Vec2(0, 0), 0, v1, w1),
                                      makeDynamicBody(Circle{r}, m, 2 * r * n, 0, v2, w2)};
    WorldSettings ws;
    ws.restitution = e;
    ws.friction = mu;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(res.collisions.size() == 1);
    const CollisionRecord& c = res.collisions[0];
    CHECK(c.time == 0.0);
    CHECK(c.models.friction);
    CHECK(c.models.rotation);
    CHECK_FALSE(c.localFrame.has_value());
    const PointTrace& pt = c.points[0];
    CHECK(pt.vn == doctest::Approx(5 * c30).epsilon(1e-12));
    CHECK(pt.vt == doctest::Approx(-1.5).epsilon(1e-12));

    const double j = -3.75 * c30;
    const double jt = expectSticking ? 0.25 : -1.0 * mu * j;
    REQUIRE(c.friction.has_value());
    CHECK(c.friction->sticking == expectSticking);
    CHECK(c.friction->stickingImpulse == doctest::Approx(0.25).epsilon(1e-12));
    CHECK(c.friction->limit == doctest::Approx(mu * 3.75 * c30).epsilon(1e-12));
    CHECK(pt.j == doctest::Approx(j).epsilon(1e-12));
    CHECK(pt.jt == doctest::Approx(jt).epsilon(1e-12));
    CHECK(std::abs(pt.jt) <= mu * std::abs(pt.j) * (1 + 1e-12));

    const Vec2 P = j * n + jt * p;
    const Vec2 v1a = v1 + P / m, v2a = v2 - P / m;
    const double w1a = w1 + r * jt / I, w2a = w2 + r * jt / I;
    CHECK(c.after[0].velocity.x() == doctest::Approx(v1a.x()).epsilon(1e-12));
    CHECK(c.after[0].velocity.y() == doctest::Approx(v1a.y()).epsilon(1e-12));
    CHECK(c.after[1].velocity.x() == doctest::Approx(v2a.x()).epsilon(1e-12));
    CHECK(c.after[1].velocity.y() == doctest::Approx(v2a.y()).epsilon(1e-12));
    CHECK(c.after[0].angularVelocity == doctest::Approx(w1a).epsilon(1e-12));
    CHECK(c.after[1].angularVelocity == doctest::Approx(w2a).epsilon(1e-12));
    // vt' = vt + M_pp jt = -1.5 + 6 jt (0 when sticking).
    CHECK(pt.vtAfter == doctest::Approx(-1.5 + 6 * jt).epsilon(1e-12).scale(1.0));
    CHECK(pt.vnAfter == doctest::Approx(-e * 5 * c30).epsilon(1e-12));

    // Audit: about the contact point r n, L = 1.5 before and after; momentum (5, 0) throughout.
    CHECK(c.audit.referencePoint.x() == doctest::Approx(r * c30).epsilon(1e-12));
    CHECK(c.audit.referencePoint.y() == doctest::Approx(r * 0.5).epsilon(1e-12));
    CHECK(c.audit.angularMomentumBefore == doctest::Approx(1.5).epsilon(1e-12));
    CHECK(c.audit.angularMomentumAfter == doctest::Approx(1.5).epsilon(1e-12));
    CHECK(c.audit.momentumAfter.x() == doctest::Approx(5.0).epsilon(1e-12));
    CHECK(std::abs(c.audit.momentumAfter.y()) < 1e-12);
    CHECK(c.audit.externalImpulse.norm() == 0.0);
    CHECK(c.audit.momentumError < 1e-12);
    CHECK(c.audit.angularMomentumError < 1e-12);
    CHECK(c.audit.energyAfter == doctest::Approx(kinetic(m, v1a, I, w1a) + kinetic(m, v2a, I, w2a)).epsilon(1e-12));
    CHECK(c.audit.energyLost > 0);
    CHECK(c.audit.conserved);
}
}  // namespace

TEST_CASE("friction: two equal spinning discs, oblique, conserve momentum and angular momentum") {
    SUBCASE("mu = 0.05 < mu* slides: jt = -mu j = 0.1875 cos 30") { checkTwoDiscs(0.05, false); }
    SUBCASE("mu = 0.1 > mu* sticks: jt = 0.25") { checkTwoDiscs(0.1, true); }
}

// ---------------------------------------------------------------------------------------------
// Case 4: a box (w = 2 m, h = 1 m, m = 1 kg, I = m (w^2 + h^2) / 12 = 5/12) lands flat on a static
// floor (top face y = 0), moving (vx, -0.1) m/s without spin; e = 0.5, mu = 0.5.
// Box is body 1: n = (0, -1), p = (1, 0). Contact points at the bottom corners, arms (+-a, -b),
// a = 1, b = 0.5.
// Normal rows: K = [[A, B], [B, A]], A = 1/m + a^2/I = 3.4, B = 1/m - a^2/I = -1.4; both points
// approach at vn = 0.1, so lambda_k = (1 + e) vn / (A + B) = 0.15 / 2 = 0.075: j_k = -0.075,
// J = -0.15. After: V = (vx, 0.05), w = 0.
// Coulomb friction acts at each corner, within mu times that corner's own normal impulse
// (friction_impulse.hpp). Impulses on the box: front corner (arm (+a, -b)): (tf, lf), back
// corner (arm (-a, -b)): (tb, lb), with l >= 0 upward, t along x; T = tf + tb. Then, with
// 1/I = 2.4 and r x P = rx Py - ry Px:
//   Vx = vx + T,  Vy = -0.1 + lf + lb,  w = 2.4 (a lf - a lb + b T)   (both arms have ry = -b),
// both corners approach at 0.1, so restitution asks each to leave upward at e 0.1 = 0.05:
//   front: Vy + w a = 0.05,  back: Vy - w a = 0.05   =>  lf + lb = 0.15,  w = 0,  lf - lb = -b T.
// Sliding (friction at the limit at both corners, against the slip): T = -mu (lf + lb) = -0.075,
//   lf - lb = 0.0375: lf = 0.09375, lb = 0.05625; Vx = vx - 0.075 (still sliding if vx > 0.075).
// Sticking (the bottom face stops: Vx + w b = 0 with w = 0): T = -vx, allowed while
//   |T| <= mu (lf + lb) = 0.075: for vx = 0.05, lf - lb = 0.025: lf = 0.0875, lb = 0.0625.
// In both, the box leaves without spin, both corners separating at 0.05.
// ---------------------------------------------------------------------------------------------
namespace {
void checkBoxLanding(double vx, double T, double lf, double lb, bool expectSticking) {
    CAPTURE(vx);
    const double m = 1.0, a = 1.0, b = 0.5, I = 5.0 / 12.0, e = 0.5, mu = 0.5, vy = -0.1;
    const std::vector<Body> bodies = {makeDynamicBody(Box{2 * a, 2 * b}, m, Vec2(0, b + 0.05), 0, Vec2(vx, vy), 0),
                                      makeStaticBody(Box{40, 1}, Vec2(0, -0.5), 0)};
    WorldSettings ws;
    ws.restitution = e;
    ws.friction = mu;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(!res.collisions.empty());
    CHECK(res.collisions.size() == 1);  // nothing left approaching at that instant
    const CollisionRecord& c = res.collisions[0];
    CHECK(c.time == doctest::Approx(0.5).epsilon(kTight));
    REQUIRE(c.pointCount == 2);
    CHECK(c.normal.y() == doctest::Approx(-1.0).epsilon(1e-12));
    REQUIRE(c.friction.has_value());
    CHECK(c.friction->sticking == expectSticking);
    CHECK(c.friction->limit == doctest::Approx(mu * (lf + lb)).epsilon(1e-9));
    if (!expectSticking) CHECK(std::abs(c.friction->stickingImpulse) > c.friction->limit);
    else CHECK(c.friction->stickingImpulse == doctest::Approx(T).epsilon(1e-9));

    const double Vx = vx + T / m, Vy = vy + (lf + lb) / m, w = (a * lf - a * lb + b * T) / I;
    CHECK(std::abs(w) < 1e-12);
    CHECK(c.after[0].velocity.x() == doctest::Approx(Vx).epsilon(1e-9));
    CHECK(c.after[0].velocity.y() == doctest::Approx(Vy).epsilon(1e-9));
    CHECK(std::abs(c.after[0].angularVelocity - w) < 1e-9);

    const int front = c.points[0].point.x() > c.points[1].point.x() ? 0 : 1;
    const PointTrace &pf = c.points[front], &pb = c.points[1 - front];
    CHECK(pf.point.x() == doctest::Approx(vx * 0.5 + a).epsilon(kTight));
    CHECK(pb.point.x() == doctest::Approx(vx * 0.5 - a).epsilon(kTight));
    // The box is body 1 with n = (0, -1): an upward impulse l on it is j = -l.
    CHECK(pf.j == doctest::Approx(-lf).epsilon(1e-9));
    CHECK(pb.j == doctest::Approx(-lb).epsilon(1e-9));
    CHECK(pf.jt + pb.jt == doctest::Approx(T).epsilon(1e-9));
    for (const PointTrace* pt : {&pf, &pb}) CHECK(std::abs(pt->jt) <= mu * std::abs(pt->j) + 1e-12);
    CHECK(c.impulse == doctest::Approx(-(lf + lb)).epsilon(1e-9));
    // Both corners leave the floor at e 0.1 = 0.05 (vn < 0: separating).
    CHECK(pf.vnAfter == doctest::Approx(-0.05).epsilon(1e-9));
    CHECK(pb.vnAfter == doctest::Approx(-0.05).epsilon(1e-9));
    if (expectSticking) {
        CHECK(std::abs(pf.vtAfter) < 1e-9);
        CHECK(std::abs(pb.vtAfter) < 1e-9);
    } else {
        CHECK(pf.vtAfter == doctest::Approx(Vx).epsilon(1e-9));
    }
    CHECK(c.audit.energyBefore == doctest::Approx(kinetic(m, Vec2(vx, vy), I, 0)).epsilon(1e-12));
    CHECK(c.audit.energyAfter == doctest::Approx(kinetic(m, Vec2(Vx, Vy), I, w)).epsilon(1e-9));
    CHECK(c.audit.energyLost > 0);
    CHECK(c.audit.conserved);
}
}  // namespace

TEST_CASE("friction: a box lands flat while sliding (two-point contact)") {
    SUBCASE("vx = 4: slides, T = -0.075") { checkBoxLanding(4.0, -0.075, 0.09375, 0.05625, false); }
    SUBCASE("vx = 0.1: still slides, T = -0.075") { checkBoxLanding(0.1, -0.075, 0.09375, 0.05625, false); }
    SUBCASE("vx = 0.05: sticks, T = -0.05") { checkBoxLanding(0.05, -0.05, 0.0875, 0.0625, true); }
}

// The sticking landing (vx = 0.05 of case 4): no corner may slip afterwards.
TEST_CASE("friction: a box landing flat that sticks ends with its contact not slipping") {
    const std::vector<Body> bodies = {makeDynamicBody(Box{2, 1}, 1.0, Vec2(0, 0.55), 0, Vec2(0.05, -0.1), 0),
                                      makeStaticBody(Box{40, 1}, Vec2(0, -0.5), 0)};
    WorldSettings ws;
    ws.restitution = 0.5;
    ws.friction = 0.5;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(!res.collisions.empty());
    const CollisionRecord& c = res.collisions[0];
    REQUIRE(c.pointCount == 2);
    REQUIRE(c.friction.has_value());
    REQUIRE(c.friction->sticking);
    for (const PointTrace& pt : c.points) CHECK(std::abs(pt.vtAfter) < 1e-9);
}

// A box corner on the floor, where the normal and tangential rows of the effective mass couple
// (arm r not along n): Newton's restitution with Coulomb friction can then create energy (Kane's
// paradox) unless the solver guards against it. The 1.6 x 1.2 box (m = 1) is turned by
// theta = atan2(-0.8, -0.6) - atan2(-0.6, -0.8) so that its corner (-0.8, -0.6) sits at arm
// (-0.6, -0.8) from the centre, the lowest point; the centre is 0.8 above the floor's top.
// Two scenes found by a scan that gained energy (0.505 -> 0.6325 J sliding with the friction
// direction taken from the initial slip; 0.625 -> 0.74 J sticking), then a scan of many more.
TEST_CASE("friction: a box corner on the floor never gains energy") {
    const double theta = std::atan2(-0.8, -0.6) - std::atan2(-0.6, -0.8);
    auto impact = [&](double vt, double vn, double w, double e, double mu) {
        const std::vector<Body> bodies = {makeDynamicBody(Box{1.6, 1.2}, 1.0, Vec2(0, 0.8), theta, Vec2(vt, -vn), w),
                                          makeStaticBody(Box{40, 1}, Vec2(0, -0.5), 0)};
        WorldSettings ws;
        ws.restitution = e;
        ws.friction = mu;
        return simulate(bodies, ws);
    };
    SUBCASE("the two scenes") {
        for (auto [vt, mu] : {std::pair{0.1, 0.2}, std::pair{0.5, 0.6}}) {
            CAPTURE(vt);
            const SimulationResult r = impact(vt, 1.0, 0.0, 1.0, mu);
            REQUIRE(r.collisions.size() >= 1);
            const CollisionRecord& c = r.collisions[0];
            REQUIRE(c.pointCount == 1);
            CHECK(c.points[0].r1.x() == doctest::Approx(-0.6).epsilon(1e-9));
            CHECK(c.points[0].r1.y() == doctest::Approx(-0.8).epsilon(1e-9));
            CHECK(c.audit.energyLost >= -1e-12);
            CHECK(c.audit.conserved);
            CHECK(std::abs(c.points[0].jt) <= mu * std::abs(c.points[0].j) + 1e-12);
        }
    }
    SUBCASE("a scan of speeds, spins, e and mu") {
        std::mt19937_64 rng(20261213);
        auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53; };
        int impacts = 0;
        for (int i = 0; i < 3000; ++i) {
            const SimulationResult r = impact(uniform(-2, 2), uniform(0.1, 3), uniform(-3, 3), uniform(0, 1), uniform(0.01, 1.5));
            for (const CollisionRecord& c : r.collisions) {
                ++impacts;
                CAPTURE(i);
                CHECK(c.audit.energyLost >= -1e-12 * c.audit.energyBefore);
                CHECK(c.audit.conserved);
            }
        }
        CHECK(impacts >= 3000);
    }
}

// Resting on a rough face (resting_contact.hpp): sliding decelerates at mu g, a box stops and is
// held, a ball spins up until it rolls.
TEST_CASE("friction: resting bodies slide to a stop (box) or into rolling (disc)") {
    const double g = 9.81, mu = 0.4;
    WorldSettings ws;
    ws.gravity = Vec2(0, -g);
    ws.friction = mu;
    ws.restitution = 0.0;
    ws.duration = 3.0;
    SUBCASE("a box sliding at 2 m/s on the floor stops after v^2 / (2 mu g), at t = v / (mu g)") {
        // Placed resting on the floor (bottom at y = 0) moving along it.
        const std::vector<Body> bodies = {makeDynamicBody(Box{0.4, 0.2}, 1.0, Vec2(0, 0.1), 0, Vec2(2, 0), 0),
                                          makeStaticBody(Box{40, 1}, Vec2(0, -0.5), 0)};
        const SimulationResult r = simulate(bodies, ws);
        const Body& end = r.keyframes.back().bodies[0];
        CHECK(end.position.x() == doctest::Approx(4.0 / (2 * mu * g)).epsilon(1e-12));
        CHECK(end.velocity.norm() == 0.0);
        const double tStop = 2.0 / (mu * g);
        // The keyframe at the stop: the slip reaches zero exactly then.
        bool found = false;
        for (const Keyframe& k : r.keyframes)
            if (std::abs(k.time - tStop) < 1e-12) found = true;
        CHECK(found);
        // Half-way in time, the closed form x = v t - mu g t^2 / 2.
        const double th = 0.5 * tStop;
        CHECK(stateAt(r, th)[0].position.x() == doctest::Approx(2 * th - 0.5 * mu * g * th * th).epsilon(1e-12));
    }
    SUBCASE("a disc sliding without spin rolls from t = v0 / (3 mu g) at 2 v0 / 3") {
        // Disc: I = m r^2 / 2. Sliding: v' = -mu g, w' = -(m r f) / I with f = -mu g: w' = 2 mu g / r
        // (counter-clockwise... the slip v - r w falls at mu g + r (2 mu g / r) = 3 mu g), so the
        // slip 3 m/s ends at t = 1 / (mu g) with v = v0 - mu g t = 2 v0 / 3 = 2 m/s, rolling
        // clockwise for motion to +x: here w = -v/r in the lecture's sign convention.
        const double v0 = 3.0, r = 0.2;
        const std::vector<Body> bodies = {makeDynamicBody(Circle{r}, 1.0, Vec2(0, r), 0, Vec2(v0, 0), 0),
                                          makeStaticBody(Box{40, 1}, Vec2(0, -0.5), 0)};
        const SimulationResult res = simulate(bodies, ws);
        const Body& end = res.keyframes.back().bodies[0];
        CHECK(end.velocity.x() == doctest::Approx(2.0 * v0 / 3.0).epsilon(1e-12));
        CHECK(end.angularVelocity == doctest::Approx(-2.0 * v0 / 3.0 / r).epsilon(1e-12));
        const double tRoll = v0 / (3 * mu * g);
        const double xRoll = v0 * tRoll - 0.5 * mu * g * tRoll * tRoll;
        CHECK(end.position.x() == doctest::Approx(xRoll + 2.0 * v0 / 3.0 * (3.0 - tRoll)).epsilon(1e-12));
    }
}
