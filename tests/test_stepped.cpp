// The time-stepped solver against closed forms, the seed sheet and its own promises: isolated
// impacts exact at any step, free flight as the integrator's closed form, first-order
// convergence where the start-of-step normal is used, no energy growth at e = 1, no tunnelling.
#include <cstring>
#include <random>

#include "physics/broad_phase.hpp"
#include "physics/energy.hpp"
#include "physics/stepped_world.hpp"
#include "scenes/bench_scenes.hpp"
#include "test_support.hpp"

using namespace impulse;

namespace {

// Runs a scene's bodies for `steps` steps and returns the end state.
std::vector<Body> run(const Scene& scene, const SteppedSettings& s, long steps) {
    SteppedWorld world(scene.bodies, scene.world, s);
    for (long k = 0; k < steps; ++k) REQUIRE(world.step());
    return world.bodies();
}

double worstSeedError(const std::vector<Body>& end) {
    return std::max((end[0].velocity - seedObliqueBall1After()).norm(),
                    (end[1].velocity - seedObliqueBall2After()).norm());
}

// Kinetic plus potential energy (height along -g) of the moving bodies.
double totalEnergy(const std::vector<Body>& bodies, const Vec2& g) {
    double e = 0;
    for (const Body& b : bodies)
        if (!b.isStatic) e += kineticEnergy(b, true) - b.mass * g.dot(b.position);
    return e;
}

}  // namespace

TEST_CASE("stepped: seed 7.1 started with a gap gives the sheet's answer for every phase of the step") {
    // The impact is resolved at its exact time of impact within the step, so the step rate and
    // where in a step the balls meet do not matter (the sheet: (4.375, -3.2476), (5.625, 3.2476)).
    for (double rate : {30.0, 60.0, 240.0})
        for (int k = 0; k < 10; ++k) {
            SteppedSettings s;
            s.rate = rate;
            const double gapTime = (1 + k / 10.0) / rate;
            CAPTURE(rate);
            CAPTURE(gapTime);
            CHECK(worstSeedError(run(seedObliqueBallsWithGap(gapTime), s, long((gapTime + 0.1) * rate))) < 1e-9);
        }
}

TEST_CASE("stepped: free flight follows each integrator's closed form") {
    const Vec2 g(0, -9.81), v0(3, 4);
    Scene scene;
    scene.bodies.push_back(makeDynamicBody(Circle{0.1}, 1.0, Vec2::Zero(), 0, v0, 0));
    scene.world.gravity = g;
    const long steps = 120;
    SteppedSettings s;
    s.rate = 60;
    s.substeps = 4;
    const double t = steps / s.rate, hs = 1 / (s.rate * s.substeps);
    const Vec2 exact = v0 * t + 0.5 * g * t * t;

    s.integrator = Integrator::Ballistic;  // the parabola itself
    const Body ballistic = run(scene, s, steps)[0];
    CHECK_NEAR((ballistic.position - exact).norm(), 0.0, 1e-12);
    CHECK_NEAR((ballistic.velocity - (v0 + g * t)).norm(), 0.0, 1e-12);

    // Symplectic Euler (v += g h, then x += v h) after n sub-steps of h:
    //   x_n = x0 + v0 n h + g h^2 n (n + 1) / 2 = the parabola + g t h / 2.
    s.integrator = Integrator::SymplecticEuler;
    const Body euler = run(scene, s, steps)[0];
    CHECK_NEAR((euler.position - (exact + 0.5 * g * t * hs)).norm(), 0.0, 1e-12);
    CHECK_NEAR((euler.velocity - (v0 + g * t)).norm(), 0.0, 1e-12);
}

TEST_CASE("stepped: with start-of-step normals (speculative) the 7.1 error shrinks at first order") {
    // The balls meet half-way through a step at 60, 180 and 540 Hz (the gap time is (N + 1/2)
    // steps at each), so each error has the same cause: the normal is taken up to half a step
    // early, tilted by an angle proportional to the step. Tripling the rate should cut the
    // error by 3 (order 1).
    const double gapTime = 6.5 / 60;
    std::vector<double> errors;
    for (double rate : {60.0, 180.0, 540.0}) {
        SteppedSettings s;
        s.rate = rate;
        s.continuous = Continuous::Speculative;
        errors.push_back(worstSeedError(run(seedObliqueBallsWithGap(gapTime), s, long((gapTime + 0.1) * rate))));
    }
    for (size_t i = 0; i + 1 < errors.size(); ++i) {
        const double order = std::log(errors[i] / errors[i + 1]) / std::log(3.0);
        CAPTURE(errors[i]);
        CAPTURE(errors[i + 1]);
        CHECK(order > 0.8);
        CHECK(order < 1.3);
    }
    CHECK(errors.front() > 1e-3);  // the scene does exercise the early normal
}

TEST_CASE("stepped: at e = 1 energy never grows (bound 1e-9 of the total)") {
    SUBCASE("a ball bouncing on the floor for 10,000 steps") {
        Scene scene;
        const Vec2 g(0, -10);
        scene.bodies.push_back(makeStaticBody(Box{10, 1}, Vec2(0, -0.5), 0));
        scene.bodies.push_back(makeDynamicBody(Circle{0.1}, 1.0, Vec2(0, 1.1), 0, Vec2::Zero(), 0));
        scene.world.gravity = g;
        scene.world.restitution = 1;
        SteppedSettings s;
        s.restitutionThreshold = 0;  // every impact bounces
        SteppedWorld world(scene.bodies, scene.world, s);
        const double e0 = totalEnergy(world.bodies(), g);
        double highest = e0, lowest = e0;
        int bounces = 0;
        for (int k = 0; k < 10000; ++k) {
            REQUIRE(world.step());
            bounces += world.lastStep().impacts;
            const double e = totalEnergy(world.bodies(), g);
            highest = std::max(highest, e), lowest = std::min(lowest, e);
        }
        // A 1 m drop lands after sqrt(2 h / g) = 0.447 s and bounces every 0.894 s: 186 in 166.7 s.
        CHECK(bounces >= 185);
        CHECK(bounces <= 187);
        CHECK(highest <= e0 * (1 + 1e-9));
        CHECK(lowest >= e0 * (1 - 1e-9));
    }
    SUBCASE("an elastic gas of 100 circles in a closed box") {
        const Scene gas = elasticGas(100, 0);
        SteppedWorld world(gas.bodies, gas.world, SteppedSettings{});
        auto kinetic = [&] {
            double e = 0;
            for (const Body& b : world.bodies()) e += kineticEnergy(b, true);
            return e;
        };
        const double e0 = kinetic();
        for (int k = 0; k < 3000; ++k) REQUIRE(world.step());
        CHECK(std::abs(kinetic() - e0) <= 1e-9 * e0);
    }
}

TEST_CASE("stepped: a small fast ball never tunnels through a thin wall") {
    // A 0.1 m ball at a 0.1 m wall: a discrete step misses the wall once it travels more than
    // 0.2 m per step, 12 m/s at 60 Hz. Tested at 10x that and at 10,000 m/s.
    for (double speed : {120.0, 10000.0}) {
        Scene scene;
        scene.bodies.push_back(makeDynamicBody(Circle{0.05}, 1.0, Vec2(-1, 0), 0, Vec2(speed, 0), 0));
        scene.bodies.push_back(makeStaticBody(Box{0.1, 2}, Vec2(0, 0), 0));
        scene.world.restitution = 1;
        CAPTURE(speed);
        for (Continuous c : {Continuous::TimeOfImpact, Continuous::Speculative}) {
            SteppedSettings s;
            s.continuous = c;
            const Body ball = run(scene, s, 6)[0];
            CHECK(ball.position.x() < -0.1);              // still on the near side
            CHECK_NEAR(ball.velocity.x(), -speed, 1e-9 * speed);  // bounced at full speed: never slowed
        }
        SteppedSettings discrete;
        discrete.continuous = Continuous::Off;
        CHECK(run(scene, discrete, 6)[0].position.x() > 0.1);  // the scene is one a discrete step misses
    }
}

TEST_CASE("stepped: a box sliding with friction stops after v0^2 / (2 mu g)") {
    const double v0 = 3, mu = 0.5, g = 10;
    Scene scene;
    scene.bodies.push_back(makeStaticBody(Box{20, 1}, Vec2(0, -0.5), 0));
    scene.bodies.push_back(makeDynamicBody(Box{0.5, 0.5}, 1.0, Vec2(0, 0.25), 0, Vec2(v0, 0), 0));
    scene.world.gravity = Vec2(0, -g);
    scene.world.friction = mu;
    scene.world.restitution = 0;
    const Body box = run(scene, SteppedSettings{}, 120)[1];
    // Closed form 0.9 m; the stepped solver may be off by the distance of about one step of
    // travel (3 m/s / 60 Hz = 0.05 m).
    CHECK_NEAR(box.position.x(), v0 * v0 / (2 * mu * g), 0.05);
    CHECK_NEAR(box.velocity.norm(), 0.0, 1e-3);
    // It slides and does not tip: friction at the base leans the box onto its front edge, which
    // the soft contact lets sink a little (measured 0.0016 rad with a slop in the push-out; bound 0.005).
    CHECK_NEAR(box.angle, 0.0, 5e-3);
}

TEST_CASE("stepped: a pyramid of 15 boxes stands for 10 s at 60 Hz") {
    const Scene scene = pyramid(5, 10);
    const std::vector<Body> end = run(scene, SteppedSettings{}, 600);
    for (size_t i = 1; i < end.size(); ++i) {
        CAPTURE(i);
        CHECK(std::abs(end[i].position.x() - scene.bodies[i].position.x()) < 0.01);
        CHECK(std::abs(end[i].position.y() - scene.bodies[i].position.y()) < 0.05);  // soft contacts settle a little
        CHECK(std::abs(end[i].angle) < 0.01);
    }
}

TEST_CASE("stepped: the bench's pyramid of 210 boxes drifts no more than Box2D v3's 0.030 m in 10 s") {
    // The reference: Box2D v3 (4 sub-steps, its defaults) on the same scene drifts 0.030 m
    // (anchors/box2d-v3's v3bench, docs/FACTS). With a slop in the push-out every one of the 21
    // contacts of a column sank to the slop's edge: 0.157 m.
    const Scene scene = pyramid(20, 10);
    const std::vector<Body> end = run(scene, SteppedSettings{}, 600);
    double drift = 0;
    for (size_t i = 1; i < end.size(); ++i) drift = std::max(drift, (end[i].position - scene.bodies[i].position).norm());
    CHECK(drift <= 0.030);
}

TEST_CASE("stepped: a ball landing plastically on a floor with friction is one impact, at sqrt(2 g h)") {
    // The plastic, frictional impact leaves the ball closing on the floor at round-off speed
    // (1e-30 m/s) and gravity brings it back at once: that is resting, not another impact. It
    // was resolved again until the step's guard (64 per body) stopped it: 192 records here.
    const double g = 10, h = 0.75;
    std::vector<Body> bodies = {makeStaticBody(Box{14, 1}, Vec2(6, -0.5), 0),
                                makeDynamicBody(Circle{0.25}, 1.0, Vec2(0.6, 0.25 + h), 0, Vec2::Zero(), 0)};
    WorldSettings w;
    w.gravity = Vec2(0, -g);
    w.friction = 0.6;
    w.restitution = 0;
    SteppedWorld world(bodies, w, SteppedSettings{});
    std::vector<CollisionRecord> impacts;
    for (int k = 0; k < 60; ++k) {
        REQUIRE(world.step());
        impacts.insert(impacts.end(), world.lastImpacts().begin(), world.lastImpacts().end());
    }
    REQUIRE(impacts.size() == 1);
    CHECK(impacts[0].points[0].vn == doctest::Approx(std::sqrt(2 * g * h)).epsilon(1e-9));
    CHECK(impacts[0].time == doctest::Approx(std::sqrt(2 * h / g)).epsilon(1e-9));
}

TEST_CASE("stepped: the sort-and-sweep broad phase finds exactly the overlapping pairs") {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> place(0, 20), size(0.1, 2);
    std::vector<Aabb> boxes;
    std::vector<bool> isStatic;
    for (int i = 0; i < 300; ++i) {
        const Vec2 lo(place(random), 0.3 * place(random));
        boxes.push_back({lo, lo + Vec2(size(random), size(random))});
        isStatic.push_back(i % 10 == 0);
    }
    std::vector<std::pair<int, int>> swept, brute;
    findPairs(boxes, isStatic, 8, swept);
    for (int i = 0; i < 300; ++i)
        for (int j = i + 1; j < 300; ++j)
            if (!(isStatic[i] && isStatic[j]) && boxes[i].overlaps(boxes[j])) brute.emplace_back(i, j);
    CHECK(swept == brute);
    CHECK(brute.size() > 100);
}

TEST_CASE("stepped: a non-finite value stops the step, names the body and leaves the state as it was") {
    Scene scene = elasticGas(4, 0);
    scene.bodies[5].velocity = Vec2(std::nan(""), 0);  // body 6 (index 5): after the four walls
    SteppedWorld world(scene.bodies, scene.world, SteppedSettings{});
    CHECK_FALSE(world.step());
    CHECK(world.failure().body == 5);
    CHECK(world.failure().quantity == "position");
    CHECK(world.bodies()[4].position == scene.bodies[4].position);  // nothing was written back
    CHECK(world.time() == 0);
}

TEST_CASE("stepped: the same scene gives the same bits") {
    const Scene scene = pour(200, 0);
    const std::vector<Body> a = run(scene, SteppedSettings{}, 120), b = run(scene, SteppedSettings{}, 120);
    for (size_t i = 0; i < a.size(); ++i) {
        CHECK(std::memcmp(a[i].position.data(), b[i].position.data(), sizeof(double) * 2) == 0);
        CHECK(std::memcmp(a[i].velocity.data(), b[i].velocity.data(), sizeof(double) * 2) == 0);
    }
}

TEST_CASE("stepped: a ball knocked to 100 m/s within a step does not pass through a wall beyond it") {
    // B at 100 m/s hits C at rest 1 ms into the step; C then meets the wall 0.1 m further on in
    // the same step. The wall was no broad-phase candidate of C's (C was at rest), so the search
    // after an impact must look beyond the candidates. e = 1: C comes back, energy is kept.
    Scene scene;
    scene.bodies.push_back(makeDynamicBody(Circle{0.5}, 1.0, Vec2(-1.1, 0), 0, Vec2(100, 0), 0));
    scene.bodies.push_back(makeDynamicBody(Circle{0.5}, 1.0, Vec2(0, 0), 0, Vec2::Zero(), 0));
    scene.bodies.push_back(makeStaticBody(Box{0.05, 4}, Vec2(0.625, 0), 0));
    scene.world.restitution = 1;
    SteppedWorld world(scene.bodies, scene.world, SteppedSettings{});
    for (int k = 0; k < 3; ++k) {
        REQUIRE(world.step());
        CHECK(world.bodies()[1].position.x() < 0.6 - 0.5 + 1e-9);  // C never crosses the wall's face
        CHECK(world.bodies()[0].position.x() < world.bodies()[1].position.x());
    }
    double e = 0;
    for (const Body& b : world.bodies()) e += kineticEnergy(b, false);
    CHECK_NEAR(e, 0.5 * 100 * 100, 1e-9 * 5000);
}

TEST_CASE("stepped: each body's own restitution combines by the lesson's rule, as in the exact solver") {
    // Equal masses, 5 m/s into one at rest, both with their own e = 0 in a world of e = 1:
    // v' = (1 -+ e) u / 2 = 2.5 m/s each.
    Scene scene;
    scene.bodies.push_back(makeDynamicBody(Circle{0.5}, 1.0, Vec2(-1, 0), 0, Vec2(5, 0), 0));
    scene.bodies.push_back(makeDynamicBody(Circle{0.5}, 1.0, Vec2(0.5, 0), 0, Vec2::Zero(), 0));
    scene.world.restitution = 1;
    scene.world.bodyRestitution = {0.0, 0.0};
    const std::vector<Body> end = run(scene, SteppedSettings{}, 30);
    CHECK_NEAR(end[0].velocity.x(), 2.5, 1e-12);
    CHECK_NEAR(end[1].velocity.x(), 2.5, 1e-12);
}
