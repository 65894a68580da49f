// impulse against Box2D 2.4 on the same scenes. Each comparison states its settings and why its
// tolerance is what it is; Box2D's errors are measured and printed, not asserted away.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "lesson/lesson.hpp"
#include "reference/box2d_reference.hpp"
#include "rod_lesson.hpp"
#include "run_process.hpp"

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
        // Two free bodies meeting at t = 0: joints, pair rules and blows have reference tests
        // of their own (below), with Box2D's joint lag and blow timing accounted for.
        const auto& st = lesson.settings;
        if (!st.joints.empty() || !st.pairs.empty() || !st.blows.empty()) continue;
        const SimulationResult exact = solveLesson(lesson);
        if (exact.collisions.empty() || exact.collisions.front().time != 0) continue;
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

namespace {
// A lesson of one ball (r = 0.1 m, 1 kg) over a static floor box, under gravity: the scene of the
// free-flight, landing and bounce comparisons. `duration` <= 0 leaves it out.
Lesson ballOverFloor(const char* title, double e, double duration, const Vec2& position, const Vec2& velocity,
                     const Vec2& floorSize, const Vec2& floorCentre) {
    char text[1024];
    std::snprintf(text, sizeof text, R"(title = "%s"
restitution = %.17g
gravity = [0.0, -9.81]
%s
[[body]]
name = "ball"
shape = "circle"
radius = 0.1
mass = 1.0
position = [%.17g, %.17g]
velocity = [%.17g, %.17g]
[[body]]
name = "floor"
shape = "box"
static = true
size = [%.17g, %.17g]
position = [%.17g, %.17g]
)", title, e, duration > 0 ? ("duration = " + std::to_string(duration)).c_str() : "", position.x(), position.y(),
                  velocity.x(), velocity.y(), floorSize.x(), floorSize.y(), floorCentre.x(), floorCentre.y());
    return parseLesson(text, title);
}
}  // namespace

TEST_CASE("free flight under gravity: impulse is the closed form, Box2D its semi-implicit Euler recurrence") {
    // A projectile with a distant floor (Box2D needs nothing else; impulse needs something to hit).
    const Lesson lesson = ballOverFloor("projectile", 1.0, 2.0, Vec2(0, 0), Vec2(3, 12), Vec2(100, 1), Vec2(0, -100));
    WorldSettings ws = lesson.settings;
    const SimulationResult exact = simulate(lesson.bodies, ws);
    const double hz = 60, dt = 1 / hz;
    Box2DSettings s;
    s.hz = hz;
    Box2DScene box2d(lesson, s);
    // Box2D integrates v += g dt, then x += v dt (symplectic Euler), in float.
    Vec2 x(0, 0), v(3, 12);
    double worstExact = 0, worstBox2D = 0, eulerVsClosed = 0;
    for (int n = 1; n <= 120; ++n) {
        box2d.step();
        v += Vec2(0, -kG) * dt;
        x += v * dt;
        const double t = n * dt;
        const Vec2 closed(3 * t, 12 * t - 0.5 * kG * t * t);
        worstExact = std::max(worstExact, (stateAt(exact, t)[0].position - closed).norm());
        worstBox2D = std::max(worstBox2D, (box2d.bodies()[0].position - x).norm());
        eulerVsClosed = std::max(eulerVsClosed, (x - closed).norm());
    }
    std::printf("  free flight, 2 s at 60 Hz: impulse vs closed form %.1e m, Box2D vs its recurrence %.1e m, "
                "the recurrence vs the closed form %.3f m\n", worstExact, worstBox2D, eulerVsClosed);
    CHECK(worstExact < 1e-12);
    CHECK(worstBox2D < 1e-4);  // float: 7 digits of positions up to ~10 m
    // Symplectic Euler is off by g t dt / 2 = 9.81 * 2 / 120 / 2 = 0.16 m after 2 s.
    CHECK(eulerVsClosed == doctest::Approx(kG * 2.0 * dt / 2).epsilon(0.01));
}

TEST_CASE("a ball dropped with e in {0.3, 0.5, 0.8, 1}: bounce heights e^(2n) h0 in both engines") {
    // Settings: 240 Hz, threshold 0. Box2D takes the bounce target from the closing speed after
    // gravity has acted for the whole step (FACTS.md), so a bounce rises higher than e^2 times the
    // last: an e = 1 ball gains about v0 dt per bounce (v0 = sqrt(2 g h0) = 4.43 m/s, dt = 1/240:
    // 0.0185 m; measured here 0.0186 m). The allowance is 2 v0 dt per bounce so far, plus 1 mm for
    // sampling the apex only at the steps. impulse is exact (1e-9).
    // (Bound used below: apex - e^2n h0 within [-1 mm, n v0 dt + 2 mm].)
    for (double e : {0.3, 0.5, 0.8, 1.0}) {
        CAPTURE(e);
        const Lesson lesson = ballOverFloor("drop", e, 3.0, Vec2(0, 1.1), Vec2::Zero(), Vec2(10, 1), Vec2(0, -0.5));
        const double h0 = 1.0, hz = 240, dt = 1 / hz;
        const SimulationResult exact = solveLesson(lesson);
        Box2DSettings s;
        s.hz = hz;
        Box2DScene box2d(lesson, s);
        // Box2D's apexes: the highest sampled bottom-of-ball height after each bounce.
        std::vector<double> apex;
        double prevVy = 0, highest = 0;
        bool rising = false;
        for (int n = 0; n < int(3.0 * hz) && apex.size() < 3; ++n) {
            box2d.step();
            const auto b = box2d.bodies()[0];
            const double height = b.position.y() - 0.1;
            if (prevVy < 0 && b.velocity.y() > 0) rising = true, highest = height;
            if (rising) highest = std::max(highest, height);
            if (rising && b.velocity.y() < 0 && prevVy >= 0) apex.push_back(highest), rising = false;
            prevVy = b.velocity.y();
        }
        REQUIRE(apex.size() == 3);
        for (int k = 0; k < 3; ++k) {
            const double expected = std::pow(e, 2 * (k + 1)) * h0;
            const double v = exact.collisions[k].after[0].velocity.y();
            const double exactApex = v * v / (2 * kG);
            const double impact = std::sqrt(2 * kG * h0);
            std::printf("  e = %.1f bounce %d: e^2n h0 = %.5f m, impulse %.5f, Box2D %.5f m\n", e, k + 1, expected,
                        exactApex, apex[k]);
            CHECK(exactApex == doctest::Approx(expected).epsilon(1e-9));
            // Box2D's bounces rise higher, by about v0 dt more with each bounce, never lower.
            CHECK(apex[k] >= expected - 1e-3);
            CHECK(apex[k] - expected <= (k + 1) * impact * dt + 2e-3);
        }
    }
}

TEST_CASE("a box dropped flat and a box dropped on its corner: both engines rest it flat at the same height") {
    // Settings: 120 Hz, threshold 0, e = 0.3, frictionless. Each polygon carries a 0.01 m skin
    // (b2_polygonRadius), so Box2D rests the box on the floor with the two skins between them,
    // 0.02 m higher, less what its position correction leaves of the 0.005 m slop: allowed
    // 0.02 + 0.005 m (measured 0.0197). Both must end on the long side (angle 0 mod pi). Box2D
    // without sleeping keeps a residual speed below one step of gravity, g dt = 0.082 m/s.
    for (double angle : {0.0, 20.0}) {
        CAPTURE(angle);
        char text[512];
        std::snprintf(text, sizeof text, R"(title = "box drop"
restitution = 0.3
gravity = [0.0, -9.81]
duration = 4.0
[[body]]
name = "box"
shape = "box"
size = [1.0, 0.5]
mass = 1.0
position = [0.0, 1.5]
angle = %g
[[body]]
name = "floor"
shape = "box"
static = true
size = [20.0, 1.0]
position = [0.0, -0.5]
)", angle);
        const Lesson lesson = parseLesson(text, "drop");
        const SimulationResult exact = solveLesson(lesson);
        const Body& mine = exact.keyframes.back().bodies[0];
        Box2DSettings s;
        s.hz = 120;
        Box2DScene box2d(lesson, s);
        while (box2d.time() < 4.0) box2d.step();
        const auto theirs = box2d.bodies()[0];
        std::printf("  box dropped at %2.0f deg: resting height impulse %.5f m, Box2D %.5f m; angle %.4f / %.4f rad\n",
                    angle, mine.position.y(), theirs.position.y(), std::remainder(mine.angle, M_PI),
                    std::remainder(theirs.angle, M_PI));
        CHECK(mine.position.y() == doctest::Approx(0.25).epsilon(1e-9));
        CHECK(std::abs(theirs.position.y() - mine.position.y()) <= 0.025);
        CHECK(std::abs(std::remainder(mine.angle, M_PI)) < 1e-9);
        CHECK(std::abs(std::remainder(theirs.angle, M_PI)) < 0.01);  // Box2D's angular slop is 2 deg; it settles closer
        CHECK(theirs.velocity.norm() < kG / 120);
    }
}

TEST_CASE("Newton's cradle with small gaps: the last ball leaves with the first one's speed in both engines") {
    // Settings: 240 Hz, threshold 0, bullets off. The gaps (1 mm) close within a step, so Box2D
    // meets the balls overlapping; its sequential impulses still pass the momentum down the row.
    const Lesson lesson = loadLesson(kDir + "/newtons-cradle.toml");
    const SimulationResult exact = solveLesson(lesson);
    Box2DSettings s;
    s.hz = 240;
    Box2DScene box2d(lesson, s);
    while (box2d.time() < *lesson.settings.duration) box2d.step();
    const auto theirs = box2d.bodies();
    const auto& mine = exact.keyframes.back().bodies;
    std::printf("  cradle, end velocities (m/s): impulse");
    for (const Body& b : mine) std::printf(" %.4f", b.velocity.x());
    std::printf("; Box2D");
    for (const auto& b : theirs) std::printf(" %.4f", b.velocity.x());
    std::printf("\n");
    CHECK(mine[3].velocity.x() == doctest::Approx(2.0).epsilon(1e-12));
    // Box2D: the last ball leaves, the others are (nearly) still; total momentum is kept in float.
    int fastest = 0;
    for (int i = 1; i < 4; ++i)
        if (theirs[i].velocity.x() > theirs[fastest].velocity.x()) fastest = i;
    CHECK(fastest == 3);
    // Box2D too: the last ball leaves at the first one's 2 m/s (float), the others stop.
    CHECK(theirs[3].velocity.x() == doctest::Approx(2.0).epsilon(1e-4));
    for (int i = 0; i < 3; ++i) CHECK(std::abs(theirs[i].velocity.x()) < 1e-4);
    double p = 0;
    for (const auto& b : theirs) p += 0.1 * b.velocity.x();
    CHECK(p == doctest::Approx(0.2).epsilon(1e-5));
}

TEST_CASE("impulse compare prints both engines' answers side by side") {
    impulse_tests::RunOptions opt;
    opt.lessonsDir = kDir;
    const auto run = impulse_tests::runProcess(IMPULSE_EXE, {"compare", kDir + "/7.1-oblique-balls.toml", "--hz", "120"}, opt);
    const std::string& out = run.out;
    CAPTURE(out);
    CAPTURE(run.err);
    CHECK(run.code == 0);
    CHECK(out.find("Box2D 2.4 at 120 Hz") != std::string::npos);
    CHECK(out.find("ball 1 vx after (m/s)           4.37500    4.37500") != std::string::npos);
    CHECK(out.find("ball 2 vy after (m/s)           3.24760    3.24760") != std::string::npos);
}

TEST_CASE("per-body restitution: Box2D gets each body's own e: compare warns when the rule is not Box2D's max") {
    // mixed-materials.toml: ball 0.9, floor 0.3, rule min (impulse: e = 0.3). Box2D mixes by
    // max: e = 0.9, so the ball leaves at about 0.9 sqrt(2 g h) with h = 1 m (a step late, in float).
    const Lesson lesson = loadLesson(kDir + "/mixed-materials.toml");
    Box2DScene box2d(lesson, Box2DSettings{});
    REQUIRE(box2d.runToFirstCollision(0, 1, 200));
    CHECK(box2d.bodies()[0].velocity.y() == doctest::Approx(0.9 * std::sqrt(2 * kG)).epsilon(0.05));
    impulse_tests::RunOptions opt;
    opt.lessonsDir = kDir;
    const auto run = impulse_tests::runProcess(IMPULSE_EXE, {"compare", "mixed-materials"}, opt);
    CHECK(run.code == 0);
    CHECK(run.out.find("Box2D combines two bodies' restitution by max(e1, e2); this lesson's rule is min(e1, e2)") !=
          std::string::npos);
    const auto plain = impulse_tests::runProcess(IMPULSE_EXE, {"compare", "7.1"}, opt);
    CHECK(plain.out.find("Box2D combines") == std::string::npos);
}

TEST_CASE("a projectile landing: impulse lands at the closed-form instant, Box2D within a step of it") {
    // Ball (r = 0.1) from the origin at (3, 12) m/s onto a floor whose top is at y = -5: its
    // bottom reaches the floor when 12 t - g t^2 / 2 - 0.1 = -5, t = (12 + sqrt(144 + 2 g 4.9)) / g.
    const Lesson lesson = ballOverFloor("landing", 0.0, 0.0, Vec2(0, 0), Vec2(3, 12), Vec2(100, 1), Vec2(0, -5.5));
    const double tLand = (12 + std::sqrt(144 + 2 * kG * 4.9)) / kG;
    const SimulationResult exact = solveLesson(lesson);
    CHECK(exact.collisions.front().time == doctest::Approx(tLand).epsilon(1e-12));
    const double hz = 60;
    Box2DSettings s;
    s.hz = hz;
    Box2DScene box2d(lesson, s);
    REQUIRE(box2d.runToFirstCollision(int(10 * hz)));
    std::printf("  projectile landing: closed form %.6f s, impulse %.6f s, Box2D step at %.6f s\n", tLand,
                exact.collisions.front().time, box2d.lastStepStart());
    // Box2D integrates a slightly different path (symplectic Euler) and detects at step starts.
    CHECK(std::abs(box2d.lastStepStart() - tLand) <= 2.0 / hz);
}

TEST_CASE("Box2D clamps motion to 2 m per step, and impulse keeps the speed") {
    // A 200 m/s ball, nothing near: at 60 Hz Box2D moves it at most b2_maxTranslation = 2 m per
    // step by scaling the velocity itself, so it keeps 120 m/s (FACTS.md). impulse's ballistic
    // motion has no clamp: its speed stays 200 m/s until something is hit.
    const Lesson lesson = parseLesson(R"(title = "fast"
[[body]]
name = "ball"
shape = "circle"
radius = 0.1
mass = 1.0
position = [0.0, 0.0]
velocity = [200.0, 0.0]
[[body]]
name = "wall"
shape = "box"
static = true
size = [1.0, 10.0]
position = [100.0, 0.0]
)", "fast");
    Box2DScene box2d(lesson, Box2DSettings{});
    box2d.step();
    CHECK(box2d.bodies()[0].velocity.x() == doctest::Approx(120.0).epsilon(1e-5));
    const SimulationResult exact = solveLesson(lesson);
    CHECK(exact.collisions.front().before[0].velocity.x() == 200.0);
    CHECK(exact.collisions.front().time == doctest::Approx((99.5 - 0.1) / 200.0).epsilon(1e-12));
}

namespace {
// A lesson from bodies placed in code (positions exact to 17 digits), for random scenes.
struct Placed {
    bool box;
    double a, b;  // radius, or width and height
    double mass;
    Vec2 position;
    double angleDeg;
    Vec2 velocity;
    double spin;
};
Lesson lessonOf(const std::vector<Placed>& bodies, double e);
// The same lesson with the bodies placed as given, skipping the loader's overlap check (Box2D's
// copy may overlap by a hair on purpose).
Lesson withPositions(const std::vector<Placed>& bodies, const Lesson& like) {
    Lesson out = like;
    for (size_t i = 0; i < bodies.size(); ++i) out.bodies[i].position = bodies[i].position;
    return out;
}
Lesson lessonOf(const std::vector<Placed>& bodies, double e) {
    std::string text = "title = \"random\"\nrestitution = " + std::to_string(e) + "\n";
    char buf[512];
    for (size_t i = 0; i < bodies.size(); ++i) {
        const Placed& p = bodies[i];
        if (p.box)
            std::snprintf(buf, sizeof buf, "[[body]]\nname = \"b%zu\"\nshape = \"box\"\nsize = [%.17g, %.17g]\n", i, p.a, p.b);
        else
            std::snprintf(buf, sizeof buf, "[[body]]\nname = \"b%zu\"\nshape = \"circle\"\nradius = %.17g\n", i, p.a);
        text += buf;
        std::snprintf(buf, sizeof buf,
                      "mass = %.17g\nposition = [%.17g, %.17g]\nangle = %.17g\nvelocity = [%.17g, %.17g]\n"
                      "angular_velocity = %.17g\n",
                      p.mass, p.position.x(), p.position.y(), p.angleDeg, p.velocity.x(), p.velocity.y(), p.spin);
        text += buf;
    }
    return parseLesson(text, "random");
}
}  // namespace

TEST_CASE("exercises no one wrote: random touching pairs agree with Box2D after the impact") {
    // Circles of any size and mass at any angle, a circle on any face of a turned box, and a turned
    // box's corner on a box's face, each pair spinning and approaching, placed exactly touching.
    // Settings: one step at 60 Hz, threshold 0. Box2D's polygon skin moves the contact point along
    // n only, which changes no (r x n): the impulses agree. Tolerance: Box2D's float, 1e-4 of the
    // largest speed involved.
    std::mt19937_64 rng(11);
    auto U = [&](double lo, double hi) { return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53; };
    int compared = 0;
    for (int k = 0; k < 60; ++k) {
        const int kind = k % 3;
        const double angle = U(0, 2 * M_PI);
        const Vec2 n(std::cos(angle), std::sin(angle));  // from body 1 toward body 2
        std::vector<Placed> bodies;
        if (kind == 0) {  // circle - circle along n
            const double r1 = U(0.2, 2), r2 = U(0.2, 2);
            bodies = {{false, r1, 0, U(0.1, 10), Vec2::Zero(), 0, 3.0 * n + Vec2(U(-2, 2), U(-2, 2)), U(-3, 3)},
                      {false, r2, 0, U(0.1, 10), (r1 + r2) * n, 0, Vec2(U(-2, 2), U(-2, 2)), U(-3, 3)}};
        } else if (kind == 1) {  // a circle on the +x face of a box turned by `angle`
            const double w = U(0.5, 3), h = U(0.5, 3), r = U(0.2, 1.5), along = U(-0.45, 0.45) * h;
            const Vec2 local(0.5 * w + r, along);
            const Vec2 centre = rotate(local, angle);
            bodies = {{true, w, h, U(0.1, 10), Vec2::Zero(), angle * 180 / M_PI, 3.0 * n + Vec2(U(-1, 1), U(-1, 1)), U(-3, 3)},
                      {false, r, 0, U(0.1, 10), centre, 0, Vec2(U(-1, 1), U(-1, 1)), U(-3, 3)}};
        } else {  // box 2's corner (turned 10..80 deg) on box 1's +x face, box 1 turned by `angle`
            const double w1 = U(1, 3), h1 = U(1, 3), w2 = U(0.5, 2), h2 = U(0.5, 2), turn = U(10, 80) * M_PI / 180;
            // Box 2's corner nearest -x after the turn sits at a point of box 1's +x face.
            const Box b2{w2, h2};
            Vec2 corner = Vec2::Zero();
            double minX = 1e9;
            for (const Vec2& c : b2.corners()) {
                const Vec2 rc = rotate(c, turn);
                if (rc.x() < minX) minX = rc.x(), corner = rc;
            }
            const Vec2 contactLocal(0.5 * w1, U(-0.4, 0.4) * h1);
            const Vec2 centre2Local = contactLocal - corner;
            bodies = {{true, w1, h1, U(0.1, 10), Vec2::Zero(), angle * 180 / M_PI, 3.0 * n, U(-2, 2)},
                      {true, w2, h2, U(0.1, 10), rotate(centre2Local, angle), (angle + turn) * 180 / M_PI,
                       Vec2(U(-1, 1), U(-1, 1)), U(-2, 2)}};
        }
        const Lesson lesson = lessonOf(bodies, U(0, 1));
        SimulationResult exact;
        try {
            exact = solveLesson(lesson);
        } catch (const LessonError&) {
            continue;  // they separate at the start (the random spins and velocities can do that)
        }
        const CollisionRecord& c = exact.collisions.front();
        if (c.time != 0) continue;
        CAPTURE(k);
        CAPTURE(kind);
        // Box2D makes a circle-circle contact only once they overlap (FACTS.md): for it, ball 2
        // starts 2e-6 m into ball 1 along n, which turns no normal by more than 1e-5 rad.
        std::vector<Placed> forBox2D = bodies;
        if (kind == 0) forBox2D[1].position -= 2e-6 * n;
        Box2DScene box2d(withPositions(forBox2D, lesson), Box2DSettings{});
        REQUIRE(box2d.runToFirstCollision(1));
        double scale = 1;
        for (const auto& s : c.before) scale = std::max(scale, s.velocity.norm() + std::abs(s.angularVelocity));
        CHECK(afterDifference(c, box2d.bodies()) < 1e-4 * scale);
        CHECK(c.audit.conserved);
        ++compared;
    }
    MESSAGE(compared << " random touching pairs compared with Box2D");
    CHECK(compared >= 30);
}

// ---------------------------------------------------------------------------------------------
// Joints, blows and pair rules in Box2D against textbook closed forms, each scene a lesson text
// with [[joint]], [[pair]] and [[blow]] tables, read by impulse's loader.
namespace {
// A slender rod hanging from a pin at its top end, on an air table (no gravity: the impact
// problems are about the instant of impact), and a ball flying at it in +x. Rod: M, length L
// (along y), width w, centre (0, -L/2), pin at the origin. Ball: m, r, at height y = -d,
// starting `gap` from the rod's left face.
struct PinnedRod {
    double M = 1.2, L = 1.0, w = 0.04;
    double m = 0.3, r = 0.05, d = 0.75, v = 4.0, gap = 0.1;
    // I about the pin: the box's m (L^2 + w^2) / 12 plus M (L/2)^2 (parallel axes).
    double pinInertia() const { return M * (L * L + w * w) / 12 + M * L * L / 4; }
};
std::string pinnedRodText(const PinnedRod& p, double e, bool stick = false) {
    char text[1536];
    std::snprintf(text, sizeof text, R"(title = "ball on a pinned rod"
restitution = %.17g
[[body]]
name = "rod"
shape = "box"
size = [%.17g, %.17g]
mass = %.17g
position = [0.0, %.17g]
[[body]]
name = "%s"
shape = "circle"
radius = %.17g
mass = %.17g
position = [%.17g, %.17g]
velocity = [%.17g, 0.0]
[[joint]]
type = "pin"
bodies = ["rod"]
at = [0.0, 0.0]
%s)", e, p.w, p.L, p.M, -p.L / 2, stick ? "bullet" : "ball", p.r, p.m, -p.w / 2 - p.r - p.gap, -p.d, p.v,
                  stick ? "[[pair]]\nbodies = [\"bullet\", \"rod\"]\nstick = true\n" : "");
    return text;
}
Lesson pinnedRodLesson(const PinnedRod& p, double e, bool stick = false) {
    return parseLesson(pinnedRodText(p, e, stick), "pinned rod");
}
}  // namespace

TEST_CASE("a ball strikes a rod pinned at one end: omega from angular momentum about the pin, in Box2D") {
    // Closed form (the textbook's method): angular momentum about the pin O is kept (the pin's
    // reaction has no moment about O), m v d = m v' d + I_O w, and Newton's law at the contact
    // point, w d - v' = e v. So w = (1 + e) m v d / (I_O + m d^2), v' = w d - e v.
    // Settings: 240 Hz, threshold 0. The ball moves along the rod's normal, so meeting the
    // contact a step late (overlapping) moves the contact point along n only: r x n = d is
    // unchanged, and the rod has not turned yet. What is left is Box2D's Gauss-Seidel coupling
    // of the contact with the pin (solved in turn, each iteration): measured here to shrink
    // about 100 times per iteration (0.3 after 1, 3e-3 after 2), so that Box2D's default 8
    // iterations reach float. Tolerance 1e-5 relative (float's 6e-8, with a margin).
    const PinnedRod p;
    for (double e : {0.0, 0.5, 1.0}) {
        CAPTURE(e);
        const Lesson lesson = pinnedRodLesson(p, e);
        const double w = (1 + e) * p.m * p.v * p.d / (p.pinInertia() + p.m * p.d * p.d);
        const double vBall = w * p.d - e * p.v;
        double error[2] = {};
        for (int k = 0; k < 2; ++k) {
            Box2DSettings s;
            s.hz = 240;
            s.velocityIterations = k == 0 ? 2 : 8;
            Box2DScene box2d(lesson, s);
            REQUIRE(box2d.runToFirstCollision(0, 1, 240));
            const auto b = box2d.bodies();
            error[k] = std::abs(b[0].angularVelocity / w - 1);
            std::printf("  ball on a pinned rod, e = %.1f, %d iterations: w = %.7f rad/s (closed form %.7f: %.1e "
                        "relative), ball %.7f m/s (%.7f)\n", e, s.velocityIterations, b[0].angularVelocity, w,
                        error[k], b[1].velocity.x(), vBall);
            if (k == 0) continue;
            CHECK(b[0].angularVelocity == doctest::Approx(w).epsilon(1e-5));
            CHECK(b[1].velocity.x() == doctest::Approx(vBall).epsilon(1e-5).scale(p.v));
            // The rod turns about the pin: its centre moves at w L/2 in +x.
            CHECK(b[0].velocity.x() == doctest::Approx(w * p.L / 2).epsilon(1e-5));
        }
        CHECK(error[0] > 10 * error[1]);  // the pin and the contact are coupled, and iterated
    }
}

TEST_CASE("a bullet embeds in a pinned rod: Box2D's weld made at contact gives the combined body's omega") {
    // Closed form: angular momentum about the pin O is kept through the impact and the weld,
    // m v d = I w, with I the combined body's inertia about O: the rod's I_O, plus the bullet
    // (a disc of radius r, centre c = (-(w/2 + r), -d) where it touches) m |c|^2 + m r^2 / 2. The
    // textbook's particle bullet leaves out the last two small terms (printed beside).
    // Settings: 240 Hz, threshold 0, pair stick: Box2D's contact with e = 0 in the impact's step,
    // the weld from the next step on (made after the step). Tolerance: the bullet is welded where
    // Box2D met it, up to v dt = 0.021 m into the rod, which changes m |c|^2 by at most
    // 2 m (w/2 + r) v dt, 4.6e-4 of I: 1e-3 relative.
    PinnedRod p;
    p.m = 0.1, p.r = 0.03, p.v = 5.0;
    const Lesson lesson = pinnedRodLesson(p, 0.5, true);  // the lesson's e does not apply to the stuck pair
    const double c2 = p.d * p.d + std::pow(p.w / 2 + p.r, 2);
    const double I = p.pinInertia() + p.m * c2 + p.m * p.r * p.r / 2;
    const double w = p.m * p.v * p.d / I;
    const double textbook = p.m * p.v * p.d / (p.pinInertia() + p.m * p.d * p.d);
    Box2DSettings s;
    s.hz = 240;
    Box2DScene box2d(lesson, s);
    REQUIRE(box2d.runToFirstCollision(0, 1, 240));
    CHECK(box2d.stuck(0, 1));
    for (int k = 0; k < 9; ++k) box2d.step();  // no gravity: the welded rod turns at a steady w
    // Box2D solves velocities at the poses of a step's start, then moves the bodies.
    const Vec2 c = box2d.bodies()[1].position;
    box2d.step();
    const auto b = box2d.bodies();
    std::printf("  bullet into a pinned rod: w = %.6f rad/s (rod), %.6f (bullet); closed form %.6f, particle "
                "bullet %.6f\n", b[0].angularVelocity, b[1].angularVelocity, w, textbook);
    CHECK(b[0].angularVelocity == doctest::Approx(w).epsilon(1e-3));
    CHECK(b[1].angularVelocity == doctest::Approx(b[0].angularVelocity).epsilon(1e-5));
    // The bullet moves with the rod: its centre's velocity is w x (c - O).
    CHECK((b[1].velocity - b[0].angularVelocity * perp(c)).norm() < 1e-5);
}

TEST_CASE("a ballistic pendulum in Box2D: the block and bullet rise V^2 / 2g with V = m v / (m + M)") {
    // Closed form: the impact keeps linear momentum (the ropes are vertical: no horizontal
    // impulse), V = m v / (m + M); then the swing keeps energy, rise h = V^2 / (2 g), of the
    // combined centre of mass. m = 0.1 kg at 10 m/s into M = 0.9 kg: V = 1 m/s, h = 0.050968 m.
    // The block hangs, as a laboratory's does, from two parallel ropes (b2DistanceJoint, min 0,
    // max L = 1.5 m) at its top corners, so it swings without turning: the bullet, stuck off the
    // block's centre, would otherwise make a compound pendulum of it about one rope's knot.
    // Settings: threshold 0, pair stick. Box2D's differences: each step the ropes take out the
    // radial part of a velocity that has turned by w dt (w = V / L), (w dt)^2 of the kinetic
    // energy per step: over the quarter swing (0.6 s, w^2 falling with the energy) 1e-3 of it
    // at 120 Hz, first order in dt (the rise is short by that); the apex is sampled at the steps
    // (g dt^2 / 8: 1e-4 relative); the bullet drops 1e-4 m before it hits. Tolerance 4e-3
    // relative, and Box2D must be closer at 240 Hz than at 120 Hz.
    const double m = 0.1, M = 0.9, v = 10;
    const Lesson lesson = parseLesson(R"(title = "ballistic pendulum"
gravity = [0.0, -9.81]
[[body]]
name = "block"
shape = "box"
size = [0.2, 0.2]
mass = 0.9
position = [0.0, 0.0]
[[body]]
name = "bullet"
shape = "circle"
radius = 0.02
mass = 0.1
position = [-0.17, 0.0]
velocity = [10.0, 0.0]
[[joint]]
type = "rope"
bodies = ["block"]
at = [-0.1, 0.1]
anchor = [-0.1, 1.6]
[[joint]]
type = "rope"
bodies = ["block"]
at = [0.1, 0.1]
anchor = [0.1, 1.6]
[[pair]]
bodies = ["bullet", "block"]
stick = true
)", "ballistic pendulum");
    const double V = m * v / (m + M), h = V * V / (2 * kG);
    double error[2] = {};
    for (int k = 0; k < 2; ++k) {
        Box2DSettings s;
        s.hz = k == 0 ? 120 : 240;
        Box2DScene box2d(lesson, s);
        REQUIRE(box2d.runToFirstCollision(0, 1, int(s.hz)));
        auto centreY = [&] {
            const auto b = box2d.bodies();
            return (M * b[0].position.y() + m * b[1].position.y()) / (m + M);
        };
        const double y0 = centreY();
        double top = y0;
        for (int n = 0; n < int(1.5 * s.hz); ++n) box2d.step(), top = std::max(top, centreY());
        const double rise = top - y0;
        error[k] = std::abs(rise / h - 1);
        std::printf("  ballistic pendulum at %3.0f Hz: rise %.6f m, closed form V^2/2g = %.6f m (%.1e relative)\n",
                    s.hz, rise, h, error[k]);
        CHECK(rise == doctest::Approx(h).epsilon(4e-3));
        CHECK(box2d.stuck(0, 1));
    }
    CHECK(error[1] < error[0]);
}

TEST_CASE("a blow on a free rod: dv = J / m and dw = (r x J) / I, exact in Box2D") {
    // A rod (1 m x 0.05 m, 2 kg) moving at (1, 0) m/s and turning at 0.5 rad/s, no gravity, is
    // struck with J = (0, 3) N s at t_b = 0.0125 s, at the world point 0.4 m along and 0.01 m
    // above its centre at that instant: r = (0.4, 0.01), I = m (w^2 + h^2) / 12.
    // At 60 Hz, Box2D applies it at the start of the nearest step (t = 1/60 s, step 1) with the
    // same arm, and nothing else acts: the answer is exact in float (1e-6 relative).
    const double mass = 2, I = mass * (1.0 + 0.05 * 0.05) / 12, tb = 0.0125;
    const Lesson lesson = parseLesson(R"(title = "struck rod"
duration = 1.0
[[body]]
name = "rod"
shape = "box"
size = [1.0, 0.05]
mass = 2.0
position = [0.0, 0.0]
velocity = [1.0, 0.0]
angular_velocity = 0.5
[[blow]]
body = "rod"
impulse = [0.0, 3.0]
at = [0.4125, 0.01]    # the centre is at (0.0125, 0) then: r = (0.4, 0.01)
time = 0.0125
)", "struck rod");
    const Vec2 J(0, 3), r(0.4, 0.01);
    Box2DSettings s;
    s.hz = 60;
    Box2DScene box2d(lesson, s);
    CHECK(box2d.blowStep(tb) == 1);
    box2d.step();
    CHECK(std::abs(box2d.bodies()[0].velocity.y()) < 1e-6);  // not yet
    box2d.step();
    const auto b = box2d.bodies()[0];
    const Vec2 v = Vec2(1, 0) + J / mass;
    const double w = 0.5 + cross(r, J) / I;
    std::printf("  blow on a rod: v = (%.7f, %.7f) m/s, w = %.7f rad/s; closed form (%.7f, %.7f), %.7f\n",
                b.velocity.x(), b.velocity.y(), b.angularVelocity, v.x(), v.y(), w);
    CHECK(b.velocity.x() == doctest::Approx(v.x()).epsilon(1e-6));
    CHECK(b.velocity.y() == doctest::Approx(v.y()).epsilon(1e-6));
    CHECK(b.angularVelocity == doctest::Approx(w).epsilon(1e-6));
}

TEST_CASE("a welded barbell in Box2D: one rigid body with the combined momentum, centre and inertia") {
    // Two balls welded at t = 0 with different velocities (a 1 kg ball of radius 0.1 m at
    // (-0.3, 0) moving at (0, 2) m/s, a 2 kg ball of radius 0.15 m at (0.3, 0) at rest): the weld's
    // impulses are internal, so the combined body has M = 3 kg, C = (0.1, 0), V = P / M =
    // (0, 2/3) m/s, and w0 = L_C / I_C with L_C = (c1 - C) x m1 v1 = -0.8 kg m^2/s and
    // I_C = sum (m_i r_i^2 / 2 + m_i |c_i - C|^2) (parallel axes) = 0.2675 kg m^2.
    // After Box2D's first step: exact in float (1e-5), since a rigid weld is one 3x3 block that
    // Box2D solves directly. Then C moves at V (the joint's impulses are internal: 1e-5 m).
    // The spin does not stay w0: Box2D moves each ball's centre in a straight line over a step
    // and then solves the weld's velocities at the new poses, which takes out the orbiting part
    // (I_orb = sum m_i |c_i - C|^2) of the energy's share (w dt)^2 per step:
    // I_C w dw/dt = -I_orb w^4 dt / 2, so 1 / w^2 = 1 / w0^2 + (I_orb / I_C) t dt: 11% slower after
    // 2 s at 60 Hz, 3% at 240 Hz (first order in dt). Checked against that law to 0.5%.
    const Lesson lesson = parseLesson(R"(title = "barbell"
[[body]]
name = "small"
shape = "circle"
radius = 0.1
mass = 1.0
position = [-0.3, 0.0]
velocity = [0.0, 2.0]
[[body]]
name = "large"
shape = "circle"
radius = 0.15
mass = 2.0
position = [0.3, 0.0]
[[joint]]
type = "weld"
bodies = ["small", "large"]
)", "barbell");
    const double m1 = 1, m2 = 2, M = m1 + m2;
    const Vec2 c1(-0.3, 0), c2(0.3, 0), C = (m1 * c1 + m2 * c2) / M, V = m1 * Vec2(0, 2) / M;
    const double LC = cross(c1 - C, m1 * Vec2(0, 2));
    const double Iorb = m1 * (c1 - C).squaredNorm() + m2 * (c2 - C).squaredNorm();
    const double IC = m1 * 0.01 / 2 + m2 * 0.0225 / 2 + Iorb;
    const double w0 = LC / IC;
    for (double hz : {60.0, 240.0}) {
        CAPTURE(hz);
        Box2DSettings s;
        s.hz = hz;
        Box2DScene box2d(lesson, s);
        box2d.step();
        auto b = box2d.bodies();
        for (int i = 0; i < 2; ++i) {
            CAPTURE(i);
            const Vec2 ci = i == 0 ? c1 : c2;
            CHECK((b[i].velocity - (V + w0 * perp(ci - C))).norm() < 1e-5);  // v_i = V + w x (c_i - C)
            CHECK(b[i].angularVelocity == doctest::Approx(w0).epsilon(1e-5));
        }
        const double T = 2.0, dt = 1 / hz;
        while (box2d.time() < T - 0.5 * dt) box2d.step();
        b = box2d.bodies();
        const Vec2 centre = (m1 * b[0].position + m2 * b[1].position) / M;
        const double w = w0 / std::sqrt(1 + Iorb / IC * w0 * w0 * T * dt);
        std::printf("  welded barbell, 2 s at %3.0f Hz: centre off by %.1e m; w = %.6f rad/s, w0 = %.6f, Box2D's "
                    "decay law %.6f\n", hz, (centre - (C + V * T)).norm(), b[0].angularVelocity, w0, w);
        CHECK((centre - (C + V * T)).norm() < 1e-5);
        CHECK(b[0].angularVelocity == doctest::Approx(w).epsilon(5e-3));
        CHECK(b[1].angularVelocity == doctest::Approx(b[0].angularVelocity).epsilon(1e-5));
        CHECK((b[1].position - b[0].position).norm() == doctest::Approx(0.6).epsilon(1e-4));  // still rigid
    }
}

namespace {
// The mean period of a swing about x = pivotX from the upward crossings of x = pivotX (linearly
// interpolated between steps), over `periods` periods.
double measuredPeriod(Box2DScene& box2d, int body, double pivotX, int periods, double maxTime) {
    std::vector<double> crossings;
    double prevX = box2d.bodies()[size_t(body)].position.x() - pivotX, prevT = box2d.time();
    while (box2d.time() < maxTime && int(crossings.size()) <= periods) {
        box2d.step();
        const double x = box2d.bodies()[size_t(body)].position.x() - pivotX, t = box2d.time();
        if (prevX < 0 && x >= 0) crossings.push_back(prevT + (t - prevT) * -prevX / (x - prevX));
        prevX = x, prevT = t;
    }
    if (int(crossings.size()) <= periods) return 0;
    return (crossings.back() - crossings.front()) / periods;
}
// The period of a pendulum of small-angle period T0 swinging to theta0 (the elliptic
// integral's series, T = T0 (1 + theta0^2 / 16 + 11 theta0^4 / 3072 + ...)).
double finiteAmplitude(double T0, double theta0) {
    return T0 * (1 + theta0 * theta0 / 16 + 11 * std::pow(theta0, 4) / 3072);
}
}  // namespace

TEST_CASE("pendulum periods in Box2D: a bob on a rope, 2 pi sqrt(L / g), and a pinned rod, 2 pi sqrt(I_O / (M g d))") {
    // Both let go from 5 degrees at rest, 240 Hz, five periods. Closed forms with the 5-degree
    // amplitude correction (+4.8e-4). Box2D's symplectic Euler shifts a harmonic oscillator's
    // frequency by (w dt)^2 / 24 (7e-6 here), and the joints' projection each step damps the
    // swing a little, which shrinks the amplitude correction: measured 1e-5. Tolerance 1e-4
    // relative, below the amplitude correction, so that leaving it out would fail.
    // The bob hangs on a 1 m rope from the origin, the rod (1 m x 0.04 m) from a pin at (2, 0).
    const double theta0 = 5 * M_PI / 180, L = 1.0;
    char text[1024];
    std::snprintf(text, sizeof text, R"(title = "pendulums"
gravity = [0.0, -9.81]
[[body]]
name = "bob"
shape = "circle"
radius = 0.05
mass = 1.0
position = [%.17g, %.17g]
[[body]]
name = "rod"
shape = "box"
size = [0.04, 1.0]
mass = 1.0
position = [%.17g, %.17g]
angle = 5.0
[[joint]]
type = "rope"
bodies = ["bob"]
anchor = [0.0, 0.0]
[[joint]]
type = "pin"
bodies = ["rod"]
at = [2.0, 0.0]
)", L * std::sin(theta0), -L * std::cos(theta0), 2 + 0.5 * std::sin(theta0), -0.5 * std::cos(theta0));
    const Lesson lesson = parseLesson(text, "pendulums");
    const double Tbob = finiteAmplitude(2 * M_PI * std::sqrt(L / kG), theta0);
    const double IO = (1.0 + 0.04 * 0.04) / 12 + 0.25;
    const double Trod = finiteAmplitude(2 * M_PI * std::sqrt(IO / (1.0 * kG * 0.5)), theta0);
    for (int body : {0, 1}) {
        CAPTURE(body);
        Box2DSettings s;
        s.hz = 240;
        Box2DScene box2d(lesson, s);
        const double T = measuredPeriod(box2d, body, body == 0 ? 0.0 : 2.0, 5, 20.0);
        const double expected = body == 0 ? Tbob : Trod;
        std::printf("  %s pendulum: period %.6f s, closed form %.6f s (%.1e relative)\n", body == 0 ? "rope" : "pinned rod",
                    T, expected, T / expected - 1);
        CHECK(T == doctest::Approx(expected).epsilon(1e-4));
    }
}

TEST_CASE("a rope in Box2D pulls only when taut, and its jerk is plastic: angular momentum about the anchor kept") {
    // A ball (no gravity) at (0.5, 0) moving at (3, 1) m/s on a 1 m rope tied at its centre to
    // the origin. Slack, the rope does nothing: the ball flies straight until |x| = 1, at
    // t* = (-3 + sqrt(39)) / 20 s. The jerk's impulse points at the anchor, so the angular
    // momentum about it, x vy - y vx = 0.5 m^2/s per kg, is kept, and Box2D's distance-joint
    // limit has no restitution: the radial speed goes to 0 (a plastic jerk; impulse applies the
    // lesson's e). After: the ball circles at 0.5 m/s. Tolerance: float (1e-5) before and just
    // after the jerk, for the speed, the angular momentum and the radial speed (measured along
    // the rope at the step's start, where Box2D solved it). After that, Box2D's position
    // correction pulls the ball back in by (v dt)^2 / 2 each step, across its tangential speed,
    // which takes (v dt)^2 / 2 of the angular momentum per step: 4e-4 by t = 1 s at 240 Hz,
    // tolerance 1e-3. (The far wall only because the loader wants a second body.)
    const Lesson lesson = parseLesson(R"(title = "rope"
[[body]]
name = "ball"
shape = "circle"
radius = 0.05
mass = 1.0
position = [0.5, 0.0]
velocity = [3.0, 1.0]
[[body]]
name = "far wall"
shape = "box"
static = true
size = [1.0, 1.0]
position = [100.0, 100.0]
[[joint]]
type = "rope"
bodies = ["ball"]
anchor = [0.0, 0.0]
length = 1.0
)", "rope");
    const double tTaut = (-3 + std::sqrt(39.0)) / 20;
    Box2DSettings s;
    s.hz = 240;
    Box2DScene box2d(lesson, s);
    while (box2d.time() < tTaut - 1.5 / s.hz) {
        box2d.step();
        CHECK((box2d.bodies()[0].velocity - Vec2(3, 1)).norm() < 1e-5);
    }
    auto check = [&](double until, double tolerance) {
        Vec2 start = Vec2::Zero();
        while (box2d.time() < until) start = box2d.bodies()[0].position, box2d.step();
        const auto b = box2d.bodies()[0];
        const double L = cross(b.position, b.velocity), radial = b.velocity.dot(start.normalized());
        std::printf("  rope going taut, t = %.4f s: |x| = %.6f m, radial %.1e m/s, speed %.6f m/s, x vy - y vx = "
                    "%.6f (closed form 0.5 and 0.5)\n", box2d.time(), b.position.norm(), radial, b.velocity.norm(), L);
        CHECK(L == doctest::Approx(0.5).epsilon(tolerance));
        CHECK(std::abs(radial) < tolerance);
        CHECK(b.velocity.norm() == doctest::Approx(0.5).epsilon(tolerance));
        CHECK(b.position.norm() == doctest::Approx(1.0).epsilon(5e-3));  // Box2D's linear slop
    };
    check(tTaut + 2.0 / s.hz, 1e-5);
    check(1.0, 1e-3);
}

TEST_CASE("pair rules in Box2D: a pair's own e and mu replace the lesson's on that pair's contact only") {
    // Two balls (R = 0.1 m, 1 kg, no gravity) strike a floor at (4, -3) m/s. The lesson: e = 0.9,
    // frictionless. The pair (ball A, floor): e = 0.5, mu = 0.2. Closed forms: ball B bounces
    // with vy' = 0.9 * 3, vx' = 4. Ball A: j_n = m (1 + e) 3 = 4.5 N s; it slides throughout
    // (sticking would need a tangential impulse m 4 / 3 = 1.33 > mu j_n = 0.9), so
    // vx' = 4 - mu j_n / m = 3.1 m/s, vy' = 1.5 m/s, w' = -R mu j_n / I = -18 rad/s. Settings:
    // 240 Hz, threshold 0. Box2D puts the contact point midway through the overlap it meets, so
    // a contact met a step late (up to vy dt = 0.0125 m deep) would shorten the friction's arm by
    // half of that (measured: w' = -17.1): the balls start where they meet the floor's 0.01 m
    // skin 1e-6 m deep at the start of step 2. Box2D's friction bound uses the normal impulse
    // of the same iteration, which converges (8 iterations): tolerance 1e-4 (float, margin).
    // y0 = R + skin + 2 steps of 3 m/s - 1e-6 = 0.1 + 0.01 + 0.025 - 0.000001.
    const Lesson lesson = parseLesson(R"(title = "pair rules"
restitution = 0.9
[[body]]
name = "ball A"
shape = "circle"
radius = 0.1
mass = 1.0
position = [0.0, 0.134999]
velocity = [4.0, -3.0]
[[body]]
name = "ball B"
shape = "circle"
radius = 0.1
mass = 1.0
position = [3.0, 0.134999]
velocity = [4.0, -3.0]
[[body]]
name = "floor"
shape = "box"
static = true
size = [20.0, 1.0]
position = [0.0, -0.5]
[[pair]]
bodies = ["ball A", "floor"]
restitution = 0.5
friction = 0.2
)", "pair rules");
    Box2DSettings s;
    s.hz = 240;
    Box2DScene box2d(lesson, s);
    REQUIRE(box2d.runToFirstCollision(0, 2, 240));
    const auto b = box2d.bodies();
    std::printf("  pair rule: ball A (%.6f, %.6f) m/s, %.5f rad/s (closed form 3.1, 1.5, -18); ball B (%.6f, %.6f), "
                "%.5f (4, 2.7, 0)\n", b[0].velocity.x(), b[0].velocity.y(), b[0].angularVelocity, b[1].velocity.x(),
                b[1].velocity.y(), b[1].angularVelocity);
    CHECK(b[0].velocity.x() == doctest::Approx(3.1).epsilon(1e-4));
    CHECK(b[0].velocity.y() == doctest::Approx(1.5).epsilon(1e-4));
    CHECK(b[0].angularVelocity == doctest::Approx(-18.0).epsilon(1e-4));
    CHECK(b[1].velocity.x() == doctest::Approx(4.0).epsilon(1e-4));
    CHECK(b[1].velocity.y() == doctest::Approx(2.7).epsilon(1e-4));
    CHECK(std::abs(b[1].angularVelocity) < 1e-4);
}

namespace {
// A lesson file written for one test, removed after it.
struct LessonFile {
    std::filesystem::path path;
    LessonFile(const std::string& name, const std::string& text)
        : path(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".toml")) {
        std::FILE* f = std::fopen(path.c_str(), "w");
        REQUIRE(f);
        std::fputs(text.c_str(), f);
        std::fclose(f);
    }
    ~LessonFile() { std::filesystem::remove(path); }
};
// The number in column `col` (0: impulse, 1: Box2D) of compare's row `label`, or NaN.
double compareColumn(const std::string& out, const std::string& label, int col) {
    const size_t at = out.find("  " + label + " ");
    if (at == std::string::npos) return NAN;
    double v[3];
    if (std::sscanf(out.c_str() + at + 2 + label.size(), "%lf %lf %lf", &v[0], &v[1], &v[2]) != 3) return NAN;
    return v[col];
}
}  // namespace

TEST_CASE("impulse compare runs lessons with pins, sticking pairs and blows: both columns have the closed form") {
    // The closed forms of the pinned-rod and blow tests above (angular momentum about the pin;
    // dv = J / m, dw = r x J / I), to the 5 decimals compare prints; a sticking pair without
    // joints: V = m v / (m + M) for both bodies, read in Box2D after its weld has acted.
    impulse_tests::RunOptions opt;
    opt.lessonsDir = kDir;
    const PinnedRod p;
    {
        const LessonFile file("pinned-rod", pinnedRodText(p, 0.5));
        const auto run = impulse_tests::runProcess(IMPULSE_EXE, {"compare", file.path.string(), "--hz", "240"}, opt);
        CAPTURE(run.out);
        CAPTURE(run.err);
        CHECK(run.code == 0);
        const double w = 1.5 * p.m * p.v * p.d / (p.pinInertia() + p.m * p.d * p.d);
        for (int col : {0, 1}) {
            CAPTURE(col);
            CHECK(compareColumn(run.out, "rod w after (rad/s)", col) == doctest::Approx(w).epsilon(1e-5));
            CHECK(compareColumn(run.out, "ball vx after (m/s)", col) == doctest::Approx(w * p.d - 0.5 * p.v).epsilon(1e-4));
        }
        CHECK(run.out.find("Joints, blows and pairs: Box2D solves its joints") != std::string::npos);
    }
    {
        const LessonFile file("putty", R"(title = "putty on a block"
[[body]]
name = "putty"
shape = "circle"
radius = 0.05
mass = 0.5
position = [-0.3, 0.0]
velocity = [3.0, 0.0]
[[body]]
name = "block"
shape = "box"
size = [0.2, 0.2]
mass = 1.0
position = [0.0, 0.0]
[[pair]]
bodies = ["putty", "block"]
stick = true
)");
        const auto run = impulse_tests::runProcess(IMPULSE_EXE, {"compare", file.path.string(), "--hz", "240"}, opt);
        CAPTURE(run.out);
        CAPTURE(run.err);
        CHECK(run.code == 0);
        CHECK(run.out.find("(stuck: Box2D welds the pair after the impact's step") != std::string::npos);
        for (int col : {0, 1}) {
            CAPTURE(col);
            CHECK(compareColumn(run.out, "putty vx after (m/s)", col) == doctest::Approx(1.0).epsilon(1e-5));
            CHECK(compareColumn(run.out, "block vx after (m/s)", col) == doctest::Approx(1.0).epsilon(1e-5));
        }
    }
    {
        // The struck rod above, at 60 Hz: Box2D applies the blow at t = 1/60 s; both columns are
        // read at the end of that step, 2/60 s.
        const LessonFile file("struck-rod", R"(title = "struck rod"
duration = 0.5
[[body]]
name = "rod"
shape = "box"
size = [1.0, 0.05]
mass = 2.0
position = [0.0, 0.0]
velocity = [1.0, 0.0]
angular_velocity = 0.5
[[blow]]
body = "rod"
impulse = [0.0, 3.0]
at = [0.4125, 0.01]
time = 0.0125
)");
        const auto run = impulse_tests::runProcess(IMPULSE_EXE, {"compare", file.path.string()}, opt);
        CAPTURE(run.out);
        CAPTURE(run.err);
        CHECK(run.code == 0);
        CHECK(run.out.find("First event: a blow on rod") != std::string::npos);
        CHECK(compareColumn(run.out, "time of the blow (s)", 0) == doctest::Approx(0.0125));
        CHECK(compareColumn(run.out, "time of the blow (s)", 1) == doctest::Approx(1.0 / 60).epsilon(1e-4));
        const double w = 0.5 + 1.2 / (2 * (1.0 + 0.05 * 0.05) / 12);
        for (int col : {0, 1}) {
            CAPTURE(col);
            CHECK(compareColumn(run.out, "rod vy after (m/s)", col) == doctest::Approx(1.5).epsilon(1e-5));
            CHECK(compareColumn(run.out, "rod w after (rad/s)", col) == doctest::Approx(w).epsilon(1e-5));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Polygons (b2PolygonShape) and given inertia (SetMassData).

TEST_CASE("Box2D polygons: 7.2 with both boxes written as 4-vertex polygons, touching, gives the sheet to 1e-4") {
    // As the bundled 7.2, each box given as a polygon (box 1 about its corner, box 2 clockwise):
    // Box2D builds them with b2PolygonShape::Set and sets impulse's mass and inertia.
    const double s2 = std::sqrt(2.0);
    char text[1024];
    std::snprintf(text, sizeof text, R"(title = "7.2 as polygons"
restitution = 0.5
[[body]]
name = "box 1"
shape = "polygon"
vertices = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
mass = 1.0
position = [0.0, 0.0]
velocity = [10.0, 0.0]
[[body]]
name = "box 2"
shape = "polygon"
vertices = [[-1.0, -1.0], [-1.0, 1.0], [1.0, 1.0], [1.0, -1.0]]
mass = 1.0
position = [%.17g, -0.5]
angle = 45.0
velocity = [%.17g, %.17g]
angular_velocity = 5.0
)", 1 + s2, -5 * s2, 5 * s2);
    const Lesson lesson = parseLesson(text, "7.2-polygons");
    Box2DScene box2d(lesson, Box2DSettings{});
    REQUIRE(box2d.runToFirstCollision(1));
    const auto b = box2d.bodies();
    CHECK(errorAgainst(sheet72(), {b[0].velocity, b[1].velocity}, {b[0].angularVelocity, b[1].angularVelocity}) < 1e-4);
}

TEST_CASE("Box2D polygons: a wedge's corner on a box's face, touching: Box2D agrees with impulse to 1e-4") {
    // A right-angled wedge (legs 0.6 and 0.3 m, 2 kg, centroid (0.2, 0.1) among its vertices),
    // turned 20 degrees and spinning, its lowest corner on a resting block's top face.
    const Lesson lesson = parseLesson(R"(title = "wedge on a block"
restitution = 0.7
[[body]]
name = "block"
shape = "box"
size = [2.0, 0.5]
mass = 3.0
position = [0.0, -0.25]
[[body]]
name = "wedge"
shape = "polygon"
vertices = [[0.0, 0.0], [0.6, 0.0], [0.0, 0.3]]
mass = 2.0
angle = 20.0
contact = { body = "block", face = "top", at = 0.6 }
velocity = [1.0, -3.0]
angular_velocity = 2.0
)",
                                      "wedge-on-block");
    const SimulationResult exact = solveLesson(lesson);
    REQUIRE(exact.collisions.front().time == 0);
    REQUIRE(exact.collisions.front().pointCount == 1);
    Box2DScene box2d(lesson, Box2DSettings{});
    REQUIRE(box2d.runToFirstCollision(1));
    CHECK(afterDifference(exact.collisions.front(), box2d.bodies()) < 1e-4);
}

TEST_CASE("Box2D given inertia: a ball strikes a thin rod's end, touching: SetMassData gives Box2D the given I") {
    // Rod 0.02 x 0.9 m, 1.2 kg, struck 0.45 m above its centre by a 0.2 kg ball at 3 m/s, e = 0.5:
    //   j = -(1 + e) v / (1/m + 1/M + d^2 / I),  w_rod = d j / I.
    const Lesson lesson = parseLesson(impulse_tests::rodStruckAtItsEnd("inertia = 0.5"), "rod");
    // inertia = 0.5 (a rod carrying weights at its ends), far from the plate's 0.081: Box2D's own
    // inertia from the fixture would be far off.
    const double m = 0.2, M = 1.2, d = 0.45, I = 0.5, e = 0.5, v = 3.0;
    const double j = -(1 + e) * v / (1 / m + 1 / M + d * d / I);
    Box2DScene box2d(lesson, Box2DSettings{});
    REQUIRE(box2d.runToFirstCollision(1));
    const auto b = box2d.bodies();
    CHECK(std::abs(b[1].angularVelocity - d * j / I) < 1e-4);
    CHECK(std::abs(b[1].velocity.x() - (-j / M)) < 1e-4);
    CHECK(std::abs(b[0].velocity.x() - (v + j / m)) < 1e-4);
}

TEST_CASE("Box2D takes polygons of at most 8 vertices: a clear message beyond") {
    std::string vertices;
    for (int k = 0; k < 12; ++k)
        vertices += (k ? ", " : "") + std::string("[") + std::to_string(std::cos(2 * M_PI * k / 12)) + ", " +
                    std::to_string(std::sin(2 * M_PI * k / 12)) + "]";
    const Lesson lesson = parseLesson(R"(title = "dodecagon"
[[body]]
name = "wheel"
shape = "polygon"
vertices = [)" + vertices + R"(]
mass = 1.0
position = [0.0, 0.0]
velocity = [1.0, 0.0]
[[body]]
name = "wall"
shape = "box"
static = true
size = [0.2, 3.0]
position = [3.0, 0.0]
)",
                                      "dodecagon");
    std::string message;
    try {
        Box2DScene box2d(lesson, Box2DSettings{});
    } catch (const std::exception& e) {
        message = e.what();
    }
    CHECK(message.find("\"wheel\" is a polygon of 12 vertices") != std::string::npos);
    CHECK(message.find("at most 8") != std::string::npos);
}

TEST_CASE("a ball strikes a double pendulum: Box2D's revolute joints and impulse's hinged chain both give 50/29") {
    // Closed form (Lagrange's impulsive equations, in the lesson's comments): J = 50/29 N s, the
    // rods turn at -30/29 and 180/29 rad/s, the ball leaves at 16/29 m/s. The bodies start
    // touching and at rest but the ball, so Box2D meets the contact in its first step; its
    // Gauss-Seidel coupling of the contact with two revolute joints converges with iterations
    // (as on one pin, above): at 240 Hz and 8 iterations it reaches float (tolerance 1e-4).
    const Lesson lesson = loadLesson(kDir + "/double-pendulum-struck.toml");
    const SimulationResult r = solveLesson(lesson);
    const CollisionRecord& c = r.collisions.at(0);
    CHECK(std::abs(c.impulse) == doctest::Approx(50.0 / 29).epsilon(1e-12));
    Box2DSettings s;
    s.hz = 240;
    Box2DScene box2d(lesson, s);
    REQUIRE(box2d.runToFirstCollision(1, 2, 240));
    const auto b = box2d.bodies();
    std::printf("  double pendulum in Box2D: upper %.6f rad/s (-30/29 = %.6f), lower %.6f (180/29 = %.6f), ball %.6f m/s\n",
                b[0].angularVelocity, -30.0 / 29, b[1].angularVelocity, 180.0 / 29, b[2].velocity.x());
    CHECK(b[0].angularVelocity == doctest::Approx(-30.0 / 29).epsilon(1e-4));
    CHECK(b[1].angularVelocity == doctest::Approx(180.0 / 29).epsilon(1e-4));
    CHECK(b[2].velocity.x() == doctest::Approx(16.0 / 29).epsilon(1e-4));
    CHECK(afterDifference(c, b) < 1e-3);
}
