// The bundled lessons, loaded and solved as a user runs them. Expected values come from the
// sheet or from closed forms written next to each check, never from the program's output.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lesson/lesson.hpp"
#include "lesson/solver_choice.hpp"

using namespace impulse;

namespace {
const std::string kDir = IMPULSE_LESSONS_DIR;
const double kG = 9.81;

SimulationResult solveFile(const std::string& name, Lesson* out = nullptr) {
    const Lesson lesson = loadLesson(kDir + "/" + name);
    if (out) *out = lesson;
    return solveLesson(lesson);
}
}  // namespace

TEST_CASE("every bundled lesson loads, solves and passes its conservation audit") {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
        if (entry.path().extension() != ".toml") continue;
        ++count;
        CAPTURE(entry.path().string());
        const Lesson lesson = loadLesson(entry.path().string());
        const SimulationResult r = solveLesson(lesson);
        CHECK(!r.collisions.empty());
        for (const auto& c : r.collisions) CHECK(c.audit.conserved);
    }
    CHECK(count >= 12);  // the library issue 7 asks for
}

TEST_CASE("lesson 7.1 reproduces the sheet") {
    Lesson lesson;
    const SimulationResult r = solveFile("7.1-oblique-balls.toml", &lesson);
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    CHECK(lesson.names[c.body1] == "ball 1");
    CHECK(c.after[0].velocity.x() == doctest::Approx(4.375).epsilon(1e-9));
    CHECK(c.after[0].velocity.y() == doctest::Approx(-3.2476).epsilon(1e-4));
    CHECK(c.after[1].velocity.x() == doctest::Approx(5.625).epsilon(1e-9));
    CHECK(c.after[1].velocity.y() == doctest::Approx(3.2476).epsilon(1e-4));
    REQUIRE(c.localFrame);
    CHECK(c.localFrame->v1After.y() == doctest::Approx(-3.2476).epsilon(1e-4));
    CHECK(c.localFrame->v2After.x() == doctest::Approx(5.625).epsilon(1e-9));
    CHECK(!r.models.rotation);
    CHECK(!r.models.gravity);
    CHECK(!r.models.friction);
    CHECK(!r.models.staticBodies);
}

TEST_CASE("lesson 7.2 reproduces the sheet") {
    const SimulationResult r = solveFile("7.2-spinning-boxes.toml");
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    CHECK(c.impulse == doctest::Approx(-10.78).epsilon(1e-3));
    CHECK(c.after[0].velocity.x() == doctest::Approx(-0.78).epsilon(3e-3));
    CHECK(std::abs(c.after[0].velocity.y()) < 1e-9);
    CHECK(c.after[0].angularVelocity == doctest::Approx(-8.09).epsilon(1e-3));
    CHECK(c.after[1].velocity.x() == doctest::Approx(3.71).epsilon(1e-3));
    CHECK(c.after[1].velocity.y() == doctest::Approx(7.07).epsilon(1e-3));
    CHECK(c.after[1].angularVelocity == doctest::Approx(5.0).epsilon(1e-9));
    CHECK(c.points[0].angular1 == doctest::Approx(3.0 / 8.0).epsilon(1e-9));
    CHECK(r.models.rotation);
}

TEST_CASE("head-on elastic lesson: time of impact and the 1D closed form") {
    // m1 = 2 at 2 m/s, m2 = 1 at -1 m/s, e = 1; surfaces 1 m apart closing at 3 m/s.
    const SimulationResult r = solveFile("head-on-elastic.toml");
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    CHECK(c.time == doctest::Approx(1.0 / 3.0).epsilon(1e-13));
    // v1' = ((m1 - e m2) v1 + (1 + e) m2 v2) / (m1 + m2) = (2 - 2) / 3 = 0
    CHECK(std::abs(c.after[0].velocity.x()) < 1e-12);
    // v2' = ((m2 - e m1) v2 + (1 + e) m1 v1) / (m1 + m2) = (1 + 8) / 3 = 3
    CHECK(c.after[1].velocity.x() == doctest::Approx(3.0).epsilon(1e-12));
    CHECK(std::abs(c.audit.energyLost) < 1e-12);
}

TEST_CASE("inelastic lesson: common velocity and the energy lost") {
    // 1 kg at 6 m/s into 2 kg at rest, e = 0: v = 6 / 3 = 2 m/s; loss = mu vrel^2 / 2 = (2/3) 36 / 2 = 12 J.
    const SimulationResult r = solveFile("head-on-inelastic.toml");
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    CHECK(c.after[0].velocity.x() == doctest::Approx(2.0).epsilon(1e-12));
    CHECK(c.after[1].velocity.x() == doctest::Approx(2.0).epsilon(1e-12));
    CHECK(c.audit.energyLost == doctest::Approx(12.0).epsilon(1e-12));
}

TEST_CASE("ball on a wall: the normal component reverses, scaled by e") {
    // 8 m/s at 30 degrees; wall face at x = 0.4, ball radius 0.2 from x = -1: gap 1.2 m at 8 cos 30.
    const SimulationResult r = solveFile("ball-on-wall.toml");
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    const double vx = 8 * std::cos(M_PI / 6);
    CHECK(c.time == doctest::Approx(1.2 / vx).epsilon(1e-12));
    CHECK(c.after[0].velocity.x() == doctest::Approx(-0.8 * vx).epsilon(1e-12));
    CHECK(c.after[0].velocity.y() == doctest::Approx(4.0).epsilon(1e-12));
    CHECK(r.models.staticBodies);
    CHECK(!r.models.rotation);  // a static box never turns; a frictionless ball's arm lies along n
}

TEST_CASE("dropped ball: first impact, bounce heights e^2n h0, and rest in finite time") {
    // Dropped from h0 = 2 m with e = 0.5: first impact at t0 = sqrt(2 h0 / g) with v0 = sqrt(2 g h0);
    // every bounce leaves at e times the arrival speed; all bounces end at t0 (1 + 2e/(1-e)) = 3 t0.
    const SimulationResult r = solveFile("ball-dropped-on-floor.toml");
    const double h0 = 2.0, e = 0.5, t0 = std::sqrt(2 * h0 / kG);
    REQUIRE(r.collisions.size() > 5);
    CHECK(r.collisions[0].time == doctest::Approx(t0).epsilon(1e-12));
    CHECK(r.collisions[0].before[0].velocity.y() == doctest::Approx(-std::sqrt(2 * kG * h0)).epsilon(1e-12));
    for (int n = 1; n <= 5; ++n) {
        const double v = r.collisions[n - 1].after[0].velocity.y();
        CHECK(v * v / (2 * kG) == doctest::Approx(std::pow(e, 2 * n) * h0).epsilon(1e-9));
    }
    const auto& last = r.collisions.back();
    CHECK(last.restingContact);
    // Bounces whose rebound would rise less than the touching tolerance (1e-9 of the ~4.5 m scene,
    // a rebound below ~3e-4 m/s) are resting contact: the cut tail would take < 2 v / (g (1 - e)) ~ 1.2e-4 s.
    CHECK(last.time <= 3 * t0);
    CHECK(last.time >= 3 * t0 - 1.3e-4);
    CHECK(r.endTime == doctest::Approx(4.0));
    const Keyframe& end = r.keyframes.back();
    CHECK(end.restingOn[0] == 1);
    CHECK(end.bodies[0].position.y() == doctest::Approx(0.1).epsilon(1e-9));  // resting on the floor top
    CHECK(end.bodies[0].velocity.norm() < 1e-9);
}

TEST_CASE("off-centre hit: the box moves and spins as the formula says") {
    // r2 = (-0.5, 0.3), n = (1, 0): r2 x n = -0.3, I2 = 2 (1 + 1) / 12 = 1/3, angular term 0.09 * 3 = 0.27.
    // j = -(1 + 0.6) 5 / (1 + 1/2 + 0.27); the ball meets the face (x = -0.5) after 1.3 m at 5 m/s.
    const SimulationResult r = solveFile("off-centre-hit.toml");
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    const double j = -1.6 * 5 / (1.5 + 0.27);
    CHECK(c.time == doctest::Approx(1.3 / 5).epsilon(1e-12));
    CHECK(c.impulse == doctest::Approx(j).epsilon(1e-12));
    CHECK(c.after[0].velocity.x() == doctest::Approx(5 + j).epsilon(1e-12));
    CHECK(c.after[1].velocity.x() == doctest::Approx(-j / 2).epsilon(1e-12));
    CHECK(c.after[1].angularVelocity == doctest::Approx(-3 * (-0.3) * j).epsilon(1e-12));  // -I2^-1 (r2 x n) j
}

TEST_CASE("Newton's cradle: the last ball leaves with the first one's speed") {
    const SimulationResult r = solveFile("newtons-cradle.toml");
    REQUIRE(r.collisions.size() == 3);
    const auto& end = r.keyframes.back().bodies;
    for (int i = 0; i < 3; ++i) CHECK(std::abs(end[i].velocity.x()) < 1e-12);
    CHECK(end[3].velocity.x() == doctest::Approx(2.0).epsilon(1e-12));
    for (size_t k = 1; k < r.collisions.size(); ++k) CHECK(r.collisions[k].time > r.collisions[k - 1].time);
}

TEST_CASE("the same lesson gives the same bits") {
    const SimulationResult a = solveFile("ball-dropped-on-floor.toml");
    const SimulationResult b = solveFile("ball-dropped-on-floor.toml");
    REQUIRE(a.collisions.size() == b.collisions.size());
    for (size_t k = 0; k < a.collisions.size(); ++k) {
        CHECK(a.collisions[k].time == b.collisions[k].time);
        CHECK(a.collisions[k].after[0].velocity == b.collisions[k].after[0].velocity);
    }
    CHECK(a.keyframes.back().bodies[0].position == b.keyframes.back().bodies[0].position);
}

// ---------------------------------------------------------------------------------------------
// The rest of the library. 1D closed form (momentum and Newton's law along the line of centres):
//   v1' = ((m1 - e m2) v1 + (1 + e) m2 v2) / (m1 + m2),  v2' = ((m2 - e m1) v2 + (1 + e) m1 v1) / (m1 + m2),
//   energy lost = mu (1 - e^2) (v1 - v2)^2 / 2 with mu = m1 m2 / (m1 + m2).

namespace {
struct OneD {
    double v1, v2, lost;
};
OneD oneD(double m1, double m2, double v1, double v2, double e) {
    const double M = m1 + m2, mu = m1 * m2 / M;
    return {((m1 - e * m2) * v1 + (1 + e) * m2 * v2) / M, ((m2 - e * m1) * v2 + (1 + e) * m1 * v1) / M,
            mu * (1 - e * e) * (v1 - v2) * (v1 - v2) / 2};
}
void checkOneD(const std::string& file, double m1, double m2, double v1, double v2, double e, double gap) {
    CAPTURE(file);
    const SimulationResult r = solveFile(file);
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    const OneD x = oneD(m1, m2, v1, v2, e);
    CHECK(c.time == doctest::Approx(gap / (v1 - v2)).epsilon(1e-12));  // the gap closes at v1 - v2
    CHECK(c.after[0].velocity.x() == doctest::Approx(x.v1).epsilon(1e-12));
    CHECK(c.after[1].velocity.x() == doctest::Approx(x.v2).epsilon(1e-12));
    CHECK(std::abs(c.after[0].velocity.y()) < 1e-12);
    CHECK(c.audit.energyLost == doctest::Approx(x.lost).epsilon(1e-12));
}
}  // namespace

TEST_CASE("head-on elastic, equal masses: the balls swap velocities") {
    // e = 1, m1 = m2: v1' = v2 = -1, v2' = v1 = 3; the closed form says the same.
    checkOneD("head-on-elastic-equal.toml", 1, 1, 3, -1, 1, 1.5);
    const SimulationResult r = solveFile("head-on-elastic-equal.toml");
    CHECK(r.collisions[0].after[0].velocity.x() == doctest::Approx(-1.0).epsilon(1e-12));
    CHECK(r.collisions[0].after[1].velocity.x() == doctest::Approx(3.0).epsilon(1e-12));
}

TEST_CASE("head-on inelastic, equal masses: (1 - e) u / 2 and (1 + e) u / 2") {
    // u = 4, e = 0.5: 1 and 3 m/s; lost (m/2)(1 - e^2) u^2 / 2 = 0.25 x 0.75 x 16 / 2 = 1.5 J.
    checkOneD("head-on-inelastic-equal.toml", 0.5, 0.5, 4, 0, 0.5, 1.0);
    const SimulationResult r = solveFile("head-on-inelastic-equal.toml");
    CHECK(r.collisions[0].after[0].velocity.x() == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(r.collisions[0].audit.energyLost == doctest::Approx(1.5).epsilon(1e-12));
}

TEST_CASE("head-on inelastic, unequal masses: the 1D closed form") {
    // 3 kg at 2, 1 kg at -2, e = 0.5: v1' = (2.5 x 2 - 1.5 x 2) / 4 = 0.5, v2' = (0.5 x 2 + 9) / 4 = 2.5;
    // lost (3/4)(0.75)(16)/2 = 4.5 J. The light ball's velocity is given as speed 2 at 180 degrees.
    checkOneD("head-on-inelastic-unequal.toml", 3, 1, 2, -2, 0.5, 1.9);
    const SimulationResult r = solveFile("head-on-inelastic-unequal.toml");
    CHECK(r.collisions[0].after[0].velocity.x() == doctest::Approx(0.5).epsilon(1e-12));
    CHECK(r.collisions[0].after[1].velocity.x() == doctest::Approx(2.5).epsilon(1e-12));
    CHECK(r.collisions[0].audit.energyLost == doctest::Approx(4.5).epsilon(1e-12));
}

TEST_CASE("billiard break: one impact after another at one instant, fastest first, flagged order-dependent") {
    // Derivation in the lesson's comment (e = 1, equal masses, v = 2): each two-body impact gives
    // the struck ball the normal component of the relative velocity.
    Lesson lesson;
    const SimulationResult r = solveFile("billiard-break.toml", &lesson);
    const double v = 2, s3 = std::sqrt(3.0);
    REQUIRE(r.collisions.size() == 4);
    for (const auto& c : r.collisions) CHECK(c.time == doctest::Approx(0.94 / v).epsilon(1e-12));
    const std::pair<std::string, std::string> pairs[] = {
        {"cue ball", "apex ball"}, {"apex ball", "upper ball"}, {"apex ball", "lower ball"}, {"cue ball", "apex ball"}};
    for (int k = 0; k < 4; ++k) {
        CHECK(lesson.names[r.collisions[k].body1] == pairs[k].first);
        CHECK(lesson.names[r.collisions[k].body2] == pairs[k].second);
    }
    CHECK(r.collisions[1].orderDependent);  // the two back balls were equally fast
    const auto& end = r.keyframes.back().bodies;
    const Vec2 expected[] = {Vec2(-v / 8, 0), Vec2(0, -s3 * v / 8), Vec2(3 * v / 4, s3 * v / 4), Vec2(3 * v / 8, -s3 * v / 8)};
    for (int i = 0; i < 4; ++i) {
        CAPTURE(i);
        CHECK(std::abs(end[i].velocity.x() - expected[i].x()) < 1e-12);
        CHECK(std::abs(end[i].velocity.y() - expected[i].y()) < 1e-12);
    }
}

TEST_CASE("box dropped on its corner: the impulse formula with an arm") {
    // See the lesson's comment: v0 = sqrt(2 g h), r1x = -0.2 (cos 30 - sin 30), I = (0.16 + 0.16) / 12.
    const SimulationResult r = solveFile("box-dropped-on-corner.toml");
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    const double h = 1, e = 0.5, m = 1, I = m * 0.32 / 12, v0 = std::sqrt(2 * kG * h);
    const double r1x = -0.2 * (std::cos(M_PI / 6) - std::sin(M_PI / 6));
    const double j = -(1 + e) * v0 / (1 / m + r1x * r1x / I);
    CHECK(c.time == doctest::Approx(std::sqrt(2 * h / kG)).epsilon(1e-12));
    CHECK(c.pointCount == 1);  // one corner
    CHECK(c.impulse == doctest::Approx(j).epsilon(1e-12));
    CHECK(std::abs(c.after[0].velocity.x()) < 1e-12);
    CHECK(c.after[0].velocity.y() == doctest::Approx(-v0 - j / m).epsilon(1e-12));
    CHECK(c.after[0].angularVelocity == doctest::Approx(-j * r1x / I).epsilon(1e-12));
    CHECK(c.after[0].angularVelocity < 0);  // clockwise: the floor pushes up left of the centre
}

TEST_CASE("centre of percussion: struck at d = I / (M q), the rod's bottom end is at rest right after") {
    // See the lesson's comment: d = 1.01 / 6, j = -(1 + e) u / (1/m + 1/M + d^2 / I).
    const SimulationResult r = solveFile("centre-of-percussion.toml");
    REQUIRE(r.collisions.size() == 1);
    const auto& c = r.collisions[0];
    const double m = 0.5, M = 1, e = 0.5, u = 4, I = M * 1.01 / 12, d = 1.01 / 6;
    const double j = -(1 + e) * u / (1 / m + 1 / M + d * d / I);
    CHECK(c.time == doctest::Approx(0.4 / u).epsilon(1e-12));
    CHECK(c.impulse == doctest::Approx(j).epsilon(1e-12));
    CHECK(c.after[1].velocity.x() == doctest::Approx(-j / M).epsilon(1e-12));  // the rod gets -j n
    CHECK(c.after[1].angularVelocity == doctest::Approx(d * j / I).epsilon(1e-12));
    // The bottom end, 0.5 m below the centre: v + w x r with r = (0, -0.5) gives vx + 0.5 w,
    // = -j/M + 0.5 d j / I = j (-1 + 0.5 x 2) = 0 (d / I = 2 / M).
    const Vec2 end = c.after[1].velocity + cross(c.after[1].angularVelocity, Vec2(0, -0.5));
    CHECK(end.norm() < 1e-12);
}

TEST_CASE("mixed materials: per-body restitution with the min rule") {
    // e = min(0.9, 0.3) = 0.3; the ball arrives at v0 = sqrt(2 g h) and leaves at 0.3 v0.
    const SimulationResult r = solveFile("mixed-materials.toml");
    REQUIRE(r.collisions.size() == 1);
    const double v0 = std::sqrt(2 * kG * 1.0);
    CHECK(r.collisions[0].restitution == 0.3);
    CHECK(r.collisions[0].after[0].velocity.y() == doctest::Approx(0.3 * v0).epsilon(1e-12));
}

// ---------------------------------------------------------------------------------------------
// A lesson whose joints the exact solver does not model goes to the stepped solver under auto.

namespace {
const std::string kHingedRods = std::string(IMPULSE_TEST_DATA_DIR) + "/hinged-rods.toml";

// The line of the n-th (1-based) line of a file that starts with `prefix`.
int lineStarting(const std::string& path, const std::string& prefix, int n) {
    std::ifstream in(path);
    std::string line;
    for (int k = 1; std::getline(in, line); ++k)
        if (line.rfind(prefix, 0) == 0 && --n == 0) return k;
    return 0;
}
}  // namespace

TEST_CASE("lesson: a hinged chain runs on the exact solver, its hinge held and its energy kept") {
    const Lesson lesson = loadLesson(kHingedRods);
    const LessonSolution auto_ = solveLessonWith(lesson);
    CHECK_FALSE(auto_.stepped);
    // The upper rod's far end stays 1 m from the pin and on the lower rod's near end (to
    // round-off, where the soft joints of the stepped solver sag), and the energy released
    // from rest is all kinetic: T = -V (potential from the start).
    const std::vector<Body>& end = auto_.result.keyframes.back().bodies;
    CHECK(end[0].toWorld(Vec2(0.5, 0)).norm() == doctest::Approx(1.0).epsilon(1e-12));
    CHECK((end[0].toWorld(Vec2(0.5, 0)) - end[1].toWorld(Vec2(-0.5, 0))).norm() < 1e-12);
    double T = 0, V = 0;
    for (int i = 0; i < 2; ++i) {
        T += 0.5 * end[i].mass * end[i].velocity.squaredNorm() + 0.5 * end[i].inertia * end[i].angularVelocity * end[i].angularVelocity;
        V += end[i].mass * 9.81 * (end[i].position.y() - lesson.bodies[i].position.y());
    }
    CHECK(T > 1.0);
    CHECK(T + V == doctest::Approx(0.0).scale(T).epsilon(1e-8));
}

TEST_CASE("lesson: auto hands a blow on a hinged chain to the stepped solver, and exact refuses it, located") {
    const std::string path = std::string(IMPULSE_TEST_DATA_DIR) + "/hinged-rods-blow.toml";
    const Lesson lesson = loadLesson(path);
    const LessonSolution auto_ = solveLessonWith(lesson);
    CHECK(auto_.stepped);
    CHECK(auto_.reason.find("auto: blow 1 strikes a body of a hinged chain") != std::string::npos);
    Lesson exact = lesson;
    exact.solver.mode = "exact";
    try {
        solveLessonWith(exact);
        FAIL("the exact solver accepted a blow on a hinged chain");
    } catch (const LessonError& e) {
        CHECK(e.key() == "joint[2]");  // the hinge that makes the struck body a chain's
        CHECK(e.where().line == lineStarting(path, "[[joint]]", 2));
        CHECK(e.message().find("blow 1 strikes a body of a hinged chain") != std::string::npos);
        CHECK(e.message().find("--mode auto") != std::string::npos);
    }
    Lesson noDuration = lesson;
    noDuration.settings.duration.reset();
    CHECK_THROWS_WITH_AS(solveLessonWith(noDuration), doctest::Contains("needs a 'duration'"), LessonError);
}
