// Scenes no one wrote by hand: random circles and boxes, masses, speeds, spins, restitution,
// friction, with and without gravity and a floor. Whatever happens, every collision must pass
// its conservation audit, nothing may become NaN, and a run the exact solver cannot finish must
// stop with a reason (never hang, never go on silently).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "physics/world.hpp"

using namespace impulse;

TEST_CASE("random scenes: audited collisions, finite states, and a reason whenever a run stops early") {
    std::mt19937_64 rng(7);
    auto uniform = [&](double a, double b) { return a + (b - a) * double(rng() >> 11) * 0x1.0p-53; };
    int runs = 0, collisions = 0, stopped = 0;
    for (int scene = 0; scene < 250; ++scene) {
        std::vector<Body> bodies;
        const bool gravity = uniform(0, 1) < 0.5;
        if (gravity) bodies.push_back(makeStaticBody(Box{20, 1}, Vec2(0, -0.5), 0));
        const int n = 2 + int(uniform(0, 3));
        for (int k = 0; k < n; ++k) {
            const Shape shape = uniform(0, 1) < 0.5 ? Shape(Circle{uniform(0.1, 0.6)})
                                                    : Shape(Box{uniform(0.2, 1.2), uniform(0.2, 1.2)});
            bodies.push_back(makeDynamicBody(shape, uniform(0.1, 10), Vec2(uniform(-4, 4), uniform(1, 5)),
                                             uniform(-3, 3), Vec2(uniform(-5, 5), uniform(-5, 5)), uniform(-5, 5)));
        }
        if (!findOverlaps(bodies, 1e-9 * sceneSize(bodies)).empty()) continue;
        WorldSettings ws;
        ws.gravity = gravity ? Vec2(0, -9.81) : Vec2::Zero();
        ws.restitution = uniform(0, 1);
        ws.friction = uniform(0, 1) < 0.3 ? uniform(0, 0.8) : 0.0;
        ws.duration = 3.0;
        const SimulationResult r = simulate(bodies, ws);
        ++runs;
        CAPTURE(scene);
        for (const CollisionRecord& c : r.collisions) {
            ++collisions;
            CHECK(c.audit.conserved);
        }
        for (const Body& b : r.keyframes.back().bodies) {
            CHECK(std::isfinite(b.position.x()));
            CHECK(std::isfinite(b.position.y()));
            CHECK(std::isfinite(b.velocity.norm()));
            CHECK(std::isfinite(b.angularVelocity));
        }
        if (r.stop == StopReason::Stalled || r.stop == StopReason::TooManyEvents) {
            ++stopped;
            CHECK(!r.problem.empty());
            CHECK(r.endTime < 3.0);
        } else {
            CHECK(r.stop == StopReason::Duration);
            CHECK(r.endTime == 3.0);
        }
    }
    MESSAGE(runs << " scenes, " << collisions << " collisions, " << stopped
                 << " stopped early with a reason (stacks of moving bodies, which need contact forces)");
    CHECK(runs >= 200);
    CHECK(collisions > 1000);
}
