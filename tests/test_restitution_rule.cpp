// Per-body restitution and the rule that combines two bodies' e into the e of their collision.
// Expected values: the rule's definition and the 1D closed form for equal masses,
//   v1' = (1 - e) u / 2,  v2' = (1 + e) u / 2   (body 2 at rest, body 1 at u),
// which follows from m u = m v1' + m v2' and v2' - v1' = e u.
#include <doctest/doctest.h>

#include "physics/body.hpp"
#include "physics/restitution_rule.hpp"
#include "physics/world.hpp"
#include "test_support.hpp"

using namespace impulse;

TEST_CASE("restitution rules combine e1 = 0.5 and e2 = 1 as defined") {
    CHECK(combinedRestitution(0.5, 1.0, RestitutionRule::Min) == 0.5);
    CHECK(combinedRestitution(0.5, 1.0, RestitutionRule::Max) == 1.0);
    CHECK(combinedRestitution(0.5, 1.0, RestitutionRule::Mean) == 0.75);
    CHECK(combinedRestitution(0.5, 1.0, RestitutionRule::Product) == 0.5);
    CHECK(combinedRestitution(0.4, 0.5, RestitutionRule::Product) == doctest::Approx(0.2));
}

TEST_CASE("a head-on collision of equal balls uses the pair's combined e under each rule") {
    const double u = 4.0;
    struct Case {
        RestitutionRule rule;
        double e;  // the rule applied by hand to 0.5 and 1.0
    };
    for (const Case& c : {Case{RestitutionRule::Min, 0.5}, Case{RestitutionRule::Max, 1.0},
                          Case{RestitutionRule::Mean, 0.75}, Case{RestitutionRule::Product, 0.5}}) {
        CAPTURE(int(c.rule));
        // Unit balls, 1 m gap between the surfaces: they meet at t = 1 / u.
        const std::vector<Body> bodies = {
            makeDynamicBody(Circle{0.5}, 1.0, Vec2(-1.0, 0), 0, Vec2(u, 0), 0),
            makeDynamicBody(Circle{0.5}, 1.0, Vec2(1.0, 0), 0, Vec2::Zero(), 0)};
        WorldSettings s;
        s.restitution = 0.2;  // the lesson-level value: unused once every body has its own
        s.bodyRestitution = {0.5, 1.0};
        s.restitutionRule = c.rule;
        const SimulationResult r = simulate(bodies, s);
        REQUIRE(r.collisions.size() == 1);
        CHECK(r.collisions[0].restitution == c.e);
        CHECK_NEAR(r.collisions[0].after[0].velocity.x(), (1 - c.e) * u / 2, 1e-12);
        CHECK_NEAR(r.collisions[0].after[1].velocity.x(), (1 + c.e) * u / 2, 1e-12);
    }
}

TEST_CASE("two bodies without their own e collide with the world's: one with its own combines with it") {
    // Three equal balls in a row, 1 m gaps, the first at 2 m/s: ball 1 (no own e) hits ball 2
    // (no own e) with e = 0.3, then ball 2 hits ball 3 (own e = 0.5) with 0.3 x 0.5 = 0.15.
    const std::vector<Body> bodies = {makeDynamicBody(Circle{0.5}, 1.0, Vec2(-2.0, 0), 0, Vec2(2, 0), 0),
                                      makeDynamicBody(Circle{0.5}, 1.0, Vec2(0.0, 0), 0, Vec2::Zero(), 0),
                                      makeDynamicBody(Circle{0.5}, 1.0, Vec2(2.0, 0), 0, Vec2::Zero(), 0)};
    WorldSettings s;
    s.restitution = 0.3;
    s.restitutionRule = RestitutionRule::Product;  // would give 0.09 if it applied to 0.3 and 0.3
    s.bodyRestitution = {std::nullopt, std::nullopt, 0.5};
    s.duration = 10.0;
    const SimulationResult r = simulate(bodies, s);
    REQUIRE(r.collisions.size() >= 2);
    CHECK(r.collisions[0].restitution == 0.3);
    CHECK_NEAR(r.collisions[0].after[1].velocity.x(), 1.3 * 2 / 2, 1e-12);  // (1 + e) u / 2
    CHECK(r.collisions[1].body1 == 1);
    CHECK(r.collisions[1].restitution == doctest::Approx(0.15));
    CHECK_NEAR(r.collisions[1].after[1].velocity.x(), 1.15 * 1.3 / 2, 1e-12);  // u = 1.3 now
}
