// Non-finite values never leave the solver (stability suite): states given to simulate()
// directly through the physics API (the lesson loader would reject most of them), each with the
// body, the instant and the quantity the guard must name, derived by hand.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lesson/lesson.hpp"
#include "physics/world.hpp"
#include "stability_support.hpp"

using namespace impulse;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every keyframe and collision record handed out is finite.
void checkAllFinite(const SimulationResult& r) {
    for (const Keyframe& k : r.keyframes) CHECK_FALSE(firstNonFinite(k.bodies, k.time));
    for (const CollisionRecord& c : r.collisions) CHECK_FALSE(firstNonFinite(c));
}

struct Expected {
    int body;
    double time;
    std::string quantity;
};

// Checks the stop, and returns the solver's own description of it for the README's table.
std::string checkStopped(const SimulationResult& r, const Expected& x) {
    REQUIRE(r.stop == StopReason::NonFinite);
    REQUIRE(r.nonFinite);
    CHECK(r.nonFinite->body == x.body);
    CHECK(r.nonFinite->time == x.time);
    CHECK(r.nonFinite->quantity == x.quantity);
    CHECK_FALSE(std::isfinite(r.nonFinite->value));
    CHECK(r.problemBodies[0] == x.body);
    CHECK(r.problem.find(x.quantity) != std::string::npos);
    CHECK(r.problem.find("body " + std::to_string(x.body)) != std::string::npos);
    checkAllFinite(r);
    return r.problem;
}

const char* kCriterion = "stops, naming body, time and quantity; nothing non-finite handed out";

Body ball(const Vec2& at, const Vec2& v, double mass = 1.0) { return makeDynamicBody(Circle{0.5}, mass, at, 0, v, 0); }

}  // namespace

TEST_CASE("stability: non-finite: a NaN velocity given through the physics API stops the run at t = 0, naming body and quantity") {
    // Body 1 of three carries NaN; nothing has happened yet, so no keyframe or collision is
    // handed out, and bodies 0 and 2 (touching body 1) never see it.
    std::vector<Body> bodies = {ball(Vec2(-1, 0), Vec2(1, 0)), ball(Vec2(0, 0), Vec2::Zero()), ball(Vec2(1, 0), Vec2(-1, 0))};
    bodies[1].velocity.y() = kNaN;
    WorldSettings ws;
    const SimulationResult r = simulate(bodies, ws);
    const std::string first = checkStopped(r, {1, 0.0, "velocity"});
    CHECK(r.keyframes.empty());
    CHECK(r.collisions.empty());
    CHECK(stateAt(r, 0.5).empty());

    // The same for a NaN spin and a NaN position.
    bodies[1].velocity.y() = 0;
    bodies[1].angularVelocity = kNaN;
    checkStopped(simulate(bodies, ws), {1, 0.0, "angular velocity"});
    bodies[1].angularVelocity = 0;
    bodies[2].position.x() = kNaN;
    checkStopped(simulate(bodies, ws), {2, 0.0, "position"});
    impulse_tests::figure("non-finite: NaN velocity, spin or position given", kCriterion, first);
}

TEST_CASE("stability: non-finite: overflow from 1e300 speeds and large masses is caught before it is used") {
    // (a) m = 1e10 kg at 1e300 m/s: momentum m v = 1e310 > DBL_MAX (1.8e308), so "momentum".
    // (b) m = 1 kg at 1e300 m/s: m v is finite, but m v^2 / 2 = 5e599 is not: "kinetic energy"
    //     (the audit would print inf and call the collision conserved or not on nonsense).
    WorldSettings ws;
    const std::string a = checkStopped(
        simulate({ball(Vec2(0, 0), Vec2(1e300, 0), 1e10), ball(Vec2(1, 0), Vec2::Zero())}, ws), {0, 0.0, "momentum"});
    const std::string b = checkStopped(
        simulate({ball(Vec2(0, 0), Vec2::Zero()), ball(Vec2(1, 0), Vec2(-1e300, 0), 1.0)}, ws), {1, 0.0, "kinetic energy"});
    impulse_tests::figure("non-finite: 1e300 m/s with 1e10 kg and with 1 kg", kCriterion, a + "; " + b);
}

TEST_CASE("stability: non-finite: an audit sum that overflows drops the collision record and stops the run") {
    // Two 2 kg balls meeting head on at 1e154 m/s each: each body's m v^2 / 2 = 1e308 J is
    // finite, the impulse -(1 + e) 2e154 / (1/2 + 1/2) = -4e154 N s too, but the audit's
    // energy of the pair, 2e308 J, is beyond DBL_MAX (1.8e308): the record is not handed out.
    WorldSettings ws;
    const SimulationResult r =
        simulate({ball(Vec2(0, 0), Vec2(1e154, 0), 2.0), ball(Vec2(1, 0), Vec2(-1e154, 0), 2.0)}, ws);
    impulse_tests::figure("non-finite: the pair's energy overflows in the audit (2 x 1e308 J)", kCriterion,
                          checkStopped(r, {0, 0.0, "kinetic energy of the colliding pair"}));
    CHECK(r.collisions.empty());
}

TEST_CASE("stability: non-finite: a position that overflows in flight stops the run at that instant") {
    // Ball 1 leaves ball 0 at 1e150 m/s (v^2 / 2 = 5e299 J: finite) for 1e160 s: x = 1 + 1e310
    // overflows to inf at the end of the flight, t = 1e160 s. The run keeps what was finite (the
    // start) and ends there.
    WorldSettings ws;
    ws.duration = 1e160;
    const SimulationResult r = simulate({ball(Vec2(0, 0), Vec2::Zero()), ball(Vec2(1, 0), Vec2(1e150, 0))}, ws);
    impulse_tests::figure("non-finite: overflow in flight (1e150 m/s for 1e160 s)", kCriterion,
                          checkStopped(r, {1, 1e160, "position"}));
    REQUIRE(!r.keyframes.empty());
    CHECK(r.keyframes.back().time == 0.0);
    CHECK(r.endTime == 0.0);
}

TEST_CASE("stability: non-finite: degenerate mass properties (zero mass, a box of zero size) are named") {
    // 1 / 0 kg = inf inverse mass; a 0 x 0 box has inertia m (0 + 0) / 12 = 0 and inverse inf.
    WorldSettings ws;
    const std::string a = checkStopped(
        simulate({ball(Vec2(0, 0), Vec2(1, 0), 0.0), ball(Vec2(1, 0), Vec2::Zero())}, ws), {0, 0.0, "inverse mass"});
    const std::string b =
        checkStopped(simulate({ball(Vec2(0, 0), Vec2(1, 0)), makeDynamicBody(Box{0, 0}, 1, Vec2(3, 0), 0, Vec2::Zero(), 0)}, ws),
                     {1, 0.0, "inverse moment of inertia"});
    impulse_tests::figure("non-finite: zero mass, a 0 x 0 box", kCriterion, a + "; " + b);
}

TEST_CASE("stability: non-finite: a lesson whose flight overflows is an error naming the body, not an answer") {
    // A ball at the loader's top speed, 1e9 m/s, bounces off a wall and then flies for the
    // lesson's duration of 1e300 s: x ~ -1e309 overflows. solveLesson must throw, naming the body.
    const std::string text =
        "title = \"overflow\"\nrestitution = 1.0\nduration = 1e300\n"
        "[[body]]\nname = \"bullet\"\nshape = \"circle\"\nradius = 0.05\nmass = 1.0\nposition = [-1.0, 0.0]\n"
        "velocity = [1e9, 0.0]\n"
        "[[body]]\nname = \"wall\"\nshape = \"box\"\nstatic = true\nsize = [0.1, 1.0]\nposition = [0.0, 0.0]\n";
    const Lesson lesson = parseLesson(text, "overflow.toml");
    std::string what;
    try {
        (void)solveLesson(lesson);
        FAIL("an overflowing lesson was solved");
    } catch (const LessonError& e) {
        what = e.what();
        CAPTURE(what);
        CHECK(e.key() == "body[1]");
        CHECK(e.where().line == 4);  // the first [[body]] header
        CHECK(what.find("\"bullet\"") != std::string::npos);
        CHECK(what.find("position") != std::string::npos);
        CHECK(what.find("inf") != std::string::npos);
    }
    impulse_tests::figure("non-finite: a lesson at 1e9 m/s for 1e300 s", "an error naming the body, never an answer",
                          what.substr(std::min(what.find("the position"), what.size())),
                          "NaN/inf in a definition trips an assert; setters check nothing: a NaN spin spreads in two steps");
}
