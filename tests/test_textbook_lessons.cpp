// The bundled textbook lessons (issues 11 and 12), loaded and solved as a user runs them, against
// the answers their books publish. Each lesson's header cites the book and the example and derives
// the closed form; docs/textbook-problems.md tabulates them. Two kinds of check per lesson:
//  - the published answer, to the figures the book gives it (CHECK_PUBLISHED: within half a unit
//    of its last figure);
//  - the closed form for the lesson's own geometry, to 1e-9 (closed forms in the lessons' headers).
// Expected values are the books' and the closed forms', never the program's output.
//
// Lessons with [find] are checked through the worked solution solveLesson returns: the run made
// with the value found (the unknown shows as the struck body's velocity before its first impact).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "lesson/inverse_question.hpp"
#include "lesson/lesson.hpp"
#include "physics/exact_support.hpp"
#include "physics/stepped_world.hpp"
#include "test_support.hpp"

using namespace impulse;

namespace {
const std::string kDir = IMPULSE_LESSONS_DIR;
const double kFt = 0.3048;           // m
const double kLb = 0.45359237;       // kg (a pound of mass; the books' weights in lb)

// |value - published| within half a unit of the published answer's last figure.
#define CHECK_PUBLISHED(value, published, halfUnit) CHECK_NEAR(value, published, halfUnit)

// 1e-9 of the value's size (at least 1e-9 absolute).
double rel(double x) { return 1e-9 * std::max(1.0, std::abs(x)); }

// A lesson with a [find] table is solved with the value found, as `impulse solve` does.
SimulationResult solveFile(const std::string& name, Lesson& lesson) {
    lesson = lessonAnswered(loadLesson(kDir + "/" + name));
    return solveLesson(lesson);
}

int bodyIndex(const Lesson& lesson, const std::string& name) {
    for (size_t i = 0; i < lesson.names.size(); ++i)
        if (lesson.names[i] == name) return int(i);
    FAIL("no body named " << name);
    return -1;
}

// The first impact between the two named bodies (either order).
const CollisionRecord& impactBetween(const Lesson& lesson, const SimulationResult& r, const std::string& a,
                                     const std::string& b) {
    const int i = bodyIndex(lesson, a), j = bodyIndex(lesson, b);
    for (const CollisionRecord& c : r.collisions)
        if (c.kind == RecordKind::Collision && ((c.body1 == i && c.body2 == j) || (c.body1 == j && c.body2 == i)))
            return c;
    FAIL("no impact between " << a << " and " << b);
    return r.collisions.front();
}

// The first blow on the named body.
const CollisionRecord& blowOn(const Lesson& lesson, const SimulationResult& r, const std::string& name) {
    const int i = bodyIndex(lesson, name);
    for (const CollisionRecord& c : r.collisions)
        if (c.kind == RecordKind::Blow && c.body1 == i) return c;
    FAIL("no blow on " << name);
    return r.collisions.front();
}

// The state of the named body before/after an impact it takes part in.
const BodyState& before(const Lesson& lesson, const CollisionRecord& c, const std::string& name) {
    return c.body1 == bodyIndex(lesson, name) ? c.before[0] : c.before[1];
}
const BodyState& after(const Lesson& lesson, const CollisionRecord& c, const std::string& name) {
    return c.body1 == bodyIndex(lesson, name) ? c.after[0] : c.after[1];
}
const SideTrace& sideOf(const Lesson& lesson, const CollisionRecord& c, const std::string& name) {
    return c.body1 == bodyIndex(lesson, name) ? c.sides[0] : c.sides[1];
}

// The named body at the end of the run.
const Body& atEnd(const Lesson& lesson, const SimulationResult& r, const std::string& name) {
    REQUIRE(!r.keyframes.empty());
    return r.keyframes.back().bodies.at(bodyIndex(lesson, name));
}

std::string fileText(const std::string& name) {
    std::ifstream in(kDir + "/" + name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

const char* const kTextbookLessons[] = {
    "cue-ball-forward-english.toml", "cue-ball-rolls-at-once.toml",   "bullet-in-pendulum-block.toml",
    "dumbbell-struck.toml",          "ball-rolls-into-wall.toml",     "wheel-over-step.toml",
    "wheel-over-step-gyration.toml", "ring-hits-step.toml",           "ball-strikes-hinged-rod.toml",
    "hinged-rod-struck.toml",        "bullet-into-door.toml",         "bullet-into-spinning-rod.toml",
    "bullet-into-disk-on-axle.toml", "ballistic-pendulum.toml",       "double-pendulum-struck.toml",
    "bar-corner-hits-wall.toml",     "bullet-block-veritasium.toml",
};
}  // namespace

TEST_CASE("textbook lessons: each cites its source and states its answer and closed form") {
    for (const char* name : kTextbookLessons) {
        CAPTURE(name);
        const std::string text = fileText(name);
        REQUIRE(!text.empty());
        CHECK(text.find("# Closed form") != std::string::npos);
        // Every lesson but the double pendulum has a published source; that one says why not.
        CHECK((text.find("# Source:") != std::string::npos || text.find("no published problem") != std::string::npos));
        CHECK((text.find("# Published answer") != std::string::npos ||
               text.find("Published result") != std::string::npos || text.find("closed form only") != std::string::npos));
        const Lesson lesson = loadLesson(kDir + "/" + name);
        CHECK(!lesson.title.empty());
        CHECK(!lesson.question.empty());
    }
}

TEST_CASE("textbook: a cue strikes a billiard ball 4R/5 above its centre and ends rolling at 9 v0/7") {
    Lesson lesson;
    const SimulationResult r = solveFile("cue-ball-forward-english.toml", lesson);
    const double R = 0.03, v0 = 2.0;
    const CollisionRecord& b = blowOn(lesson, r, "ball");
    CHECK(b.body2 == -1);
    CHECK_NEAR(b.after[0].velocity.x(), v0, rel(v0));          // J/m
    CHECK_NEAR(b.after[0].velocity.y(), 0.0, 1e-12);
    // w = -5 v0 h/(2 R^2) with h = 4R/5: -2 v0/R, twice the rolling spin.
    CHECK_NEAR(b.after[0].angularVelocity, -2 * v0 / R, rel(2 * v0 / R));
    // Published: it ends rolling at 9 v0/7 (angular momentum about the contact line kept).
    const Body& end = atEnd(lesson, r, "ball");
    CHECK_NEAR(end.velocity.x(), 9 * v0 / 7, rel(v0));
    CHECK_NEAR(end.angularVelocity, -9 * v0 / (7 * R), rel(v0 / R));
    CHECK_NEAR(end.velocity.y(), 0.0, 1e-9);
}

TEST_CASE("textbook: struck 7R/5 above the table a billiard ball rolls at once (Giancoli)") {
    Lesson lesson;
    const SimulationResult r = solveFile("cue-ball-rolls-at-once.toml", lesson);
    const double R = 0.03, v0 = 2.0;
    const CollisionRecord& b = blowOn(lesson, r, "ball");
    CHECK_NEAR(b.after[0].velocity.x(), v0, rel(v0));
    CHECK_NEAR(b.after[0].angularVelocity, -v0 / R, rel(v0 / R));  // -5 v0 (2R/5)/(2 R^2)
    // Its contact point is at rest from the start: friction never acts, it rolls on unchanged.
    const Body& end = atEnd(lesson, r, "ball");
    CHECK_NEAR(end.velocity.x(), v0, rel(v0));
    CHECK_NEAR(end.angularVelocity, -v0 / R, rel(v0 / R));
}

TEST_CASE("textbook: a projectile embeds in a pendulum's block (Hibbeler 19-44: 6.94 rad/s)") {
    Lesson lesson;
    const SimulationResult r = solveFile("bullet-in-pendulum-block.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "projectile", "block");
    REQUIRE(c.stick.has_value());
    const double a = 2 * kFt, b = 1 * kFt, mr = 5 * kLb, mb = 10 * kLb, mp = 0.2 * kLb, v = 1000 * kFt, rp = 0.002;
    // Angular momentum about the pin A: m_p v (a + b/2) = I_A w2 (the lesson's header).
    const double IA = mr * a * a / 3 + mb * b * b / 6 + mb * (a + b / 2) * (a + b / 2) + mp * rp * rp / 2 +
                      mp * ((0.01 + rp) * (0.01 + rp) + (a + b / 2) * (a + b / 2));
    const double w2 = mp * v * (a + b / 2) / IA;
    CHECK_NEAR(c.stick->angularVelocity, w2, rel(w2));
    CHECK_NEAR(after(lesson, c, "block").angularVelocity, w2, rel(w2));
    CHECK_PUBLISHED(c.stick->angularVelocity, 6.94, 0.005);
    // The pendulum turns about A: the block's centre, a + b/2 below A, moves at w2 (a + b/2).
    CHECK_NEAR(after(lesson, c, "block").velocity.x(), w2 * (a + b / 2), rel(w2));
    REQUIRE(c.stick->combined.pin.has_value());
    CHECK_NEAR(c.stick->combined.pinInertia, IA, rel(IA));
}

TEST_CASE("textbook: a ball strikes one sphere of a dumbbell (Irodov 1.198: l m v0/3)") {
    Lesson lesson;
    const SimulationResult r = solveFile("dumbbell-struck.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "ball", "sphere A");
    const double m = 1.0, l = 1.0, v0 = 3.0;
    CHECK_NEAR(after(lesson, c, "ball").velocity.x(), v0 / 3, rel(v0));        // v0 - J/m, J = 2 m v0/3
    CHECK_NEAR(after(lesson, c, "sphere A").velocity.x(), 4 * v0 / 3, rel(v0));  // V + w l/2
    const double w = after(lesson, c, "sphere A").angularVelocity;
    CHECK_NEAR(w, -4 * v0 / (3 * l), rel(v0));
    // Published: the proper angular momentum I_C w = -l m v0/3 (clockwise here).
    const SideTrace& s = sideOf(lesson, c, "sphere A");
    REQUIRE(s.welded());
    CHECK_NEAR(s.mass, m, rel(m));
    CHECK_NEAR(s.inertia, m * l * l / 4, 1e-9);
    CHECK_NEAR(s.inertia * w, -l * m * v0 / 3, 1e-9);
    CHECK_NEAR(atEnd(lesson, r, "sphere B").velocity.x(), 0.0, 1e-9);          // V - w l/2
    CHECK_NEAR(c.audit.energyLost, 0.0, 1e-9);                                 // elastic
}

TEST_CASE("textbook: a rolling ball off a smooth wall rolls back at 3v/7 (H. C. Verma)") {
    Lesson lesson;
    const SimulationResult r = solveFile("ball-rolls-into-wall.toml", lesson);
    const double v = 1.4, R = 0.1;
    const CollisionRecord& c = impactBetween(lesson, r, "ball", "wall");
    CHECK_NEAR(c.time, 0.2 / v, 1e-12);
    CHECK_NEAR(after(lesson, c, "ball").velocity.x(), -v, rel(v));            // the smooth wall reverses v
    CHECK_NEAR(after(lesson, c, "ball").angularVelocity, -v / R, rel(v / R));  // and leaves the spin
    const Body& end = atEnd(lesson, r, "ball");
    CHECK_NEAR(end.velocity.x(), -3 * v / 7, rel(v));
    CHECK_NEAR(end.angularVelocity, 3 * v / (7 * R), rel(v / R));
}

namespace {
// A wheel rolling into a step of height h (Hibbeler): the smallest speed v1 that climbs it, and
// its spin right after the plastic no-slip impact at the edge A (angular momentum about A).
double stepMinimumSpeed(double m, double IG, double r, double h, double g) {
    const double IA = IG + m * r * r;
    const double w2 = std::sqrt(2 * m * g * h / IA);
    return r * IA * w2 / (IG + m * r * (r - h));
}
double stepSpinAfter(double m, double IG, double r, double h, double v1) {
    return -(IG + m * r * (r - h)) * (v1 / r) / (IG + m * r * r);  // clockwise: rolling to +x
}
}  // namespace

TEST_CASE("textbook: the smallest speed at which a wheel rolls over a step (Hibbeler: 0.729 m/s)") {
    Lesson lesson;
    const SimulationResult r = solveFile("wheel-over-step.toml", lesson);
    const double m = 10, IG = 0.156, R = 0.2, h = 0.03, g = 9.81;
    const CollisionRecord& c = impactBetween(lesson, r, "wheel", "step");
    const double v1 = before(lesson, c, "wheel").velocity.x();  // the speed [find] found
    CHECK_PUBLISHED(v1, 0.729, 0.0005);
    // The smallest speed is found by running the climb (the pivoting is integrated), so the
    // closed form holds to the integration's accuracy, not to round-off.
    CHECK_NEAR(v1, stepMinimumSpeed(m, IG, R, h, g), 1e-6);
    CHECK_NEAR(before(lesson, c, "wheel").angularVelocity, -v1 / R, rel(v1 / R));  // it was rolling
    CHECK_NEAR(after(lesson, c, "wheel").angularVelocity, stepSpinAfter(m, IG, R, h, v1), rel(v1 / R));
    CHECK(c.restitution == 0.0);
}

TEST_CASE("textbook: a wheel with radius of gyration 125 mm over a 25 mm step (Hibbeler 19-52)") {
    Lesson lesson;
    const SimulationResult r = solveFile("wheel-over-step-gyration.toml", lesson);
    const double m = 50, k = 0.125, R = 0.15, h = 0.025, g = 9.81;
    const double IG = m * k * k;
    const CollisionRecord& c = impactBetween(lesson, r, "wheel", "step");
    const double v1 = before(lesson, c, "wheel").velocity.x();
    CHECK_NEAR(v1 / R, stepMinimumSpeed(m, IG, R, h, g) / R, 1e-5);  // w1 = 3.978 rad/s
    CHECK_PUBLISHED(v1 / R, 3.98, 0.005);  // the closed form's three figures (the book's were not found)
    CHECK_NEAR(after(lesson, c, "wheel").angularVelocity, stepSpinAfter(m, IG, R, h, v1), rel(v1 / R));
}

TEST_CASE("textbook: a rolling ring meets a step of half its radius: w = 3v/(4R)") {
    Lesson lesson;
    const SimulationResult r = solveFile("ring-hits-step.toml", lesson);
    const double v = 2.0, R = 0.5;
    const CollisionRecord& c = impactBetween(lesson, r, "ring", "step");
    CHECK_NEAR(after(lesson, c, "ring").angularVelocity, -3 * v / (4 * R), rel(v / R));
    // It turns about the edge: its centre moves at w R = 3v/4 at right angles to the line from
    // the edge, which is 60 degrees from the horizontal (cos = (R - R/2)/R).
    CHECK_NEAR(after(lesson, c, "ring").velocity.x(), 0.75 * v * 0.5, rel(v));
    CHECK_NEAR(after(lesson, c, "ring").velocity.y(), 0.75 * v * std::sqrt(3.0) / 2, rel(v));
}

TEST_CASE("textbook: a sphere strikes the lower end of a hinged rod (Beer & Johnston SP 17.10)") {
    Lesson lesson;
    const SimulationResult r = solveFile("ball-strikes-hinged-rod.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "sphere", "rod AB");
    const double w = after(lesson, c, "rod AB").angularVelocity;
    const double vs = after(lesson, c, "sphere").velocity.x();
    CHECK_PUBLISHED(w, 3.21, 0.005);
    CHECK_PUBLISHED(vs, -0.143, 0.0005);
    CHECK_NEAR(w, 45.0 / 14.0, rel(w));   // m_s v L (1 + e)/(m_s L^2 + m L^2/3)
    CHECK_NEAR(vs, -1.0 / 7.0, 1e-9);     // L w - e v
    CHECK_NEAR(after(lesson, c, "rod AB").velocity.x(), 0.6 * w, rel(w));  // G turns about A
    const SideTrace& rod = sideOf(lesson, c, "rod AB");
    REQUIRE(rod.pin.has_value());
    CHECK_NEAR(rod.pinInertia, 3.84, 1e-9);                  // m L^2/3
    CHECK_NEAR(rod.pinImpulse.x(), 36.0 / 7.0, 1e-9);         // m (L/2) w - m_s (v - v_s')
    CHECK_NEAR(rod.pinImpulse.y(), 0.0, 1e-9);
}

TEST_CASE("textbook: a ball strikes the centre of a hinged rod (Hibbeler: 3.65 rad/s, -6.52 ft/s)") {
    Lesson lesson;
    const SimulationResult r = solveFile("hinged-rod-struck.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "ball B", "rod");
    const double mB = 2 * kLb, mR = 10 * kLb, L = 3 * kFt, d = 1.5 * kFt, v = 30 * kFt, e = 0.4;
    const double w2 = mB * v * d * (1 + e) / (mB * d * d + mR * L * L / 3);
    const double vB2 = d * w2 - e * v;
    const double w = after(lesson, c, "rod").angularVelocity;
    const double vB = after(lesson, c, "ball B").velocity.x();
    CHECK_NEAR(w, w2, rel(w2));
    CHECK_NEAR(vB, vB2, rel(v));
    CHECK_PUBLISHED(w, 3.65, 0.005);
    CHECK_PUBLISHED(vB / kFt, -6.52, 0.005);  // ft/s
    CHECK_NEAR(sideOf(lesson, c, "rod").pinImpulse.x(), mR * (L / 2) * w2 - mB * (v - vB2), rel(mB * v));
}

TEST_CASE("textbook: a bullet embeds in a hinged door (NCERT 7.24: 0.625 rad/s)") {
    Lesson lesson;
    const SimulationResult r = solveFile("bullet-into-door.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "bullet", "door");
    REQUIRE(c.stick.has_value());
    const double M = 12, L = 1.0, m = 0.01, v = 500, t = 0.04, rb = 0.004;
    const double I = M * L * L / 3 + m * (0.25 + (t / 2 + rb) * (t / 2 + rb)) + m * rb * rb / 2;
    const double w = c.stick->angularVelocity;
    CHECK_NEAR(w, m * v * (L / 2) / I, rel(w));
    CHECK_PUBLISHED(w, 0.625, 0.0005);
    CHECK_NEAR(after(lesson, c, "door").angularVelocity, w, rel(w));
    CHECK(c.stick->angularMomentum == doctest::Approx(m * v * (L / 2)).epsilon(1e-12));
}

TEST_CASE("textbook: the speed of a bullet that lodges in a rod turning about its centre (Halliday 11-55)") {
    Lesson lesson;
    const SimulationResult r = solveFile("bullet-into-spinning-rod.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "bullet", "rod");
    const double v = before(lesson, c, "bullet").velocity.norm();  // the speed [find] found
    const double M = 4.0, L = 0.5, m = 0.003, rb = 0.002, s60 = std::sqrt(3.0) / 2;
    const double cx = 0.2459585481156726, cy = -0.007;  // where the bullet lodges (its centre)
    const double I = M * L * L / 12 + m * (cx * cx + cy * cy) + m * rb * rb / 2;
    CHECK_NEAR(v, 10.0 * I / (m * 0.25 * s60), 1e-8 * v);  // [find] to 1e-9 of the unknown
    CHECK_PUBLISHED(v, 1300.0, 50.0);                       // 1.3 x 10^3 m/s
    CHECK_NEAR(after(lesson, c, "rod").angularVelocity, 10.0, 1e-8);
}

TEST_CASE("textbook: the speed of a bullet that embeds in the rim of a disk on an axle (Young & Freedman)") {
    Lesson lesson;
    const SimulationResult r = solveFile("bullet-into-disk-on-axle.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "bullet", "disk");
    const double v = before(lesson, c, "bullet").velocity.x();
    const double M = 1.6, R = 0.6, m = 0.02, rb = 0.005;
    const double I = M * R * R / 2 + m * (R + rb) * (R + rb) + m * rb * rb / 2;
    CHECK_NEAR(v, 4.0 * I / (m * R), 1e-8 * v);
    // The book's own answer was not found; the closed form's three figures (an online answer of
    // 648 m/s is wrong).
    CHECK_PUBLISHED(v, 98.4, 0.05);
    CHECK_NEAR(after(lesson, c, "disk").angularVelocity, 4.0, 1e-8);
}

TEST_CASE("textbook: a ballistic pendulum, the bullet's speed from the rise (Cutnell & Johnson 7.66: 896 m/s)") {
    Lesson lesson;
    const SimulationResult r = solveFile("ballistic-pendulum.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "bullet", "block");
    REQUIRE(c.stick.has_value());
    const double m = 0.01, M = 2.5, g = 9.80, h = 0.65;
    const double v = before(lesson, c, "bullet").velocity.x();
    CHECK_PUBLISHED(v, 896.0, 0.5);
    // The point-mass closed form ((m + M)/m) sqrt(2 g h); the lesson's block is 0.2 m across and
    // its combined centre 0.4 mm off the wire's tie point, worth about 1e-4 of the rise.
    CHECK_NEAR(v, (m + M) / m * std::sqrt(2 * g * h), 2e-4 * v);
    // Right after: momentum kept, and no spin (the bullet's line passes through the combined centre).
    CHECK_NEAR(c.stick->velocity.x(), m * v / (m + M), rel(v));
    CHECK_NEAR(c.stick->angularVelocity, 0.0, 1e-12);
    CHECK_NEAR(after(lesson, c, "block").velocity.x(), m * v / (m + M), rel(v));
}

TEST_CASE("textbook: a ball strikes a double pendulum (closed form: -30/29 and 180/29 rad/s)") {
    Lesson lesson;
    const SimulationResult r = solveFile("double-pendulum-struck.toml", lesson);
    // The exact solver moves the hinged chain (hinged_chain.hpp): the closed form to round-off.
    REQUIRE_FALSE(exactSolverLimit(lesson.bodies, lesson.settings).has_value());
    const CollisionRecord& c = impactBetween(lesson, r, "ball", "lower rod");
    const double tol = 1e-12;
    CHECK_NEAR(std::abs(c.impulse), 50.0 / 29.0, tol);
    CHECK_NEAR(after(lesson, c, "ball").velocity.x(), 16.0 / 29.0, tol);
    CHECK_NEAR(after(lesson, c, "lower rod").angularVelocity, 180.0 / 29.0, tol);
    const int rodSide = c.body1 == bodyIndex(lesson, "lower rod") ? 0 : 1;
    REQUIRE(c.sides[size_t(rodSide)].chain.has_value());
    const ChainTrace& ch = *c.sides[size_t(rodSide)].chain;
    CHECK_NEAR(ch.normalInverseMass, 2.64, tol);  // k = [l, d] M^-1 [l, d]
    for (const ChainMemberTrace& m : ch.members)
        if (m.body == bodyIndex(lesson, "upper rod")) CHECK_NEAR(m.after.angularVelocity, -30.0 / 29.0, tol);
    // The hinge B passes X = 10/29 N s to the lower rod.
    for (const HingeTrace& h : ch.hinges)
        if (h.body2 >= 0) {
            const double onLower = h.body1 == bodyIndex(lesson, "lower rod") ? h.impulse.x() : -h.impulse.x();
            CHECK_NEAR(onLower, 10.0 / 29.0, 1e-10);
        }
    // The time-stepped solver, which the lesson's [solver]-less run no longer uses, still meets it
    // within 0.2 % at 240 Hz.
    SteppedSettings st;
    st.rate = 240;
    WorldSettings ws = lesson.settings;
    ws.duration = 0.05;
    const SimulationResult sr = simulateStepped(lesson.bodies, ws, st);
    const CollisionRecord& sc = impactBetween(lesson, sr, "ball", "lower rod");
    CHECK_NEAR(std::abs(sc.impulse), 50.0 / 29.0, 2e-3 * 50.0 / 29.0);
    CHECK_NEAR(after(lesson, sc, "lower rod").angularVelocity, 180.0 / 29.0, 2e-3 * 180.0 / 29.0);
}

TEST_CASE("textbook: a bar moving sideways hits a wall with one end (16.714 rad/s, 7.714 ft/s)") {
    Lesson lesson;
    const SimulationResult r = solveFile("bar-corner-hits-wall.toml", lesson);
    const CollisionRecord& c = impactBetween(lesson, r, "bar", "wall");
    const double v = 30 * kFt, e = 0.3, L = 4 * kFt;
    const double Jm = (1 + e) * v / 1.75;  // J/m = (1 + e) v / (1 + m s^2/I), m s^2/I = 3/4
    const double w = after(lesson, c, "bar").angularVelocity;
    const double vG = after(lesson, c, "bar").velocity.x();
    CHECK_NEAR(w, -Jm * 3 / L, rel(w));
    CHECK_NEAR(vG, -v + Jm, rel(v));
    CHECK_NEAR(after(lesson, c, "bar").velocity.y(), 0.0, 1e-9);  // a smooth wall: J along x only
    CHECK_PUBLISHED(w, -16.714, 0.0005);
    CHECK_PUBLISHED(vG / kFt, -7.714, 0.0005);  // ft/s
    CHECK(c.pointCount == 1);                    // the bar's end, a vertex, meets the wall
}

TEST_CASE("textbook: two blocks shot from below, on and off centre, move up equally fast (the bullet-block puzzle)") {
    Lesson lesson;
    const SimulationResult r = solveFile("bullet-block-veritasium.toml", lesson);
    const CollisionRecord& on = impactBetween(lesson, r, "bullet on centre", "block on centre");
    const CollisionRecord& off = impactBetween(lesson, r, "bullet off centre", "block off centre");
    REQUIRE(on.stick.has_value());
    REQUIRE(off.stick.has_value());
    const double M = 1.0, m = 0.01, v = 300, V = m * v / (M + m);
    // Published: both rise to the same height, since both combined centres leave at V.
    CHECK_NEAR(on.stick->velocity.y(), V, rel(V));
    CHECK_NEAR(off.stick->velocity.y(), V, rel(V));
    CHECK_NEAR(on.stick->angularVelocity, 0.0, 1e-12);
    // The off-centre one spins: L_C / I_C about the combined centre C (the lesson's header).
    const double xC = m * 0.08 / (M + m), yC = m * -0.052 / (M + m);
    const double IC = M * (0.2 * 0.2 + 0.1 * 0.1) / 12 + M * (xC * xC + yC * yC) + m * 0.002 * 0.002 / 2 +
                      m * ((0.08 - xC) * (0.08 - xC) + (-0.052 - yC) * (-0.052 - yC));
    const double w = (0.08 - xC) * m * v / IC;
    CHECK_NEAR(off.stick->angularVelocity, w, rel(w));
    CHECK_NEAR(w, 55.82, 0.005);
}
