// Event-driven runs of simulate() against closed forms: bouncing to rest, Newton's cradle,
// simultaneous contacts, free fall, determinism, a flat box, and stateAt() between events.
#include <doctest/doctest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include "physics/world.hpp"
#include "test_support.hpp"

using namespace impulse;


namespace {

constexpr double kG = 9.81;
const Vec2 kGravity(0.0, -kG);

// Ball (index 0): r = 0.5, 1 kg, its bottom h0 above the floor's top y = 0.
// Floor (index 1): static 20 x 2 box at (0, -1).
std::vector<Body> ballOverFloor(double h0, double vx) {
    return {makeDynamicBody(Circle{0.5}, 1.0, Vec2(0, 0.5 + h0), 0, Vec2(vx, 0), 0),
            makeStaticBody(Box{20, 2}, Vec2(0, -1), 0)};
}

// Touching tolerance of ballOverFloor(h0, .) for h0 <= 8, by hand: the floor's bounding circle
// (radius R = sqrt(10^2 + 1^2) about (0, -1)) spans x in [-R, R], y in [-1 - R, R - 1]; the ball's
// box x in [-0.5, 0.5], y in [h0, h0 + 1] lies inside it for h0 + 1 <= R - 1. The scene size is
// the diagonal 2 sqrt 2 R, and the tolerance 1e-9 of it (world.hpp).
double floorSceneTolerance() { return 1e-9 * 2 * std::sqrt(2.0) * std::hypot(10.0, 1.0); }

// Closed form of the ball dropped from rest at h0 with restitution e (no air, frictionless):
// impact speed u0 = v1 = sqrt(2 g h0) at t1 = sqrt(2 h0 / g); bounce k leaves at e^(k+1) v1 and
// flies 2 e^(k+1) v1 / g, so impact k (0-based) is at
//   T_k = t1 + (2 v1 / g) (e + e^2 + ... + e^k),
// with speed e^k v1, and the apex after it is (e^(k+1) v1)^2 / (2 g) = e^(2(k+1)) h0.
struct Bounces {
    double h0, e, v1, t1;
    double impactTime(int k) const {
        double sum = 0, p = 1;
        for (int i = 1; i <= k; ++i) p *= e, sum += p;
        return t1 + 2 * v1 / kG * sum;
    }
    double reboundSpeed(int k) const { return std::pow(e, k + 1) * v1; }
    double apex(int k) const { return std::pow(e, 2 * (k + 1)) * h0; }
};
Bounces bounces(double h0, double e) { return {h0, e, std::sqrt(2 * kG * h0), std::sqrt(2 * h0 / kG)}; }

bool sameBody(const Body& a, const Body& b) {
    return a.position == b.position && a.angle == b.angle && a.velocity == b.velocity &&
           a.angularVelocity == b.angularVelocity;
}

}  // namespace

TEST_CASE("ball dropped on a static floor bounces with apexes e^(2n) h0 and settles into rest") {
    const double h0 = 2.0, duration = 12.0;
    for (const double e : {0.3, 0.5, 0.8}) {
        CAPTURE(e);
        const Bounces B = bounces(h0, e);
        WorldSettings ws;
        ws.gravity = kGravity;
        ws.restitution = e;
        ws.duration = duration;
        const SimulationResult res = simulate(ballOverFloor(h0, 0), ws);
        CHECK_NEAR(res.tolerance, floorSceneTolerance(), 1e-22);

        // Resting contact (world.hpp): the impact whose rebound would rise no more than the
        // tolerance, i.e. the first k with e^(2(k+1)) h0 <= tol, is taken with e = 0.
        const double tol = floorSceneTolerance();
        int K = 0;
        while (B.apex(K) > tol) ++K;
        REQUIRE(std::abs(std::log(B.apex(K) / tol)) > 1e-6);  // not on the edge of the criterion
        CAPTURE(K);
        // The last rebound before rest settles in t1 + (2 v1/g) e (1 - e^K)/(1 - e) < duration.
        REQUIRE(B.impactTime(K) < duration - 1);

        REQUIRE(res.collisions.size() == size_t(K + 1));
        for (int k = 0; k < K; ++k) {
            CAPTURE(k);
            const CollisionRecord& c = res.collisions[k];
            CHECK(c.body1 == 0);
            CHECK(c.body2 == 1);
            CHECK_FALSE(c.restingContact);
            CHECK_NEAR(c.time, B.impactTime(k), 1e-9);
            CHECK_NEAR(c.before[0].velocity.y(), -std::pow(e, k) * B.v1, 1e-9 * B.v1);
            CHECK_NEAR(c.after[0].velocity.y(), B.reboundSpeed(k), 1e-9 * B.v1);
            // Apex to 1e-9 relative, but no finer than the resolution of the positions: the
            // impact instant of a ball at speed u is fixed only to ulp(y) / u (ulp(0.5) = 1.1e-16 m),
            // so its rebound speed carries g ulp / u and the apex about ulp, accumulated over
            // the bounces with weight 1/(1 - e) <= 5: allow 1e-15 m absolute (the last
            // apexes before rest are ~3e-8 m, where this is ~3e-8 relative).
            const double apex = c.after[0].velocity.y() * c.after[0].velocity.y() / (2 * kG);
            CHECK_NEAR(apex, B.apex(k), 1e-9 * B.apex(k) + 1e-15);
            CHECK_NEAR(c.points[0].measuredRestitution, e, 1e-9);
            CHECK(c.audit.conserved);
        }
        const CollisionRecord& last = res.collisions[K];
        CHECK(last.restingContact);
        CHECK(last.restitution == 0.0);
        CHECK_NEAR(last.time, B.impactTime(K), 1e-9);
        CHECK(std::abs(last.after[0].velocity.y()) <= 1e-12);

        // Finitely many events, long before the 1e5 guard; the run reaches its duration.
        CHECK(res.stop == StopReason::Duration);
        CHECK(res.endTime == duration);
        CHECK(res.keyframes.size() <= size_t(K + 4));
        const Keyframe& end = res.keyframes.back();
        CHECK(end.time == duration);
        CHECK(end.restingOn[0] == 1);
        CHECK(end.restingOn[1] == -1);
        CHECK_NEAR(end.bodies[0].position.y(), 0.5, 1e-12);  // resting on y = 0 with r = 0.5
        CHECK(end.bodies[0].position.x() == 0.0);
        CHECK(end.bodies[0].velocity.norm() <= 1e-12);
        const std::vector<Body> atEnd = stateAt(res, duration);
        CHECK_NEAR(atEnd[0].position.y(), 0.5, 1e-12);
    }
}

TEST_CASE("elastic ball (e = 1) keeps its height") {
    // Impacts at t1 (1 + 2k), each at v1 and leaving at v1; apex 0.5 + h0 at t1 (2 + 2k).
    const double h0 = 2.0, duration = 8.0;
    const Bounces B = bounces(h0, 1.0);
    WorldSettings ws;
    ws.gravity = kGravity;
    ws.restitution = 1.0;
    ws.duration = duration;
    const SimulationResult res = simulate(ballOverFloor(h0, 0), ws);
    // t1 = 0.6386 s: impacts k = 0..5 before 8 s (the 7th would be at 13 t1 = 8.30 s).
    REQUIRE(res.collisions.size() == 6);
    for (int k = 0; k < 6; ++k) {
        CAPTURE(k);
        const CollisionRecord& c = res.collisions[k];
        CHECK_FALSE(c.restingContact);
        CHECK_NEAR(c.time, B.t1 * (1 + 2 * k), 1e-9);
        CHECK_NEAR(c.after[0].velocity.y(), B.v1, 1e-9 * B.v1);
        CHECK_NEAR(c.audit.energyLost, 0.0, 1e-12 * kG * h0);
        const double apexTime = B.t1 * (2 + 2 * k);
        if (apexTime <= duration) {
            const std::vector<Body> s = stateAt(res, apexTime);
            CHECK_NEAR(s[0].position.y(), 0.5 + h0, 1e-9);
            CHECK_NEAR(s[0].velocity.y(), 0.0, 1e-9);
        }
    }
    CHECK(res.keyframes.back().restingOn[0] == -1);
    CHECK(res.stop == StopReason::Duration);
}

TEST_CASE("Newton's cradle with small gaps: the last ball leaves with the first one's speed") {
    // Five 2 kg balls, r = 0.5, centres 1 + gap apart; ball 0 moves at v, the rest are at rest.
    // Equal masses, e = 1: each impact swaps the velocities (v1' = 0, v2' = v), so ball k hits
    // ball k + 1 after crossing one gap more: T_k = (k + 1) gap / v. At t = 1 s, ball k < 4 has
    // moved exactly one gap (x = k (1 + gap) + gap) and ball 4 has moved v (1 - 4 gap/v):
    // x = 4 (1 + gap) + v - 4 gap = 4 + v.
    const int N = 5;
    const double gap = 0.01, v = 1.5;
    std::vector<Body> balls;
    for (int i = 0; i < N; ++i)
        balls.push_back(makeDynamicBody(Circle{0.5}, 2.0, Vec2(i * (1 + gap), 0), 0, Vec2(i == 0 ? v : 0, 0), 0));
    WorldSettings ws;
    ws.restitution = 1.0;
    ws.duration = 1.0;
    const SimulationResult res = simulate(balls, ws);
    REQUIRE(res.collisions.size() == size_t(N - 1));
    for (int k = 0; k < N - 1; ++k) {
        CAPTURE(k);
        const CollisionRecord& c = res.collisions[k];
        CHECK(c.body1 == k);
        CHECK(c.body2 == k + 1);
        CHECK_NEAR(c.time, (k + 1) * gap / v, 1e-12);
        CHECK(std::abs(c.after[0].velocity.x()) <= 1e-12);
        CHECK_NEAR(c.after[1].velocity.x(), v, 1e-12);
    }
    const std::vector<Body> end = stateAt(res, 1.0);
    for (int i = 0; i < N - 1; ++i) {
        CAPTURE(i);
        CHECK(end[i].velocity.norm() <= 1e-12);
        CHECK_NEAR(end[i].position.x(), i * (1 + gap) + gap, 1e-12);
    }
    CHECK_NEAR(end[N - 1].velocity.x(), v, 1e-12);
    CHECK_NEAR(end[N - 1].position.x(), 4 + v, 1e-12);
    CHECK(res.stop == StopReason::Duration);
}

TEST_CASE("a row of touching balls at t = 0: sequential two-body impacts, fastest first") {
    // world.hpp: simultaneous contacts are resolved as two-body impacts at one instant, the
    // fastest-approaching contact first (ties: lowest indices), re-measuring after each, until
    // none approaches. Three 1 kg balls, r = 0.5, at x = 0, 1, 2 (touching).
    auto row = [](double v0, double v1, double v2) {
        return std::vector<Body>{makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(v0, 0), 0),
                                 makeDynamicBody(Circle{0.5}, 1, Vec2(1, 0), 0, Vec2(v1, 0), 0),
                                 makeDynamicBody(Circle{0.5}, 1, Vec2(2, 0), 0, Vec2(v2, 0), 0)};
    };
    struct Case {
        const char* what;
        double e;
        double v[3];
        std::vector<std::pair<int, int>> order;
        double after[3];
    };
    const Case cases[] = {
        // Equal masses, e = 1: each impact swaps the pair's velocities.
        // (2, 0, 0): (0,1) -> (0, 2, 0); (1,2) -> (0, 0, 2).
        {"cradle", 1.0, {2, 0, 0}, {{0, 1}, {1, 2}}, {0, 0, 2}},
        // (2, 0, -2): both contacts approach at 2 (tie: (0,1) first) -> (0, 2, -2);
        // (1,2) at 4 -> (0, -2, 2); (0,1) at 2 -> (-2, 0, 2); nothing approaches.
        {"tie", 1.0, {2, 0, -2}, {{0, 1}, {1, 2}, {0, 1}}, {-2, 0, 2}},
        // (1, 0, -3): (1,2) approaches at 3 > 1: first -> (1, -3, 0); (0,1) at 4 -> (-3, 1, 0);
        // (1,2) at 1 -> (-3, 0, 1).
        {"fastest first", 1.0, {1, 0, -3}, {{1, 2}, {0, 1}, {1, 2}}, {-3, 0, 1}},
        // e = 1/2: pair impact v' = ((1 - e) v + (1 + e) u)/2, u' = ((1 - e) u + (1 + e) v)/2:
        // (2, 0, 0) -> (0,1): (0.5, 1.5, 0) -> (1,2): (0.5, 0.375, 1.125) -> (0,1) approaches at
        // 0.125: (0.40625, 0.46875, 1.125); then neither contact approaches.
        {"inelastic", 0.5, {2, 0, 0}, {{0, 1}, {1, 2}, {0, 1}}, {0.40625, 0.46875, 1.125}},
    };
    for (const Case& k : cases) {
        CAPTURE(k.what);
        WorldSettings ws;
        ws.restitution = k.e;
        const SimulationResult res = simulate(row(k.v[0], k.v[1], k.v[2]), ws);
        CHECK(res.stop == StopReason::FirstCollision);
        REQUIRE(res.collisions.size() == k.order.size());
        for (size_t i = 0; i < k.order.size(); ++i) {
            CAPTURE(i);
            CHECK(res.collisions[i].time == 0.0);
            CHECK(res.collisions[i].body1 == k.order[i].first);
            CHECK(res.collisions[i].body2 == k.order[i].second);
            CHECK_NEAR(res.collisions[i].points[0].measuredRestitution, k.e, 1e-12);
        }
        const std::vector<Body>& end = res.keyframes.back().bodies;
        double p = 0;
        for (int b = 0; b < 3; ++b) {
            CAPTURE(b);
            CHECK_NEAR(end[b].velocity.x(), k.after[b], 1e-14);
            p += end[b].velocity.x();
        }
        CHECK_NEAR(p, k.v[0] + k.v[1] + k.v[2], 1e-14);
        // Nothing approaches any more.
        CHECK(end[0].velocity.x() <= end[1].velocity.x());
        CHECK(end[1].velocity.x() <= end[2].velocity.x());
    }
}

TEST_CASE("two bodies falling under gravity: the relative motion is straight") {
    // Both accelerate by g, so relative to each other they move uniformly. A (r = 0.5, 1 kg)
    // at (0, 10) with (2, 0); B (r = 0.5, 3 kg) at (6, 10.6) with (-1, 0). d = (6, 0.6),
    // w = (-3, 0): |d + w t| = 1 when (6 - 3 t)^2 = 1 - 0.36, t = (6 - 0.8)/3 = 5.2/3, with
    // n = (0.8, 0.6). Velocities then: A (2, -g T), B (-1, -g T); along n they follow the 1D
    // closed form, along p = (-0.6, 0.8) they keep their components.
    const double T = 5.2 / 3, e = 0.8, m1 = 1, m2 = 3;
    const std::vector<Body> bodies = {makeDynamicBody(Circle{0.5}, m1, Vec2(0, 10), 0, Vec2(2, 0), 0),
                                      makeDynamicBody(Circle{0.5}, m2, Vec2(6, 10.6), 0, Vec2(-1, 0), 0)};
    WorldSettings ws;
    ws.gravity = kGravity;
    ws.restitution = e;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(res.collisions.size() == 1);
    const CollisionRecord& c = res.collisions[0];
    CHECK_NEAR(c.time, T, 1e-12);
    CHECK_NEAR(c.normal.x(), 0.8, 1e-12);
    CHECK_NEAR(c.normal.y(), 0.6, 1e-12);
    const Vec2 n(0.8, 0.6), p(-0.6, 0.8);
    const Vec2 vA(2, -kG * T), vB(-1, -kG * T);
    CHECK_NEAR(c.before[0].velocity.y(), -kG * T, 1e-12);
    CHECK_NEAR(c.before[1].velocity.y(), -kG * T, 1e-12);
    const double an = vA.dot(n), bn = vB.dot(n);
    const double anAfter = ((m1 - e * m2) * an + (1 + e) * m2 * bn) / (m1 + m2);
    const double bnAfter = ((m2 - e * m1) * bn + (1 + e) * m1 * an) / (m1 + m2);
    const Vec2 vAAfter = anAfter * n + vA.dot(p) * p, vBAfter = bnAfter * n + vB.dot(p) * p;
    CHECK_NEAR(c.after[0].velocity.x(), vAAfter.x(), 1e-11);
    CHECK_NEAR(c.after[0].velocity.y(), vAAfter.y(), 1e-11);
    CHECK_NEAR(c.after[1].velocity.x(), vBAfter.x(), 1e-11);
    CHECK_NEAR(c.after[1].velocity.y(), vBAfter.y(), 1e-11);
    // Positions at the collision (the run ends there) and halfway through the fall.
    const Keyframe& end = res.keyframes.back();
    CHECK_NEAR(end.time, T, 1e-12);
    CHECK_NEAR(end.bodies[0].position.x(), 2 * T, 1e-11);
    CHECK_NEAR(end.bodies[0].position.y(), 10 - kG * T * T / 2, 1e-11);
    CHECK_NEAR(end.bodies[1].position.x(), 6 - T, 1e-11);
    CHECK_NEAR(end.bodies[1].position.y(), 10.6 - kG * T * T / 2, 1e-11);
    const std::vector<Body> half = stateAt(res, T / 2);
    CHECK_NEAR(half[0].position.y(), 10 - kG * T * T / 8, 1e-11);
    CHECK_NEAR(half[1].position.y(), 10.6 - kG * T * T / 8, 1e-11);
    CHECK_NEAR(half[1].position.x() - half[0].position.x(), 6 - 3 * T / 2, 1e-11);
    // Bodies apart and falling side by side at the same height never meet: no collision.
    const std::vector<Body> apart = {makeDynamicBody(Circle{0.5}, 1, Vec2(0, 10), 0, Vec2(1, 0), 0),
                                     makeDynamicBody(Circle{0.5}, 1, Vec2(3, 10), 0, Vec2(1, 0), 0)};
    WorldSettings fall;
    fall.gravity = kGravity;
    fall.duration = 2.0;
    const SimulationResult fr = simulate(apart, fall);
    CHECK(fr.collisions.empty());
    const std::vector<Body> s = stateAt(fr, 2.0);
    CHECK_NEAR(s[0].position.y(), 10 - kG * 2, 1e-11);
    CHECK_NEAR(s[1].position.x() - s[0].position.x(), 3.0, 1e-12);
}

TEST_CASE("determinism: two runs give bit-identical results") {
    const std::vector<Body> scene = {
        makeStaticBody(Box{20, 2}, Vec2(0, -1), 0),
        makeDynamicBody(Circle{0.3}, 1.0, Vec2(-2, 2), 0, Vec2(1, 0), 0),
        makeDynamicBody(Box{0.8, 0.5}, 2.0, Vec2(1, 3), 0.3, Vec2(-0.5, 0), 2.0),
        makeDynamicBody(Circle{0.4}, 1.5, Vec2(2.5, 1.5), 0, Vec2(-1, 1), 0),
    };
    WorldSettings ws;
    ws.gravity = kGravity;
    ws.restitution = 0.6;
    ws.duration = 2.0;
    const SimulationResult a = simulate(scene, ws), b = simulate(scene, ws);
    REQUIRE(a.collisions.size() > 3);  // the scene really does something
    CHECK(a.stop == b.stop);
    CHECK(a.endTime == b.endTime);
    REQUIRE(a.collisions.size() == b.collisions.size());
    for (size_t k = 0; k < a.collisions.size(); ++k) {
        CAPTURE(k);
        const CollisionRecord &x = a.collisions[k], &y = b.collisions[k];
        CHECK(x.time == y.time);
        CHECK(x.body1 == y.body1);
        CHECK(x.body2 == y.body2);
        CHECK(x.normal == y.normal);
        CHECK(x.impulse == y.impulse);
        CHECK(x.pointCount == y.pointCount);
        for (int i = 0; i < x.pointCount; ++i) {
            CHECK(x.points[i].point == y.points[i].point);
            CHECK(x.points[i].j == y.points[i].j);
        }
        for (int i = 0; i < 2; ++i) {
            CHECK(x.after[i].velocity == y.after[i].velocity);
            CHECK(x.after[i].angularVelocity == y.after[i].angularVelocity);
        }
        CHECK(x.audit.energyLost == y.audit.energyLost);
    }
    REQUIRE(a.keyframes.size() == b.keyframes.size());
    for (size_t k = 0; k < a.keyframes.size(); ++k) {
        CAPTURE(k);
        CHECK(a.keyframes[k].time == b.keyframes[k].time);
        CHECK(a.keyframes[k].restingOn == b.keyframes[k].restingOn);
        for (size_t i = 0; i < scene.size(); ++i) CHECK(sameBody(a.keyframes[k].bodies[i], b.keyframes[k].bodies[i]));
    }
}

TEST_CASE("a box dropped flat on the floor: two-point contacts, no spin, rests flat") {
    // Box 1 x 0.5, 2 kg, bottom h = 1.2 above the floor, at x = 0.3. It lands flat at
    // t1 = sqrt(2 h / g) with v1 = sqrt(2 g h) on its two bottom corners (-0.2, 0), (0.8, 0).
    // Symmetric about the centre, the two impulses are equal and the torques cancel: w = 0.
    // n = (0, -1) (box -> floor), vn = v1, total j = -(1 + e) m v1 (shared equally), and the box
    // leaves at e v1 upward. Later bounces repeat this at e^k v1 until it rests at y = 0.25.
    const double h = 1.2, e = 0.5, m = 2.0, duration = 5.0;
    const std::vector<Body> bodies = {makeDynamicBody(Box{1, 0.5}, m, Vec2(0.3, 0.25 + h), 0, Vec2::Zero(), 0),
                                      makeStaticBody(Box{20, 2}, Vec2(0, -1), 0)};
    WorldSettings ws;
    ws.gravity = kGravity;
    ws.restitution = e;
    ws.duration = duration;
    const SimulationResult res = simulate(bodies, ws);
    const Bounces B = bounces(h, e);
    REQUIRE(!res.collisions.empty());
    const CollisionRecord& c = res.collisions[0];
    CHECK_NEAR(c.time, B.t1, 1e-9);
    REQUIRE(c.pointCount == 2);
    const Vec2 p0 = c.points[0].point, p1 = c.points[1].point;
    const bool ordered = p0.x() < p1.x();
    const Vec2 left = ordered ? p0 : p1, right = ordered ? p1 : p0;
    CHECK_NEAR(left.x(), -0.2, 1e-12);
    CHECK_NEAR(right.x(), 0.8, 1e-12);
    CHECK(std::abs(left.y()) <= 1e-9);
    CHECK(std::abs(right.y()) <= 1e-9);
    CHECK_NEAR(c.normal.y(), -1.0, 1e-15);
    CHECK_NEAR(c.impulse, -(1 + e) * m * B.v1, 1e-9 * m * B.v1);
    CHECK_NEAR(c.points[0].j, c.points[1].j, 1e-12 * m * B.v1);
    CHECK_NEAR(c.after[0].velocity.y(), e * B.v1, 1e-9 * B.v1);
    CHECK(std::abs(c.after[0].velocity.x()) <= 1e-12);
    CHECK(std::abs(c.after[0].angularVelocity) < 1e-12);
    CHECK(c.audit.conserved);
    for (size_t k = 0; k < res.collisions.size(); ++k) {
        CAPTURE(k);
        const CollisionRecord& ck = res.collisions[k];
        CHECK(ck.pointCount == 2);
        CHECK(std::abs(ck.after[0].angularVelocity) < 1e-12);
        if (!ck.restingContact) CHECK_NEAR(ck.after[0].velocity.y(), B.reboundSpeed(int(k)), 1e-9 * B.v1);
        CHECK_NEAR(ck.time, B.impactTime(int(k)), 1e-9);
    }
    CHECK(res.collisions.back().restingContact);
    const Keyframe& end = res.keyframes.back();
    CHECK(res.stop == StopReason::Duration);
    CHECK(end.restingOn[0] == 1);
    CHECK_NEAR(end.bodies[0].position.y(), 0.25, 1e-12);
    CHECK(std::abs(end.bodies[0].angle) < 1e-12);
    CHECK(end.bodies[0].velocity.norm() <= 1e-12);
}

TEST_CASE("stateAt() between events follows the ballistic closed form") {
    // The ball of the bounce test with a horizontal 0.3 m/s (frictionless: x = 0.3 t always).
    // Between impact k and k + 1: y = 0.5 + u (t - T_k) - g (t - T_k)^2 / 2, vy = u - g (t - T_k),
    // u = e^(k+1) v1; before the first impact y = 0.5 + h0 - g t^2 / 2.
    const double h0 = 2.0, e = 0.5, vx = 0.3, duration = 4.0;
    const Bounces B = bounces(h0, e);
    WorldSettings ws;
    ws.gravity = kGravity;
    ws.restitution = e;
    ws.duration = duration;
    const SimulationResult res = simulate(ballOverFloor(h0, vx), ws);
    auto checkAt = [&](double t, double y, double vy) {
        CAPTURE(t);
        const std::vector<Body> s = stateAt(res, t);
        CHECK_NEAR(s[0].position.x(), vx * t, 1e-12);
        CHECK_NEAR(s[0].position.y(), y, 1e-9);
        CHECK_NEAR(s[0].velocity.x(), vx, 1e-12);
        CHECK_NEAR(s[0].velocity.y(), vy, 1e-9);
        CHECK(s[1].position == Vec2(0, -1));  // the floor never moves
    };
    for (const double f : {0.0, 0.25, 0.5, 0.99}) {
        const double t = f * B.t1;
        checkAt(t, 0.5 + h0 - kG * t * t / 2, -kG * t);
    }
    for (int k = 0; k < 6; ++k) {
        const double Tk = B.impactTime(k), Tn = B.impactTime(k + 1), u = B.reboundSpeed(k);
        for (const double f : {0.1, 0.5, 0.9}) {
            const double tau = f * (Tn - Tk);
            checkAt(Tk + tau, 0.5 + u * tau - kG * tau * tau / 2, u - kG * tau);
        }
    }
    // At rest (long after the last bounce, ~1.92 s): on the floor, sliding at vx.
    checkAt(3.5, 0.5, 0.0);
    checkAt(duration, 0.5, 0.0);
}
