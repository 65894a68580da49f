// Collision responses against closed forms derived by hand (the derivations are in the
// comments). Nothing here is the solver's own output pasted back.
//
// Conventions (vec.hpp): n points from body 1 to body 2, body 1 receives +j n, body 2
// receives -j n, so j < 0 for approaching bodies; vn = (vp1 - vp2) . n > 0 approaching.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <random>
#include <sstream>
#include <vector>

#include "physics/collide.hpp"
#include "physics/collision_response.hpp"
#include "physics/world.hpp"
#include "test_support.hpp"

using namespace impulse;


namespace {

constexpr double kDeg = M_PI / 180.0;

// ---------------------------------------------------------------- 1D closed form
// Momentum and Newton's law along the line of centres:
//   m1 v1 + m2 v2 = m1 v1' + m2 v2',   v1' - v2' = -e (v1 - v2).
// Substituting v2' = v1' + e (v1 - v2) into the first:
//   (m1 + m2) v1' = m1 v1 + m2 v2 - e m2 (v1 - v2) = (m1 - e m2) v1 + (1 + e) m2 v2,
// and symmetrically (m1 + m2) v2' = (m2 - e m1) v2 + (1 + e) m1 v1.
// The impulse on body 1 is m1 (v1' - v1) = -(1 + e) mu (v1 - v2) with mu = m1 m2 / (m1 + m2),
// and the kinetic energy lost is mu (1 - e^2) (v1 - v2)^2 / 2 (energy in the centre-of-mass
// frame, mu vrel^2 / 2, times 1 - e^2).
struct OneD {
    double v1, v2, j, energyLost;
};

OneD oneD(double m1, double m2, double v1, double v2, double e) {
    const double mu = m1 * m2 / (m1 + m2), vrel = v1 - v2;
    return {((m1 - e * m2) * v1 + (1 + e) * m2 * v2) / (m1 + m2), ((m2 - e * m1) * v2 + (1 + e) * m1 * v1) / (m1 + m2),
            -(1 + e) * mu * vrel, 0.5 * mu * (1 - e * e) * vrel * vrel};
}

// The single collision of a scene whose bodies touch at t = 0 (no duration: simulate() stops
// after the first collision and the simultaneous ones).
CollisionRecord onlyCollision(const std::vector<Body>& bodies, double e) {
    WorldSettings ws;
    ws.restitution = e;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(res.stop == StopReason::FirstCollision);
    REQUIRE(res.collisions.size() == 1);
    CHECK(res.collisions[0].time == 0.0);
    return res.collisions[0];
}

// Deterministic uniform numbers from std::mt19937_64 (whose output the standard fixes);
// std::uniform_real_distribution is implementation-defined, so it is not used.
struct Rng {
    std::mt19937_64 gen;
    explicit Rng(std::uint64_t seed) : gen(seed) {}
    double unit() { return double(gen() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    int index(int n) { return int(gen() % std::uint64_t(n)); }
};

// v + w x r and the closed-form single-point impulse of the lecture:
//   j = -(1 + e) vn / (1/m1 + 1/m2 + (r1 x n)^2 / I1 + (r2 x n)^2 / I2),
// with the effective mass m_eff = 1 / denominator; the energy lost is then
//   m_eff (1 - e^2) vn^2 / 2
// (the work of the impulse is j (vn + vn') / 2 along n with vn' = -e vn).
struct PointSolution {
    double vn, denominator, j, energyLost;
};

PointSolution pointSolution(const Body& b1, const Body& b2, const Vec2& x, const Vec2& n, double e) {
    const Vec2 r1 = x - b1.position, r2 = x - b2.position;
    const Vec2 vp1 = b1.velocity + cross(b1.angularVelocity, r1);
    const Vec2 vp2 = b2.velocity + cross(b2.angularVelocity, r2);
    const double vn = (vp1 - vp2).dot(n);
    const double c1 = cross(r1, n), c2 = cross(r2, n);
    const double den = b1.invMass + b2.invMass + b1.invInertia * c1 * c1 + b2.invInertia * c2 * c2;
    const double j = -(1 + e) * vn / den;
    return {vn, den, j, 0.5 * (1 - e * e) * vn * vn / den};
}

double kinetic(const Body& b) {
    return b.isStatic ? 0.0 : 0.5 * b.mass * b.velocity.squaredNorm() + 0.5 * b.inertia * b.angularVelocity * b.angularVelocity;
}

}  // namespace

// ============================================================================ 1D

TEST_CASE("1D collisions of two circles: velocities, impulse, energy, momentum, restitution") {
    struct Masses {
        double m1, m2;
    };
    const Masses masses[] = {{1, 1}, {1, 3}, {5, 1}, {1, 1000}, {1e6, 1}};
    const double r1 = 0.5, r2 = 0.8;
    const double v1 = 3.0, v2 = -2.0;  // approaching head-on at 5 m/s
    for (const Masses& M : masses)
        for (const double e : {0.0, 0.5, 1.0}) {
            CAPTURE(M.m1);
            CAPTURE(M.m2);
            CAPTURE(e);
            // Touching at t = 0 on the x axis: centres r1 + r2 apart.
            const std::vector<Body> bodies = {makeDynamicBody(Circle{r1}, M.m1, Vec2(0, 0), 0, Vec2(v1, 0), 0),
                                              makeDynamicBody(Circle{r2}, M.m2, Vec2(r1 + r2, 0), 0, Vec2(v2, 0), 0)};
            const CollisionRecord c = onlyCollision(bodies, e);
            const OneD x = oneD(M.m1, M.m2, v1, v2, e);
            const double vScale = 3.0;                                   // largest |v| involved
            const double pScale = M.m1 * std::abs(v1) + M.m2 * std::abs(v2);  // momentum scale
            const double eBefore = 0.5 * M.m1 * v1 * v1 + 0.5 * M.m2 * v2 * v2;

            CHECK(c.body1 == 0);
            CHECK(c.body2 == 1);
            CHECK_NEAR(c.normal.x(), 1.0, 1e-15);
            CHECK_NEAR(c.normal.y(), 0.0, 1e-15);
            CHECK(c.restitution == e);
            CHECK_FALSE(c.restingContact);
            REQUIRE(c.pointCount == 1);
            CHECK_NEAR(c.points[0].vn, v1 - v2, 1e-15 * vScale);

            CHECK_NEAR(c.after[0].velocity.x(), x.v1, 1e-12 * vScale);
            CHECK_NEAR(c.after[1].velocity.x(), x.v2, 1e-12 * vScale);
            CHECK(c.after[0].velocity.y() == 0.0);
            CHECK(c.after[1].velocity.y() == 0.0);
            CHECK_NEAR(c.impulse, x.j, 1e-12 * std::abs(x.j));

            // Energy: lost = mu (1 - e^2) vrel^2 / 2 (0 for e = 1).
            CHECK_NEAR(c.audit.energyBefore, eBefore, 1e-14 * eBefore);
            CHECK_NEAR(c.audit.energyLost, x.energyLost, 1e-12 * eBefore);
            // Momentum: the same before and after, to round-off, from the velocities themselves.
            const double pAfter = M.m1 * c.after[0].velocity.x() + M.m2 * c.after[1].velocity.x();
            CHECK_NEAR(pAfter, M.m1 * v1 + M.m2 * v2, 1e-13 * pScale);
            CHECK(c.audit.momentumError <= 1e-13 * pScale);
            CHECK(c.audit.conserved);

            // Newton's law at the contact: -vn'/vn == e.
            CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-12);
            CHECK_NEAR(c.points[0].vnAfter, -e * (v1 - v2), 1e-12 * vScale);

            // The lecture's first method (local frame) agrees.
            REQUIRE(c.localFrame.has_value());
            CHECK_NEAR(c.localFrame->v1nAfter, x.v1, 1e-12 * vScale);
            CHECK_NEAR(c.localFrame->v2nAfter, x.v2, 1e-12 * vScale);
            CHECK(c.localFrame->maxDifference <= 1e-12 * vScale);
        }
}

TEST_CASE("1D collisions through resolveCollision directly match the same closed form") {
    // Same physics without the event loop: collide() then resolveCollision().
    const double m1 = 1.0, m2 = 3.0, e = 0.5, v1 = 2.0, v2 = -1.0;
    Body a = makeDynamicBody(Circle{1.0}, m1, Vec2(-1, 0), 0, Vec2(v1, 0), 0);
    Body b = makeDynamicBody(Circle{1.0}, m2, Vec2(1, 0), 0, Vec2(v2, 0), 0);
    const Manifold m = collide(a, b, 1e-9);
    ResponseSettings rs;
    rs.restitution = e;
    const CollisionRecord c = resolveCollision(a, b, m, rs);
    // v1' = ((1 - 1.5) 2 + 1.5*3*(-1))/4 = (-1 - 4.5)/4 = -1.375,
    // v2' = ((3 - 0.5) (-1) + 1.5*1*2)/4 = (-2.5 + 3)/4 = 0.125.
    CHECK_NEAR(a.velocity.x(), -1.375, 1e-15);
    CHECK_NEAR(b.velocity.x(), 0.125, 1e-15);
    CHECK_NEAR(c.after[0].velocity.x(), -1.375, 1e-15);
    // j = -(1 + e) mu vrel = -1.5 * 0.75 * 3 = -3.375.
    CHECK_NEAR(c.impulse, -3.375, 1e-14);
    // Energy: 0.75 * 0.75 * 9 / 2 = 2.53125.
    CHECK_NEAR(c.audit.energyLost, 2.53125, 1e-13);
    CHECK(c.audit.conserved);
}

TEST_CASE("extreme mass ratios 1e6:1 and 1:1e6 to 1e-9 relative") {
    // Each velocity is compared relative to its own size, even the tiny ones
    // (a light ball hitting a heavy one at rest moves the heavy one at 2 m1 v1/(m1+m2) ~ 2e-6 v1).
    struct Case {
        double m1, m2, v1, v2;
    };
    const Case cases[] = {{1e6, 1, 1.0, 0.0}, {1, 1e6, 1.0, 0.0}, {1e6, 1, 2.0, -3.0}, {1, 1e6, 2.0, -3.0}};
    for (const Case& k : cases)
        for (const double e : {0.0, 0.5, 1.0}) {
            CAPTURE(k.m1);
            CAPTURE(k.m2);
            CAPTURE(k.v2);
            CAPTURE(e);
            const std::vector<Body> bodies = {makeDynamicBody(Circle{0.5}, k.m1, Vec2(0, 0), 0, Vec2(k.v1, 0), 0),
                                              makeDynamicBody(Circle{0.5}, k.m2, Vec2(1, 0), 0, Vec2(k.v2, 0), 0)};
            const CollisionRecord c = onlyCollision(bodies, e);
            const OneD x = oneD(k.m1, k.m2, k.v1, k.v2, e);
            CHECK_NEAR(c.after[0].velocity.x(), x.v1, 1e-9 * std::abs(x.v1));
            CHECK_NEAR(c.after[1].velocity.x(), x.v2, 1e-9 * std::abs(x.v2));
            CHECK_NEAR(c.impulse, x.j, 1e-9 * std::abs(x.j));
            // energyLost is a difference of energies up to 1e6 x larger: allow their round-off.
            const double eBefore = 0.5 * k.m1 * k.v1 * k.v1 + 0.5 * k.m2 * k.v2 * k.v2;
            CHECK_NEAR(c.audit.energyLost, x.energyLost, 1e-9 * x.energyLost + 1e-14 * eBefore);
            CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-9);
            CHECK(c.audit.conserved);
        }
    // The limits themselves: heavy on light at rest, e = 1: v_light' = 2 m1 v1 / (m1 + m2) -> 2 v1.
    const std::vector<Body> heavyOnLight = {makeDynamicBody(Circle{0.5}, 1e6, Vec2(0, 0), 0, Vec2(1, 0), 0),
                                            makeDynamicBody(Circle{0.5}, 1, Vec2(1, 0), 0, Vec2(0, 0), 0)};
    const CollisionRecord c = onlyCollision(heavyOnLight, 1.0);
    CHECK_NEAR(c.after[1].velocity.x(), 2e6 / (1e6 + 1), 1e-9 * 2);
    CHECK_NEAR(c.after[0].velocity.x(), (1e6 - 1) / (1e6 + 1), 1e-9);
}

// ============================================================================ oblique circles

TEST_CASE("oblique collision of two circles with unequal radii and masses") {
    // Ball 2 sits on the line of action at angle theta, touching ball 1: n = (cos t, sin t),
    // p = (-sin t, cos t). Frictionless: the p components are unchanged; the n components
    // follow the 1D closed form with v_n = v . n.
    const double r1 = 0.7, r2 = 1.3, m1 = 2.0, m2 = 5.0;
    const Vec2 c1(1.0, -2.0);
    const Vec2 v1(4.0, 0.5), v2(-1.0, -0.3);
    for (const double deg : {-60.0, -20.0, 0.0, 35.0, 80.0})
        for (const double e : {0.0, 0.7, 1.0}) {
            CAPTURE(deg);
            CAPTURE(e);
            const double th = deg * kDeg;
            const Vec2 n(std::cos(th), std::sin(th)), p(-std::sin(th), std::cos(th));
            const std::vector<Body> bodies = {makeDynamicBody(Circle{r1}, m1, c1, 0, v1, 0),
                                              makeDynamicBody(Circle{r2}, m2, c1 + (r1 + r2) * n, 0, v2, 0)};
            const double v1n = v1.dot(n), v2n = v2.dot(n);
            REQUIRE(v1n - v2n > 0.5);  // approaching along n
            const OneD x = oneD(m1, m2, v1n, v2n, e);
            const Vec2 v1After = x.v1 * n + v1.dot(p) * p;
            const Vec2 v2After = x.v2 * n + v2.dot(p) * p;

            const CollisionRecord c = onlyCollision(bodies, e);
            CHECK_NEAR(c.normal.x(), n.x(), 1e-14);
            CHECK_NEAR(c.normal.y(), n.y(), 1e-14);
            CHECK_NEAR(c.tangent.x(), p.x(), 1e-14);
            CHECK_NEAR(c.tangent.y(), p.y(), 1e-14);
            // Contact point: on the line of centres, r1 from centre 1.
            CHECK_NEAR(c.points[0].point.x(), (c1 + r1 * n).x(), 1e-14);
            CHECK_NEAR(c.points[0].point.y(), (c1 + r1 * n).y(), 1e-14);
            CHECK_NEAR(c.after[0].velocity.x(), v1After.x(), 1e-12 * 5);
            CHECK_NEAR(c.after[0].velocity.y(), v1After.y(), 1e-12 * 5);
            CHECK_NEAR(c.after[1].velocity.x(), v2After.x(), 1e-12 * 5);
            CHECK_NEAR(c.after[1].velocity.y(), v2After.y(), 1e-12 * 5);
            // Tangential components unchanged, each.
            CHECK_NEAR(Vec2(c.after[0].velocity).dot(p), v1.dot(p), 1e-12 * 5);
            CHECK_NEAR(Vec2(c.after[1].velocity).dot(p), v2.dot(p), 1e-12 * 5);
            CHECK_NEAR(c.impulse, x.j, 1e-12 * std::abs(x.j));
            // Only the normal part of the relative motion loses energy.
            CHECK_NEAR(c.audit.energyLost, x.energyLost, 1e-12 * 100);
            CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-12);
            CHECK(c.audit.conserved);
            // No spin appears: frictionless balls, impulse through the centres.
            CHECK(c.after[0].angularVelocity == 0.0);
            CHECK(c.after[1].angularVelocity == 0.0);
        }
}

// ============================================================================ static wall

TEST_CASE("ball on a static wall: v_n' = -e v_n, tangential unchanged, either body order") {
    // Wall: static 2 x 20 box at the origin turned by phi; its face e1 (local +x, x = 1) has the
    // world normal f = (cos phi, sin phi) and tangent s = (-sin phi, cos phi). The ball (r = 0.4,
    // m = 1.5) touches that face at 1.5 m along it, moving with v = -3 f + 1.2 s.
    // Infinite wall mass: v' = v - (1 + e)(v . f) f, i.e. v . f: -3 -> 3 e, v . s = 1.2 kept;
    // the wall's impulse on the ball is m (v' - v) = 3 (1 + e) m f, energy lost (1 - e^2) m 9 / 2.
    const double r = 0.4, m = 1.5;
    for (const double phiDeg : {0.0, 30.0, -50.0, 120.0})
        for (const double e : {0.0, 0.5, 1.0})
            for (const bool ballFirst : {true, false}) {
                CAPTURE(phiDeg);
                CAPTURE(e);
                CAPTURE(ballFirst);
                const double phi = phiDeg * kDeg;
                const Vec2 f(std::cos(phi), std::sin(phi)), s(-std::sin(phi), std::cos(phi));
                const Body wall = makeStaticBody(Box{2, 20}, Vec2(0, 0), phi);
                const Vec2 v = -3.0 * f + 1.2 * s;
                const Body ball = makeDynamicBody(Circle{r}, m, (1 + r) * f + 1.5 * s, 0, v, 0);
                const std::vector<Body> bodies = ballFirst ? std::vector<Body>{ball, wall} : std::vector<Body>{wall, ball};
                const int bi = ballFirst ? 0 : 1;
                const CollisionRecord c = onlyCollision(bodies, e);
                // n from body 1 to body 2: ball -> wall is -f, wall -> ball is +f.
                const Vec2 n = ballFirst ? Vec2(-f) : f;
                CHECK_NEAR(c.normal.x(), n.x(), 1e-14);
                CHECK_NEAR(c.normal.y(), n.y(), 1e-14);
                CHECK(c.points[0].feature == ContactFeature::CircleOnFace);
                const Vec2 vAfter = c.after[bi].velocity;
                CHECK_NEAR(vAfter.dot(f), 3.0 * e, 1e-13);
                CHECK_NEAR(vAfter.dot(s), 1.2, 1e-13);
                CHECK(std::abs(c.after[bi].angularVelocity) < 1e-12);  // impulse through the centre
                CHECK(c.after[1 - bi].velocity == Vec2::Zero());       // the wall never moves
                // j is on body 1 along n; either way its value is -(1 + e) m vn with vn = 3.
                CHECK_NEAR(c.impulse, -(1 + e) * m * 3.0, 1e-13);
                CHECK_NEAR(c.audit.externalImpulse.x(), (3.0 * (1 + e) * m * f).x(), 1e-13);
                CHECK_NEAR(c.audit.externalImpulse.y(), (3.0 * (1 + e) * m * f).y(), 1e-13);
                CHECK_NEAR(c.audit.energyLost, 0.5 * (1 - e * e) * m * 9.0, 1e-12);
                CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-12);
                CHECK(c.audit.conserved);
            }
}

// ============================================================================ off-centre box hit

TEST_CASE("circle hits a box face off-centre: impulse and spin from the lecture's formula") {
    // Box (body 2): w = 2, h = 1, mass m2 = 3 at the origin, angle 0: I2 = m2 (w^2 + h^2)/12
    // = 3 * 5 / 12 = 1.25. Circle (body 1): r = 0.25 at (-1.25, y0), touching the left face
    // x = -1 at the point x = (-1, y0). n = (1, 0) (circle -> box).
    //   r1 = (0.25, 0): r1 x n = 0 (no circle term);  r2 = (-1, y0): r2 x n = -y0.
    //   vp2 = v2 + w2 x r2 = (v2x - w2 y0, v2y - w2);  vn = v1x - (v2x - w2 y0).
    //   j = -(1 + e) vn / (1/m1 + 1/m2 + y0^2 / I2)
    //   v1' = v1 + j/m1 n,  w1' = w1;   v2' = v2 - j/m2 n,  w2' = w2 - (r2 x n) j / I2 = w2 + y0 j / I2.
    // Pushing +x on the left face above the centre (y0 > 0) spins the box clockwise (j < 0).
    const double w = 2, h = 1, m2 = 3, I2 = m2 * (w * w + h * h) / 12.0, r = 0.25;
    REQUIRE(I2 == 1.25);
    struct Case {
        double m1, y0, w2;
        Vec2 v2;
    };
    const Case cases[] = {{1.0, 0.3, 0.0, Vec2(0, 0)},     {1.0, -0.45, 0.0, Vec2(0, 0)},
                          {1.0, 0.0, 0.0, Vec2(0, 0)},     {2.5, 0.3, 0.7, Vec2(-0.5, 0.2)},
                          {1e6, 0.4, 0.0, Vec2(0, 0)},     {1e-6, -0.2, 0.0, Vec2(0, 0)}};
    const Vec2 v1(4.0, 0.6);
    for (const Case& k : cases)
        for (const double e : {0.0, 0.5, 1.0}) {
            CAPTURE(k.m1);
            CAPTURE(k.y0);
            CAPTURE(k.w2);
            CAPTURE(e);
            const std::vector<Body> bodies = {makeDynamicBody(Circle{r}, k.m1, Vec2(-1 - r, k.y0), 0, v1, 0),
                                              makeDynamicBody(Box{w, h}, m2, Vec2(0, 0), 0, k.v2, k.w2)};
            const double vn = v1.x() - (k.v2.x() - k.w2 * k.y0);
            const double den = 1 / k.m1 + 1 / m2 + k.y0 * k.y0 / I2;
            const double j = -(1 + e) * vn / den;
            const CollisionRecord c = onlyCollision(bodies, e);
            REQUIRE(c.pointCount == 1);
            const PointTrace& pt = c.points[0];
            CHECK(pt.feature == ContactFeature::CircleOnFace);
            CHECK_NEAR(c.normal.x(), 1.0, 1e-15);
            CHECK_NEAR(pt.point.x(), -1.0, 1e-15);
            CHECK_NEAR(pt.point.y(), k.y0, 1e-15);
            CHECK_NEAR(pt.vn, vn, 1e-14);
            CHECK_NEAR(pt.angular1, 0.0, 1e-15);
            CHECK_NEAR(pt.angular2, k.y0 * k.y0 / I2, 1e-14);
            CHECK_NEAR(c.impulse, j, 1e-9 * std::abs(j));
            CHECK_NEAR(c.after[0].velocity.x(), v1.x() + j / k.m1, 1e-9 * std::abs(v1.x() + j / k.m1) + 1e-14);
            CHECK_NEAR(c.after[0].velocity.y(), v1.y(), 1e-14);
            CHECK(std::abs(c.after[0].angularVelocity) < 1e-12);
            CHECK_NEAR(c.after[1].velocity.x(), k.v2.x() - j / m2, 1e-9 * std::abs(k.v2.x() - j / m2));
            CHECK_NEAR(c.after[1].velocity.y(), k.v2.y(), 1e-14);
            // Spin change of the box: -(r2 x n) j / I2 = y0 j / I2.
            CHECK_NEAR(c.after[1].angularVelocity - k.w2, k.y0 * j / I2, 1e-9 * std::abs(k.y0 * j / I2) + 1e-14);
            if (k.y0 > 0) CHECK(c.after[1].angularVelocity < k.w2);  // clockwise kick above the centre
            CHECK_NEAR(pt.measuredRestitution, e, 1e-9);
            CHECK_NEAR(c.audit.energyLost, 0.5 * (1 - e * e) * vn * vn / den,
                       1e-9 * 0.5 * vn * vn / den + 1e-14 * c.audit.energyBefore);
            CHECK(c.audit.conserved);
        }
}

// ============================================================================ randomized

TEST_CASE("randomized oblique box-box corner-on-face collisions conserve and restitute") {
    // Box 1 (w1 x h1, angle a1) and box 2 turned by psi relative to it, psi mod 90 deg in
    // [15, 75] deg, so box 2 has a unique deepest corner toward each face of box 1. That corner
    // is put on face k of box 1 at a fraction of the face's half-length: a single-point contact,
    // corner of box 2 on face of box 1, n = box 1's face normal. The closed form is
    // pointSolution(); the audit must pass, no energy may be gained and -vn'/vn must equal e.
    Rng rng(0x5eed'b0c5ULL);
    int checked = 0;
    for (int sample = 0; sample < 300; ++sample) {
        CAPTURE(sample);
        const double w1 = rng.uniform(0.5, 3), h1 = rng.uniform(0.5, 3), w2 = rng.uniform(0.5, 3),
                     h2 = rng.uniform(0.5, 3);
        const double m1 = rng.logUniform(0.1, 10), m2 = rng.logUniform(0.1, 10);
        const double a1 = rng.uniform(-M_PI, M_PI);
        const double psi = rng.uniform(15, 75) * kDeg + rng.index(4) * 0.5 * M_PI;
        const Vec2 c1(rng.uniform(-5, 5), rng.uniform(-5, 5));
        const int face = rng.index(4);
        const Vec2 nLocal[4] = {Vec2(0, -1), Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0)};
        const Vec2 nl = nLocal[face], tl = perp(nl);
        const double halfNormal = (face % 2 == 0) ? 0.5 * h1 : 0.5 * w1;  // centre-to-face distance
        const double halfFace = (face % 2 == 0) ? 0.5 * w1 : 0.5 * h1;
        const Vec2 contactLocal = halfNormal * nl + rng.uniform(-0.8, 0.8) * halfFace * tl;
        // Deepest corner of box 2 along -nl (in box 1's frame).
        Vec2 deepest;
        double best = INFINITY;
        for (const Vec2& corner : {Vec2(-w2 / 2, -h2 / 2), Vec2(w2 / 2, -h2 / 2), Vec2(w2 / 2, h2 / 2),
                                  Vec2(-w2 / 2, h2 / 2)}) {
            const Vec2 rc = rotate(corner, psi);
            if (rc.dot(nl) < best) best = rc.dot(nl), deepest = rc;
        }
        const Vec2 c2Local = contactLocal - deepest;
        const Vec2 x = c1 + rotate(contactLocal, a1), n = rotate(nl, a1);
        const Vec2 c2 = c1 + rotate(c2Local, a1);
        Body b1 = makeDynamicBody(Box{w1, h1}, m1, c1, a1, Vec2::Zero(), 0);
        Body b2 = makeDynamicBody(Box{w2, h2}, m2, c2, a1 + psi, Vec2::Zero(), 0);
        // Velocities until the contact approaches at >= 0.2 m/s (flip them all if it separates).
        double vn = 0;
        while (std::abs(vn) < 0.2) {
            b1.velocity = Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5));
            b2.velocity = Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5));
            b1.angularVelocity = rng.uniform(-5, 5);
            b2.angularVelocity = rng.uniform(-5, 5);
            vn = pointSolution(b1, b2, x, n, 0).vn;
        }
        if (vn < 0) {
            b1.velocity = -b1.velocity, b2.velocity = -b2.velocity;
            b1.angularVelocity = -b1.angularVelocity, b2.angularVelocity = -b2.angularVelocity;
        }
        const double e = rng.unit();
        const bool swap = rng.index(2) == 1;  // also test body 2 -> body 1 order
        Body& first = swap ? b2 : b1;
        Body& second = swap ? b1 : b2;
        const Vec2 nFirstToSecond = swap ? Vec2(-n) : n;
        const PointSolution expect = pointSolution(first, second, x, nFirstToSecond, e);
        REQUIRE(expect.vn > 0.19);
        const double eBefore = kinetic(first) + kinetic(second);
        const double pScale = first.mass * first.velocity.norm() + second.mass * second.velocity.norm();
        const Vec2 pBefore = first.mass * first.velocity + second.mass * second.velocity;

        const Manifold man = collide(first, second, 1e-9);
        REQUIRE(man.pointCount == 1);
        CHECK(std::abs(man.separation) <= 1e-12);
        CHECK_NEAR(man.normal.x(), nFirstToSecond.x(), 1e-12);
        CHECK_NEAR(man.normal.y(), nFirstToSecond.y(), 1e-12);
        CHECK_NEAR(man.points[0].point.x(), x.x(), 1e-12);
        CHECK_NEAR(man.points[0].point.y(), x.y(), 1e-12);
        CHECK(man.points[0].feature == (swap ? ContactFeature::CornerOfBody1 : ContactFeature::CornerOfBody2));

        ResponseSettings rs;
        rs.restitution = e;
        rs.models.rotation = true;
        const CollisionRecord c = resolveCollision(first, second, man, rs);
        CHECK(c.audit.conserved);
        CHECK(c.audit.energyLost >= -1e-12 * eBefore);  // never gained
        CHECK_NEAR(c.audit.energyLost, expect.energyLost, 1e-9 * eBefore);
        CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-9);
        CHECK_NEAR(c.impulse, expect.j, 1e-9 * std::abs(expect.j));
        const Vec2 pAfter = first.mass * first.velocity + second.mass * second.velocity;
        CHECK((pAfter - pBefore).norm() <= 1e-12 * pScale);
        ++checked;
    }
    CHECK(checked == 300);
}

TEST_CASE("randomized circle-box collisions on faces and corners conserve and restitute") {
    // A box (random size, mass, angle) and a circle touching it either on a face (at a fraction
    // of the face half-length: n = face normal) or at a corner (centre at r along a direction
    // strictly inside the corner's exterior quadrant: n = that direction). Single point; the
    // circle's arm is along n so only the box contributes an angular term.
    Rng rng(20240611ULL);
    for (int sample = 0; sample < 300; ++sample) {
        CAPTURE(sample);
        const double w = rng.uniform(0.4, 3), h = rng.uniform(0.4, 3), angle = rng.uniform(-M_PI, M_PI);
        const double mBox = rng.logUniform(0.1, 10), mBall = rng.logUniform(0.1, 10), r = rng.uniform(0.2, 1.5);
        const Vec2 cb(rng.uniform(-5, 5), rng.uniform(-5, 5));
        const bool onCorner = rng.index(2) == 1;
        Vec2 xLocal, nLocal;
        if (!onCorner) {
            const int face = rng.index(4);
            const Vec2 nl[4] = {Vec2(0, -1), Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0)};
            const double halfNormal = (face % 2 == 0) ? 0.5 * h : 0.5 * w;
            const double halfFace = (face % 2 == 0) ? 0.5 * w : 0.5 * h;
            nLocal = nl[face];
            xLocal = halfNormal * nLocal + rng.uniform(-0.9, 0.9) * halfFace * perp(nLocal);
        } else {
            const int k = rng.index(4);
            const double sx = (k == 1 || k == 2) ? 1 : -1, sy = (k >= 2) ? 1 : -1;
            const double phi = rng.uniform(5, 85) * kDeg;
            xLocal = Vec2(sx * w / 2, sy * h / 2);
            nLocal = Vec2(sx * std::cos(phi), sy * std::sin(phi));
        }
        const Vec2 x = cb + rotate(xLocal, angle), nOut = rotate(nLocal, angle);  // out of the box
        Body box = makeDynamicBody(Box{w, h}, mBox, cb, angle, Vec2::Zero(), 0);
        Body ball = makeDynamicBody(Circle{r}, mBall, x + r * nOut, 0, Vec2::Zero(), 0);
        double vn = 0;
        while (std::abs(vn) < 0.2) {
            box.velocity = Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5));
            ball.velocity = Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5));
            box.angularVelocity = rng.uniform(-5, 5);
            ball.angularVelocity = rng.uniform(-5, 5);
            vn = pointSolution(box, ball, x, nOut, 0).vn;
        }
        if (vn < 0) {
            box.velocity = -box.velocity, ball.velocity = -ball.velocity;
            box.angularVelocity = -box.angularVelocity, ball.angularVelocity = -ball.angularVelocity;
        }
        const double e = rng.unit();
        const bool ballFirst = rng.index(2) == 1;
        Body& first = ballFirst ? ball : box;
        Body& second = ballFirst ? box : ball;
        const Vec2 n = ballFirst ? Vec2(-nOut) : nOut;
        const PointSolution expect = pointSolution(first, second, x, n, e);
        REQUIRE(expect.vn > 0.19);
        const double eBefore = kinetic(first) + kinetic(second);
        const double pScale = first.mass * first.velocity.norm() + second.mass * second.velocity.norm();
        const Vec2 pBefore = first.mass * first.velocity + second.mass * second.velocity;
        const double ballSpin = ball.angularVelocity;

        const Manifold man = collide(first, second, 1e-9);
        REQUIRE(man.pointCount == 1);
        CHECK(std::abs(man.separation) <= 1e-12);
        CHECK_NEAR(man.normal.x(), n.x(), 1e-12);
        CHECK_NEAR(man.normal.y(), n.y(), 1e-12);
        CHECK_NEAR(man.points[0].point.x(), x.x(), 1e-12);
        CHECK_NEAR(man.points[0].point.y(), x.y(), 1e-12);
        CHECK(man.points[0].feature == (onCorner ? ContactFeature::CircleOnCorner : ContactFeature::CircleOnFace));

        ResponseSettings rs;
        rs.restitution = e;
        rs.models.rotation = true;
        const CollisionRecord c = resolveCollision(first, second, man, rs);
        CHECK(c.audit.conserved);
        CHECK(c.audit.energyLost >= -1e-12 * eBefore);
        CHECK_NEAR(c.audit.energyLost, expect.energyLost, 1e-9 * eBefore);
        CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-9);
        CHECK_NEAR(c.impulse, expect.j, 1e-9 * std::abs(expect.j));
        const Vec2 pAfter = first.mass * first.velocity + second.mass * second.velocity;
        CHECK((pAfter - pBefore).norm() <= 1e-12 * pScale);
        // Frictionless, impulse through the ball's centre: its spin is unchanged.
        CHECK_NEAR(ball.angularVelocity, ballSpin, 1e-9 * (std::abs(ballSpin) + 1));
    }
}

TEST_CASE("corner-on-corner impact of two aligned boxes: the impulse acts at the touching corners") {
    // A: 2 x 2, 1 kg, at the origin moving (1, 1); B: 2 x 2, 1 kg, at rest at (2 + g, 2 + g).
    // Both axis gaps close at t = g, when A's corner (1 + g, 1 + g) meets B's corner: an exact
    // corner-on-corner contact. Whichever face normal collide() picks, (1, 0) or (0, 1):
    //   r1 = (1, 1), r2 = (-1, -1) (the touching corners from each centre), vn = 1,
    //   (r1 x n)^2 = (r2 x n)^2 = 1, I = m (4 + 4)/12 = 2/3, so with e = 1
    //   j = -2 * 1 / (1 + 1 + 1.5 + 1.5) = -0.4, |w1'| = |w2'| = |r x n| |j| / I = 0.6.
    const double g = 0.04;
    const std::vector<Body> bodies = {makeDynamicBody(Box{2, 2}, 1, Vec2(0, 0), 0, Vec2(1, 1), 0),
                                      makeDynamicBody(Box{2, 2}, 1, Vec2(2 + g, 2 + g), 0, Vec2::Zero(), 0)};
    WorldSettings ws;
    ws.restitution = 1.0;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(res.collisions.size() == 1);
    const CollisionRecord& c = res.collisions[0];
    CHECK_NEAR(c.time, g, 1e-12);
    REQUIRE(c.pointCount == 1);
    const bool axisNormal = std::abs(c.normal.x() * c.normal.y()) < 1e-12;
    CHECK(axisNormal);
    // The contact point is where the corners touch, (1 + g, 1 + g), not elsewhere on an edge.
    CHECK((c.points[0].point - Vec2(1 + g, 1 + g)).norm() <= 1e-9);
    CHECK_NEAR(c.impulse, -0.4, 1e-12);
    CHECK_NEAR(std::abs(c.after[0].angularVelocity), 0.6, 1e-12);
    CHECK_NEAR(std::abs(c.after[1].angularVelocity), 0.6, 1e-12);
    CHECK(c.audit.conserved);
}
