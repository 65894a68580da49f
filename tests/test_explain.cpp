// The worked solution formats the solver's trace; it must never recompute physics.
#include <doctest/doctest.h>

#include "explain/json_report.hpp"
#include "explain/solution_steps.hpp"

using namespace impulse;

namespace {
const std::string kDir = IMPULSE_LESSONS_DIR;

std::string textOf(const std::string& file) {
    const Lesson lesson = loadLesson(kDir + "/" + file);
    return solutionText(workedSolution(lesson, solveLesson(lesson)));
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("the explanation prints the trace it is given, not numbers of its own") {
    // A hand-made trace with values no solver would produce for these bodies: if the text
    // recomputed anything, it would print the physical values instead of these markers.
    const Lesson lesson = loadLesson(kDir + "/7.2-spinning-boxes.toml");
    SimulationResult r = solveLesson(lesson);
    CollisionRecord& c = r.collisions[0];
    c.points[0].numerator = -123.4;
    c.points[0].angular1 = 0.7777;
    c.points[0].j = -55.55;
    c.after[1].angularVelocity = 42.42;
    const std::string text = solutionText(workedSolution(lesson, r));
    CHECK(has(text, "-123.4 m/s"));
    CHECK(has(text, "0.7777"));
    CHECK(has(text, "= -55.55 N s"));
    CHECK(has(text, "w2+ = w2- - I2^-1 (r2 x j n) = 42.42 rad/s"));
    CHECK_FALSE(has(text, "-10.78"));
}

TEST_CASE("7.1 text: both methods with the sheet's numbers, and nothing about rotation or friction") {
    const std::string t = textOf("7.1-oblique-balls.toml");
    CHECK(has(t, "n = (0.866, 0.5)"));
    CHECK(has(t, "p = (-0.5, 0.866)"));
    CHECK(has(t, "method 1: the local frame"));
    CHECK(has(t, "v1n+ = 2.165 m/s"));
    CHECK(has(t, "v2n+ = 6.495 m/s"));
    CHECK(has(t, "v1+ = v1- + j n / m1 = (4.375, -3.248) m/s"));
    CHECK(has(t, "v2+ = v2- - j n / m2 = (5.625, 3.248) m/s"));
    CHECK(has(t, "both methods agree"));
    // A frictionless two-ball exercise: no friction, no inertia, no arms.
    CHECK_FALSE(has(t, "friction ="));
    CHECK_FALSE(has(t, "mu"));
    CHECK_FALSE(has(t, "I1"));
    CHECK_FALSE(has(t, "inertia"));
    CHECK_FALSE(has(t, "r1 ="));
    CHECK_FALSE(has(t, "w1"));
}

TEST_CASE("7.2 text: arms, point velocities, each denominator term, and the results") {
    const std::string t = textOf("7.2-spinning-boxes.toml");
    CHECK(has(t, "r1 = (1, -0.5) m,  r2 = (-1.414, 0) m"));
    CHECK(has(t, "= (10, 0) m/s"));
    CHECK(has(t, "= (-7.071, 0) m/s"));
    CHECK(has(t, "= 1 + 1 + 0.375 + 0 = 2.375 1/kg"));
    CHECK(has(t, "j = -25.61 / 2.375 = -10.78 N s"));
    CHECK(has(t, "w1+ = w1- + I1^-1 (r1 x j n) = -8.086 rad/s"));
    CHECK(has(t, "(3.711, 7.071) m/s"));
    CHECK(has(t, "Measured restitution at the contact: -(-8.536) / 17.07 = 0.5"));
    CHECK_FALSE(has(t, "method 1"));  // the local-frame method is for two balls only
}

TEST_CASE("the JSON report follows the documented shape and sign convention") {
    const Lesson lesson = loadLesson(kDir + "/7.1-oblique-balls.toml");
    const auto j = jsonReport(lesson, solveLesson(lesson));
    CHECK(j["title"] == lesson.title);
    REQUIRE(j["collisions"].size() == 1);
    const auto& c = j["collisions"][0];
    CHECK(c["bodies"][0] == "ball 1");
    CHECK(c["bodies"][1] == "ball 2");
    const double j0 = c["impulse"];
    CHECK(j0 == doctest::Approx(-7.5 * std::cos(M_PI / 6)).epsilon(1e-12));
    // The first named body receives +impulse * normal.
    const double v1x = c["after"][0]["velocity"][0], v1x0 = c["before"][0]["velocity"][0];
    const double nx = c["normal"][0];
    CHECK(v1x - v1x0 == doctest::Approx(j0 * nx).epsilon(1e-12));
    CHECK(c["before"][1]["name"] == "ball 2");
    CHECK(c["audit"]["conserved"] == true);
}
