// Sustained contact against static bodies: a ball going over a table's edge, a box falling flat
// from a corner. Expected values from closed forms (energy and the contact-force condition).
#include <doctest/doctest.h>

#include <cmath>

#include "physics/world.hpp"

using namespace impulse;

namespace {
const double kG = 9.81;
}

TEST_CASE("a ball slides off a table's edge, goes over the corner and lifts off where the force vanishes") {
    // Frictionless ball, radius r, sliding at v0 < sqrt(g r) to the edge. Over the corner its centre
    // turns by theta from the vertical; energy gives v^2 = v0^2 + 2 g r (1 - cos theta), and the
    // contact force vanishes when g cos theta = v^2 / r: cos theta = (v0^2 + 2 g r) / (3 g r).
    const double r = 0.1, v0 = 0.5;
    const std::vector<Body> bodies = {makeDynamicBody(Circle{r}, 1.0, Vec2(0.0, r), 0, Vec2(v0, 0), 0),
                                      makeStaticBody(Box{2, 1}, Vec2(0, -0.5), 0)};  // edge at (1, 0)
    WorldSettings ws;
    ws.gravity = Vec2(0, -kG);
    ws.restitution = 0.0;
    ws.duration = 2.3;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(res.stop == StopReason::Duration);
    const double cosTheta = (v0 * v0 + 2 * kG * r) / (3 * kG * r);
    const double vLift = std::sqrt(kG * r * cosTheta);
    // After lift-off the flight is a parabola: the horizontal velocity stays v cos theta.
    const Body& end = res.keyframes.back().bodies[0];
    CHECK(end.velocity.x() == doctest::Approx(vLift * cosTheta).epsilon(1e-7));
    // The lift-off point: the centre at r (sin theta, cos theta) from the edge.
    const double sinTheta = std::sqrt(1 - cosTheta * cosTheta);
    bool seen = false;
    for (const Keyframe& k : res.keyframes) {
        const Vec2 x = k.bodies[0].position;
        if (k.restingOn[0] < 0 && x.x() > 1.0 && x.y() > 0) {  // the first free keyframe past the edge
            CHECK(x.x() == doctest::Approx(1.0 + r * sinTheta).epsilon(1e-7));
            CHECK(x.y() == doctest::Approx(r * cosTheta).epsilon(1e-7));
            CHECK(k.bodies[0].velocity.norm() == doctest::Approx(vLift).epsilon(1e-7));
            seen = true;
            break;
        }
    }
    CHECK(seen);
}

TEST_CASE("a box dropped on its corner pivots, lands flat and rests at its half-height") {
    const std::vector<Body> bodies = {makeDynamicBody(Box{1.0, 0.5}, 1.0, Vec2(0, 2), 20 * M_PI / 180, Vec2::Zero(), 0),
                                      makeStaticBody(Box{20, 1}, Vec2(0, -0.5), 0)};
    WorldSettings ws;
    ws.gravity = Vec2(0, -kG);
    ws.restitution = 0.3;
    ws.duration = 5.0;
    const SimulationResult res = simulate(bodies, ws);
    REQUIRE(res.stop == StopReason::Duration);
    const Keyframe& end = res.keyframes.back();
    CHECK(end.restingOn[0] == 1);
    CHECK(end.bodies[0].position.y() == doctest::Approx(0.25).epsilon(1e-9));
    // Flat: on its long side (angle a multiple of pi) and still.
    CHECK(std::abs(std::remainder(end.bodies[0].angle, M_PI)) < 1e-9);
    CHECK(end.bodies[0].velocity.norm() < 1e-9);
    CHECK(std::abs(end.bodies[0].angularVelocity) < 1e-9);
    // Frictionless floor: no horizontal impulse, so the centre of mass never moves sideways.
    for (const Keyframe& k : res.keyframes) CHECK(std::abs(k.bodies[0].position.x()) < 1e-9);
    for (const CollisionRecord& c : res.collisions) CHECK(c.audit.conserved);
}
