// impulse against Box2D 2.4 on the same scenes. Each comparison states its settings and why its
// tolerance is what it is; Box2D's errors are measured and printed, not asserted away.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lesson/lesson.hpp"
#include "reference/box2d_reference.hpp"

using namespace impulse;
using reference::Box2DScene;
using reference::Box2DSettings;

namespace {
const std::string kDir = IMPULSE_LESSONS_DIR;
const double kG = 9.81;

// Largest difference in velocity or spin of the collision's two bodies.
double afterDifference(const CollisionRecord& c, const std::vector<reference::BodySnapshot>& b) {
    double worst = 0;
    for (int k = 0; k < 2; ++k) {
        const int i = k == 0 ? c.body1 : c.body2;
        worst = std::max(worst, (c.after[k].velocity - b[i].velocity).cwiseAbs().maxCoeff());
        worst = std::max(worst, std::abs(c.after[k].angularVelocity - b[i].angularVelocity));
    }
    return worst;
}
}  // namespace

TEST_CASE("every bundled lesson that starts touching: Box2D agrees after the first collision to 1e-4") {
    // Settings: restitution threshold 0 (exact restitution), one step at 60 Hz. With the bodies
    // touching at t = 0 both engines solve the same impulse; Box2D does it in float (about 7
    // significant digits of velocities ~10 m/s: 1e-5), so 1e-4 m/s (rad/s) leaves a margin.
    int compared = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
        if (entry.path().extension() != ".toml") continue;
        const Lesson lesson = loadLesson(entry.path().string());
        const SimulationResult exact = solveLesson(lesson);
        if (exact.collisions.front().time != 0) continue;
        CAPTURE(entry.path().filename().string());
        Box2DScene box2d(lesson, Box2DSettings{});
        REQUIRE(box2d.runToFirstCollision(1));
        CHECK(afterDifference(exact.collisions.front(), box2d.bodies()) < 1e-4);
        ++compared;
    }
    CHECK(compared >= 3);  // 7.1, 7.2 and the inelastic head-on collision
}

namespace {
// The sheet's answers (exercise 7.1: j = -7.5 cos 30; exercise 7.2: the impulse formula).
struct Sheet {
    std::vector<Vec2> v;
    std::vector<double> w;
};
Sheet sheet71() {
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), j = -7.5 * c;
    return {{Vec2(10 + j * c, j * s), Vec2(-j * c, -j * s)}, {0, 0}};
}
Sheet sheet72() {
    const double s2 = std::sqrt(2.0), j = -1.5 * (10 + 5 * s2) / 2.375;
    return {{Vec2(10 + j, 0), Vec2(-5 * s2 - j, 5 * s2)}, {0.75 * j, 5.0}};
}

// Exercise 7.1 with ball 1 moved back by d along its path: contact at t = d / 10, geometry as the sheet's.
std::string lesson71(double d) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, R"(title = "7.1 with a gap"
restitution = 0.5
[[body]]
name = "ball 1"
shape = "circle"
radius = 1.0
mass = 1.0
position = [%.17g, 0.0]
velocity = [10.0, 0.0]
[[body]]
name = "ball 2"
shape = "circle"
radius = 1.0
mass = 1.0
position = [1.7320508075688772, 1.0]
)", -d);
    return buf;
}

// Exercise 7.2 run back by tau along both boxes' motions (translation and box 2's spin).
std::string lesson72(double tau) {
    const double s2 = std::sqrt(2.0);
    char buf[1024];
    std::snprintf(buf, sizeof buf, R"(title = "7.2 with a gap"
restitution = 0.5
[[body]]
name = "box 1"
shape = "box"
size = [2.0, 2.0]
mass = 1.0
position = [%.17g, 0.0]
velocity = [10.0, 0.0]
[[body]]
name = "box 2"
shape = "box"
size = [2.0, 2.0]
mass = 1.0
position = [%.17g, %.17g]
angle = %.17g
velocity = [%.17g, %.17g]
angular_velocity = 5.0
)", -10 * tau, 1 + s2 + 5 * s2 * tau, -0.5 - 5 * s2 * tau, 45.0 - 5 * tau * 180 / M_PI, -5 * s2, 5 * s2);
    return buf;
}

double errorAgainst(const Sheet& s, const std::vector<Vec2>& v, const std::vector<double>& w) {
    double worst = 0;
    for (int k = 0; k < 2; ++k) {
        worst = std::max(worst, (v[k] - s.v[k]).norm());
        worst = std::max(worst, std::abs(w[k] - s.w[k]));
    }
    return worst;
}
}  // namespace

TEST_CASE("the seed exercises started with gaps: impulse stays exact, Box2D's error is measured") {
    // Settings: restitution threshold 0; default iterations (8, 3). The gap is not a whole number
    // of steps at any rate, so Box2D meets the contact part of a step late (for boxes also 0.02 m
    // early, its skin), with the bodies overlapping and the normal turned: FACTS.md measured
    // 0.35 m/s mean, 0.72 max for 7.1 at 60 Hz. impulse finds the contact's exact time.
    struct Case {
        const char* name;
        std::string text;
        Sheet sheet;
        double contactTime;
    };
    const double tau = 0.0123;
    const std::vector<Case> cases = {{"7.1, ball 1 0.37 m back", lesson71(0.37), sheet71(), 0.037},
                                     {"7.2, both run back 0.0123 s", lesson72(tau), sheet72(), tau}};
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const Lesson lesson = parseLesson(c.text, c.name);
        const SimulationResult exact = solveLesson(lesson);
        const CollisionRecord& rec = exact.collisions.front();
        CHECK(rec.time == doctest::Approx(c.contactTime).epsilon(1e-9));
        const double impulseError = errorAgainst(c.sheet, {rec.after[0].velocity, rec.after[1].velocity},
                                                 {rec.after[0].angularVelocity, rec.after[1].angularVelocity});
        CHECK(impulseError < 1e-9);
        for (double hz : {30.0, 60.0, 120.0, 240.0}) {
            Box2DSettings s;
            s.hz = hz;
            Box2DScene box2d(lesson, s);
            REQUIRE(box2d.runToFirstCollision(int(hz)));
            const auto b = box2d.bodies();
            const double box2dError = errorAgainst(c.sheet, {b[0].velocity, b[1].velocity}, {b[0].angularVelocity, b[1].angularVelocity});
            std::printf("  %-30s %5.0f Hz: Box2D off by %.4f (m/s or rad/s), impulse by %.1e\n", c.name, hz, box2dError,
                        impulseError);
            CHECK(impulseError < box2dError);
        }
    }
}
