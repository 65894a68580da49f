// Exercises 7.1 and 7.2 of the lecture sheet (shared/seeds/000_a4f74ff2485e62cb.txt).
// Expected values are the sheet's (and its closed forms), not the solver's own output.
#include <doctest/doctest.h>

#include <cmath>

#include "physics/collide.hpp"
#include "physics/collision_response.hpp"
#include "physics/audit.hpp"
#include "physics/restitution_impulse.hpp"
#include "physics/world.hpp"

using namespace impulse;

namespace {
const double kDeg = M_PI / 180.0;

std::vector<Body> exercise71() {
    // Two 1 kg balls; ball 2 sits on the line of action at 30 degrees, touching ball 1.
    const double r = 1.0;
    return {makeDynamicBody(Circle{r}, 1.0, Vec2(0, 0), 0, Vec2(10, 0), 0),
            makeDynamicBody(Circle{r}, 1.0, 2 * r * Vec2(std::cos(30 * kDeg), std::sin(30 * kDeg)), 0,
                            Vec2::Zero(), 0)};
}

std::vector<Body> exercise72() {
    // 2 x 2 boxes, 1 kg; box 2 turned 45 degrees, its corner on box 1's face at a quarter height.
    const double s2 = std::sqrt(2.0);
    return {makeDynamicBody(Box{2, 2}, 1.0, Vec2(0, 0), 0, Vec2(10, 0), 0),
            makeDynamicBody(Box{2, 2}, 1.0, Vec2(1 + s2, -0.5), 45 * kDeg, Vec2(-5 * s2, 5 * s2), 5.0)};
}
}  // namespace

TEST_CASE("exercise 7.1: oblique collision of two balls, both methods") {
    WorldSettings ws;
    ws.restitution = 0.5;
    const SimulationResult res = simulate(exercise71(), ws);
    REQUIRE(res.collisions.size() == 1);
    const CollisionRecord& c = res.collisions[0];
    CHECK(c.time == 0.0);
    // n = (cos 30, sin 30), p = (-sin 30, cos 30).
    CHECK(c.normal.x() == doctest::Approx(std::cos(30 * kDeg)).epsilon(1e-12));
    CHECK(c.normal.y() == doctest::Approx(0.5).epsilon(1e-12));
    CHECK(c.tangent.x() == doctest::Approx(-0.5).epsilon(1e-12));
    // Sheet: j = -7.5 cos 30.
    CHECK(c.impulse == doctest::Approx(-7.5 * std::cos(30 * kDeg)).epsilon(1e-12));
    // Sheet: v1+ = (4.375, -3.248), v2+ = (5.625, 3.248); exactly 10 - 7.5 cos^2 30 etc.
    const double v1x = 10 - 7.5 * 0.75, v1y = -7.5 * std::cos(30 * kDeg) * 0.5;
    CHECK(c.after[0].velocity.x() == doctest::Approx(4.375).epsilon(1e-12));
    CHECK(c.after[0].velocity.x() == doctest::Approx(v1x).epsilon(1e-12));
    CHECK(c.after[0].velocity.y() == doctest::Approx(v1y).epsilon(1e-12));
    CHECK(c.after[0].velocity.y() == doctest::Approx(-3.248).epsilon(1e-3));
    CHECK(c.after[1].velocity.x() == doctest::Approx(5.625).epsilon(1e-12));
    CHECK(c.after[1].velocity.y() == doctest::Approx(3.248).epsilon(1e-3));
    // The first method: v1n- = 8.66, v1p- = -5, v1n+ = 2.165, v2n+ = 6.495, v2p+ = 0.
    REQUIRE(c.localFrame.has_value());
    CHECK(c.localFrame->v1n == doctest::Approx(10 * std::cos(30 * kDeg)));
    CHECK(c.localFrame->v1p == doctest::Approx(-5.0));
    CHECK(c.localFrame->v1nAfter == doctest::Approx(0.25 * 10 * std::cos(30 * kDeg)));
    CHECK(c.localFrame->v2nAfter == doctest::Approx(0.75 * 10 * std::cos(30 * kDeg)));
    CHECK(c.localFrame->v1pAfter == doctest::Approx(-5.0));
    CHECK(c.localFrame->v2pAfter == 0.0);
    CHECK(c.localFrame->maxDifference < 1e-12);
    // Frictionless balls: no rotation or friction model ran.
    CHECK_FALSE(c.models.rotation);
    CHECK_FALSE(c.models.friction);
    CHECK_FALSE(c.friction.has_value());
    CHECK(c.points[0].angular1 == 0.0);
    CHECK(c.audit.conserved);
}

TEST_CASE("exercise 7.2: spinning box hits a box at a corner") {
    WorldSettings ws;
    ws.restitution = 0.5;
    const SimulationResult res = simulate(exercise72(), ws);
    REQUIRE(res.collisions.size() == 1);
    const CollisionRecord& c = res.collisions[0];
    REQUIRE(c.pointCount == 1);
    const PointTrace& pt = c.points[0];
    const double s2 = std::sqrt(2.0);
    CHECK(c.normal.x() == doctest::Approx(1.0));
    CHECK(std::abs(c.normal.y()) < 1e-12);
    // Sheet data: r1 = (1, -0.5), r2 = (-sqrt 2, 0).
    CHECK(pt.r1.x() == doctest::Approx(1.0));
    CHECK(pt.r1.y() == doctest::Approx(-0.5));
    CHECK(pt.r2.x() == doctest::Approx(-s2));
    CHECK(std::abs(pt.r2.y()) < 1e-9);
    // vp1 = (10, 0), vp2 = (-5 sqrt 2, 0).
    CHECK(pt.vp1.x() == doctest::Approx(10.0));
    CHECK(pt.vp2.x() == doctest::Approx(-5 * s2));
    CHECK(std::abs(pt.vp2.y()) < 1e-9);
    // Numerator -(1 + 0.5)(10 + 5 sqrt 2) = -25.6; denominator terms 1, 1, 3/8, 0.
    CHECK(pt.numerator == doctest::Approx(-1.5 * (10 + 5 * s2)));
    CHECK(pt.invMass1 == 1.0);
    CHECK(pt.invMass2 == 1.0);
    CHECK(pt.angular1 == doctest::Approx(3.0 / 8.0));
    CHECK(std::abs(pt.angular2) < 1e-12);
    // Sheet: j = -10.78, v1 = (-0.78, 0), w1 = -8.09, v2 = (3.71, 7.07), w2 = 5.
    const double j = -1.5 * (10 + 5 * s2) / (2 + 3.0 / 8.0);
    CHECK(c.impulse == doctest::Approx(j).epsilon(1e-12));
    CHECK(c.impulse == doctest::Approx(-10.78).epsilon(1e-3));
    CHECK(c.after[0].velocity.x() == doctest::Approx(-0.78).epsilon(3e-3));
    CHECK(std::abs(c.after[0].velocity.y()) < 1e-12);
    CHECK(c.after[0].angularVelocity == doctest::Approx(-8.09).epsilon(1e-3));
    CHECK(c.after[0].angularVelocity == doctest::Approx(1.5 * 0.5 * j).epsilon(1e-12));  // (r1 x n) j / I1
    CHECK(c.after[1].velocity.x() == doctest::Approx(3.71).epsilon(1e-3));
    CHECK(c.after[1].velocity.y() == doctest::Approx(7.07).epsilon(1e-3));
    CHECK(c.after[1].angularVelocity == doctest::Approx(5.0).epsilon(1e-12));
    CHECK(c.models.rotation);
    CHECK(c.audit.conserved);
}

TEST_CASE("the conservation audit catches a wrong answer, not only unbalanced totals") {
    // Exercise 7.2 resolved, then audited again with one thing wrong at a time.
    std::vector<Body> bodies = exercise72();
    Body b1 = bodies[0], b2 = bodies[1];
    const Body b1Before = b1, b2Before = b2;
    ResponseSettings rs;
    rs.restitution = 0.5;
    rs.models.rotation = true;
    const CollisionRecord rec = resolveCollision(b1, b2, collide(b1Before, b2Before, 1e-9), rs);
    REQUIRE(auditCollision(b1Before, b2Before, b1, b2, rec).conserved);
    SUBCASE("a light body's velocity off while a heavy one's momentum dominates the totals") {
        // 1e12 kg at 10 m/s onto 1 kg at rest, e = 1: the light ball leaves at 20 m/s. Report 10
        // instead: the total momentum is off by 10 in 1e13, within round-off of the totals.
        Body heavy = makeDynamicBody(Circle{1}, 1e12, Vec2(0, 0), 0, Vec2(10, 0), 0);
        Body light = makeDynamicBody(Circle{1}, 1.0, Vec2(2, 0), 0, Vec2::Zero(), 0);
        const Body heavyBefore = heavy, lightBefore = light;
        ResponseSettings elastic;
        elastic.restitution = 1.0;
        const CollisionRecord r = resolveCollision(heavy, light, collide(heavy, light, 1e-9), elastic);
        REQUIRE(light.velocity.x() == doctest::Approx(20.0).epsilon(1e-9));
        REQUIRE(auditCollision(heavyBefore, lightBefore, heavy, light, r).conserved);
        Body wrong = light;
        wrong.velocity.x() = 10.0;
        const ConservationAudit a = auditCollision(heavyBefore, lightBefore, heavy, wrong, r);
        CHECK(a.momentumError <= 1e-10 * 1e13);  // the totals alone would not notice
        CHECK_FALSE(a.conserved);
    }
    SUBCASE("an impulse that balances but breaks Newton's restitution law") {
        // Half the impulse applied consistently to both: momentum balances, restitution does not.
        CollisionRecord half = rec;
        Body h1 = b1Before, h2 = b2Before;
        half.points[0].j *= 0.5;
        applyImpulse(h1, h2, half.points[0].j * half.normal, half.points[0].point, true);
        PointTrace after = half.points[0];
        measurePoint(after, h1, h2, half.normal, true);
        half.points[0].vnAfter = after.vn;
        CHECK_FALSE(auditCollision(b1Before, b2Before, h1, h2, half).conserved);
    }
}

TEST_CASE("a tie between simultaneous contacts sharing a body is flagged as order-dependent") {
    // A cue ball at 10 m/s touching two balls at +-30 degrees: both contacts approach at
    // 10 cos 30 at once. Resolved one pair at a time, the answer depends on which goes first.
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    std::vector<Body> bodies = {makeDynamicBody(Circle{1}, 1, Vec2(0, 0), 0, Vec2(10, 0), 0),
                                makeDynamicBody(Circle{1}, 1, Vec2(2 * c, 2 * s), 0, Vec2::Zero(), 0),
                                makeDynamicBody(Circle{1}, 1, Vec2(2 * c, -2 * s), 0, Vec2::Zero(), 0)};
    WorldSettings ws;
    const SimulationResult r = simulate(bodies, ws);
    REQUIRE(!r.collisions.empty());
    CHECK(r.collisions[0].orderDependent);
    // One ball alone is no tie.
    bodies.pop_back();
    const SimulationResult one = simulate(bodies, ws);
    REQUIRE(one.collisions.size() == 1);
    CHECK_FALSE(one.collisions[0].orderDependent);
}

TEST_CASE("a slow collision in a fast scene is still a collision") {
    // Two touching equal balls, a creeping into b at 1e-7 m/s, while a third body flies at
    // 1000 m/s far away. Equal masses, e = 1: a stops and b leaves at 1e-7 m/s. Round-off is
    // judged against the pair's own speeds, not the fastest body's.
    const std::vector<Body> bodies = {makeDynamicBody(Circle{0.5}, 1, Vec2(0, 0), 0, Vec2(1e-7, 0), 0),
                                      makeDynamicBody(Circle{0.5}, 1, Vec2(1, 0), 0, Vec2::Zero(), 0),
                                      makeDynamicBody(Circle{0.5}, 1, Vec2(0, 100), 0, Vec2(1000, 0), 0)};
    WorldSettings ws;
    const SimulationResult r = simulate(bodies, ws);
    REQUIRE(r.collisions.size() == 1);
    CHECK(r.collisions[0].time == 0.0);
    CHECK(std::abs(r.collisions[0].after[0].velocity.x()) < 1e-20);
    CHECK(r.collisions[0].after[1].velocity.x() == doctest::Approx(1e-7).epsilon(1e-9));
}
