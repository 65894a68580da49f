// The command line, run as a user runs it: the impulse binary in a child process, with its
// exit code, standard output and standard error captured separately.
//
// Bad lessons live in tests/data/bad/, one mistake per file. The expected line and column of
// every message are counted from those files by hand (and each test also checks that the line
// it names really holds the mistake, so an edit to a data file cannot silently shift them).
// Expected numbers of the worked solutions come from the exercise sheet or closed forms.
#include <doctest/doctest.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_process.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kExe = IMPULSE_EXE;
const std::string kLessonsDir = IMPULSE_LESSONS_DIR;
const std::string kBadDir = IMPULSE_BAD_DIR;
// The project's source folder: `solve lessons/...` is run from there, as the sheet says.
const std::string kSourceDir = fs::path(kLessonsDir).parent_path().string();

using impulse_tests::RunOptions;
using impulse_tests::RunResult;

// The bundled lessons are the child's IMPULSE_LESSONS_DIR unless a test says otherwise.
RunOptions cliOptions() {
    RunOptions o;
    o.lessonsDir = kLessonsDir;
    return o;
}

RunOptions inDir(const std::string& cwd) {
    RunOptions o = cliOptions();
    o.cwd = cwd;
    return o;
}

RunOptions withInput(const std::string& input) {
    RunOptions o = cliOptions();
    o.input = input;
    o.timeoutSeconds = 20;
    return o;
}

RunOptions withLessonsDir(std::optional<std::string> dir) {
    RunOptions o;
    o.lessonsDir = std::move(dir);
    return o;
}

RunResult runImpulse(const std::vector<std::string>& args, const RunOptions& opt = cliOptions()) {
    return impulse_tests::runProcess(kExe, args, opt);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

size_t countOf(const std::string& text, const std::string& part) {
    size_t n = 0;
    for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Line `n` (1-based) of a file, "" past the end.
std::string lineOf(const std::string& path, int n) {
    std::istringstream in(readText(path));
    std::string line;
    for (int i = 1; std::getline(in, line); ++i)
        if (i == n) return line;
    return "";
}

// The title of a lesson file, read with a regular expression (the tests do not link TOML).
std::string titleOf(const std::string& path) {
    static const std::regex re(R"re(^title\s*=\s*"([^"]*)")re", std::regex::multiline);
    std::smatch m;
    const std::string text = readText(path);
    return std::regex_search(text, m, re) ? m[1].str() : "";
}

// A line of `impulse lessons`: "  FILE", the padding that aligns the titles, then `rest`.
bool listsLesson(const std::string& out, const std::string& file, const std::string& rest) {
    size_t at = 0;
    while ((at = out.find("  " + file + " ", at)) != std::string::npos) {
        if (at == 0 || out[at - 1] == '\n') {
            size_t k = at + 2 + file.size();
            while (k < out.size() && out[k] == ' ') ++k;
            if (out.compare(k, rest.size(), rest) == 0) return true;
        }
        ++at;
    }
    return false;
}

std::vector<std::string> bundledLessonFiles() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(kLessonsDir))
        if (e.path().extension() == ".toml") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

// What a bad lesson must produce: "FILE:LINE:COL: error: KEY: message" on standard error.
struct Expected {
    std::string file;                // in tests/data/bad, given as a relative name from that folder
    int line = 0;                    // 0: the message names no line (nor column)
    int column = 0;                  // checked whenever line > 0
    std::string lineText;            // what line `line` of the file holds (checks the test data)
    std::string key;                 // key path; empty: none
    std::vector<std::string> words;  // must all appear in the message
};

std::string expectedPrefix(const Expected& x) {
    std::string p = x.file;
    // Appended piece by piece: "literal" + std::string trips GCC 12's false -Wrestrict (PR 105329).
    if (x.line > 0) p.append(":").append(std::to_string(x.line)).append(":").append(std::to_string(x.column));
    p += ": error: ";
    if (!x.key.empty()) p += x.key + ": ";
    return p;
}

// Runs `impulse solve FILE` in tests/data/bad and checks the message; `validate FILE` and
// `step FILE` must fail the same way.
void checkBadLesson(const Expected& x) {
    CAPTURE(x.file);
    if (x.line > 0) {
        INFO("line " << x.line << " of the test data file should hold: " << x.lineText);
        REQUIRE(contains(lineOf(kBadDir + "/" + x.file, x.line), x.lineText));
    }
    const RunResult r = runImpulse({"solve", x.file}, inDir(kBadDir));
    CAPTURE(r.err);
    CHECK_FALSE(r.signalled);
    CHECK(r.code == 1);
    CHECK(r.out.empty());
    const std::string prefix = expectedPrefix(x);
    CAPTURE(prefix);
    CHECK(r.err.rfind(prefix, 0) == 0);
    for (const auto& w : x.words) {
        CAPTURE(w);
        CHECK(contains(r.err, w));
    }
    CHECK(countOf(r.err, "\n") == 1);  // one message, one line
    CHECK((!r.err.empty() && r.err.back() == '\n'));

    const RunResult v = runImpulse({"validate", x.file}, inDir(kBadDir));
    CHECK(v.code == 1);
    CHECK(v.out.empty());
    CHECK(v.err == r.err);

    const RunResult st = runImpulse({"step", x.file}, inDir(kBadDir));
    CHECK(st.code == 1);
    CHECK(st.out.empty());
    CHECK(st.err == r.err);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Bad lessons: exit code 1 and a message naming file, line, column, key and what is wrong.

TEST_CASE("cli: bad lesson: TOML syntax error names line and column") {
    // "mass = 1.0 kg": the stray 'k' is column 12.
    checkBadLesson({"syntax-error.toml", 8, 12, "mass = 1.0 kg", "", {"TOML syntax"}});
}

TEST_CASE("cli: bad lesson: missing title") {
    checkBadLesson({"missing-title.toml", 1, 1, "", "title", {"missing required key 'title'"}});
}

TEST_CASE("cli: bad lesson: missing body name points at the [[body]] header") {
    checkBadLesson({"missing-name.toml", 12, 1, "[[body]]", "body[2].name", {"missing required key 'name'"}});
}

TEST_CASE("cli: bad lesson: missing shape") {
    checkBadLesson({"missing-shape.toml", 12, 1, "[[body]]", "body[2].shape",
                    {"missing required key 'shape'", "\"circle\", \"box\" or \"polygon\"", "right ball"}});
}

TEST_CASE("cli: bad lesson: missing radius of a circle") {
    checkBadLesson({"missing-radius.toml", 12, 1, "[[body]]", "body[2].radius",
                    {"missing required key 'radius'", "circle", "right ball"}});
}

TEST_CASE("cli: bad lesson: missing size of a box") {
    checkBadLesson({"missing-size.toml", 12, 1, "[[body]]", "body[2].size",
                    {"missing required key 'size'", "box", "crate"}});
}

TEST_CASE("cli: bad lesson: missing mass of a dynamic body suggests static = true") {
    checkBadLesson({"missing-mass.toml", 12, 1, "[[body]]", "body[2].mass",
                    {"missing required key 'mass'", "static = true", "right ball"}});
}

TEST_CASE("cli: bad lesson: missing position") {
    checkBadLesson({"missing-position.toml", 12, 1, "[[body]]", "body[2].position",
                    {"missing required key 'position'", "right ball"}});
}

TEST_CASE("cli: bad lesson: unknown top-level key with a suggestion") {
    checkBadLesson({"unknown-top-key.toml", 3, 15, "restitutoin = 0.5", "restitutoin",
                    {"unknown key 'restitutoin'", "did you mean 'restitution'?"}});
}

TEST_CASE("cli: bad lesson: unknown body key with a suggestion") {
    checkBadLesson({"unknown-body-key.toml", 18, 11, "velocty = [-1.0, 0.0]", "body[2].velocty",
                    {"unknown key 'velocty'", "did you mean 'velocity'?", "right ball"}});
}

TEST_CASE("cli: bad lesson: a string where a number belongs") {
    checkBadLesson({"type-string-for-number.toml", 8, 8, "mass = \"2.0\"", "body[1].mass",
                    {"expected a number", "kg", "found a string", "left ball"}});
}

TEST_CASE("cli: bad lesson: a number where a string belongs") {
    checkBadLesson({"type-number-for-string.toml", 13, 8, "name = 2", "body[2].name",
                    {"expected a string", "found an integer"}});
}

TEST_CASE("cli: bad lesson: a boolean where a number belongs") {
    checkBadLesson({"type-bool-for-number.toml", 7, 10, "radius = true", "body[1].radius",
                    {"expected a number", "found true/false", "left ball"}});
}

TEST_CASE("cli: bad lesson: a string where a boolean belongs") {
    checkBadLesson({"type-string-for-bool.toml", 15, 10, "static = \"yes\"", "body[2].static",
                    {"expected true or false", "found a string", "wall"}});
}

TEST_CASE("cli: bad lesson: nan") {
    checkBadLesson({"nan-mass.toml", 16, 8, "mass = nan", "body[2].mass", {"finite", "nan", "right ball"}});
}

TEST_CASE("cli: bad lesson: inf") {
    checkBadLesson({"inf-radius.toml", 7, 10, "radius = inf", "body[1].radius", {"finite", "inf", "left ball"}});
}

TEST_CASE("cli: bad lesson: -inf inside an array points at the element") {
    // "velocity = [-inf, 0.0]": the element -inf starts at column 13.
    checkBadLesson({"inf-velocity.toml", 18, 13, "velocity = [-inf, 0.0]", "body[2].velocity",
                    {"finite", "-inf", "right ball"}});
}

TEST_CASE("cli: bad lesson: mass 0") {
    checkBadLesson({"mass-zero.toml", 8, 8, "mass = 0.0", "body[1].mass",
                    {"greater than 0 kg", "found 0", "left ball"}});
}

TEST_CASE("cli: bad lesson: negative mass") {
    checkBadLesson({"mass-negative.toml", 16, 8, "mass = -2.5", "body[2].mass",
                    {"greater than 0 kg", "found -2.5", "right ball"}});
}

TEST_CASE("cli: bad lesson: radius 0") {
    checkBadLesson({"radius-zero.toml", 7, 10, "radius = 0", "body[1].radius",
                    {"greater than 0 m", "found 0", "left ball"}});
}

TEST_CASE("cli: bad lesson: negative radius") {
    checkBadLesson({"radius-negative.toml", 15, 10, "radius = -0.25", "body[2].radius",
                    {"greater than 0 m", "found -0.25", "right ball"}});
}

TEST_CASE("cli: bad lesson: box height 0") {
    checkBadLesson({"size-zero.toml", 15, 8, "size = [1.0, 0.0]", "body[2].size",
                    {"greater than 0 m", "[1, 0]", "crate"}});
}

TEST_CASE("cli: bad lesson: negative box width") {
    checkBadLesson({"size-negative.toml", 15, 8, "size = [-1.5, 1.0]", "body[2].size",
                    {"greater than 0 m", "[-1.5, 1]", "crate"}});
}

TEST_CASE("cli: bad lesson: restitution below 0") {
    checkBadLesson({"restitution-negative.toml", 3, 15, "restitution = -0.1", "restitution",
                    {"between 0 and 1", "found -0.1"}});
}

TEST_CASE("cli: bad lesson: restitution above 1") {
    checkBadLesson({"restitution-too-big.toml", 4, 15, "restitution = 1.5", "restitution",
                    {"between 0 and 1", "found 1.5"}});
}

TEST_CASE("cli: bad lesson: duplicate body names name the earlier body's line") {
    // The third body (line 19) reuses the name of the first, whose [[body]] is on line 4.
    checkBadLesson({"duplicate-name.toml", 20, 8, "name = \"ball\"", "body[3].name",
                    {"duplicate body name \"ball\"", "body[1]", "line 4"}});
    CHECK(lineOf(kBadDir + "/duplicate-name.toml", 4) == "[[body]]");
}

TEST_CASE("cli: bad lesson: unknown shape with a suggestion") {
    checkBadLesson({"unknown-shape.toml", 14, 9, "shape = \"cirle\"", "body[2].shape",
                    {"unknown shape \"cirle\"", "did you mean \"circle\"?", "right ball"}});
}

TEST_CASE("cli: bad lesson: zero or negative inertia") {
    checkBadLesson({"inertia-zero.toml", 17, 11, "inertia = 0.0", "body[2].inertia",
                    {"must be greater than 0 kg m^2", "found 0", "wheel"}});
    checkBadLesson({"inertia-negative.toml", 17, 11, "inertia = -2", "body[2].inertia",
                    {"must be greater than 0 kg m^2", "found -2"}});
}

TEST_CASE("cli: bad lesson: unknown inertia name with a suggestion") {
    checkBadLesson({"inertia-unknown.toml", 17, 11, "inertia = \"solid-sphre\"", "body[2].inertia",
                    {"unknown inertia \"solid-sphre\"", "did you mean \"solid-sphere\"?", "\"thin-rod\"", "sphere"}});
}

TEST_CASE("cli: bad lesson: an inertia name that does not fit the shape") {
    checkBadLesson({"inertia-wrong-shape.toml", 17, 11, "inertia = \"thin-rod\"", "body[2].inertia",
                    {"\"thin-rod\" does not fit a circle", "\"solid-sphere\""}});
}

TEST_CASE("cli: bad lesson: a polygon needs 3 to 16 vertices") {
    checkBadLesson({"polygon-two-vertices.toml", 15, 12, "vertices = [[0.0, 0.0], [1.0, 0.0]]", "body[2].vertices",
                    {"3 to 16 vertices", "found 2", "wedge"}});
    checkBadLesson({"polygon-seventeen-vertices.toml", 15, 12, "vertices = [[1.0, 0.0],", "body[2].vertices",
                    {"3 to 16 vertices", "found 17"}});
}

TEST_CASE("cli: bad lesson: a concave polygon names the vertex, a self-crossing one the edges and where") {
    // Column 49 is the fourth vertex, [0.5, 1.0].
    checkBadLesson({"polygon-concave.toml", 15, 49, "[0.5, 1.0]]", "body[2].vertices",
                    {"concave at vertex 4 (0.5, 1)", "convex", "arrow"}});
    // Column 37 is the third vertex, where the crossing edge starts.
    checkBadLesson({"polygon-self-crossing.toml", 15, 37, "[2.0, 0.0]", "body[2].vertices",
                    {"crosses itself", "vertex 1 to vertex 2", "vertex 3 to vertex 4", "at (1, 1)"}});
}

TEST_CASE("cli: bad lesson: vertices on a circle") {
    checkBadLesson({"vertices-on-circle.toml", 16, 12, "vertices = [[0.0, 0.0]", "body[2].vertices",
                    {"'vertices' is for polygons", "a circle takes 'radius'", "right ball"}});
}

TEST_CASE("cli: bad lesson: position with 3 numbers") {
    checkBadLesson({"position-three.toml", 9, 12, "position = [-1.0, 0.0, 0.0]", "body[1].position",
                    {"expected 2 numbers", "found 3", "left ball"}});
}

TEST_CASE("cli: bad lesson: velocity with 1 number") {
    checkBadLesson({"velocity-one.toml", 18, 12, "velocity = [-1.0]", "body[2].velocity",
                    {"expected 2 numbers", "found 1", "right ball"}});
}

TEST_CASE("cli: bad lesson: empty file") {
    REQUIRE(fs::file_size(kBadDir + "/empty.toml") == 0);
    checkBadLesson({"empty.toml", 0, 0, "", "", {"empty"}});
}

TEST_CASE("cli: bad lesson: whitespace-only file") {
    const std::string text = readText(kBadDir + "/whitespace.toml");
    REQUIRE(!text.empty());
    REQUIRE(text.find_first_not_of(" \t\n") == std::string::npos);
    checkBadLesson({"whitespace.toml", 0, 0, "", "", {"empty"}});
}

TEST_CASE("cli: bad lesson: missing file") {
    REQUIRE_FALSE(fs::exists(kBadDir + "/no-such-lesson.toml"));
    checkBadLesson({"no-such-lesson.toml", 0, 0, "", "", {"cannot open", "No such file"}});
}

TEST_CASE("cli: bad lesson: bodies overlapping at the start name both bodies and the depth") {
    // Radii 1 + 1, centres 1.5 m apart: depth 0.5 m.
    checkBadLesson({"overlap.toml", 17, 12, "position = [1.5, 0.0]", "body[2].position",
                    {"\"ball A\"", "\"ball B\"", "overlap by 0.5 m"}});
}

TEST_CASE("cli: bad lesson: balls moving apart never collide") {
    checkBadLesson({"moving-apart.toml", 0, 0, "", "", {"nothing ever collides"}});
}

TEST_CASE("cli: bad lesson: a duration too short for the collision") {
    // The message points at the duration, the thing to change ("duration = 0.25": column 12).
    checkBadLesson({"duration-too-short.toml", 3, 12, "duration = 0.25", "duration",
                    {"nothing ever collides", "duration of 0.25 s"}});
}

TEST_CASE("cli: bad lesson: a single body") {
    checkBadLesson({"single-body.toml", 4, 1, "[[body]]", "body", {"only one body", "at least two"}});
}

TEST_CASE("cli: bad lesson: a static body with a mass") {
    checkBadLesson({"static-mass.toml", 17, 8, "mass = 100.0", "body[2].mass", {"static", "mass", "wall"}});
}

TEST_CASE("cli: bad lesson: a static body with a velocity") {
    checkBadLesson({"static-velocity.toml", 18, 12, "velocity = [-1.0, 0.0]", "body[2].velocity",
                    {"static body never moves", "wall"}});
}

TEST_CASE("cli: bad lesson: duration 0") {
    checkBadLesson({"duration-zero.toml", 3, 12, "duration = 0.0", "duration", {"greater than 0 s", "found 0"}});
}

TEST_CASE("cli: bad lesson: negative duration") {
    checkBadLesson({"duration-negative.toml", 4, 12, "duration = -2", "duration", {"greater than 0 s", "found -2"}});
}

TEST_CASE("cli: bad lesson: negative friction") {
    checkBadLesson({"friction-negative.toml", 3, 12, "friction = -0.2", "friction", {"0 or more", "found -0.2"}});
}

TEST_CASE("cli: bad lesson: gravity with 3 numbers") {
    checkBadLesson({"gravity-length.toml", 3, 11, "gravity = [0.0, -9.81, 0.0]", "gravity",
                    {"expected 2 numbers", "found 3"}});
}

TEST_CASE("cli: bad lesson: a folder given as the lesson file is not called empty") {
    // `impulse solve .` in tests/data/bad: the argument exists, but it is a folder.
    const RunResult r = runImpulse({"solve", "."}, inDir(kBadDir));
    CAPTURE(r.err);
    CHECK_FALSE(r.signalled);
    CHECK(r.code == 1);
    CHECK(r.err.rfind(".: error: ", 0) == 0);
    CHECK(contains(r.err, "directory"));
    CHECK_FALSE(contains(r.err, "empty"));
}

TEST_CASE("cli: bad lesson: an ambiguous bundled-lesson name lists the candidates") {
    // "7" is the start of both 7.1-oblique-balls.toml and 7.2-spinning-boxes.toml.
    const RunResult r = runImpulse({"solve", "7"}, inDir(kBadDir));
    CAPTURE(r.err);
    CHECK(r.code == 1);
    CHECK(contains(r.err, "7.1-oblique-balls.toml"));
    CHECK(contains(r.err, "7.2-spinning-boxes.toml"));
}

TEST_CASE("cli: every file in tests/data/bad is rejected by validate") {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(kBadDir))
        if (e.path().extension() == ".toml") files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 40);
    std::vector<std::string> args = {"validate"};
    args.insert(args.end(), files.begin(), files.end());
    const RunResult r = runImpulse(args, inDir(kBadDir));
    CAPTURE(r.out);
    CHECK(r.code == 1);
    CHECK(r.out.empty());
    CHECK(countOf(r.err, "\n") == files.size());
    for (const auto& f : files) {
        CAPTURE(f);
        CHECK(contains(r.err, f + ":"));
    }
}

// ---------------------------------------------------------------------------------------------
// solve

TEST_CASE("cli: solve 7.1 prints the sheet's velocities") {
    const RunResult r = runImpulse({"solve", "7.1"});
    CAPTURE(r.err);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(contains(r.out, "Exercise 7.1"));
    CHECK(contains(r.out, "(4.375, -3.248)"));
    CHECK(contains(r.out, "(5.625, 3.248)"));
}

TEST_CASE("cli: solve lessons/7.2-spinning-boxes.toml prints the sheet's numbers") {
    const RunResult r = runImpulse({"solve", "lessons/7.2-spinning-boxes.toml"}, inDir(kSourceDir));
    CAPTURE(r.err);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(contains(r.out, "Exercise 7.2"));
    for (const char* number : {"-10.78", "-0.7817", "-8.086", "3.711", "7.071"}) {
        CAPTURE(number);
        CHECK(contains(r.out, number));
    }
}

TEST_CASE("cli: solve 7.1 --json matches the closed form") {
    const RunResult r = runImpulse({"solve", "7.1", "--json"});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    CHECK(r.err.empty());
    nlohmann::json doc;
    REQUIRE_NOTHROW(doc = nlohmann::json::parse(r.out));
    CHECK(doc["title"] == "Exercise 7.1: oblique collision of two balls");
    REQUIRE(doc["collisions"].is_array());
    REQUIRE(doc["collisions"].size() == 1);
    const auto& c = doc["collisions"][0];
    const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
    CHECK(c["time"].get<double>() == 0.0);  // the balls touch at the start
    CHECK(c["bodies"] == nlohmann::json::array({"ball 1", "ball 2"}));
    // Radius 1: the contact point is 1 m from ball 1's centre along the normal.
    REQUIRE(c["point"].size() == 2);
    CHECK(c["point"][0].get<double>() == doctest::Approx(c30).epsilon(1e-12));
    CHECK(c["point"][1].get<double>() == doctest::Approx(s30).epsilon(1e-12));
    REQUIRE(c["normal"].size() == 2);
    CHECK(std::abs(c["normal"][0].get<double>() - c30) < 1e-12);
    CHECK(std::abs(c["normal"][1].get<double>() - s30) < 1e-12);
    // j = -(1 + e) (v1 - v2).n / (1/m1 + 1/m2) = -1.5 * 10 cos 30 / 2.
    CHECK(std::abs(c["impulse"].get<double>() - (-7.5 * c30)) < 1e-12);

    REQUIRE(c["before"].size() == 2);
    REQUIRE(c["after"].size() == 2);
    for (const char* when : {"before", "after"}) {
        CAPTURE(when);
        CHECK(c[when][0]["name"] == "ball 1");
        CHECK(c[when][1]["name"] == "ball 2");
        for (int k = 0; k < 2; ++k) {
            CHECK(c[when][k]["velocity"].size() == 2);
            CHECK(c[when][k]["angular_velocity"].get<double>() == 0.0);
        }
    }
    CHECK(c["before"][0]["velocity"] == nlohmann::json::array({10.0, 0.0}));
    CHECK(c["before"][1]["velocity"] == nlohmann::json::array({0.0, 0.0}));
    // v1+ = v1- + j n / m1, v2+ = v2- - j n / m2.
    const double j = -7.5 * c30;
    CHECK(c["after"][0]["velocity"][0].get<double>() == doctest::Approx(10 + j * c30).epsilon(1e-12));
    CHECK(c["after"][0]["velocity"][1].get<double>() == doctest::Approx(j * s30).epsilon(1e-12));
    CHECK(c["after"][1]["velocity"][0].get<double>() == doctest::Approx(-j * c30).epsilon(1e-12));
    CHECK(c["after"][1]["velocity"][1].get<double>() == doctest::Approx(-j * s30).epsilon(1e-12));
    CHECK(c["after"][0]["velocity"][0].get<double>() == doctest::Approx(4.375).epsilon(1e-12));
    CHECK(c["after"][1]["velocity"][0].get<double>() == doctest::Approx(5.625).epsilon(1e-12));
}

TEST_CASE("cli: solve 7.2 --json has the sheet's numbers") {
    const RunResult r = runImpulse({"solve", "lessons/7.2-spinning-boxes.toml", "--json"}, inDir(kSourceDir));
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    nlohmann::json j;
    REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));
    CHECK(j["title"] == "Exercise 7.2: a spinning box hits a box at a corner");
    REQUIRE(j["collisions"].size() == 1);
    const auto& c = j["collisions"][0];
    CHECK(c["time"].get<double>() == 0.0);
    CHECK(c["bodies"] == nlohmann::json::array({"box 1", "box 2"}));
    CHECK(c["point"][0].get<double>() == doctest::Approx(1.0).epsilon(1e-9));
    CHECK(c["point"][1].get<double>() == doctest::Approx(-0.5).epsilon(1e-9));
    CHECK(c["normal"][0].get<double>() == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(c["normal"][1].get<double>()) < 1e-12);
    CHECK(c["impulse"].get<double>() == doctest::Approx(-10.78).epsilon(1e-3));
    REQUIRE(c["after"].size() == 2);
    CHECK(c["after"][0]["name"] == "box 1");
    CHECK(c["after"][0]["velocity"][0].get<double>() == doctest::Approx(-0.7817).epsilon(1e-3));
    CHECK(c["after"][0]["angular_velocity"].get<double>() == doctest::Approx(-8.086).epsilon(1e-3));
    CHECK(c["after"][1]["name"] == "box 2");
    CHECK(c["after"][1]["velocity"][0].get<double>() == doctest::Approx(3.711).epsilon(1e-3));
    CHECK(c["after"][1]["velocity"][1].get<double>() == doctest::Approx(7.071).epsilon(1e-3));
    CHECK(c["before"][1]["angular_velocity"].get<double>() == doctest::Approx(5.0));
}

// ---------------------------------------------------------------------------------------------
// step

namespace {
// Positions of each "Step i/N:" header, in order of appearance.
std::vector<std::pair<int, int>> stepHeaders(const std::string& out) {
    static const std::regex re(R"(\nStep (\d+)/(\d+): )");
    std::vector<std::pair<int, int>> steps;
    for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it)
        steps.emplace_back(std::stoi((*it)[1]), std::stoi((*it)[2]));
    return steps;
}
}  // namespace

TEST_CASE("cli: step with standard input not a terminal prints every step and exits") {
    for (const char* lesson : {"7.1", "7.2"}) {
        CAPTURE(lesson);
        const RunResult r = runImpulse({"step", lesson});  // stdin: /dev/null
        CAPTURE(r.err);
        CHECK_FALSE(r.timedOut);
        CHECK(r.code == 0);
        CHECK(r.err.empty());
        const auto steps = stepHeaders(r.out);
        REQUIRE(steps.size() >= 2);
        const int n = steps.front().second;
        CHECK(int(steps.size()) == n);
        for (int i = 0; i < int(steps.size()); ++i) {
            CHECK(steps[i].first == i + 1);
            CHECK(steps[i].second == n);
        }
        CHECK(contains(r.out, "Step " + std::to_string(n) + "/" + std::to_string(n) + ":"));
        CHECK_FALSE(contains(r.out, "[q] quit"));  // no prompt without a terminal
    }
}

TEST_CASE("cli: step --interactive: next, back, quit") {
    const RunResult r = runImpulse({"step", "--interactive", "7.1"}, withInput("n\nb\nq\n"));
    CAPTURE(r.out);
    CAPTURE(r.err);
    CHECK_FALSE(r.timedOut);
    CHECK(r.code == 0);
    const auto steps = stepHeaders(r.out);
    REQUIRE(steps.size() == 3);
    CHECK(steps[0].first == 1);
    CHECK(steps[1].first == 2);
    CHECK(steps[2].first == 1);
    CHECK(steps[0].second > 2);  // there was more to see: q stopped it
    CHECK(countOf(r.out, "[q] quit") == 3);  // asked after each shown step
}

TEST_CASE("cli: step --interactive at the end of input stops") {
    const RunResult r = runImpulse({"step", "--interactive", "7.1"}, withInput(""));
    CHECK_FALSE(r.timedOut);
    CHECK(r.code == 0);
    CHECK(stepHeaders(r.out).size() == 1);
}

// ---------------------------------------------------------------------------------------------
// validate and lessons

TEST_CASE("cli: validate accepts every bundled lesson") {
    const auto files = bundledLessonFiles();
    REQUIRE(files.size() >= 8);
    std::vector<std::string> args = {"validate"};
    args.insert(args.end(), files.begin(), files.end());
    const RunResult r = runImpulse(args);
    CAPTURE(r.err);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(countOf(r.out, ": ok: ") == files.size());
    for (const auto& f : files) {
        CAPTURE(f);
        CHECK(contains(r.out, f + ": ok: \"" + titleOf(f) + "\""));
    }
}

TEST_CASE("cli: validate on good and bad lessons exits 1 and reports only the bad ones on stderr") {
    const std::string good1 = kLessonsDir + "/7.1-oblique-balls.toml";
    const std::string good2 = kLessonsDir + "/head-on-elastic.toml";
    const std::string bad1 = kBadDir + "/mass-zero.toml";
    const std::string bad2 = kBadDir + "/syntax-error.toml";
    const RunResult r = runImpulse({"validate", good1, bad1, good2, bad2});
    CAPTURE(r.out);
    CAPTURE(r.err);
    CHECK(r.code == 1);
    CHECK(contains(r.out, good1 + ": ok: "));
    CHECK(contains(r.out, good2 + ": ok: "));
    CHECK_FALSE(contains(r.out, "mass-zero"));
    CHECK_FALSE(contains(r.out, "syntax-error"));
    CHECK(contains(r.err, bad1 + ":8:8: error: body[1].mass: "));
    CHECK(contains(r.err, bad2 + ":8:12: error: "));
    CHECK(countOf(r.err, "\n") == 2);
    CHECK_FALSE(contains(r.err, "oblique"));
    CHECK_FALSE(contains(r.err, "head-on"));
}

TEST_CASE("cli: lessons lists every bundled lesson with its title") {
    const auto files = bundledLessonFiles();
    REQUIRE(files.size() >= 8);
    const RunResult r = runImpulse({"lessons"});
    CAPTURE(r.out);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK_FALSE(contains(r.out, "(invalid"));
    for (const auto& f : files) {
        CAPTURE(f);
        CHECK(!titleOf(f).empty());
        CHECK(listsLesson(r.out, fs::path(f).filename().string(), titleOf(f) + "\n"));
    }
}

TEST_CASE("cli: without IMPULSE_LESSONS_DIR the bundled lessons are still found") {
    const RunResult r = runImpulse({"lessons"}, withLessonsDir(std::nullopt));
    CAPTURE(r.out);
    CHECK(r.code == 0);
    const std::string head = "Bundled lessons (";
    REQUIRE(r.out.rfind(head, 0) == 0);
    const size_t end = r.out.find("):\n");
    REQUIRE(end != std::string::npos);
    const std::string dir = r.out.substr(head.size(), end - head.size());
    std::error_code ec;
    CHECK(fs::equivalent(dir, kLessonsDir, ec));
    CHECK(listsLesson(r.out, "7.1-oblique-balls.toml", "Exercise 7.1"));

    const RunResult s = runImpulse({"solve", "7.1"}, withLessonsDir(std::nullopt));
    CHECK(s.code == 0);
    CHECK(contains(s.out, "(4.375, -3.248)"));
}

TEST_CASE("cli: lessons goes on past an invalid lesson in its folder") {
    const RunResult r = runImpulse({"lessons"}, withLessonsDir(kBadDir));
    CAPTURE(r.out);
    CHECK(r.code == 0);
    CHECK(contains(r.out, "Bundled lessons (" + kBadDir + "):\n"));
    CHECK(listsLesson(r.out, "empty.toml", "(invalid: the lesson file is empty"));
    CHECK(listsLesson(r.out, "moving-apart.toml", "Bad: the balls move apart\n"));  // loads; only solving fails
    CHECK(listsLesson(r.out, "mass-zero.toml", "(invalid: "));
}

// ---------------------------------------------------------------------------------------------
// help and usage errors

TEST_CASE("cli: --help for the app and each subcommand exits 0 with an example") {
    const RunResult app = runImpulse({"--help"});
    CHECK(app.code == 0);
    CHECK(contains(app.out, "Example"));
    for (const char* sub : {"solve", "step", "validate", "new", "lessons"}) CHECK(contains(app.out, sub));

    const std::vector<std::pair<std::string, std::string>> subs = {{"solve", "--json"},
                                                                   {"step", "--interactive"},
                                                                   {"validate", "LESSON"},
                                                                   {"new", "--template"},
                                                                   {"lessons", "List the bundled"}};
    for (const auto& [sub, own] : subs) {
        CAPTURE(sub);
        const RunResult r = runImpulse({sub, "--help"});
        CAPTURE(r.out);
        CHECK(r.code == 0);
        CHECK(contains(r.out, "Example"));
        CHECK(contains(r.out, own));
        // The subcommand's own example, not the app's list of examples.
        CHECK((contains(r.out, "Example:\n  impulse " + sub) || contains(r.out, "Examples:\n  impulse " + sub)));
    }
}

TEST_CASE("cli: bad usage exits 2") {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{}, "subcommand"},
        {{"solve"}, "LESSON"},
        {{"step"}, "LESSON"},
        {{"validate"}, "LESSON"},
        {{"solve", "7.1", "--jsn"}, "--jsn"},
        {{"solve", "7.1", "extra"}, "extra"},
    };
    for (const auto& [args, word] : cases) {
        std::string shown;
        for (const auto& a : args) shown += " " + a;
        CAPTURE(shown);
        const RunResult r = runImpulse(args);
        CAPTURE(r.err);
        CHECK_FALSE(r.signalled);
        CHECK(r.code == 2);
        CHECK(contains(r.err, word));
        CHECK_FALSE(contains(r.out, "== Exercise"));
    }
}

TEST_CASE("cli: an unknown subcommand exits 2 and the message names it") {
    for (const std::string word : {"frobnicate", "slove"}) {
        CAPTURE(word);
        const RunResult r = runImpulse({word, "7.1"});
        CAPTURE(r.err);
        CHECK_FALSE(r.signalled);
        CHECK(r.code == 2);
        CHECK(r.out.empty());
        // The user typed a subcommand, so "a subcommand is required" alone misleads: the message
        // must say which word was not understood.
        CHECK(contains(r.err, word));
    }
}

// ---------------------------------------------------------------------------------------------
// authoring: every problem at once, and `impulse new`

TEST_CASE("cli: validate reports every mistake of a file at once") {
    // tests/data/multi/several-mistakes.toml: five mistakes, each on the line its comment marks.
    const std::string file = fs::path(kBadDir).parent_path().string() + "/multi/several-mistakes.toml";
    const std::vector<Expected> expected = {
        {file, 3, 15, "restitution = 1.5", "restitution", {"between 0 and 1", "found 1.5"}},
        {file, 4, 10, "gravty = [0.0, -9.81]", "gravty", {"unknown key 'gravty'", "did you mean 'gravity'?"}},
        {file, 10, 8, "mass = -1.0", "body[1].mass", {"greater than 0 kg", "found -1", "ball 1"}},
        {file, 13, 9, "speed = 2.0", "body[1].speed", {"'velocity'", "not both", "ball 1"}},
        {file, 17, 9, "shape = \"cirlce\"", "body[2].shape", {"did you mean \"circle\"?", "ball 2"}},
    };
    const RunResult r = runImpulse({"validate", file});
    CAPTURE(r.err);
    CHECK_FALSE(r.signalled);
    CHECK(r.code == 1);
    CHECK(r.out.empty());
    std::istringstream lines(r.err);
    std::string line;
    size_t k = 0;
    for (; std::getline(lines, line); ++k) {
        REQUIRE(k < expected.size());
        const Expected& x = expected[k];
        CAPTURE(line);
        CHECK(contains(lineOf(file, x.line), x.lineText));
        CHECK(line.rfind(expectedPrefix(x), 0) == 0);
        for (const auto& w : x.words) CHECK(contains(line, w));
    }
    CHECK(k == expected.size());
    // solve stops on the same problems, all of them.
    const RunResult s = runImpulse({"solve", file});
    CHECK(s.code == 1);
    CHECK(s.err == r.err);
}

namespace {
// A fresh empty folder under the system's temporary folder, removed at the end of the test.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("impulse_cli_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    // Writes a file into the folder and returns its path.
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name, std::ios::binary) << text;
        return (path / name).string();
    }
};
}  // namespace

TEST_CASE("cli: new writes every template, and each validates and solves as written") {
    TempDir dir;
    for (const std::string name : {"two-balls", "boxes", "wall", "floor", "cradle", "wedge", "cue", "bullet"}) {
        CAPTURE(name);
        const RunResult w = runImpulse({"new", "my-" + name, "--template", name}, inDir(dir.path.string()));
        CAPTURE(w.err);
        CHECK(w.code == 0);
        const fs::path file = dir.path / ("my-" + name + ".toml");
        REQUIRE(fs::exists(file));
        // The text written is the template in lessons/templates, comments and all.
        CHECK(readText(file.string()) == readText(kLessonsDir + "/templates/" + name + ".toml"));
        const RunResult v = runImpulse({"validate", file.string()});
        CAPTURE(v.err);
        CHECK(v.code == 0);
        CHECK(contains(v.out, ": ok: "));
        const RunResult s = runImpulse({"solve", file.string()});
        CHECK(s.code == 0);
        CHECK(s.err.empty());
        CHECK(contains(s.out, titleOf(file.string())));
    }
}

TEST_CASE("cli: new refuses to overwrite a file without --force, keeps .toml names, rejects unknown templates") {
    TempDir dir;
    const RunOptions here = inDir(dir.path.string());
    CHECK(runImpulse({"new", "lesson.toml"}, here).code == 0);  // already ends in .toml: not lesson.toml.toml
    REQUIRE(fs::exists(dir.path / "lesson.toml"));
    CHECK_FALSE(fs::exists(dir.path / "lesson.toml.toml"));
    { std::ofstream(dir.path / "lesson.toml") << "# mine\n"; }
    const RunResult again = runImpulse({"new", "lesson", "--template", "wall"}, here);
    CHECK(again.code == 1);
    CHECK(contains(again.err, "lesson.toml already exists"));
    CHECK(contains(again.err, "--force"));
    CHECK(readText((dir.path / "lesson.toml").string()) == "# mine\n");
    const RunResult forced = runImpulse({"new", "lesson", "--template", "wall", "--force"}, here);
    CHECK(forced.code == 0);
    CHECK(readText((dir.path / "lesson.toml").string()) == readText(kLessonsDir + "/templates/wall.toml"));
    const RunResult unknown = runImpulse({"new", "x", "--template", "walls"}, here);
    CHECK(unknown.code == 2);
    CHECK(contains(unknown.err, "walls"));
    CHECK_FALSE(fs::exists(dir.path / "x.toml"));
    const RunResult help = runImpulse({"new", "--help"});
    CHECK(help.code == 0);
    CHECK(contains(help.out, "Examples:\n  impulse new"));
    CHECK(contains(help.out, "--force"));
}

TEST_CASE("cli: a bundled lesson's whole name wins over the longer names it starts") {
    // head-on-elastic.toml and head-on-elastic-equal.toml: "head-on-elastic" is the first.
    const RunResult r = runImpulse({"solve", "head-on-elastic"}, inDir(kBadDir));
    CAPTURE(r.err);
    CHECK(r.code == 0);
    CHECK(contains(r.out, titleOf(kLessonsDir + "/head-on-elastic.toml")));
    const RunResult both = runImpulse({"solve", "head-on-el"}, inDir(kBadDir));
    CHECK(both.code == 1);
    CHECK(contains(both.err, "head-on-elastic-equal.toml"));
}

TEST_CASE("cli: solve shows each body's own restitution and the rule that combines them") {
    // mixed-materials.toml: ball 0.9, floor 0.3, restitution_rule = "min".
    const RunResult r = runImpulse({"solve", "mixed-materials"});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    CHECK(contains(r.out, "own e = 0.9"));
    CHECK(contains(r.out, "own e = 0.3"));
    CHECK(contains(r.out, "e = min(e1, e2)"));
    const RunResult j = runImpulse({"solve", "mixed-materials", "--json"});
    REQUIRE(j.code == 0);
    const nlohmann::json doc = nlohmann::json::parse(j.out);
    CHECK(doc["body_restitution"] == nlohmann::json::array({0.9, 0.3}));
    CHECK(doc["restitution_rule"] == "min(e1, e2)");
    CHECK(doc["collisions"][0]["restitution"].get<double>() == 0.3);
}

// ---------------------------------------------------------------------------------------------
// Choosing the solver: [solver] mode and the --mode flags

TEST_CASE("cli: solve --mode stepped runs the time-stepped solver, says so, and keeps the cradle's impacts exact") {
    const RunResult r = runImpulse({"solve", "newtons-cradle", "--mode", "stepped", "--json"});
    REQUIRE(r.code == 0);
    nlohmann::json doc;
    REQUIRE_NOTHROW(doc = nlohmann::json::parse(r.out));
    CHECK(doc["solver"]["mode"] == "stepped");
    CHECK(doc["solver"]["settings"]["rate_hz"] == 60.0);
    // The balls hang 1 mm apart, so each meets the next from apart: three impacts of equal
    // masses at e = 1, each passing the 2 m/s on (v1' = 0, v2' = v1).
    const auto& c = doc["collisions"];
    REQUIRE(c.size() == 3);
    for (const auto& collision : c) {
        CHECK(std::abs(collision["after"][0]["velocity"][0].get<double>() - 0.0) < 1e-12);
        CHECK(std::abs(collision["after"][1]["velocity"][0].get<double>() - 2.0) < 1e-12);
    }
    const RunResult text = runImpulse({"solve", "newtons-cradle", "--mode", "stepped", "--rate", "120"});
    CHECK(text.out.find("time-stepped solver, 120 Hz") != std::string::npos);
}

TEST_CASE("cli: a stepped solution lists its impacts: who, when, the impulse and the motion just after") {
    // The cradle's first impact at e = 1 between equal masses: ball 1 stops, ball 2 takes 2 m/s.
    const RunResult r = runImpulse({"solve", "newtons-cradle", "--mode", "stepped"});
    REQUIRE(r.code == 0);
    CHECK(r.out.find("  1. t = ") != std::string::npos);
    CHECK(r.out.find("just after: velocity (2, 0) m/s") != std::string::npos);
    CHECK(r.out.find("just after: velocity (0, 0) m/s") != std::string::npos);
    // A hinged chain: the rod not in the contact is shown at the end of the step that met it.
    const RunResult chain = runImpulse({"solve", "double-pendulum-struck", "--mode", "stepped"});
    REQUIRE(chain.code == 0);
    CHECK(chain.out.find("upper rod (jointed), at the step's end") != std::string::npos);
}

TEST_CASE("cli: the time-stepped solver needs a duration, and says so naming the file") {
    const RunResult r = runImpulse({"solve", "7.1", "--mode", "stepped"});
    CHECK(r.code == 1);
    CHECK(r.err.find("7.1-oblique-balls.toml") != std::string::npos);
    CHECK(r.err.find("duration") != std::string::npos);
}

TEST_CASE("cli: auto runs the exact solver where it can, and the stepped one for a stack, saying why") {
    const RunResult exact = runImpulse({"solve", "7.1", "--json"});
    REQUIRE(exact.code == 0);
    CHECK(nlohmann::json::parse(exact.out)["solver"]["mode"] == "exact");
    const RunResult stack = runImpulse({"solve", "ball-hits-a-stack"});
    REQUIRE(stack.code == 0);
    CHECK(stack.out.find("time-stepped solver") != std::string::npos);
    CHECK(stack.out.find("auto: the exact solver stopped") != std::string::npos);
    const RunResult forced = runImpulse({"solve", "ball-hits-a-stack", "--mode", "exact"});
    CHECK(forced.code == 1);  // the exact solver, asked for, cannot model the stack
    CHECK(forced.err.find("resting on moving bodies") != std::string::npos);
}

TEST_CASE("cli: a hinged chain runs exactly, and a blow on one goes to the stepped solver, which exact refuses, located") {
    const std::string lesson = std::string(IMPULSE_TEST_DATA_DIR) + "/hinged-rods.toml";
    const RunResult r = runImpulse({"solve", lesson, "--json"});
    REQUIRE(r.code == 0);
    CHECK(nlohmann::json::parse(r.out)["solver"]["mode"] == "exact");
    // The same bits in another process.
    const RunResult hash1 = runImpulse({"solve", lesson, "--state-hash"}), hash2 = runImpulse({"solve", lesson, "--state-hash"});
    CHECK(hash1.code == 0);
    CHECK(hash1.out == hash2.out);

    const std::string struck = std::string(IMPULSE_TEST_DATA_DIR) + "/hinged-rods-blow.toml";
    const RunResult s = runImpulse({"solve", struck, "--json"});
    REQUIRE(s.code == 0);
    const nlohmann::json doc = nlohmann::json::parse(s.out);
    CHECK(doc["solver"]["mode"] == "stepped");
    CHECK(doc["solver"]["reason"].get<std::string>().find("blow 1 strikes a body of a hinged chain") != std::string::npos);
    const RunResult exact = runImpulse({"solve", struck, "--mode", "exact"});
    CHECK(exact.code == 1);
    // Located at the second [[joint]] header (line 28), the hinge.
    CHECK(exact.err.find(struck + ":28:1: error: joint[2]: the exact solver cannot solve this lesson") != std::string::npos);
}

TEST_CASE("cli: solver flags are checked") {
    const RunResult mode = runImpulse({"solve", "7.1", "--mode", "steped"});
    CHECK(mode.code == 2);
    CHECK(mode.err.find("--mode") != std::string::npos);
    CHECK(runImpulse({"solve", "7.1", "--rate", "0"}).code == 2);
    CHECK(runImpulse({"solve", "7.1", "--substeps", "0"}).code == 2);
    CHECK(runImpulse({"solve", "7.1", "--continuous", "sometimes"}).code == 2);
}

TEST_CASE("cli: bench LESSON measures the stepped solver against the exact one") {
    const fs::path out = fs::temp_directory_path() / ("impulse_cli_bench_" + std::to_string(::getpid()));
    const RunResult r = runImpulse({"bench", "newtons-cradle", "--repeats", "1", "--json", "--out", out.string()});
    REQUIRE(r.code == 0);
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    bool sawDefault = false, sawDiscrete = false;
    for (const auto& row : doc["rows"]) {
        if (row["engine"] != "impulse") continue;
        CHECK(row["us_per_step"].get<double>() > 0);
        const double error = row["metrics"]["velocity_error"].get<double>();
        if (row["default"] == true) {
            sawDefault = true;
            CHECK(error < 1e-9);  // impacts from apart are exact at any step
        }
        if (row["label"] == "continuous=off") {
            sawDiscrete = true;
            CHECK(error > 1e-3);  // caught late, once overlapping: the metric does see errors
        }
    }
    CHECK(sawDefault);
    CHECK(sawDiscrete);
    CHECK(fs::exists(out / "bench.csv"));
    CHECK(fs::exists(out / "bench.json"));
    fs::remove_all(out);
}

// ---------------------------------------------------------------------------------------------
// Hostile input (issue 6): numbers at the edge of double precision, text that is not UTF-8,
// deep nesting, huge files, garbage. Each a located error with exit code 1, or a correct answer;
// never a crash. The two fuzz-* files are inputs the lesson fuzzer (tests/fuzz) found.

TEST_CASE("cli: hostile lesson: 1e308, 1e-308 and the smallest denormal are range errors, not overflows") {
    checkBadLesson({"number-huge-mass.toml", 8, 8, "mass = 1e308", "body[1].mass",
                    {"between 1e-15 and 1e+15 kg", "found 1e+308", "left ball"}});
    checkBadLesson({"number-tiny-radius.toml", 7, 10, "radius = 1e-308", "body[1].radius",
                    {"between 1e-09 and 1e+09 m", "found 1e-308"}});
    // 4.9e-324 reads as 2^-1074 = 4.94066e-324 (six digits as messages print them).
    checkBadLesson({"number-denormal-mass.toml", 8, 8, "mass = 4.9e-324", "body[1].mass", {"found 4.94066e-324"}});
}

TEST_CASE("cli: hostile lesson: a denormal speed never reaches the other ball in representable time") {
    // The gap of 1 m at 4.9e-324 m/s closes after 2e323 s, more than the largest double (1.8e308).
    checkBadLesson({"number-denormal-speed.toml", 0, 0, "", "", {"nothing ever collides"}});
}

TEST_CASE("cli: hostile lesson: 64-bit integers at and past the limit") {
    // 9223372036854775807 = 2^63 - 1 has no exact double: it is read as the nearest, 2^63 =
    // 9.22337e+18 (once it was a garbage 6.9e-310 from an empty optional).
    checkBadLesson({"integer-max-mass.toml", 8, 8, "mass = 9223372036854775807", "body[1].mass", {"found 9.22337e+18"}});
    // 2^63 is no TOML integer: a syntax error on that line (toml++ points past the digits).
    checkBadLesson({"integer-overflow-mass.toml", 8, 27, "mass = 9223372036854775808", "",
                    {"TOML syntax", "not representable in 64 bits"}});
}

TEST_CASE("cli: hostile lesson: a name that is not UTF-8, and binary garbage") {
    // toml++ points at the character before the bad bytes: the space after "ball" (column 13).
    checkBadLesson({"name-not-utf8.toml", 5, 13, "name = \"ball ", "", {"TOML syntax", "utf-8"}});
    const RunResult r = runImpulse({"solve", "binary-garbage.toml"}, inDir(kBadDir));
    CAPTURE(r.err);
    CHECK_FALSE(r.signalled);
    CHECK(r.code == 1);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("binary-garbage.toml:1:", 0) == 0);
    CHECK(contains(r.err, "TOML syntax"));
    CHECK(countOf(r.err, "\n") == 1);
}

TEST_CASE("cli: hostile lesson: characters toml++ 3.3 cannot classify are rejected before it parses") {
    // Found by the fuzzer: toml++ 3.3 reaches __builtin_unreachable (undefined behaviour) when it
    // asks whether U+FEEF, or U+00D4 after a bare value, is whitespace (toml_prescan.hpp).
    checkBadLesson({"fuzz-unicode-whitespace.toml", 1, 1, "", "", {"TOML syntax", "U+FEEF", "outside quotes"}});
    checkBadLesson({"fuzz-unicode-after-value.toml", 1, 10, "o=2", "", {"TOML syntax", "U+00D4", "in a value"}});
}

TEST_CASE("cli: hostile lesson: nesting: 300 arrays deep, a 101-part key, a 150-part table header") {
    // toml++ stops nested values at 256: the 257th '[' is column 5 + 256.
    checkBadLesson({"deep-array.toml", 3, 261, "x = [[[", "", {"TOML syntax", "256"}});
    // Dotted keys have no such limit in toml++, which recurses once per part (200,000 parts
    // overflowed the stack): the loader stops at 100. The 100th '.' of a.a.a... is column 200;
    // of [t.t.t..., column 201.
    checkBadLesson({"deep-key.toml", 3, 200, "a.a.a.a", "", {"TOML syntax", "more than 100 levels"}});
    checkBadLesson({"deep-table.toml", 3, 201, "[t.t.t", "", {"TOML syntax", "more than 100 levels"}});
}

TEST_CASE("cli: hostile lesson: a flight that overflows double precision is an error naming the body") {
    // The ball leaves the wall at -1e9 m/s; after 1e300 s it would be at -1e309 m, beyond the
    // largest double: the solver's guard stops there (world.hpp) instead of printing -inf.
    checkBadLesson({"duration-overflow.toml", 7, 1, "[[body]]", "body[1]", {"\"bullet\"", "position", "-inf", "overflowed"}});
}

namespace {
// 7.1 (two balls, radius 1, touching at 30 degrees) with the title and ball 1's velocity given.
std::string twoBalls(const std::string& title, const std::string& velocity1, const std::string& extra = "") {
    return "title = \"" + title + "\"\nrestitution = 0.5\n" + extra +
           "[[body]]\nname = \"ball 1\"\nshape = \"circle\"\nradius = 1.0\nmass = 1.0\nposition = [0.0, 0.0]\n"
           "velocity = " + velocity1 + "\n"
           "[[body]]\nname = \"ball 2\"\nshape = \"circle\"\nradius = 1.0\nmass = 1.0\n"
           "position = [1.7320508075688772, 1.0]\n";
}

// `impulse solve FILE` fails cleanly: exit code 1, no signal, and a message that starts with
// `prefix` and contains `word`.
void checkRejected(const std::string& file, const std::string& prefix, const std::string& word) {
    const RunResult r = runImpulse({"solve", file});
    CAPTURE(r.err.substr(0, 300));
    CHECK_FALSE(r.signalled);
    CHECK(r.code == 1);
    CHECK(r.err.rfind(prefix, 0) == 0);
    CHECK(contains(r.err, word));
}
}  // namespace

TEST_CASE("cli: hostile lesson: a 1 MB title is printed whole, with the right answer") {
    TempDir dir;
    const std::string title(1 << 20, 'x');
    const RunResult r = runImpulse({"solve", dir.write("long-title.toml", twoBalls(title, "[10.0, 0.0]")), "--json"});
    CHECK(r.code == 0);
    nlohmann::json doc;
    REQUIRE_NOTHROW(doc = nlohmann::json::parse(r.out));
    CHECK(doc["title"].get<std::string>() == title);
    // The sheet's v1' = (4.375, -3.248).
    CHECK(doc["collisions"][0]["after"][0]["velocity"][0].get<double>() == doctest::Approx(4.375).epsilon(1e-12));
}

TEST_CASE("cli: hostile lesson: an array of a million numbers is a length error at the array") {
    TempDir dir;
    std::string numbers = "[";
    for (int i = 0; i < 1000000; ++i) numbers += i ? ", 1.0" : "1.0";
    numbers += "]";
    const std::string file = dir.write("huge-array.toml", twoBalls("huge", numbers));
    // Line 9 ("velocity = [...") column 12, counted from twoBalls().
    checkRejected(file, file + ":9:12: error: body[1].velocity: expected 2 numbers", "found 1000000");
}

TEST_CASE("cli: hostile lesson: a key and a table header 200,000 parts deep are errors, not a stack overflow") {
    TempDir dir;
    std::string key = "a";
    for (int i = 1; i < 200000; ++i) key += ".a";
    for (const std::string& text : {"title = \"t\"\n" + key + " = 1\n", "title = \"t\"\n[" + key + "]\n"}) {
        const std::string file = dir.write("deep.toml", text);
        checkRejected(file, file + ":2:", "more than 100 levels");
    }
}

TEST_CASE("cli: hostile lesson: -0.0 gives the same answer as 0.0") {
    // Zero's sign bit must change nothing a student sees: the same JSON, number for number.
    TempDir dir;
    const RunResult plus = runImpulse({"solve", dir.write("plus.toml", twoBalls("zeros", "[10.0, 0.0]", "gravity = [0.0, 0.0]\n")), "--json"});
    const RunResult minus =
        runImpulse({"solve", dir.write("minus.toml", twoBalls("zeros", "[10.0, -0.0]", "gravity = [-0.0, -0.0]\n")), "--json"});
    REQUIRE(plus.code == 0);
    REQUIRE(minus.code == 0);
    CHECK(minus.out == plus.out);
}
