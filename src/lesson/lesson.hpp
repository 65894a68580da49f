// A lesson: one exercise, as a teacher writes it in lessons/*.toml, turned into a scene.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "find_question.hpp"
#include "lesson_error.hpp"
#include "physics/body.hpp"
#include "physics/world.hpp"

namespace impulse {

// The lesson's [render] table: how `impulse render` shows it (every key optional; the command
// line overrides). Plain data: the lesson module knows nothing of rendering.
struct LessonRender {
    std::optional<double> from, to;           // s
    std::optional<double> fps;
    std::optional<double> slowMotion;         // >= 1
    std::optional<double> slowWindow;         // s, > 0
    std::optional<std::array<double, 4>> camera;  // xmin, ymin, xmax, ymax in m
    std::optional<std::string> frame;         // "motion" | "impact": what the camera frames
    std::optional<std::string> theme;
    std::vector<std::string> show, hide;      // overlay names
};

// The lesson's [solver] table: which solver runs the lesson and how (every key optional). Plain
// data, read and checked here; the solvers that act on it live elsewhere.
struct LessonSolver {
    std::string mode = "auto";              // "exact" | "stepped" | "auto"
    std::optional<double> rate;             // Hz, time steps per second (> 0, <= 1e6)
    std::optional<int> substeps;            // 1..1000 per step
    std::optional<int> iterations;          // 1..1000 velocity iterations
    std::optional<std::string> integrator;  // "symplectic-euler" | "ballistic"
    std::optional<bool> warmStart;
    std::optional<std::string> continuous;  // "toi" | "speculative" | "off"
};

// The lesson's [sheet] table: how `impulse sheet` draws it (every key optional).
struct LessonSheet {
    std::optional<double> figureTime;  // s: the instant of the question's figure (default 0)
};

// Overlay names `show` and `hide` accept (checked by the loader, with suggestions).
const std::vector<std::string>& lessonOverlayNames();

struct Lesson {
    std::string path;                 // as given, for messages
    std::string title;
    std::string question;             // may be empty
    bool restitutionGiven = false;    // false: the default e = 1 applies
    bool restitutionRuleGiven = false;  // false: the default rule (max) applies
    // Each body's own `restitution`, where it sets one (also in settings.bodyRestitution, which
    // is left empty when no body sets one).
    std::vector<std::optional<double>> ownRestitution;
    WorldSettings settings;           // gravity, restitution, friction, duration
    std::vector<std::string> names;   // one per body, unique
    std::vector<Body> bodies;         // SI units, radians
    std::vector<SourceLocation> bodyLocations;  // the [[body]] header of each
    SourceLocation durationAt;        // where `duration` is set (line 0 if it is not)
    LessonRender render;
    LessonSheet sheet;
    LessonSolver solver;
    // The [[joint]], [[pair]] and [[blow]] tables are in settings.joints, .pairs and .blows, in
    // the order given; where each was written:
    std::vector<SourceLocation> jointLocations, pairLocations, blowLocations;
    // Per body: the `inertia` name it gave ("solid-sphere", ...; "" for a number or none) and
    // whether it rolls (its spin was set from its velocity).
    std::vector<std::string> inertiaNames;
    std::vector<bool> rolling;
    // The [find] table: an inverse question (find_question.hpp), answered by inverse_question.hpp.
    std::optional<FindQuestion> find;
    // Per body: for a polygon, where its centroid lay in the frame its `vertices` were given in
    // (its vertices were moved by minus this, so that the centroid is at `position`).
    std::vector<std::optional<Vec2>> givenCentroids;
    // What looks like a slip but loads (lesson_warning.hpp): an angle in radians, a spin in
    // degrees per second, bodies a hair inside each other. Each command prints them on stderr.
    std::vector<LessonWarning> warnings;
};

// Reads and checks a lesson file. Throws LessonError, naming file, line, column and key, for
// anything wrong: TOML syntax, missing or unknown keys, wrong types or lengths, NaN or infinite
// numbers, impossible values, duplicate names, and bodies that overlap at the start. Every
// problem of the file is reported at once (a LessonErrors when there are several); a TOML
// syntax error stops the reading, so it comes alone.
Lesson loadLesson(const std::string& path);

// The same, from text in memory (`path` is used in messages only).
Lesson parseLesson(const std::string& text, const std::string& path);

// Runs the lesson's scene with the solver its [solver] table chooses (see solver_choice.hpp for
// the mode and the reason): the exact event-driven solver by default.
SimulationResult solveLesson(const Lesson& lesson);

// Runs the lesson with the exact event-driven solver. Throws LessonError if nothing ever
// collides, or the solver cannot get past an instant (named in the message).
SimulationResult solveLessonExact(const Lesson& lesson);
// The checks of solveLessonExact on a result of simulate(). requireCollision = false leaves out
// "nothing ever collides" (a time range that ends before the first collision is still a motion).
void requireExactSolution(const Lesson& lesson, const SimulationResult& result, bool requireCollision = true);

// Every key the loader knows, for documentation and suggestions.
const std::vector<std::string>& lessonTopLevelKeys();
const std::vector<std::string>& lessonBodyKeys();
const std::vector<std::string>& lessonRenderKeys();
const std::vector<std::string>& lessonSolverKeys();
const std::vector<std::string>& lessonSheetKeys();
const std::vector<std::string>& lessonTouchingKeys();  // inside a body's `touching = { ... }`
const std::vector<std::string>& lessonContactKeys();   // inside a body's `contact = { ... }`
// The keys a [template.NAME] table may hold: the body keys but `name` and `like`.
const std::vector<std::string>& lessonTemplateKeys();

// The allowed strings of the keys that take one of a few words.
const std::vector<std::string>& lessonShapeNames();
const std::vector<std::string>& lessonInertiaNames();  // `inertia` as a name
const std::vector<std::string>& lessonFaceNames();
const std::vector<std::string>& lessonRestitutionRules();
const std::vector<std::string>& lessonSolverModes();
const std::vector<std::string>& lessonIntegrators();
const std::vector<std::string>& lessonContinuousModes();

}  // namespace impulse
