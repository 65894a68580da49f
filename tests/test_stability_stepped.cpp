// The stability suite for the time-stepped solver (CTest label `stability`): each extreme with
// the promise it makes, checked, and the measured figure printed for the README's table
// (scripts/stability-table.sh). The exact solver's extremes are in test_stability.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/energy.hpp"
#include "physics/stepped_world.hpp"
#include "scenes/bench_scenes.hpp"
#include "stability_support.hpp"

using namespace impulse;
using impulse_tests::figure;
using impulse_tests::sci;

namespace {

const Vec2 kG(0, -10);

// Height-plus-speed energy of the moving bodies (J).
double totalEnergy(const std::vector<Body>& bodies, const Vec2& g) {
    double e = 0;
    for (const Body& b : bodies)
        if (!b.isStatic) e += kineticEnergy(b, true) - b.mass * g.dot(b.position);
    return e;
}

double seedError(const std::vector<Body>& end, double scale) {
    return std::max((end[0].velocity - scale * seedObliqueBall1After()).norm(),
                    (end[1].velocity - scale * seedObliqueBall2After()).norm());
}

// Seed 7.1 with a gap, every length and speed times `scale`, moved by `offset`.
std::vector<Body> seedScaled(double scale, const Vec2& offset, double gapTime) {
    std::vector<Body> b = seedObliqueBallsWithGap(gapTime).bodies;
    for (Body& x : b) {
        x = makeDynamicBody(Circle{scale * std::get<Circle>(x.shape).radius}, x.mass, offset + scale * x.position, 0,
                            scale * x.velocity, 0);
    }
    return b;
}

// A 1 kg ball of radius 0.1 m whose lowest point is `drop` above a static floor (top at y = 0).
std::vector<Body> ballOverFloor(double drop) {
    return {makeStaticBody(Box{10, 1}, Vec2(0, -0.5), 0),
            makeDynamicBody(Circle{0.1}, 1.0, Vec2(0, 0.1 + drop), 0, Vec2::Zero(), 0)};
}

// Gravity kG and restitution e.
WorldSettings falling(double e) {
    WorldSettings w;
    w.gravity = kG;
    w.restitution = e;
    return w;
}

std::vector<Body> runSteps(std::vector<Body> bodies, const WorldSettings& w, const SteppedSettings& s, long steps) {
    SteppedWorld world(std::move(bodies), w, s);
    for (long k = 0; k < steps; ++k) REQUIRE(world.step());
    return world.bodies();
}

// A box of mass `heavy` resting on a 1 kg box on the floor, both 1 m, friction 0.6.
struct StackOutcome {
    double sideways, tilt, sink;
    double bounce;  // m/s, the heavy box's fastest vertical speed in the last second
};
StackOutcome heavyOnLight(double heavy, const SteppedSettings& s) {
    const std::vector<Body> start = {makeStaticBody(Box{10, 1}, Vec2(0, -0.5), 0),
                                     makeDynamicBody(Box{1, 1}, 1.0, Vec2(0, 0.5), 0, Vec2::Zero(), 0),
                                     makeDynamicBody(Box{1, 1}, heavy, Vec2(0, 1.5), 0, Vec2::Zero(), 0)};
    WorldSettings w;
    w.gravity = kG;
    w.friction = 0.6;
    w.restitution = 0;
    SteppedWorld world(start, w, s);
    const long steps = long(10 * s.rate);
    double bounce = 0;
    for (long k = 0; k < steps; ++k) {
        REQUIRE(world.step());
        if (k >= steps - long(s.rate)) bounce = std::max(bounce, std::abs(world.bodies()[2].velocity.y()));
    }
    const std::vector<Body>& end = world.bodies();
    return {std::abs(end[2].position.x()), std::abs(end[2].angle), start[2].position.y() - end[2].position.y(), bounce};
}

}  // namespace

TEST_CASE("stability: stepped: a heavy box on a light one stands for 10 s at 60 Hz at 10:1, 100:1 and 1000:1") {
    // Criterion: the heavy box stays on (sideways < 0.05 m, tilt < 0.02 rad) and sinks less than 0.15 m.
    // What it takes: the two points of each face contact are solved together (a 2x2 block solve);
    // solved one after the other they lean the heavy box, which at 1000:1 tips over within 2 s.
    // The sink is the soft contact's: its spring is set per unit of the light box's mass, so the
    // heavy box's weight W compresses it by about W / (m w^2); more sub-steps do not stiffen it.
    for (double ratio : {10.0, 100.0, 1000.0}) {
        const StackOutcome o = heavyOnLight(ratio, SteppedSettings{});
        CAPTURE(ratio);
        CHECK(o.sideways < 0.05);
        CHECK(o.tilt < 0.02);
        CHECK(o.sink < 0.15);
        figure("heavy box on a light one, " + std::to_string(int(ratio)) + ":1 (stepped, 60 Hz, defaults)",
               "stands 10 s: sideways < 0.05 m, tilt < 0.02 rad, sink < 0.15 m",
               "x " + sci(o.sideways) + " m, tilt " + sci(o.tilt) + " rad, sink " + sci(o.sink) + " m",
               ratio == 1000 ? "fails within 0.2 s at 60 Hz (needs 64+ iterations or 240 Hz)" : "");
    }
}

TEST_CASE("stability: stepped: a heavy box on a light one comes to rest at every mass ratio from 1:1 to 1000:1") {
    // At rest the boxes do not move: the heavy box's vertical speed over the last of 10 s stays
    // under 1 cm/s. With the whole overlap pushed out and Box2D v3's damping ratio 10, the stack
    // bounced without end at 30:1 to 300:1 (0.45 m/s at 100:1, measured).
    double worst = 0;
    for (double ratio : {1.0, 3.0, 10.0, 30.0, 50.0, 70.0, 100.0, 150.0, 200.0, 300.0, 500.0, 700.0, 1000.0}) {
        const StackOutcome o = heavyOnLight(ratio, SteppedSettings{});
        CAPTURE(ratio);
        CHECK(o.bounce < 0.01);
        CHECK(o.sideways < 0.05);
        worst = std::max(worst, o.bounce);
    }
    figure("heavy box on a light one, 13 ratios 1:1 to 1000:1 (stepped, 60 Hz, defaults)",
           "at rest: vertical speed in the last second < 0.01 m/s", "largest " + sci(worst) + " m/s", "");
}

TEST_CASE("stability: stepped: two-body impacts at mass ratios 1e6:1 and 1:1e6 match the closed form to 1e-9") {
    // Head-on, e = 1: v1' = (m1 - m2) u / (m1 + m2), v2' = 2 m1 u / (m1 + m2) (ball 2 at rest).
    double worst = 0;
    for (double m1 : {1e6, 1e-6}) {
        const double u = 3;
        std::vector<Body> b = {makeDynamicBody(Circle{0.5}, m1, Vec2(-1, 0), 0, Vec2(u, 0), 0),
                               makeDynamicBody(Circle{0.5}, 1.0, Vec2(0.5, 0), 0, Vec2::Zero(), 0)};
        WorldSettings w;
        w.restitution = 1;
        const std::vector<Body> end = runSteps(b, w, SteppedSettings{}, 60);
        const double v1 = (m1 - 1) * u / (m1 + 1), v2 = 2 * m1 * u / (m1 + 1);
        const double e = std::max(std::abs(end[0].velocity.x() - v1), std::abs(end[1].velocity.x() - v2)) / std::max(u, v2);
        worst = std::max(worst, e);
    }
    CHECK(worst < 1e-9);
    figure("mass ratio 1e6:1 and 1:1e6 (stepped)", "closed form to 1e-9 relative", sci(worst));
}

TEST_CASE("stability: stepped: a 0.1 m ball at 10 to 10,000 m/s never tunnels through a 0.1 m wall and keeps its speed") {
    double worst = 0;
    for (double speed : {10.0, 100.0, 1000.0, 10000.0}) {
        std::vector<Body> b = {makeDynamicBody(Circle{0.05}, 1.0, Vec2(-1, 0), 0, Vec2(speed, 0), 0),
                               makeStaticBody(Box{0.1, 2}, Vec2(0, 0), 0)};
        WorldSettings w;
        w.restitution = 1;
        const long steps = long(std::ceil(2.0 / speed * 60)) + 2;  // until it is back past its start
        const Body ball = runSteps(b, w, SteppedSettings{}, steps)[0];
        CAPTURE(speed);
        CHECK(ball.position.x() < -0.1);
        worst = std::max(worst, std::abs(ball.velocity.x() + speed) / speed);
    }
    CHECK(worst < 1e-12);
    figure("0.1 m ball at 10 to 10,000 m/s, 0.1 m wall (stepped, 60 Hz)", "no tunnelling, speed kept",
           "never tunnels; speed error " + sci(worst) + " relative", "clamps to 120 m/s at 60 Hz");
}

TEST_CASE("stability: stepped: a box spinning at up to 1,000 rad/s hits a wall: exact impact, audit holds, no overlap after") {
    for (double w0 : {10.0, 100.0, 1000.0}) {
        std::vector<Body> b = {makeDynamicBody(Box{0.2, 0.1}, 1.0, Vec2(-1, 0), 0, Vec2(5, 0), w0),
                               makeStaticBody(Box{0.1, 4}, Vec2(0, 0), 0)};
        WorldSettings w;
        w.restitution = 0.8;
        SteppedWorld world(b, w, SteppedSettings{});
        int impacts = 0;
        bool audited = true;
        double deepest = 0;
        for (int k = 0; k < 60; ++k) {
            REQUIRE(world.step());
            for (const CollisionRecord& r : world.lastImpacts()) ++impacts, audited = audited && r.audit.conserved;
            deepest = std::max(deepest, world.lastStep().maxPenetration);
        }
        CAPTURE(w0);
        CHECK(impacts >= 1);
        CHECK(audited);
        CHECK(deepest < world.linearSlop());
        CHECK(world.bodies()[0].position.x() < -0.1);
        if (w0 == 1000.0)
            figure("box spinning at 10 to 1,000 rad/s hits a wall (stepped)", "impacts audited, overlap under the slop",
                   std::to_string(impacts) + " impacts at 1,000 rad/s, deepest overlap " + sci(deepest) + " m");
    }
}

TEST_CASE("stability: stepped: e = 1 ball on the floor, 1,000 bounces: energy kept to 1e-9 and never gained") {
    SteppedSettings s;
    s.restitutionThreshold = 0;  // every impact bounces
    SteppedWorld world(ballOverFloor(1), falling(1), s);
    const double e0 = totalEnergy(world.bodies(), kG);
    double highest = -INFINITY, lowest = INFINITY;
    int bounces = 0;
    while (bounces < 1000) {
        REQUIRE(world.step());
        bounces += world.lastStep().impacts;
        const double e = totalEnergy(world.bodies(), kG);
        highest = std::max(highest, e), lowest = std::min(lowest, e);
    }
    CHECK((highest - e0) / e0 <= 1e-9);
    CHECK((e0 - lowest) / e0 <= 1e-9);
    figure("e = 1, 1,000 bounces (stepped, 60 Hz)", "energy within 1e-9, never above the start",
           "max gain " + sci((highest - e0) / e0) + ", max loss " + sci((e0 - lowest) / e0),
           "gains about v dt of height per bounce");
}

TEST_CASE("stability: stepped: e = 0 rests on the first impact, 0 < e < 1 bounces to e^(2n) h0 and settles without jitter") {
    // Closed form: after impact n the ball rises to e^(2n) h0. Bounces slower than the threshold
    // 2 |g| / rate (0.33 m/s at 60 Hz: 5.6 mm high) are taken as e = 0, so it settles in finite time.
    for (double e : {0.0, 0.5}) {
        const double h0 = 1;
        SteppedWorld world(ballOverFloor(h0), falling(e), SteppedSettings{});
        std::vector<double> apexes;
        double lastVy = 0, worst = 0, stillSince = -1, maxLateSpeed = 0;
        int impacts = 0;
        for (int k = 0; k < 60 * 20; ++k) {
            REQUIRE(world.step());
            impacts += world.lastStep().impacts;
            const Body& ball = world.bodies()[1];
            if (lastVy > 0 && ball.velocity.y() <= 0) {
                // The apex lies within the step: from the ballistic state at its end.
                const double vy = ball.velocity.y();
                apexes.push_back(ball.position.y() - 0.1 + vy * vy / (2 * 10));
            }
            lastVy = ball.velocity.y();
            if (world.time() > 10) maxLateSpeed = std::max(maxLateSpeed, ball.velocity.norm());
            if (stillSince < 0 && impacts > 0 && ball.velocity.norm() < 1e-9) stillSince = world.time();
        }
        for (size_t n = 0; n < apexes.size(); ++n)
            worst = std::max(worst, std::abs(apexes[n] - std::pow(e, 2.0 * (n + 1)) * h0) / h0);
        CAPTURE(e);
        CHECK(worst < 1e-9);
        CHECK(maxLateSpeed < 1e-9);  // no jitter once at rest
        if (e == 0) CHECK(apexes.empty());
        // 0.25, 0.0625, 0.0156 m rise faster than the threshold; the 4th impact (0.98 m/s in, 0.49
        // out, 0.012 m) too; the 5th comes in at 0.49 m/s and leaves at 0.245 < 0.33: it rests.
        if (e == 0.5) CHECK(apexes.size() == 4);
        figure("e = " + sci(e) + ", ball dropped 1 m (stepped, 60 Hz)",
               e == 0 ? "rests on the first impact, no jitter" : "apexes e^(2n) h0 to 1e-9, then rest, no jitter",
               std::to_string(impacts) + " impacts, apex error " + sci(worst) + ", still from t = " + sci(stillSince) +
                   " s, later speed " + sci(maxLateSpeed) + " m/s");
    }
}

TEST_CASE("stability: stepped: 1 mm and 1 km scenes, and one 1e6 m from the origin, give the same answers") {
    // Seed 7.1 with a gap, scaled: speeds scale with lengths, so the answer scales too.
    SteppedSettings s;
    double worst = 0;
    for (double scale : {1e-3, 1e3}) {
        WorldSettings w;
        w.restitution = 0.5;
        const std::vector<Body> end = runSteps(seedScaled(scale, Vec2::Zero(), 1.5 / 60), w, s, 20);
        worst = std::max(worst, seedError(end, scale) / (10 * scale));
    }
    CHECK(worst < 1e-12);
    // Far from the origin positions carry ulp(1e6) = 1.2e-10 m: the normal, and so the answer, is
    // off by about that over the 2 m of the balls' radii, times their 10 m/s.
    WorldSettings w;
    w.restitution = 0.5;
    const double far = seedError(runSteps(seedScaled(1, Vec2(1e6, 1e6), 1.5 / 60), w, s, 20), 1);
    CHECK(far < 1e-8);
    figure("1 mm and 1 km balls; 7.1 at 1e6 m from the origin (stepped)",
           "scaled answers to 1e-12 of the speed; far scene to 1e-8 m/s (ulp(1e6) / r x v)",
           "scaled " + sci(worst) + "; far " + sci(far) + " m/s");
}

TEST_CASE("stability: stepped: steps of 1e-6 s to 0.1 s keep 7.1's answer, 1e6 steps stay finite and bounded, dt <= 0 is refused") {
    double worst = 0;
    for (double rate : {10.0, 1e3, 1e6}) {
        SteppedSettings s;
        s.rate = rate;
        WorldSettings w;
        w.restitution = 0.5;
        const double gapTime = 1.5 / rate;
        worst = std::max(worst, seedError(runSteps(seedScaled(1, Vec2::Zero(), gapTime), w, s, 3), 1));
    }
    CHECK(worst < 1e-9);
    // A million steps of an e = 1 ball bouncing on the floor at 60 Hz: 4.6 hours of motion.
    SteppedSettings s;
    s.restitutionThreshold = 0;  // every impact bounces
    SteppedWorld world(ballOverFloor(1), falling(1), s);
    const double e0 = totalEnergy(world.bodies(), kG);
    bool finite = true;
    for (long k = 0; k < 1000000 && finite; ++k) finite = world.step();
    const double drift = std::abs(totalEnergy(world.bodies(), kG) - e0) / e0;
    CHECK(finite);
    CHECK(drift < 1e-8);
    for (double bad : {0.0, -60.0, double(NAN), double(INFINITY)}) {
        SteppedSettings s2;
        s2.rate = bad;
        CHECK_THROWS_AS(SteppedWorld(ballOverFloor(1), falling(1), s2), std::invalid_argument);
    }
    SteppedSettings noSubsteps;
    noSubsteps.substeps = 0;
    CHECK_THROWS_AS(SteppedWorld(ballOverFloor(1), falling(1), noSubsteps), std::invalid_argument);
    figure("steps of 1e-6 s to 0.1 s; 1e6 steps (stepped)", "7.1 to 1e-9 at every step; finite, energy drift < 1e-8; dt <= 0, NaN refused",
           "7.1 error " + sci(worst) + " m/s; after 1e6 steps drift " + sci(drift));
}

TEST_CASE("stability: stepped: a box landing exactly flat gets no spin") {
    std::vector<Body> b = {makeStaticBody(Box{10, 1}, Vec2(0, -0.5), 0),
                           makeDynamicBody(Box{1, 0.5}, 1.0, Vec2(0, 1.25), 0, Vec2::Zero(), 0)};
    WorldSettings w;
    w.gravity = kG;
    w.restitution = 0.3;
    w.friction = 0.5;
    double spin = 0, angle = 0;
    SteppedWorld world(b, w, SteppedSettings{});
    for (int k = 0; k < 600; ++k) {
        REQUIRE(world.step());
        spin = std::max(spin, std::abs(world.bodies()[1].angularVelocity));
        angle = std::max(angle, std::abs(world.bodies()[1].angle));
    }
    CHECK(spin < 1e-9);
    CHECK(angle < 1e-9);
    figure("box landing exactly flat (stepped)", "no spin (< 1e-9 rad/s)", "max spin " + sci(spin) + " rad/s, angle " + sci(angle) + " rad");
}
