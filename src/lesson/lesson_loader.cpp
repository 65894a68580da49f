// Lesson files: TOML in, a checked physics scene out. Every error names file, line and key.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "lesson.hpp"
#include "physics/collide.hpp"
#include "suggest.hpp"
#include "toml_prescan.hpp"

namespace impulse {

const std::vector<std::string>& lessonTopLevelKeys() {
    static const std::vector<std::string> keys = {"title",    "question", "restitution", "gravity",
                                                  "friction", "duration", "body",        "render"};
    return keys;
}

const std::vector<std::string>& lessonBodyKeys() {
    static const std::vector<std::string> keys = {"name",     "shape", "radius", "size",     "mass",
                                                  "static",   "position", "angle", "velocity", "angular_velocity"};
    return keys;
}

const std::vector<std::string>& lessonRenderKeys() {
    static const std::vector<std::string> keys = {"from",   "to",    "fps",  "slow_motion", "slow_window",
                                                  "camera", "theme", "show", "hide"};
    return keys;
}

const std::vector<std::string>& lessonOverlayNames() {
    static const std::vector<std::string> names = {"velocity", "momentum",       "spin",   "contact", "normal",
                                                   "impulse",  "centre_of_mass", "labels", "time",    "energy"};
    return names;
}

namespace {

constexpr double kDegree = M_PI / 180.0;

std::string show(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

// The ranges the solver is built for: beyond them double precision runs out (1/m overflows,
// squared speeds overflow, tolerances underflow) and an answer could be silently wrong.
constexpr double kMinLength = 1e-9, kMaxLength = 1e9;       // m
constexpr double kMinMass = 1e-15, kMaxMass = 1e15;         // kg
constexpr double kMaxPosition = 1e12;                       // m from the origin
constexpr double kMaxSpeed = 1e9;                           // m/s, rad/s, m/s^2

std::string rangeText(double lo, double hi, const std::string& unit) {
    return "between " + show(lo) + " and " + show(hi) + " " + unit;
}

std::string typeName(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "true/false";
        case toml::node_type::array: return "an array";
        case toml::node_type::table: return "a table";
        default: return "a date or time";
    }
}

SourceLocation where(const toml::node& n) {
    return {int(n.source().begin.line), int(n.source().begin.column)};
}

// Reads the keys of one TOML table, each checked for type and value, with errors in place.
class TableReader {
public:
    TableReader(const std::string& file, const toml::table& table, std::string prefix, std::string owner)
        : file_(file), table_(table), prefix_(std::move(prefix)), owner_(std::move(owner)) {}

    [[noreturn]] void fail(const toml::node* at, const std::string& key, const std::string& message) const {
        const SourceLocation loc = at ? where(*at) : where(table_);
        throw LessonError(file_, loc, prefix_ + key, message + owner_);
    }

    const toml::node* node(const std::string& key) const { return table_.get(key); }

    void rejectUnknownKeys(const std::vector<std::string>& known, const std::string& what) const {
        for (auto&& [k, v] : table_) {
            const std::string key(k.str());
            if (std::find(known.begin(), known.end(), key) != known.end()) continue;
            std::string msg = "unknown key '" + key + "' in " + what;
            if (auto s = closestMatch(key, known)) msg += "; did you mean '" + *s + "'?";
            else {
                msg += " (known keys:";
                for (const auto& kk : known) msg += " " + kk;
                msg += ")";
            }
            fail(&v, key, msg);
        }
    }

    std::optional<std::string> text(const std::string& key) const {
        const toml::node* n = node(key);
        if (!n) return std::nullopt;
        if (!n->is_string()) fail(n, key, "expected a string in quotes, found " + typeName(*n));
        return std::string(*n->value<std::string_view>());
    }

    std::optional<bool> flag(const std::string& key) const {
        const toml::node* n = node(key);
        if (!n) return std::nullopt;
        if (!n->is_boolean()) fail(n, key, "expected true or false, found " + typeName(*n));
        return *n->value<bool>();
    }

    double numberAt(const toml::node& n, const std::string& key, const std::string& unit) const {
        if (!n.is_number()) fail(&n, key, "expected a number" + unit + ", found " + typeName(n));
        // Not n.value<double>(): toml++ leaves it empty for an integer no double holds exactly
        // (beyond 2^53, e.g. 9223372036854775807), and reading that empty optional gave a
        // garbage number (6.9e-310 kg). An integer is read as the nearest double instead, as a
        // number literal is.
        const double x = n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
        if (!std::isfinite(x)) fail(&n, key, "must be a finite number, found " + show(x));
        return x;
    }

    std::optional<double> number(const std::string& key, const std::string& unit = "") const {
        const toml::node* n = node(key);
        if (!n) return std::nullopt;
        return numberAt(*n, key, unit.empty() ? "" : " (" + unit + ")");
    }

    // A pair [x, y] of finite numbers.
    std::optional<Vec2> pair(const std::string& key, const std::string& shape) const {
        const toml::node* n = node(key);
        if (!n) return std::nullopt;
        const toml::array* arr = n->as_array();
        if (!arr) fail(n, key, "expected an array of 2 numbers " + shape + ", found " + typeName(*n));
        if (arr->size() != 2)
            fail(n, key, "expected 2 numbers " + shape + ", found " + std::to_string(arr->size()));
        return Vec2(numberAt(*arr->get(0), key, ""), numberAt(*arr->get(1), key, ""));
    }

    const toml::table& table() const { return table_; }

private:
    const std::string& file_;
    const toml::table& table_;
    std::string prefix_;
    std::string owner_;  // appended to messages, e.g. ' (body "ball 1")'
};

std::string readFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw LessonError(path, {}, "", "this is a directory, not a lesson file (give a .toml file inside it)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw LessonError(path, {}, "", "cannot open the lesson file: " + std::string(std::strerror(errno)));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct BodyEntry {
    std::string name;
    Body body;
    SourceLocation at;
    const toml::node* positionNode;
};

BodyEntry readBody(const std::string& file, const toml::table& t, int index) {
    const std::string prefix = "body[" + std::to_string(index) + "].";
    TableReader pre(file, t, prefix, "");
    const auto name = pre.text("name");
    const std::string owner = name && !name->empty() ? " (body \"" + *name + "\")" : "";
    TableReader r(file, t, prefix, owner);
    r.rejectUnknownKeys(lessonBodyKeys(), "[[body]]");
    if (!name) r.fail(nullptr, "name", "missing required key 'name' (each body needs a unique name)");
    if (name->empty()) r.fail(r.node("name"), "name", "must not be empty");

    const auto shapeName = r.text("shape");
    if (!shapeName) r.fail(nullptr, "shape", "missing required key 'shape' (\"circle\" or \"box\")");
    Shape shape;
    if (*shapeName == "circle") {
        if (r.node("size")) r.fail(r.node("size"), "size", "'size' is for boxes; a circle takes 'radius'");
        const auto radius = r.number("radius", "m");
        if (!radius) r.fail(nullptr, "radius", "missing required key 'radius' (m) for a circle");
        if (*radius <= 0) r.fail(r.node("radius"), "radius", "must be greater than 0 m, found " + show(*radius));
        if (*radius < kMinLength || *radius > kMaxLength)
            r.fail(r.node("radius"), "radius", "must be " + rangeText(kMinLength, kMaxLength, "m") + ", found " + show(*radius));
        shape = Circle{*radius};
    } else if (*shapeName == "box") {
        if (r.node("radius")) r.fail(r.node("radius"), "radius", "'radius' is for circles; a box takes 'size'");
        const auto size = r.pair("size", "[width, height] in m");
        if (!size) r.fail(nullptr, "size", "missing required key 'size' ([width, height] in m) for a box");
        if (size->x() <= 0 || size->y() <= 0)
            r.fail(r.node("size"), "size", "width and height must be greater than 0 m, found [" + show(size->x()) +
                                               ", " + show(size->y()) + "]");
        for (double x : {size->x(), size->y()})
            if (x < kMinLength || x > kMaxLength)
                r.fail(r.node("size"), "size", "width and height must be " + rangeText(kMinLength, kMaxLength, "m") +
                                                   ", found " + show(x));
        shape = Box{size->x(), size->y()};
    } else {
        std::string msg = "unknown shape \"" + *shapeName + "\" (use \"circle\" or \"box\")";
        if (auto s = closestMatch(*shapeName, {"circle", "box"})) msg += "; did you mean \"" + *s + "\"?";
        r.fail(r.node("shape"), "shape", msg);
    }

    const bool isStatic = r.flag("static").value_or(false);
    const auto position = r.pair("position", "[x, y] in m");
    if (!position) r.fail(nullptr, "position", "missing required key 'position' ([x, y] in m, the centre of mass)");
    const double angle = r.number("angle", "degrees").value_or(0.0) * kDegree;
    const auto velocity = r.pair("velocity", "[vx, vy] in m/s");
    const auto spin = r.number("angular_velocity", "rad/s");
    if (position->norm() > kMaxPosition)
        r.fail(r.node("position"), "position", "must be within " + show(kMaxPosition) + " m of the origin");
    if (velocity && velocity->norm() > kMaxSpeed)
        r.fail(r.node("velocity"), "velocity", "must be at most " + show(kMaxSpeed) + " m/s");
    if (spin && std::abs(*spin) > kMaxSpeed)
        r.fail(r.node("angular_velocity"), "angular_velocity", "must be at most " + show(kMaxSpeed) + " rad/s");
    const auto mass = r.number("mass", "kg");

    BodyEntry e{*name, {}, where(t), r.node("position")};
    if (isStatic) {
        if (mass) r.fail(r.node("mass"), "mass", "a static body has infinite mass: remove 'mass' or set static = false");
        if (velocity && *velocity != Vec2::Zero())
            r.fail(r.node("velocity"), "velocity", "a static body never moves: remove 'velocity' or set static = false");
        if (spin && *spin != 0)
            r.fail(r.node("angular_velocity"), "angular_velocity", "a static body never moves: remove 'angular_velocity'");
        e.body = makeStaticBody(shape, *position, angle);
    } else {
        if (!mass) r.fail(nullptr, "mass", "missing required key 'mass' (kg); or set static = true for a wall or floor");
        if (*mass <= 0) r.fail(r.node("mass"), "mass", "must be greater than 0 kg, found " + show(*mass));
        if (*mass < kMinMass || *mass > kMaxMass)
            r.fail(r.node("mass"), "mass", "must be " + rangeText(kMinMass, kMaxMass, "kg") + ", found " + show(*mass));
        e.body = makeDynamicBody(shape, *mass, *position, angle, velocity.value_or(Vec2::Zero()), spin.value_or(0.0));
    }
    return e;
}

LessonRender readRender(const std::string& file, const toml::table& t) {
    TableReader r(file, t, "render.", "");
    r.rejectUnknownKeys(lessonRenderKeys(), "[render]");
    LessonRender out;
    out.from = r.number("from", "s");
    out.to = r.number("to", "s");
    if (out.from && out.to && !(*out.to > *out.from))
        r.fail(r.node("to"), "to", "must be after 'from' (" + show(*out.from) + " s), found " + show(*out.to));
    if ((out.fps = r.number("fps")) && !(*out.fps > 0 && *out.fps <= 1000))
        r.fail(r.node("fps"), "fps", "must be greater than 0 and at most 1000, found " + show(*out.fps));
    if ((out.slowMotion = r.number("slow_motion")) && !(*out.slowMotion >= 1 && *out.slowMotion <= 1000))
        r.fail(r.node("slow_motion"), "slow_motion", "must be between 1 (normal speed) and 1000, found " + show(*out.slowMotion));
    if ((out.slowWindow = r.number("slow_window", "s")) && !(*out.slowWindow > 0))
        r.fail(r.node("slow_window"), "slow_window", "must be greater than 0 s, found " + show(*out.slowWindow));
    if (const toml::node* n = r.node("camera")) {
        const toml::array* a = n->as_array();
        if (!a || a->size() != 4) r.fail(n, "camera", "expected 4 numbers [xmin, ymin, xmax, ymax] in m");
        std::array<double, 4> c{};
        for (int k = 0; k < 4; ++k) c[k] = r.numberAt(*a->get(k), "camera", "");
        if (!(c[2] > c[0] && c[3] > c[1])) r.fail(n, "camera", "needs xmin < xmax and ymin < ymax");
        out.camera = c;
    }
    out.theme = r.text("theme");
    for (const char* key : {"show", "hide"}) {
        const toml::node* n = r.node(key);
        if (!n) continue;
        const toml::array* a = n->as_array();
        if (!a) r.fail(n, key, "expected a list of overlay names, e.g. [\"momentum\", \"centre_of_mass\"]");
        for (size_t k = 0; k < a->size(); ++k) {
            const auto name = a->get(k)->value<std::string>();
            if (!name) r.fail(a->get(k), key, "expected overlay names in quotes");
            const auto& names = lessonOverlayNames();
            if (std::find(names.begin(), names.end(), *name) == names.end()) {
                std::string msg = "unknown overlay \"" + *name + "\"";
                if (auto sug = closestMatch(*name, names)) msg += "; did you mean \"" + *sug + "\"?";
                r.fail(a->get(k), key, msg);
            }
            (std::string(key) == "show" ? out.show : out.hide).push_back(*name);
        }
    }
    return out;
}

}  // namespace

Lesson parseLesson(const std::string& text, const std::string& path) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw LessonError(path, {}, "", "the lesson file is empty (it needs at least a title and two [[body]] tables)");
    if (auto p = prescanToml(text)) throw LessonError(path, p->at, "", p->message);
    toml::table root;
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& err) {
        const auto& b = err.source().begin;
        throw LessonError(path, {int(b.line), int(b.column)}, "", "TOML syntax: " + std::string(err.description()));
    }

    TableReader top(path, root, "", "");
    top.rejectUnknownKeys(lessonTopLevelKeys(), "the lesson");
    Lesson lesson;
    lesson.path = path;
    const auto title = top.text("title");
    if (!title) throw LessonError(path, {1, 1}, "title", "missing required key 'title'");
    lesson.title = *title;
    lesson.question = top.text("question").value_or("");

    if (auto e = top.number("restitution")) {
        if (*e < 0 || *e > 1) top.fail(top.node("restitution"), "restitution", "must be between 0 and 1, found " + show(*e));
        lesson.settings.restitution = *e;
        lesson.restitutionGiven = true;
    }
    if (auto g = top.pair("gravity", "[gx, gy] in m/s^2")) {
        if (g->norm() > kMaxSpeed) top.fail(top.node("gravity"), "gravity", "must be at most " + show(kMaxSpeed) + " m/s^2");
        lesson.settings.gravity = *g;
    }
    if (auto mu = top.number("friction")) {
        if (*mu < 0) top.fail(top.node("friction"), "friction", "must be 0 or more, found " + show(*mu));
        lesson.settings.friction = *mu;
    }
    if (auto d = top.number("duration", "s")) {
        if (*d <= 0) top.fail(top.node("duration"), "duration", "must be greater than 0 s, found " + show(*d));
        lesson.settings.duration = *d;
        lesson.durationAt = where(*top.node("duration"));
    }

    if (const toml::node* renderNode = root.get("render")) {
        const toml::table* rt = renderNode->as_table();
        if (!rt) top.fail(renderNode, "render", "expected a [render] table, found " + typeName(*renderNode));
        lesson.render = readRender(path, *rt);
    }

    const toml::node* bodiesNode = root.get("body");
    if (!bodiesNode) throw LessonError(path, {}, "body", "no [[body]] tables: a lesson needs at least two bodies");
    const toml::array* bodies = bodiesNode->as_array();
    if (!bodies || !bodies->is_array_of_tables())
        top.fail(bodiesNode, "body", "expected [[body]] tables, found " + typeName(*bodiesNode));

    std::vector<const toml::node*> positionNodes;
    for (size_t i = 0; i < bodies->size(); ++i) {
        BodyEntry e = readBody(path, *bodies->get(i)->as_table(), int(i + 1));
        for (size_t k = 0; k < lesson.names.size(); ++k)
            if (lesson.names[k] == e.name)
                throw LessonError(path, where(*bodies->get(i)->as_table()->get("name")),
                                  "body[" + std::to_string(i + 1) + "].name",
                                  "duplicate body name \"" + e.name + "\" (already used by body[" +
                                      std::to_string(k + 1) + "] at line " +
                                      std::to_string(lesson.bodyLocations[k].line) + ")");
        lesson.names.push_back(e.name);
        lesson.bodies.push_back(e.body);
        lesson.bodyLocations.push_back(e.at);
        positionNodes.push_back(e.positionNode);
    }
    if (lesson.bodies.size() < 2)
        throw LessonError(path, lesson.bodyLocations.front(), "body",
                          "only one body: a collision needs at least two (add a [[body]], e.g. a static wall)");

    const double tol = 1e-9 * sceneSize(lesson.bodies);
    for (const Overlap& o : findOverlaps(lesson.bodies, tol)) {
        std::ostringstream msg;
        msg << "bodies \"" << lesson.names[o.body1] << "\" and \"" << lesson.names[o.body2] << "\" overlap by "
            << o.depth << " m at the start; move them apart (or exactly into contact)";
        throw LessonError(path, where(*positionNodes[o.body2]), "body[" + std::to_string(o.body2 + 1) + "].position",
                          msg.str());
    }
    return lesson;
}

Lesson loadLesson(const std::string& path) { return parseLesson(readFile(path), path); }

SimulationResult solveLesson(const Lesson& lesson) {
    SimulationResult result = simulate(lesson.bodies, lesson.settings);
    if (const auto& bad = result.nonFinite) {
        // The loader's ranges keep a lesson's own numbers finite; this is what is left: a
        // combination of them that overflows double precision (or a solver bug). Never printed
        // as an answer.
        std::ostringstream msg;
        msg << "the solver stopped: the " << bad->quantity << " of body \"" << lesson.names.at(bad->body) << "\" became "
            << bad->value << " at t = " << bad->time
            << " s (double precision overflowed); no answer is printed rather than a wrong one";
        throw LessonError(lesson.path, lesson.bodyLocations.at(bad->body),
                          "body[" + std::to_string(bad->body + 1) + "]", msg.str());
    }
    if (result.stop == StopReason::Stalled || result.stop == StopReason::TooManyEvents) {
        std::string msg = "the event-driven solver cannot continue: " + result.problem;
        if (result.problemBodies[0] >= 0)
            msg += ", between \"" + lesson.names[result.problemBodies[0]] + "\" and \"" +
                   lesson.names[result.problemBodies[1]] + "\"";
        msg += ". The exact solver models sustained contact only against static bodies: resting or sliding "
               "on a face, a box pivoting on its corner, a ball going over a corner. Not (yet): a box tipping "
               "over the edge of a face, a ball resting on a round body, bodies resting on moving bodies";
        if (lesson.settings.duration) msg += " (a shorter 'duration' may end the lesson before this)";
        throw LessonError(lesson.path, lesson.durationAt, lesson.settings.duration ? "duration" : "", msg);
    }
    if (result.collisions.empty()) {
        std::string msg = "nothing ever collides in this lesson";
        if (lesson.settings.duration)
            msg += " within its duration of " + show(*lesson.settings.duration) + " s";
        msg += ": check the bodies' positions and velocities";
        throw LessonError(lesson.path, lesson.durationAt, lesson.settings.duration ? "duration" : "", msg);
    }
    return result;
}

}  // namespace impulse
