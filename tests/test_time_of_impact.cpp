// Time of impact against closed forms derived by hand, to 1e-12 s.
#include <doctest/doctest.h>

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "physics/collide.hpp"
#include "physics/motion.hpp"
#include "physics/time_of_impact.hpp"
#include "test_support.hpp"

using namespace impulse;


namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kG = 9.81;
const Vec2 kGravity(0.0, -kG);

double separationAt(const Body& a, const Vec2& accA, const Body& b, const Vec2& accB, double t) {
    return separation(advanced(a, accA, t), advanced(b, accB, t));
}

// The time of impact, checked against the closed form `expected` (to 1e-12 s), and the state
// at the returned time: touching (|separation| <= the 1e-9 m tolerance), not overlapping
// beyond it, and the same time with the bodies given in the other order.
void checkToi(const Body& a, const Vec2& accA, const Body& b, const Vec2& accB, double horizon, double expected) {
    const ToiSettings s;
    const std::optional<double> t = timeOfImpact(a, accA, b, accB, horizon, s);
    REQUIRE(t.has_value());
    CHECK_NEAR(*t, expected, 1e-12);
    const double d = separationAt(a, accA, b, accB, *t);
    CHECK(d >= -1e-9);
    CHECK(d <= 1e-9);
    const std::optional<double> swapped = timeOfImpact(b, accB, a, accA, horizon, s);
    REQUIRE(swapped.has_value());
    CHECK_NEAR(*swapped, expected, 1e-12);
}

}  // namespace

TEST_CASE("straight-line approach of two circles: t = gap / closing speed") {
    // r1 = 0.5 at x = 0 moving +2, r2 = 1 at x = 5 moving -1: gap 5 - 1.5 = 3.5, closing 3 m/s.
    const Body a = makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(2, 0), 0);
    const Body b = makeDynamicBody(Circle{1.0}, 1, Vec2(5, 0), 0, Vec2(-1, 0), 0);
    checkToi(a, Vec2::Zero(), b, Vec2::Zero(), 100, 3.5 / 3.0);

    // The same along the diagonal u = (0.6, 0.8), from (1, 1): still 3.5 / 3.
    const Vec2 u(0.6, 0.8);
    const Body c = makeDynamicBody(Circle{0.5}, 1, Vec2(1, 1), 0, 2 * u, 0);
    const Body d = makeDynamicBody(Circle{1.0}, 1, Vec2(1, 1) + 5 * u, 0, -u, 0);
    checkToi(c, Vec2::Zero(), d, Vec2::Zero(), 100, 3.5 / 3.0);

    // Only one moves, slowly: gap 0.25 at 0.01 m/s -> 25 s.
    const Body e = makeDynamicBody(Circle{1.0}, 1, Vec2(0, 0), 0, Vec2(0, 0), 0);
    const Body f = makeDynamicBody(Circle{1.0}, 1, Vec2(0, 2.25), 0, Vec2(0, -0.01), 0);
    checkToi(e, Vec2::Zero(), f, Vec2::Zero(), 100, 25.0);
}

TEST_CASE("oblique approach of two circles: first root of |d + w t| = r1 + r2") {
    // d = xb - xa = (4, 1.5), w = vb - va = (-2, -0.5), R = 0.3 + 0.7 = 1:
    //   |w|^2 t^2 + 2 (d.w) t + |d|^2 - R^2 = 0,  |w|^2 = 4.25, d.w = -8.75, |d|^2 - R^2 = 17.25.
    // Smaller root, in the form without cancellation: t = c / (-(d.w) + sqrt((d.w)^2 - |w|^2 c)),
    // c = 17.25: sqrt(76.5625 - 73.3125) = sqrt(3.25).
    const Body a = makeDynamicBody(Circle{0.3}, 1, Vec2(0, 0), 0, Vec2(1, 0.5), 0);
    const Body b = makeDynamicBody(Circle{0.7}, 2, Vec2(4, 1.5), 0, Vec2(-1, 0), 0);
    const double t = 17.25 / (8.75 + std::sqrt(3.25));
    checkToi(a, Vec2::Zero(), b, Vec2::Zero(), 100, t);
    // At that instant the centres are exactly R apart along d + w t.
    const Vec2 dT = Vec2(4, 1.5) + t * Vec2(-2, -0.5);
    CHECK_NEAR(dT.norm(), 1.0, 1e-14);

    // A grazing-free oblique approach under the same gravity on both: the relative motion is
    // still the straight line, so the time is the same.
    checkToi(a, kGravity, b, kGravity, 100, t);
}

TEST_CASE("ball falling under gravity onto a static floor box") {
    // Floor: static 10 x 1 box at (0, -0.5), top face y = 0. Ball r = 0.25 at height
    // y = 2.25 (gap h = 2), vertical speed v0. Gap(t) = h + v0 t - g t^2 / 2 = 0:
    //   t = (v0 + s) / g = 2 h / (s - v0),  s = sqrt(v0^2 + 2 g h)
    // (the first form for v0 >= 0, the second for v0 < 0: neither cancels).
    const Body floor = makeStaticBody(Box{10, 1}, Vec2(0, -0.5), 0);
    const double h = 2.0;
    for (const double v0 : {0.0, 1.0, -1.5, 4.0}) {
        CAPTURE(v0);
        const Body ball = makeDynamicBody(Circle{0.25}, 1, Vec2(0.3, 0.25 + h), 0, Vec2(0.4, v0), 0);
        const double s = std::sqrt(v0 * v0 + 2 * kG * h);
        const double t = v0 >= 0 ? (v0 + s) / kG : 2 * h / (s - v0);
        checkToi(ball, kGravity, floor, Vec2::Zero(), 100, t);
    }
}

TEST_CASE("ball touching the floor and moving up comes back after 2 v0 / g") {
    // Touching at t = 0 (separation 0) and leaving at v0 = 3 m/s: gap(t) = v0 t - g t^2/2 = 0
    // again at t = 2 v0 / g. Also: the search must not return the contact at t = 0.
    const Body floor = makeStaticBody(Box{10, 1}, Vec2(0, -0.5), 0);
    const Body ball = makeDynamicBody(Circle{0.25}, 1, Vec2(0, 0.25), 0, Vec2(0, 3), 0);
    REQUIRE(separation(ball, floor) == 0.0);
    checkToi(ball, kGravity, floor, Vec2::Zero(), 100, 2 * 3.0 / kG);
}

TEST_CASE("projectile on a parabola hits a vertical wall") {
    // Wall: static 1 x 20 box at (5.5, 0), face x = 5. Ball r = 0.2 from the origin at (3, 4):
    // x(t) = 3 t reaches 5 - 0.2 at t = 1.6 s, when y = 4 * 1.6 - 9.81 * 1.6^2 / 2 = -6.1568
    // (inside the face, |y| < 10).
    const Body wall = makeStaticBody(Box{1, 20}, Vec2(5.5, 0), 0);
    const Body ball = makeDynamicBody(Circle{0.2}, 1, Vec2(0, 0), 0, Vec2(3, 4), 0);
    checkToi(ball, kGravity, wall, Vec2::Zero(), 100, 1.6);
}

TEST_CASE("projectile on a parabola hits a tilted wall: quadratic along the face normal") {
    // Wall: static 2 x 40 box at the origin turned 120 deg; face e1 has the outward normal
    // f = (cos 120, sin 120) and lies on f.x = 1. The ball (r = 0.3) from p0 = (-3, 4) with
    // v0 = (2, 1) touches it when f.p(t) = 1 + r, p(t) = p0 + v0 t + g t^2/2:
    //   A t^2 + B t + C = 0,  A = f.g / 2 < 0,  B = f.v0,  C = f.p0 - 1 - r > 0,
    // positive root without cancellation (B < 0): t = 2 C / (-B + sqrt(B^2 - 4 A C)).
    const double phi = 120 * kDeg, r = 0.3;
    const Vec2 f(std::cos(phi), std::sin(phi)), s(-std::sin(phi), std::cos(phi));
    const Vec2 p0(-3, 4), v0(2, 1);
    const double A = 0.5 * f.dot(kGravity), B = f.dot(v0), C = f.dot(p0) - 1 - r;
    REQUIRE(A < 0);
    REQUIRE(B < 0);
    REQUIRE(C > 0);
    const double t = 2 * C / (-B + std::sqrt(B * B - 4 * A * C));
    // The touching point is well inside the 40 m face (|s . x| < 19), so it is a face contact.
    const Vec2 pT = p0 + v0 * t + 0.5 * kGravity * t * t;
    REQUIRE(std::abs(s.dot(pT - r * f)) < 19);
    const Body wall = makeStaticBody(Box{2, 40}, Vec2(0, 0), phi);
    const Body ball = makeDynamicBody(Circle{r}, 1, p0, 0, v0, 0);
    checkToi(ball, kGravity, wall, Vec2::Zero(), 100, t);
}

TEST_CASE("spinning square box reaches a wall with a corner") {
    // Square of half-size a at the origin, not translating, angle theta(t) = theta0 + w t.
    // Its corners are at a sqrt(2) (cos, sin)(theta + 45 deg + k 90 deg); the largest x is
    //   X(theta) = a (|cos theta| + |sin theta|),
    // = a sqrt 2 cos(theta - 45 deg) on [0, 90 deg] (corner v1 = (a, -a)) and
    // = a sqrt 2 cos(theta + 45 deg) on [-90 deg, 0] (corner v2 = (a, a)).
    // X is smallest (= a) at theta = 0 and grows towards |theta| = 45 deg (a sqrt 2).
    // Wall face at x = D with a < D < a sqrt 2; let alpha = acos(D / (a sqrt 2)) in (0, 45 deg).
    //  w > 0 from theta0 in [0, 45 deg - alpha):  contact at theta = 45 deg - alpha,
    //      t = (45 deg - alpha - theta0) / w;
    //  w < 0 from theta0 in (alpha - 45 deg, 45 deg - alpha): contact at theta = alpha - 45 deg
    //      (corner v2), t = (theta0 - (alpha - 45 deg)) / |w|.
    const double a = 0.5, D = 0.6;
    const double alpha = std::acos(D / (a * std::sqrt(2.0)));
    const Body wall = makeStaticBody(Box{1, 10}, Vec2(D + 0.5, 0), 0);
    struct Case {
        double theta0, w, t;
    };
    const Case cases[] = {{0.0, 2.0, (M_PI / 4 - alpha) / 2.0},
                          {10 * kDeg, 2.0, (M_PI / 4 - alpha - 10 * kDeg) / 2.0},
                          {10 * kDeg, -2.0, (10 * kDeg - (alpha - M_PI / 4)) / 2.0},
                          {-8 * kDeg, 0.5, (M_PI / 4 - alpha + 8 * kDeg) / 0.5}};
    for (const Case& k : cases) {
        CAPTURE(k.theta0);
        CAPTURE(k.w);
        REQUIRE(a * (std::abs(std::cos(k.theta0)) + std::abs(std::sin(k.theta0))) < D);  // apart at t = 0
        const Body box = makeDynamicBody(Box{2 * a, 2 * a}, 1, Vec2(0, 0), k.theta0, Vec2::Zero(), k.w);
        checkToi(box, Vec2::Zero(), wall, Vec2::Zero(), 100, k.t);
    }
    // Last case, from -8 deg (> alpha - 45 deg = -13.06 deg) spinning +: X first falls to a at
    // theta = 0, then grows until theta = 45 deg - alpha: the first contact is corner v1.
}

TEST_CASE("spinning rectangle reaches a wall: X(theta) = R cos(theta - beta)") {
    // w x h box: X(theta) = (w/2) cos theta + (h/2) sin theta = R cos(theta - beta) on
    // [0, 90 deg], R = |(w/2, h/2)|, beta = atan2(h/2, w/2). From theta0 = 0 (X = w/2 < D),
    // spinning at +w: contact when theta = beta - acos(D / R).
    const double w = 1.2, h = 0.6, D = 0.65, spin = 1.5;
    const double R = std::hypot(w / 2, h / 2), beta = std::atan2(h / 2, w / 2);
    const double thetaC = beta - std::acos(D / R);
    REQUIRE(thetaC > 0);
    const Body wall = makeStaticBody(Box{1, 10}, Vec2(D + 0.5, 0), 0);
    const Body box = makeDynamicBody(Box{w, h}, 1, Vec2(0, 0), 0, Vec2::Zero(), spin);
    checkToi(box, Vec2::Zero(), wall, Vec2::Zero(), 100, thetaC / spin);
}

TEST_CASE("spinning and accelerating box reaches a wall at a designed time") {
    // Inverse design: choose the contact time T, then place the wall where the box's corner is
    // at T. Square half-size a, theta(t) = theta0 + w t, centre x(t) = u t + A t^2/2 (it also
    // drifts along the wall at vy, which does not matter). Wall face at
    //   D0 = a sqrt 2 cos(theta(T) - 45 deg) + u T + A T^2 / 2.
    // Gap(t) = D0 - x(t) - a sqrt 2 cos(theta(t) - 45 deg) is strictly decreasing on [0, T]
    // (x grows, and theta stays in [5 deg, 30.8 deg] where the cosine grows), so T is the
    // first contact.
    const double a = 0.5, theta0 = 5 * kDeg, spin = 3.0, u = 0.8, A = 1.5, T = 0.15;
    const double thetaT = theta0 + spin * T;
    REQUIRE(thetaT < M_PI / 4);
    const double D0 = a * std::sqrt(2.0) * std::cos(thetaT - M_PI / 4) + u * T + 0.5 * A * T * T;
    const Body wall = makeStaticBody(Box{1, 10}, Vec2(D0 + 0.5, 0), 0);
    const Body box = makeDynamicBody(Box{2 * a, 2 * a}, 1, Vec2(0, 0), theta0, Vec2(u, 0.3), spin);
    checkToi(box, Vec2(A, 0), wall, Vec2::Zero(), 100, T);
}

TEST_CASE("tilted box translating onto a wall: gap over speed") {
    // Square half-size a = 0.5 at 30 deg: its largest x is a (cos 30 + sin 30). Wall face at
    // x = 2, box centre at 0 moving at 1.25 m/s: t = (2 - a (cos 30 + sin 30)) / 1.25.
    const double a = 0.5;
    const Body wall = makeStaticBody(Box{1, 10}, Vec2(2.5, 0), 0);
    const Body box = makeDynamicBody(Box{1, 1}, 1, Vec2(0, 0), 30 * kDeg, Vec2(1.25, 0), 0);
    checkToi(box, Vec2::Zero(), wall, Vec2::Zero(), 100,
             (2 - a * (std::cos(30 * kDeg) + std::sin(30 * kDeg))) / 1.25);
}

TEST_CASE("no contact: bodies moving apart, passing by, out of reach, or beyond the horizon") {
    const ToiSettings s;
    // Moving apart along the line of centres.
    const Body a = makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(-1, 0), 0);
    const Body b = makeDynamicBody(Circle{0.5}, 1, Vec2(2, 0), 0, Vec2(1, 0), 0);
    CHECK_FALSE(timeOfImpact(a, Vec2::Zero(), b, Vec2::Zero(), 100, s).has_value());
    // Touching and separating.
    const Body c = makeDynamicBody(Circle{0.5}, 1, Vec2(1, 0), 0, Vec2(1, 0), 0);
    REQUIRE(separation(a, c) == 0.0);
    CHECK_FALSE(timeOfImpact(a, Vec2::Zero(), c, Vec2::Zero(), 100, s).has_value());
    // Passing by: closest distance of centres 2 > r1 + r2 = 1.
    const Body d = makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(1, 0), 0);
    const Body e = makeDynamicBody(Circle{0.5}, 1, Vec2(5, 2), 0, Vec2(0, 0), 0);
    CHECK_FALSE(timeOfImpact(d, Vec2::Zero(), e, Vec2::Zero(), 100, s).has_value());
    // A spinning square whose corner circle (a sqrt 2 = 0.7071) never reaches a wall at 0.75.
    const Body wall = makeStaticBody(Box{1, 10}, Vec2(0.75 + 0.5, 0), 0);
    const Body box = makeDynamicBody(Box{1, 1}, 1, Vec2(0, 0), 0, Vec2::Zero(), 2.0);
    CHECK_FALSE(timeOfImpact(box, Vec2::Zero(), wall, Vec2::Zero(), 10, s).has_value());
    // A ball thrown up from the floor comes back at 2 v0 / g: not within a shorter horizon.
    const Body floor = makeStaticBody(Box{10, 1}, Vec2(0, -0.5), 0);
    const Body ball = makeDynamicBody(Circle{0.25}, 1, Vec2(0, 0.25), 0, Vec2(0, 3), 0);
    const double back = 2 * 3.0 / kG;
    CHECK_FALSE(timeOfImpact(ball, kGravity, floor, Vec2::Zero(), 0.9 * back, s).has_value());
    const auto within = timeOfImpact(ball, kGravity, floor, Vec2::Zero(), 1.1 * back, s);
    REQUIRE(within.has_value());
    CHECK_NEAR(*within, back, 1e-12);
    // Head-on circles that would meet at t = 7/6 s, with the horizon at 1 s.
    const Body f = makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(2, 0), 0);
    const Body g = makeDynamicBody(Circle{1.0}, 1, Vec2(5, 0), 0, Vec2(-1, 0), 0);
    CHECK_FALSE(timeOfImpact(f, Vec2::Zero(), g, Vec2::Zero(), 1.0, s).has_value());
}

TEST_CASE("escape time is no earlier than the last overlap of the bounding circles") {
    // Circles r = 0.5 with centres 10 m apart closing at 1 m/s: the centres are within
    // R = 1 of each other while |10 - t| <= 1, i.e. for t in [9, 11]. A time after which they
    // "can never overlap again" must therefore be >= 11 s (and finite: they separate for good).
    const Body a = makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(0, 0), 0);
    const Body b = makeDynamicBody(Circle{0.5}, 1, Vec2(10, 0), 0, Vec2(-1, 0), 0);
    const double t = escapeTime(a, Vec2::Zero(), b, Vec2::Zero());
    CHECK(t >= 11.0);
    CHECK(t < INFINITY);
    // Thrown away and pulled back: b from x = 10 at +3 m/s with -2 m/s^2, x(t) = 10 + 3 t - t^2.
    // It passes through a's bounding circle while |x| <= 1 and is last there at x = -1:
    // t^2 - 3 t - 11 = 0, t = (3 + sqrt 53) / 2 = 5.14 s.
    const Body c = makeDynamicBody(Circle{0.5}, 1, Vec2(10, 0), 0, Vec2(3, 0), 0);
    const double tc = escapeTime(a, Vec2::Zero(), c, Vec2(-2, 0));
    CHECK(tc >= (3 + std::sqrt(53.0)) / 2);
    CHECK(tc < INFINITY);
}
