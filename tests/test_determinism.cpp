// Determinism (stability suite): same input, same bits, in one process, across processes, and
// against hashes stored here; and replay from a saved state.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lesson/inverse_question.hpp"
#include "lesson/lesson.hpp"
#include "physics/state_hash.hpp"
#include "run_process.hpp"
#include "stability_support.hpp"

using namespace impulse;
using impulse_tests::figure;

namespace {

const std::string kLessonsDir = IMPULSE_LESSONS_DIR;
const std::string kExe = IMPULSE_EXE;

// The final state's hash of every bundled lesson, as `impulse solve LESSON --state-hash` prints
// it. These are the one kind of expected value in the tests that the program itself produced:
// they assert "unchanged", not "right" (the other tests check the answers against closed forms).
// A change in the solver that moves any bit of any lesson's end state must be deliberate; then
// regenerate them with `scripts/state-hashes.sh` (it prints these lines) and say why in the
// commit.
const std::map<std::string, std::string> kStoredHashes = {
    // state-hashes: begin
    {"7.1-oblique-balls.toml", "24962e054a058910"},
    {"7.2-spinning-boxes.toml", "a7066046a7778ab6"},
    {"ball-dropped-on-floor.toml", "c928d7453be6a459"},
    {"ball-hits-a-stack.toml", "c7d64866aeb8afd0"},
    {"ball-on-wall.toml", "45493b2103d1bff6"},
    {"ball-rolls-into-wall.toml", "677ee1a572e05f44"},
    {"ball-strikes-hinged-rod.toml", "51fa0e45014ec35d"},
    {"ballistic-pendulum.toml", "fe2f76e6415c8b98"},
    {"bar-corner-hits-wall.toml", "6cb12d296f70b244"},
    {"billiard-break.toml", "37621816ec14d3e8"},
    {"box-dropped-on-corner.toml", "90eb99eb79a05cb1"},
    {"bullet-block-veritasium.toml", "5270a25ffede4b18"},
    {"bullet-in-pendulum-block.toml", "005dd803e42d2601"},
    {"bullet-into-disk-on-axle.toml", "b0c8284c90a3dd48"},
    {"bullet-into-door.toml", "6bd3cdc031baac61"},
    {"bullet-into-spinning-rod.toml", "22aee8c1f8e12c8a"},
    {"bullet-speed-from-rise.toml", "fe8d77ae5b8d1440"},
    {"centre-of-percussion.toml", "05e08758fac6bade"},
    {"cue-ball-forward-english.toml", "d433506d803b80f3"},
    {"cue-ball-rolls-at-once.toml", "0c7e4c66dac53ea8"},
    {"double-pendulum-struck.toml", "7dc5d303f1216a33"},
    {"dumbbell-struck.toml", "15fa921af0ec8686"},
    {"head-on-elastic-equal.toml", "bbe3904d3400591c"},
    {"head-on-elastic.toml", "4ff97aa90625318a"},
    {"head-on-inelastic-equal.toml", "401e40140b198959"},
    {"head-on-inelastic-unequal.toml", "c100c4d8dbff165a"},
    {"head-on-inelastic.toml", "e2d50cd4dd5db368"},
    {"hinged-rod-struck.toml", "2d84089a811a8bf2"},
    {"mixed-materials.toml", "9782385635fb2566"},
    {"newtons-cradle.toml", "e9ac2a96a22b7f82"},
    {"off-centre-hit.toml", "ac5dbcb5b1d1d101"},
    {"restitution-from-rebound.toml", "b719af797754f3a8"},
    {"ring-hits-step.toml", "742a9fa8203c605b"},
    {"spinning-ball-bounce.toml", "89895c07a3a6372d"},
    {"unknown-mass-rebound.toml", "5970a8fbdb5afb9f"},
    {"wheel-over-step-gyration.toml", "e0c1f8b4ecb2af0c"},
    {"wheel-over-step.toml", "0d50c003d4480ec6"},
    // state-hashes: end
};

std::string hex(std::uint64_t h) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string finalHash(const std::string& path) {
    // A lesson with a [find] question is solved with the value found, as `impulse solve` does.
    const SimulationResult r = solveLesson(lessonAnswered(loadLesson(path)));
    return hex(stateHash(r.keyframes.back().bodies));
}

std::vector<std::string> bundledLessons() {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(kLessonsDir))
        if (e.path().extension() == ".toml") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("stability: determinism: every bundled lesson's final state hash is the same twice in-process, in two processes, and equals the stored hash") {
    const auto files = bundledLessons();
    REQUIRE(files.size() >= 8);
    int same = 0;
    for (const std::string& file : files) {
        CAPTURE(file);
        const std::string path = kLessonsDir + "/" + file;
        const std::string first = finalHash(path), second = finalHash(path);
        CHECK(first == second);
        for (int run = 0; run < 2; ++run) {
            impulse_tests::RunOptions o;
            o.lessonsDir = kLessonsDir;
            const impulse_tests::RunResult r = impulse_tests::runProcess(kExe, {"solve", path, "--state-hash"}, o);
            CAPTURE(r.err);
            CHECK(r.code == 0);
            CHECK(r.out == first + "\n");
        }
        const auto stored = kStoredHashes.find(file);
        INFO("no stored hash for this lesson: add it with scripts/state-hashes.sh");
        REQUIRE(stored != kStoredHashes.end());
        CHECK(stored->second == first);
        same += stored->second == first;
    }
    CHECK(kStoredHashes.size() == files.size());  // no hash left for a lesson that is gone
    figure("determinism: every bundled lesson", "final-state hash equal in-process x2, in 2 processes, and to the stored one",
           std::to_string(same) + " of " + std::to_string(files.size()) + " lessons equal",
           "bitwise repeatable; creating bodies in another order changes the result");
}

namespace {

// Saving a state: every double written with %.17g, which round-trips any double exactly
// (17 significant digits identify a binary64 uniquely; strtod rounds correctly).
std::string saveState(const std::vector<Body>& bodies) {
    std::string text;
    char buf[256];
    for (const Body& b : bodies) {
        std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g %.17g %.17g\n", b.position.x(), b.position.y(), b.angle,
                      b.velocity.x(), b.velocity.y(), b.angularVelocity);
        text += buf;
    }
    return text;
}

// The bodies of `scene` with the state read back from saveState's text.
std::vector<Body> restoreState(std::vector<Body> scene, const std::string& text) {
    std::istringstream in(text);
    std::string line;
    for (Body& b : scene) {
        REQUIRE(std::getline(in, line));
        char* at = line.data();
        double x[6];
        for (double& v : x) v = std::strtod(at, &at);
        b.position = Vec2(x[0], x[1]);
        b.angle = x[2];
        b.velocity = Vec2(x[3], x[4]);
        b.angularVelocity = x[5];
    }
    return scene;
}

bool sameBits(const std::vector<Body>& a, const std::vector<Body>& b) { return stateHash(a) == stateHash(b); }

}  // namespace

TEST_CASE("stability: replay: a state saved between events round-trips bit-exactly and resumes bit-identically, and across the cut agrees to 1e-12") {
    // The dropped ball of lessons/ball-dropped-on-floor.toml (h0 = 2 m, e = 0.5, 4 s): impacts at
    // t1 = sqrt(2 h0 / g) = 0.6386 s and t1 (1 + 2 e) = 1.2771 s, so t = 0.9 s lies between two
    // events, in free flight. Promises, each checked:
    //  (1) the run stopped at 0.9 s is bit for bit the uninterrupted run's state at 0.9 s
    //      (where a run stops does not change its history);
    //  (2) the state saved with %.17g reads back to the same bits;
    //  (3) resuming from the file gives the same bits as resuming from memory, on every run;
    //  (4) across the cut the resumed run agrees with the uninterrupted one to 1e-12 (s, m, m/s),
    //      not to the bit: the exact solver's flight is a closed form from the last event, and
    //      x0 + v a + g a^2/2 followed by a flight of b rounds differently from one flight of a + b.
    const Lesson lesson = loadLesson(kLessonsDir + "/ball-dropped-on-floor.toml");
    const double cut = 0.9, end = *lesson.settings.duration;
    const double t1 = std::sqrt(2 * 2.0 / 9.81);
    REQUIRE(t1 < cut);
    REQUIRE(t1 * (1 + 2 * 0.5) > cut);
    const SimulationResult whole = simulate(lesson.bodies, lesson.settings);

    WorldSettings first = lesson.settings;
    first.duration = cut;
    const SimulationResult toCut = simulate(lesson.bodies, first);
    REQUIRE(toCut.collisions.size() == 1);
    const std::vector<Body>& atCut = toCut.keyframes.back().bodies;
    CHECK(sameBits(atCut, stateAt(whole, cut)));  // (1)

    const std::string saved = saveState(atCut);
    const std::vector<Body> restored = restoreState(lesson.bodies, saved);
    CHECK(sameBits(restored, atCut));  // (2)

    WorldSettings rest = lesson.settings;
    rest.duration = end - cut;
    const SimulationResult fromFile = simulate(restored, rest), again = simulate(restoreState(lesson.bodies, saved), rest);
    const SimulationResult fromMemory = simulate(atCut, rest);
    CHECK(sameBits(fromFile.keyframes.back().bodies, fromMemory.keyframes.back().bodies));  // (3)
    CHECK(sameBits(fromFile.keyframes.back().bodies, again.keyframes.back().bodies));
    const bool bitIdentical = sameBits(atCut, stateAt(whole, cut)) && sameBits(restored, atCut) &&
                              sameBits(fromFile.keyframes.back().bodies, fromMemory.keyframes.back().bodies) &&
                              sameBits(fromFile.keyframes.back().bodies, again.keyframes.back().bodies);

    // (4): the same impacts at the same instants, and the same end.
    REQUIRE(fromFile.collisions.size() + 1 == whole.collisions.size());
    double worst = 0;
    for (size_t k = 0; k < fromFile.collisions.size(); ++k) {
        const double dt = std::abs(cut + fromFile.collisions[k].time - whole.collisions[k + 1].time);
        CHECK(dt <= 1e-12);
        worst = std::max(worst, dt);
    }
    const Body& a = fromFile.keyframes.back().bodies[0];
    const Body& b = whole.keyframes.back().bodies[0];
    CHECK((a.position - b.position).norm() <= 1e-12);
    CHECK((a.velocity - b.velocity).norm() <= 1e-12);
    worst = std::max({worst, (a.position - b.position).norm(), (a.velocity - b.velocity).norm()});
    figure("replay from a state saved between events (%.17g)", "save/load and resume bit-identical; across the cut 1e-12",
           std::string(bitIdentical ? "bit-identical" : "NOT bit-identical") + "; across the cut " + impulse_tests::sci(worst),
           "");
}
