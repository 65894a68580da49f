// The stability suite for the exact solver: for each extreme (mass ratio, speed, spin,
// restitution, scale, geometry), what impulse promises, checked against a closed form derived
// in the comments, with the measured figure printed for the README (stability_support.hpp).
// Every test case's name states its criterion. Heavy-on-light stacking and the 1e6-step runs
// belong to the time-stepped solver (issue 5) and are not here.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "lesson/lesson.hpp"
#include "physics/world.hpp"
#include "stability_support.hpp"
#include "test_support.hpp"

using namespace impulse;
using impulse_tests::figure;
using impulse_tests::sci;
using impulse_tests::ulp;

namespace {

constexpr double kG = 9.81;

double relErr(double actual, double expected) { return std::abs(actual - expected) / std::abs(expected); }

// 1D closed form along the line of centres (momentum and Newton's law):
//   (m1 + m2) v1' = (m1 - e m2) v1 + (1 + e) m2 v2,   (m1 + m2) v2' = (m2 - e m1) v2 + (1 + e) m1 v1,
// and the impulse on body 1, m1 (v1' - v1) = -(1 + e) m1 m2 (v1 - v2) / (m1 + m2).
struct OneD {
    double v1, v2, j;
};
OneD oneD(double m1, double m2, double v1, double v2, double e) {
    return {((m1 - e * m2) * v1 + (1 + e) * m2 * v2) / (m1 + m2), ((m2 - e * m1) * v2 + (1 + e) * m1 * v1) / (m1 + m2),
            -(1 + e) * m1 * m2 * (v1 - v2) / (m1 + m2)};
}

// A ball of radius r whose lowest point is h0 above a static floor whose top is y = 0 (the
// floor is 20 x 2, centred at (0, -1)), optionally shifted by `offset`.
std::vector<Body> ballOverFloor(double r, double h0, const Vec2& offset = Vec2::Zero()) {
    return {makeDynamicBody(Circle{r}, 1.0, offset + Vec2(0, r + h0), 0, Vec2::Zero(), 0),
            makeStaticBody(Box{20, 2}, offset + Vec2(0, -1), 0)};
}

WorldSettings dropSettings(double e, double duration) {
    WorldSettings ws;
    ws.gravity = Vec2(0, -kG);
    ws.restitution = e;
    ws.duration = duration;
    return ws;
}

bool allFinite(const SimulationResult& r) {
    for (const Keyframe& k : r.keyframes)
        if (firstNonFinite(k.bodies, k.time)) return false;
    for (const CollisionRecord& c : r.collisions)
        if (firstNonFinite(c)) return false;
    return true;
}

}  // namespace

// ============================================================================ mass ratios

TEST_CASE("stability: mass ratios 1e6:1 and 1:1e6: velocities, impulse and time of impact equal the closed form to 1e-9 relative") {
    // Two balls r = 0.5 whose surfaces start `gap` apart on the x axis: they meet at
    // t = gap / (v1 - v2) and then follow the 1D closed form above. Each velocity is compared
    // relative to its own size, even the tiny ones (the heavy ball's 2e-6 v1).
    double worst = 0;
    for (const double ratio : {1e6, 1e-6})
        for (const double v2 : {0.0, -3.0})
            for (const double e : {0.0, 0.5, 1.0})
                for (const double gap : {0.0, 0.25}) {
                    const double m1 = ratio >= 1 ? ratio : 1.0, m2 = ratio >= 1 ? 1.0 : 1.0 / ratio, v1 = 1.0;
                    CAPTURE(m1);
                    CAPTURE(m2);
                    CAPTURE(v2);
                    CAPTURE(e);
                    CAPTURE(gap);
                    const std::vector<Body> bodies = {
                        makeDynamicBody(Circle{0.5}, m1, Vec2(0, 0), 0, Vec2(v1, 0), 0),
                        makeDynamicBody(Circle{0.5}, m2, Vec2(1 + gap, 0), 0, Vec2(v2, 0), 0)};
                    WorldSettings ws;
                    ws.restitution = e;
                    const SimulationResult r = simulate(bodies, ws);
                    REQUIRE(r.collisions.size() == 1);
                    const CollisionRecord& c = r.collisions[0];
                    const OneD x = oneD(m1, m2, v1, v2, e);
                    const double errors[] = {relErr(c.after[0].velocity.x(), x.v1), relErr(c.after[1].velocity.x(), x.v2),
                                             relErr(c.impulse, x.j)};
                    for (double err : errors) {
                        CHECK(err <= 1e-9);
                        worst = std::max(worst, err);
                    }
                    // The touching tolerance (1e-9 of the scene) over the closing speed bounds the
                    // instant; 1e-15 s is the root bracket.
                    const double t = gap / (v1 - v2);
                    CHECK(std::abs(c.time - t) <= r.tolerance / (v1 - v2) + 1e-15);
                    CHECK(c.audit.conserved);
                }
    figure("mass ratio 1e6:1 and 1:1e6 (two balls; e = 0, 0.5, 1)", "velocities, impulse = closed form to 1e-9 relative",
           "max relative error " + sci(worst), "");
}

// ============================================================================ speeds

TEST_CASE("stability: a 0.1 m ball at 10 to 10,000 m/s at a 0.1 m wall: never tunnels, never slowed (speed kept to 1e-12)") {
    // Ball r = 0.05 (0.1 m across), 1 kg, centre at x0 = -1 moving at +v; static wall 0.1 x 1
    // centred at the origin, face at x = -0.05. Contact when the centre reaches -0.1:
    // t* = 0.9 / v. With e = 1 against infinite mass, j = -2 m v and the ball leaves at exactly
    // -v; by t = 2 t* it is back at x0. A tunnelling solver would let it through (x > 0.05); a
    // clamping one (Box2D: 2 m per step, 120 m/s at 60 Hz) would slow it for good.
    double worstSpeed = 0, worstTime = 0;
    for (const double v : {10.0, 100.0, 1000.0, 10000.0}) {
        CAPTURE(v);
        const double x0 = -1, tStar = 0.9 / v;
        const std::vector<Body> bodies = {makeDynamicBody(Circle{0.05}, 1.0, Vec2(x0, 0), 0, Vec2(v, 0), 0),
                                          makeStaticBody(Box{0.1, 1}, Vec2(0, 0), 0)};
        WorldSettings ws;
        ws.restitution = 1.0;
        ws.duration = 2 * tStar;
        const SimulationResult r = simulate(bodies, ws);
        REQUIRE(r.collisions.size() == 1);
        const CollisionRecord& c = r.collisions[0];
        const double timeErr = std::abs(c.time - tStar);
        CHECK(timeErr <= r.tolerance / v + 4 * ulp(tStar));
        worstTime = std::max(worstTime, timeErr * v / r.tolerance);
        const double speedErr = relErr(-c.after[0].velocity.x(), v);
        CHECK(speedErr <= 1e-12);
        worstSpeed = std::max(worstSpeed, speedErr);
        // Never through the wall: at every keyframe and at the end the ball is on its own side.
        for (const Keyframe& k : r.keyframes) CHECK(k.bodies[0].position.x() <= -0.1 + r.tolerance);
        const Body& end = r.keyframes.back().bodies[0];
        CHECK(r.stop == StopReason::Duration);
        CHECK_NEAR(end.position.x(), x0, 1e-12 * std::abs(x0) + 4 * r.tolerance);
        CHECK(relErr(-end.velocity.x(), v) <= 1e-12);
        CHECK(c.audit.conserved);
    }
    figure("speed: 0.1 m ball at 10, 100, 1,000, 10,000 m/s at a 0.1 m wall",
           "no tunnelling; speed after = speed before to 1e-12; impact within tolerance/v of 0.9/v",
           "speed error " + sci(worstSpeed) + "; time error <= " + sci(worstTime) + " of tolerance/v",
           "motion clamped to 2 m per step: 120 m/s at 60 Hz, for good");
}

namespace {
// How far a box of half extents (hx, hy) at angle theta reaches along +x from its centre: the
// corner farthest along x, hx |cos theta| + hy |sin theta|.
double reachX(double hx, double hy, double theta) { return hx * std::abs(std::cos(theta)) + hy * std::abs(std::sin(theta)); }
}  // namespace

TEST_CASE("stability: a box spinning at up to 1,000 rad/s hits a wall: exact time of impact, audit holds") {
    // Box 0.2 x 0.1 (hx = 0.1, hy = 0.05), 1 kg, centre at x0 = -0.5 moving at +1 m/s and
    // spinning at w; static wall face at x = -0.05. It touches when
    //   f(t) = x0 + t + reachX(w t) - (-0.05) = 0,
    // first found here by conservative advancement on this closed-form support function (no
    // point of the box moves along x faster than 1 + |w| rho, rho = |(hx, hy)|, so a step of
    // -f / (1 + |w| rho) cannot pass the root). The solver's instant must be within
    // tolerance / vn of it, vn the corner's closing speed there: 1 + d/dt reachX.
    const double hx = 0.1, hy = 0.05, x0 = -0.5, face = -0.05, v = 1.0, e = 0.8;
    const double rho = std::hypot(hx, hy);
    double worst = 0;
    for (const double w : {10.0, 100.0, 1000.0}) {
        CAPTURE(w);
        auto f = [&](double t) { return x0 + v * t + reachX(hx, hy, w * t) - face; };
        double t = 0;
        for (int i = 0; i < 10000000 && f(t) < -1e-15; ++i) t += -f(t) / (v + w * rho);
        const double tStar = t, theta = w * tStar;
        // d/dt reachX = w (-hx sin theta sgn cos theta + hy cos theta sgn sin theta).
        const double vn = v + w * (-hx * std::sin(theta) * std::copysign(1.0, std::cos(theta)) +
                                   hy * std::cos(theta) * std::copysign(1.0, std::sin(theta)));
        REQUIRE(vn > 0.01);  // a real impact, not a graze: the bound below is meaningful
        const std::vector<Body> bodies = {makeDynamicBody(Box{2 * hx, 2 * hy}, 1.0, Vec2(x0, 0), 0, Vec2(v, 0), w),
                                          makeStaticBody(Box{0.1, 1}, Vec2(0, 0), 0)};
        WorldSettings ws;
        ws.restitution = e;
        const SimulationResult r = simulate(bodies, ws);
        REQUIRE(r.collisions.size() == 1);
        const CollisionRecord& c = r.collisions[0];
        const double bound = r.tolerance / vn + 4 * ulp(tStar);
        CHECK(std::abs(c.time - tStar) <= bound);
        worst = std::max(worst, std::abs(c.time - tStar) / (r.tolerance / vn));
        CHECK(c.pointCount == 1);
        CHECK_NEAR(c.normal.x(), 1.0, 1e-12);  // from the box (body 1) into the wall
        CHECK_NEAR(c.points[0].point.x(), face, r.tolerance);
        CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-9);
        CHECK(c.audit.conserved);
        CHECK(allFinite(r));
    }
    figure("spin: box at 10, 100, 1,000 rad/s hitting a wall", "time of impact within tolerance/vn of the closed form; audit holds",
           "time error <= " + sci(worst) + " of tolerance/vn", "rotation clamped to pi/2 per step: 94 rad/s at 60 Hz");
}

// ============================================================================ restitution

TEST_CASE("stability: e = 1 ball on the floor, 1,000 bounces: every apex equals the drop height to 1e-9 relative") {
    // Dropped from h0 = 1 m (lowest point), r = 0.1: impacts at t1 (1 + 2k), t1 = sqrt(2 h0 / g),
    // and after each the ball rises back to h0: y + vy^2 / (2 g) - r = h0 (energy), wherever the
    // impulse reversed it. 2000 t1 holds impacts k = 0 .. 999 and ends at the last apex.
    const double h0 = 1.0, r = 0.1, t1 = std::sqrt(2 * h0 / kG);
    const SimulationResult res = simulate(ballOverFloor(r, h0), dropSettings(1.0, 2000 * t1));
    REQUIRE(res.collisions.size() == 1000);
    double worst = 0;
    for (size_t k = 1; k + 1 < res.keyframes.size(); ++k) {
        const Body& b = res.keyframes[k].bodies[0];
        const double apex = b.position.y() + b.velocity.y() * b.velocity.y() / (2 * kG) - r;
        worst = std::max(worst, relErr(apex, h0));
    }
    CHECK(worst <= 1e-9);
    CHECK_FALSE(std::any_of(res.collisions.begin(), res.collisions.end(), [](const CollisionRecord& c) { return c.restingContact; }));
    const double lastErr = relErr(res.collisions.back().time, t1 * (1 + 2 * 999));
    CHECK(lastErr <= 1e-9);
    figure("restitution e = 1: ball on the floor, 1,000 bounces", "every apex = h0 to 1e-9 relative",
           "max apex error " + sci(worst) + "; 1000th impact time error " + sci(lastErr) + " relative",
           "rises every bounce: +0.0186 m per bounce from 1 m at 240 Hz (README)");
}

TEST_CASE("stability: e = 0 ball comes to rest on its first impact and stays there") {
    // Dropped from h0 = 1 m: one impact at t1 = sqrt(2 h0 / g), vy' = 0, then resting on the
    // floor (y = r) for the rest of the run with no further events.
    const double h0 = 1.0, r = 0.1, t1 = std::sqrt(2 * h0 / kG);
    const SimulationResult res = simulate(ballOverFloor(r, h0), dropSettings(0.0, 10.0));
    REQUIRE(res.collisions.size() == 1);
    CHECK_NEAR(res.collisions[0].time, t1, 1e-12);
    CHECK(std::abs(res.collisions[0].after[0].velocity.y()) <= 1e-12);
    CHECK(res.stop == StopReason::Duration);
    CHECK(res.keyframes.size() <= 4);  // given, after t = 0, the impact, the end
    const Keyframe& end = res.keyframes.back();
    CHECK(end.restingOn[0] == 1);
    CHECK_NEAR(end.bodies[0].position.y(), r, 1e-12);
    CHECK(end.bodies[0].velocity.norm() <= 1e-12);
    figure("restitution e = 0", "at rest after the first impact, no further events",
           sci(double(res.collisions.size())) + " impact, " + std::to_string(res.keyframes.size()) + " keyframes", "");
}

TEST_CASE("stability: 0 < e < 1: bounce heights e^(2n) h0 to 1e-9 relative, rest in finite time, no jitter after") {
    // Impact k (0-based) at T_k = t1 + (2 v1 / g)(e + ... + e^k) with speed e^k v1, apex after it
    // e^(2(k+1)) h0. The bounces would end at T_inf = t1 (1 + 2 e / (1 - e)) after infinitely many
    // impacts (Zeno); the solver takes the first impact whose rebound would rise no more than the
    // touching tolerance as resting contact (world.hpp), so there are K + 1 impacts with K the
    // first k with e^(2(k+1)) h0 <= tolerance, all before T_inf. After it: resting, for 100 s,
    // with no event and no motion.
    const double h0 = 1.0, r = 0.1, v1 = std::sqrt(2 * kG * h0), t1 = std::sqrt(2 * h0 / kG);
    double worst = 0, earliest = INFINITY;
    std::string events;
    for (const double e : {0.3, 0.5, 0.9}) {
        CAPTURE(e);
        const double tInf = t1 * (1 + 2 * e / (1 - e));
        const SimulationResult res = simulate(ballOverFloor(r, h0), dropSettings(e, tInf + 100));
        int K = 0;
        while (std::pow(e, 2 * (K + 1)) * h0 > res.tolerance) ++K;
        REQUIRE(std::abs(std::log(std::pow(e, 2 * (K + 1)) * h0 / res.tolerance)) > 1e-6);  // off the edge
        REQUIRE(res.collisions.size() == size_t(K + 1));
        double sum = 0, p = 1;
        for (int k = 0; k <= K; ++k) {
            CAPTURE(k);
            const CollisionRecord& c = res.collisions[k];
            CHECK_NEAR(c.time, t1 + 2 * v1 / kG * sum, 1e-9);
            p *= e, sum += p;
            if (k == K) break;
            // Apex from the rebound speed; 1e-15 m floor: the positions' resolution near y = r
            // (ulp(0.1) = 1.4e-17 m) carried through the bounces (see test_events.cpp).
            const double apex = c.after[0].velocity.y() * c.after[0].velocity.y() / (2 * kG);
            const double expected = std::pow(e, 2 * (k + 1)) * h0;
            CHECK(std::abs(apex - expected) <= 1e-9 * expected + 1e-15);
            if (expected > 1e-6) worst = std::max(worst, relErr(apex, expected));
        }
        CHECK(res.collisions.back().restingContact);
        CHECK(res.collisions.back().time < tInf);
        earliest = std::min(earliest, tInf - res.collisions.back().time);
        // Finitely many events, then nothing: every keyframe after the rest is resting, still.
        CHECK(res.keyframes.size() <= size_t(K + 5));
        for (const Keyframe& k : res.keyframes)
            if (k.time > res.collisions.back().time) {
                CHECK(k.restingOn[0] == 1);
                CHECK_NEAR(k.bodies[0].position.y(), r, 1e-12);
                CHECK(k.bodies[0].velocity.norm() <= 1e-12);
            }
        CHECK(res.stop == StopReason::Duration);
        events += (events.empty() ? "" : ", ") + std::to_string(K + 1);
    }
    figure("restitution 0 < e < 1 (0.3, 0.5, 0.9)", "apex n = e^(2n) h0 to 1e-9 relative",
           "max apex error " + sci(worst) + " relative (above 1e-6 m)", "rises higher each bounce (+ impact speed x dt)");
    figure("bouncing to rest (e = 0.3, 0.5, 0.9)", "finite events, at rest before T_inf = t1 (1 + 2e/(1-e)), no jitter after",
           events + " impacts; at rest >= " + sci(earliest) + " s before T_inf; still for 100 s after",
           "restitution threshold 1 m/s: slower impacts do not bounce");
}

// ============================================================================ scale

namespace {

// Exercise 7.1 scaled by L, starting apart: ball 1 (radius L, mass L^3) at the origin moving at
// (10 L, 0), ball 2 (the same) at rest where ball 1 meets it at 30 degrees after 3 L of travel:
// at (3 L, 0) + 2 L (cos 30, sin 30). Impact at t = 0.3 s whatever L, then (e = 0.5, equal
// masses) v1' = (4.375, -3.2476) L, v2' = (5.625, 3.2476) L: the sheet's answer times L.
std::vector<Body> oblique(double L, const Vec2& offset) {
    const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6), m = L * L * L;
    return {makeDynamicBody(Circle{L}, m, offset, 0, Vec2(10 * L, 0), 0),
            makeDynamicBody(Circle{L}, m, offset + Vec2(3 * L + 2 * L * c30, 2 * L * s30), 0, Vec2::Zero(), 0)};
}

// Exercise 7.2 scaled by L and run back 0.0123 s (as in the README's Box2D comparison) so the boxes start apart: lengths and velocities
// times L, spins unchanged, masses L^3 (inertia L^5). Same dimensionless motion for every L.
std::vector<Body> spinningBoxes(double L, const Vec2& offset) {
    const double m = L * L * L, a = 45 * M_PI / 180, back = 0.0123, w2 = 5.0;
    const Vec2 v1(10 * L, 0), v2(-7.0710678118654752 * L, 7.0710678118654752 * L);
    return {makeDynamicBody(Box{2 * L, 2 * L}, m, offset - back * v1, 0, v1, 0),
            makeDynamicBody(Box{2 * L, 2 * L}, m, offset + Vec2(2.4142135623730951 * L, -0.5 * L) - back * v2,
                            a - back * w2, v2, w2)};
}

struct Dimensionless {
    double time;
    std::vector<double> values;  // velocities / L, spins, of both bodies after the first impact
};

Dimensionless firstImpact(const std::vector<Body>& bodies, double L, double e) {
    WorldSettings ws;
    ws.restitution = e;
    const SimulationResult r = simulate(bodies, ws);
    REQUIRE(r.collisions.size() == 1);
    const CollisionRecord& c = r.collisions[0];
    CHECK(c.audit.conserved);
    return {c.time, {c.after[0].velocity.x() / L, c.after[0].velocity.y() / L, c.after[0].angularVelocity,
                     c.after[1].velocity.x() / L, c.after[1].velocity.y() / L, c.after[1].angularVelocity}};
}

}  // namespace

TEST_CASE("stability: 1 mm and 1 km bodies give the same dimensionless answers as 1 m ones (1e-9 relative)") {
    // The touching and velocity tolerances are relative to the scene (world.hpp), so nothing
    // depends on the unit of length: t, v / L and w must agree between L = 1e-3, 1, 1e3, and
    // the balls' with the sheet's closed form.
    const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
    // Sheet 7.1: j = -(1 + e) v.n / 2 per unit mass along n = (c30, s30), v = (10, 0).
    const double jn = -1.5 * 10 * c30 / 2;
    const std::vector<double> ballsExpected = {10 + jn * c30, jn * s30, 0, -jn * c30, -jn * s30, 0};
    const Dimensionless boxesUnit = firstImpact(spinningBoxes(1, Vec2::Zero()), 1, 0.5);
    double worst = 0;
    for (const double L : {1e-3, 1.0, 1e3}) {
        CAPTURE(L);
        const Dimensionless balls = firstImpact(oblique(L, Vec2::Zero()), L, 0.5);
        CHECK_NEAR(balls.time, 0.3, 1e-9 * 0.3);
        for (size_t k = 0; k < 6; ++k) {
            CHECK_NEAR(balls.values[k], ballsExpected[k], 1e-9 * 10);
            worst = std::max(worst, std::abs(balls.values[k] - ballsExpected[k]) / 10);
        }
        const Dimensionless boxes = firstImpact(spinningBoxes(L, Vec2::Zero()), L, 0.5);
        CHECK_NEAR(boxes.time, boxesUnit.time, 1e-9 * boxesUnit.time);
        // They meet when run forward by exactly the time they were run back.
        CHECK_NEAR(boxes.time, 0.0123, 1e-9);
        for (size_t k = 0; k < 6; ++k) {
            CHECK_NEAR(boxes.values[k], boxesUnit.values[k], 1e-9 * 10);
            worst = std::max(worst, std::abs(boxes.values[k] - boxesUnit.values[k]) / 10);
        }
    }
    figure("scale: bodies of 1 mm and 1 km (7.1 balls, 7.2 boxes)", "same t, v/L, w as at 1 m (balls: the sheet) to 1e-9",
           "max difference " + sci(worst) + " of the scene speed", "fixed 0.01 m polygon skin and 0.005 m slop: 10 and 5 times a 1 mm body");
}

TEST_CASE("stability: a scene 1e6 m from the origin behaves as at the origin, to 16 ulp(1e6 m) in position") {
    // Far from the origin positions are stored to ulp(1e6) = 2^-33 m = 1.2e-10 m; each contact
    // test differences them, so relative positions carry a few ulp. Allowed: 16 ulp(1e6) in
    // every relative position; that over the closing speed in time of impact; and in velocities,
    // the normal's direction error (16 ulp over the contact distance 2 L) times the speed.
    const Vec2 far(1e6, 1e6);
    const double u = ulp(1e6 * std::sqrt(2.0)), posTol = 16 * u;
    double worstPos = 0, worstVel = 0;
    struct Scene {
        const char* name;
        std::vector<Body> near, away;
        double speed, closing;
        double e;
        std::optional<double> duration;
        Vec2 gravity;
    };
    std::vector<Scene> scenes = {
        {"7.1 balls", oblique(1, Vec2::Zero()), oblique(1, far), 10, 10 * std::cos(M_PI / 6), 0.5, std::nullopt, Vec2::Zero()},
        {"7.2 boxes", spinningBoxes(1, Vec2::Zero()), spinningBoxes(1, far), 20, 5, 0.5, std::nullopt, Vec2::Zero()},
        {"ball bouncing (e = 0.8, 4 bounces)", ballOverFloor(0.5, 2.0), ballOverFloor(0.5, 2.0, far), 6.3, 1.0, 0.8, 3.5,
         Vec2(0, -kG)},
    };
    for (const Scene& s : scenes) {
        CAPTURE(s.name);
        WorldSettings ws;
        ws.restitution = s.e;
        ws.duration = s.duration;
        ws.gravity = s.gravity;
        const SimulationResult a = simulate(s.near, ws), b = simulate(s.away, ws);
        REQUIRE(a.collisions.size() == b.collisions.size());
        REQUIRE(!a.collisions.empty());
        const double velTol = 16 * u / 2.0 * s.speed;
        for (size_t k = 0; k < a.collisions.size(); ++k) {
            CAPTURE(k);
            CHECK(std::abs(a.collisions[k].time - b.collisions[k].time) <= posTol / s.closing + 1e-15);
            for (int i = 0; i < 2; ++i) {
                const double dv = (a.collisions[k].after[i].velocity - b.collisions[k].after[i].velocity).norm();
                CHECK(dv <= velTol);
                worstVel = std::max(worstVel, dv / velTol);
            }
        }
        const auto& ea = a.keyframes.back().bodies;
        const auto& eb = b.keyframes.back().bodies;
        for (size_t i = 0; i < ea.size(); ++i) {
            const double dp = (ea[i].position - (eb[i].position - far)).norm();
            CHECK(dp <= posTol + s.speed * posTol / s.closing);
            worstPos = std::max(worstPos, dp / u);
            CHECK((ea[i].velocity - eb[i].velocity).norm() <= velTol);
        }
    }
    figure("a scene 1e6 m from the origin (7.1, 7.2, a bouncing ball)",
           "same relative positions to 16 ulp(1e6 m) = 3.7e-9 m (+ speed x time tolerance), velocities to 16 ulp / 2 m x speed",
           "positions within " + sci(worstPos) + " ulp(1e6 m); velocities " + sci(worstVel) + " of the allowance",
           "float positions: resolution 0.06 m at 1e6 m");
}

// ============================================================================ geometry

TEST_CASE("stability: corner on corner (tip to tip): a face normal, the closed-form impulse, finite, audit holds") {
    // Two unit boxes turned 45 degrees, tips touching on the x axis at (a, 0), a = sqrt(2) / 2;
    // box 1 moves at (1, 0). The line of centres runs through both tips: no face is the natural
    // one, and the model (collide.hpp) takes a face normal of the reference face, which here is
    // at +-45 degrees: n = (1, +-1) / sqrt 2. For it, r1 = (a, 0), r2 = (-a, 0),
    // (r x n)^2 = a^2 / 2 = 1/4 for both, I = m (1 + 1) / 12 = 1/6, vn = 1 / sqrt 2, e = 1:
    //   j = -(1 + e) vn / (1/m1 + 1/m2 + (r1 x n)^2 / I1 + (r2 x n)^2 / I2)
    //     = -sqrt 2 / (2 + 1.5 + 1.5) = -sqrt 2 / 5.
    const double a = std::sqrt(0.5), deg45 = M_PI / 4;
    const Body box1 = makeDynamicBody(Box{1, 1}, 1, Vec2(0, 0), deg45, Vec2(1, 0), 0);
    // The tip of a turned unit box, computed as collide() will see it, so they touch to round-off.
    const double tip = box1.toWorld(Vec2(0.5, -0.5)).x();
    const std::vector<Body> bodies = {box1, makeDynamicBody(Box{1, 1}, 1, Vec2(2 * tip, 0), deg45, Vec2::Zero(), 0)};
    WorldSettings ws;
    ws.restitution = 1.0;
    const SimulationResult r = simulate(bodies, ws);
    REQUIRE(r.collisions.size() >= 1);
    const CollisionRecord& c = r.collisions[0];
    CHECK(c.time == 0.0);
    CHECK(allFinite(r));
    CHECK_NEAR(std::abs(c.normal.x()), a, 1e-12);
    CHECK_NEAR(std::abs(c.normal.y()), a, 1e-12);
    CHECK(c.normal.x() > 0);
    CHECK_NEAR(c.impulse, -std::sqrt(2.0) / 5, 1e-12);
    CHECK((c.points[0].point - Vec2(tip, 0)).norm() <= 1e-9);
    CHECK(c.audit.conserved);
    figure("corner on corner (two 45-degree boxes tip to tip)", "a face normal (+-45 deg), j = -sqrt(2)/5 closed form, finite",
           "j error " + sci(std::abs(c.impulse + std::sqrt(2.0) / 5)), "");
}

TEST_CASE("stability: a box landing exactly flat gets a two-point contact and no spurious spin (abs(w) r <= 1e-12 v)") {
    // A 1 x 0.5 box, 2 kg, dropped flat (angle 0, and 90 degrees turned so it lands on a long
    // side, whose cos(pi/2) = 6e-17 leaves a tilt far below the tolerance) from 1.2 m at various
    // x: both bottom corners land together, the two impulses are equal by symmetry and their
    // torques cancel, so w stays 0 and the box leaves at e v1 straight up.
    const double h = 1.2, e = 0.5, v1 = std::sqrt(2 * kG * h);
    double worst = 0;
    for (const double angle : {0.0, M_PI / 2})
        for (const double x : {0.0, 0.3, -7.1}) {
            CAPTURE(angle);
            CAPTURE(x);
            const double halfHeight = angle == 0 ? 0.25 : 0.5;
            const std::vector<Body> bodies = {
                makeDynamicBody(Box{1, 0.5}, 2, Vec2(x, halfHeight + h), angle, Vec2::Zero(), 0),
                makeStaticBody(Box{20, 2}, Vec2(0, -1), 0)};
            const SimulationResult r = simulate(bodies, dropSettings(e, 1.0));
            REQUIRE(!r.collisions.empty());
            const CollisionRecord& c = r.collisions[0];
            CHECK(c.pointCount == 2);
            CHECK_NEAR(c.after[0].velocity.y(), e * v1, 1e-9 * v1);
            const double spin = std::abs(c.after[0].angularVelocity) * 0.56;  // times the bounding radius
            CHECK(spin <= 1e-12 * v1);
            worst = std::max(worst, spin / v1);
            CHECK(c.audit.conserved);
        }
    figure("box landing exactly flat (angle 0 and 90 deg, 3 positions)", "two-point contact; abs(w) r <= 1e-12 v",
           "abs(w) r / v <= " + sci(worst), "rests 0.0197 m high (two 0.01 m skins, less slop)");
}

TEST_CASE("stability: grazing contacts (normal approach 1e-12 of the speed): no NaN, no impulse, velocities bit-unchanged") {
    // The stated outcome: a normal approach below 1e-9 of the pair's speed is round-off, not a
    // collision (world.cpp, pairVelocityTolerance), so a touching pair that approaches at 1e-12
    // of its speed gets no impulse; within the run it cannot dig in deeper than 1e-12 m/s x 1 s,
    // a thousandth of the touching tolerance, so no later contact appears either.
    // (1) a ball sliding along a static box's top face; (2) two balls passing side by side.
    std::vector<std::vector<Body>> scenes;
    size_t impulses = 0;
    scenes.push_back({makeDynamicBody(Circle{0.5}, 1, Vec2(-5, 0.5), 0, Vec2(1, -1e-12), 0),
                      makeStaticBody(Box{20, 2}, Vec2(0, -1), 0)});
    scenes.push_back({makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(1e-12, 1), 0),
                      makeDynamicBody(Circle{0.5}, 1, Vec2(1, 0), 0, Vec2(0, -1), 0)});
    for (size_t s = 0; s < scenes.size(); ++s) {
        CAPTURE(s);
        WorldSettings ws;
        ws.duration = 1.0;
        const SimulationResult r = simulate(scenes[s], ws);
        CHECK(allFinite(r));
        CHECK(r.collisions.empty());
        impulses += r.collisions.size();
        CHECK(r.stop == StopReason::Duration);
        for (size_t i = 0; i < scenes[s].size(); ++i) {
            CHECK(r.keyframes.back().bodies[i].velocity == scenes[s][i].velocity);
            CHECK(r.keyframes.back().bodies[i].angularVelocity == scenes[s][i].angularVelocity);
        }
    }
    // Just above the threshold (approach 1e-6 of the speed): a real, tiny impact, with the
    // closed-form impulse j = -(1 + e) m vn against the static floor, to 1e-9 relative.
    const std::vector<Body> slow = {makeDynamicBody(Circle{0.5}, 1, Vec2(-5, 0.5), 0, Vec2(1, -1e-6), 0),
                                    makeStaticBody(Box{20, 2}, Vec2(0, -1), 0)};
    WorldSettings ws;
    ws.restitution = 0.5;
    const SimulationResult r = simulate(slow, ws);
    REQUIRE(r.collisions.size() == 1);
    const double jErr = relErr(r.collisions[0].impulse, -(1 + 0.5) * 1e-6);
    CHECK(jErr <= 1e-9);
    CHECK(r.collisions[0].after[0].velocity.x() == 1.0);
    figure("grazing contact (normal approach 1e-12 of the speed)", "no NaN, no impulse, velocities unchanged to the bit",
           std::to_string(impulses) + " impulses; at 1e-6 approach j error " + sci(jErr) + " relative", "");
}

TEST_CASE("stability: bodies starting in overlap are rejected, naming the pair and the depth") {
    // Circles r = 1 with centres 1.5 apart overlap by 2 - 1.5 = 0.5 m; a ball r = 0.5 centred
    // 0.3 above a floor's top overlaps it by 0.2 m.
    struct Case {
        std::string text, pair, depth;
    };
    const std::string ball = "[[body]]\nname = \"a\"\nshape = \"circle\"\nradius = 1.0\nmass = 1.0\nposition = [0.0, 0.0]\n";
    const Case cases[] = {
        {"title = \"t\"\n" + ball +
             "[[body]]\nname = \"b\"\nshape = \"circle\"\nradius = 1.0\nmass = 1.0\nposition = [1.5, 0.0]\n",
         "\"a\" and \"b\"", "overlap by 0.5 m"},
        {"title = \"t\"\n[[body]]\nname = \"ball\"\nshape = \"circle\"\nradius = 0.5\nmass = 1.0\nposition = [0.0, 0.3]\n"
         "[[body]]\nname = \"floor\"\nshape = \"box\"\nstatic = true\nsize = [4.0, 2.0]\nposition = [0.0, -1.0]\n",
         "\"ball\" and \"floor\"", "overlap by 0.2 m"},
    };
    int named = 0;
    for (const Case& k : cases) {
        CAPTURE(k.pair);
        try {
            (void)parseLesson(k.text, "overlap.toml");
            FAIL("an overlapping start was accepted");
        } catch (const LessonError& e) {
            CAPTURE(e.what());
            CHECK(e.key() == "body[2].position");
            CHECK(e.where().line > 0);
            const bool both = std::string(e.what()).find(k.pair) != std::string::npos;
            const bool depth = std::string(e.what()).find(k.depth) != std::string::npos;
            CHECK(both);
            CHECK(depth);
            named += both && depth;
        }
    }
    figure("bodies starting in overlap (circle-circle 0.5 m, circle-box 0.2 m)", "rejected; the message names both bodies and the depth",
           std::to_string(named) + " of 2 rejected naming both and the depth", "");
}

TEST_CASE("stability: Newton's cradle of touching balls: the model's sequential impacts leave only the last ball moving") {
    // What the model predicts (world.hpp): contacts approaching at one instant are resolved as
    // two-body impacts, fastest first, re-measured after each. Equal masses with e = 1 swap
    // velocities, so a row of N touching balls hit at v passes v down the row in N - 1 impacts at
    // t = 0, in order (0,1), (1,2), ..., and only the last ball leaves, at v: what a real cradle
    // does (a simultaneous-impulse model instead spreads the momentum over the row). Exact in
    // floating point: each swap moves the same double.
    double worst = 0;
    for (const int N : {5, 20}) {
        CAPTURE(N);
        std::vector<Body> balls;
        for (int i = 0; i < N; ++i) balls.push_back(makeDynamicBody(Circle{0.5}, 1, Vec2(i, 0), 0, Vec2(i == 0 ? 2.0 : 0.0, 0), 0));
        WorldSettings ws;
        ws.restitution = 1.0;
        const SimulationResult r = simulate(balls, ws);
        REQUIRE(r.collisions.size() == size_t(N - 1));
        for (int k = 0; k < N - 1; ++k) {
            CHECK(r.collisions[k].time == 0.0);
            CHECK(r.collisions[k].body1 == k);
            CHECK(r.collisions[k].body2 == k + 1);
        }
        const auto& end = r.keyframes.back().bodies;
        for (int i = 0; i < N - 1; ++i) {
            CHECK(end[i].velocity.norm() <= 1e-15);
            worst = std::max(worst, end[i].velocity.norm());
        }
        CHECK_NEAR(end[N - 1].velocity.x(), 2.0, 1e-15);
        worst = std::max(worst, std::abs(end[N - 1].velocity.x() - 2.0));
    }
    figure("Newton's cradle, 5 and 20 touching balls (e = 1)", "sequential impacts: N - 1 impacts, last ball leaves at v (1e-15)",
           "largest velocity error " + sci(worst) + " m/s", "with 1 mm gaps at 240 Hz: the last leaves at 2 m/s (README)");
}
