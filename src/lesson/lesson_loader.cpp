// Lesson files: TOML in, a checked physics scene out. Every error names file, line and key, and
// every problem of a file is reported at once: each key is checked on its own (Diagnostics::
// attempt), and a check that depends on another key is skipped when that key is wrong, so one
// mistake gives one message.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "find_question_reader.hpp"
#include "lesson.hpp"
#include "physics/collide.hpp"
#include "physics/exact_support.hpp"
#include "lesson_links.hpp"
#include "physics/mass_properties.hpp"
#include "physics/polygon_check.hpp"
#include "placement.hpp"
#include "slips.hpp"
#include "table_reader.hpp"
#include "suggest.hpp"
#include "toml_prescan.hpp"
#include "toml_syntax.hpp"

namespace impulse {

const std::vector<std::string>& lessonTopLevelKeys() {
    static const std::vector<std::string> keys = {"title",    "question", "restitution", "restitution_rule",
                                                  "gravity",  "friction", "duration",    "body",
                                                  "template", "render",   "solver",      "joint",
                                                  "pair",     "blow",     "find",        "sheet"};
    return keys;
}

const std::vector<std::string>& lessonBodyKeys() {
    static const std::vector<std::string> keys = {
        "name",     "like",    "shape",    "radius",    "size",     "vertices", "mass",  "inertia", "static",
        "restitution", "position", "touching", "contact", "angle", "velocity", "speed",
        "direction", "angular_velocity", "rolling"};
    return keys;
}

const std::vector<std::string>& lessonTemplateKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const auto& key : lessonBodyKeys())
            if (key != "name" && key != "like") k.push_back(key);
        return k;
    }();
    return keys;
}

const std::vector<std::string>& lessonRenderKeys() {
    static const std::vector<std::string> keys = {"from",   "to",    "fps",  "slow_motion", "slow_window",
                                                  "camera", "frame", "theme", "show", "hide"};
    return keys;
}

const std::vector<std::string>& lessonSolverKeys() {
    static const std::vector<std::string> keys = {"mode",       "rate",      "substeps",  "iterations",
                                                  "integrator", "warm_start", "continuous"};
    return keys;
}

const std::vector<std::string>& lessonSheetKeys() {
    static const std::vector<std::string> keys = {"figure_time"};
    return keys;
}

const std::vector<std::string>& lessonTouchingKeys() {
    static const std::vector<std::string> keys = {"body", "angle"};
    return keys;
}

const std::vector<std::string>& lessonContactKeys() {
    static const std::vector<std::string> keys = {"body", "face", "at"};
    return keys;
}

const std::vector<std::string>& lessonOverlayNames() {
    static const std::vector<std::string> names = {
        "velocity", "momentum", "spin", "contact",  "normal",   "impulse", "centre_of_mass", "labels", "time",
        "energy",   "energy_plot", "joints", "blows", "arms", "friction", "incoming", "angles", "trail", "potential"};
    return names;
}

const std::vector<std::string>& lessonShapeNames() {
    static const std::vector<std::string> names = {"circle", "box", "polygon"};
    return names;
}

const std::vector<std::string>& lessonInertiaNames() {
    static const std::vector<std::string> names = {"disc", "solid-sphere", "hollow-sphere", "ring", "plate", "thin-rod"};
    return names;
}

const std::vector<std::string>& lessonFaceNames() {
    static const std::vector<std::string> names = {"right", "left", "top", "bottom"};
    return names;
}

const std::vector<std::string>& lessonRestitutionRules() {
    static const std::vector<std::string> names = {"min", "max", "mean", "product"};
    return names;
}

const std::vector<std::string>& lessonSolverModes() {
    static const std::vector<std::string> names = {"exact", "stepped", "auto"};
    return names;
}

const std::vector<std::string>& lessonIntegrators() {
    static const std::vector<std::string> names = {"symplectic-euler", "ballistic"};
    return names;
}

const std::vector<std::string>& lessonContinuousModes() {
    static const std::vector<std::string> names = {"toi", "speculative", "off"};
    return names;
}

namespace {

using namespace lesson_reading;

// A body template, [template.NAME]: keys a body inherits with `like = "NAME"`.
struct Template {
    const toml::table* table = nullptr;
    SourceLocation at;
};

// Line `n` (1-based) of `text`, without its end of line.
std::string lineOf(const std::string& text, int n) {
    size_t begin = 0;
    for (int k = 1; k < n && begin != std::string::npos; ++k) {
        begin = text.find('\n', begin);
        if (begin != std::string::npos) ++begin;
    }
    if (begin == std::string::npos || begin > text.size()) return "";
    const size_t end = text.find('\n', begin);
    return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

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

// The bodies read so far, for `touching` and `contact` (which place a body next to an earlier one).
struct EarlierBodies {
    std::vector<std::string> names;          // every [[body]] so far, read or not
    std::vector<std::optional<Body>> bodies;  // nullopt: that body has errors (reported already)
};

struct BodyEntry {
    std::string name;
    std::optional<Body> body;  // nullopt: the body has errors
    std::optional<double> restitution;
    std::string inertiaName;            // `inertia` as a name; "" for a number or none
    std::optional<Vec2> givenCentroid;  // a polygon's centroid in the frame of its `vertices`
    SourceLocation at;
    const toml::node* positionNode = nullptr;  // position, touching or contact: where it was placed
};

// The vertices of a polygon: 3 to 16 points [x, y] in m, either winding, convex.
std::vector<Vec2> readVertices(const TableReader& r) {
    const toml::node* n = r.node("vertices");
    if (!n) r.fail(nullptr, "vertices", "missing required key 'vertices' ([[x, y], ...] in m, 3 to 16) for a polygon");
    const toml::array* arr = n->as_array();
    const std::string example = "[[0.0, 0.0], [1.0, 0.0], [0.0, 0.5]]";
    if (!arr) r.fail(n, "vertices", "expected a list of points [x, y] in m such as " + example + ", found " + typeName(*n));
    if (arr->size() < 3 || arr->size() > size_t(Polygon::kMaxVertices))
        r.fail(n, "vertices", "a polygon needs 3 to " + std::to_string(Polygon::kMaxVertices) + " vertices, found " +
                                  std::to_string(arr->size()));
    std::vector<Vec2> out;
    for (size_t k = 0; k < arr->size(); ++k) {
        const toml::node& p = *arr->get(k);
        const toml::array* xy = p.as_array();
        const std::string which = "vertex " + std::to_string(k + 1);
        if (!xy || xy->size() != 2) r.fail(&p, "vertices", which + ": expected a point [x, y] in m, found " + typeName(p) +
                                                               (xy ? " of " + std::to_string(xy->size()) : ""));
        const Vec2 v(r.numberAt(*xy->get(0), "vertices", " (m)"), r.numberAt(*xy->get(1), "vertices", " (m)"));
        if (v.norm() > kMaxPosition) r.fail(&p, "vertices", which + " must be within " + show(kMaxPosition) + " m of the origin");
        out.push_back(v);
    }
    auto vertexText = [&](int k) {
        return "vertex " + std::to_string(k + 1) + " (" + show(out[k].x()) + ", " + show(out[k].y()) + ")";
    };
    if (const auto bad = checkConvexPolygon(out)) {
        const toml::node* at = bad->vertex >= 0 ? arr->get(size_t(bad->vertex)) : n;
        const int count = int(out.size());
        auto edge = [&](int e) {
            return "the edge from vertex " + std::to_string(e + 1) + " to vertex " + std::to_string((e + 1) % count + 1);
        };
        switch (bad->kind) {
            case PolygonProblem::Repeated:
                r.fail(at, "vertices", vertexText(bad->vertex) + " is the same point as the vertex before it: remove one");
            case PolygonProblem::SelfCrossing:
                r.fail(arr->get(size_t(bad->edge2)), "vertices",
                       "the polygon crosses itself: " + edge(bad->edge1) + " crosses " + edge(bad->edge2) + " at (" +
                           show(bad->at.x()) + ", " + show(bad->at.y()) +
                           "); list the vertices in order around the polygon");
            case PolygonProblem::OnALine: r.fail(n, "vertices", "the vertices all lie on one straight line: the polygon has no area");
            case PolygonProblem::Straight:
                r.fail(at, "vertices", vertexText(bad->vertex) +
                                           " lies on the straight line through its two neighbours: remove it");
            case PolygonProblem::Concave:
                r.fail(at, "vertices", "the polygon is concave at " + vertexText(bad->vertex) +
                                           ": the boundary turns the other way there; a polygon must be convex "
                                           "(split the body, or move or remove that vertex)");
            default: r.fail(n, "vertices", "not a convex polygon");
        }
    }
    return out;
}

// The shape, and for a polygon where its centroid lay in the frame of its `vertices` (the body's
// vertices are kept about the centroid, which goes to `position`).
std::optional<Shape> readShape(const TableReader& r, std::optional<Vec2>& givenCentroid) {
    const auto shapeName = r.text("shape");
    if (!shapeName) r.fail(nullptr, "shape", "missing required key 'shape' (" + listed(lessonShapeNames()) + ")");
    if (*shapeName != "polygon" && r.node("vertices"))
        r.fail(r.node("vertices"), "vertices",
               "'vertices' is for polygons; a " + *shapeName + " takes '" + (*shapeName == "box" ? "size" : "radius") +
                   "' (or set shape = \"polygon\")");
    if (*shapeName == "circle") {
        if (r.node("size")) r.fail(r.node("size"), "size", "'size' is for boxes; a circle takes 'radius'");
        const auto radius = r.number("radius", "m");
        if (!radius) r.fail(nullptr, "radius", "missing required key 'radius' (m) for a circle");
        if (*radius <= 0) r.fail(r.node("radius"), "radius", "must be greater than 0 m, found " + show(*radius));
        if (*radius < kMinLength || *radius > kMaxLength)
            r.fail(r.node("radius"), "radius", "must be " + rangeText(kMinLength, kMaxLength, "m") + ", found " + show(*radius));
        return Circle{*radius};
    }
    if (*shapeName == "box") {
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
        return Box{size->x(), size->y()};
    }
    if (*shapeName == "polygon") {
        for (const char* key : {"radius", "size"})
            if (r.node(key)) r.fail(r.node(key), key, std::string("'") + key + "' is not for polygons; a polygon takes 'vertices'");
        const CentredPolygon p = centredPolygon(readVertices(r));
        const double size = boundingRadius(p.polygon);
        if (size < kMinLength || size > kMaxLength)
            r.fail(r.node("vertices"), "vertices", "the polygon's size (its farthest vertex from its centroid) must be " +
                                                       rangeText(kMinLength, kMaxLength, "m") + ", found " + show(size));
        givenCentroid = p.centroid;
        return p.polygon;
    }
    std::string msg = "unknown shape \"" + *shapeName + "\" (use " + listed(lessonShapeNames()) + ")";
    if (auto hint = shapeSynonymHint(*shapeName)) msg += *hint;
    else if (auto s = closestMatch(*shapeName, lessonShapeNames())) msg += "; did you mean \"" + *s + "\"?";
    r.fail(r.node("shape"), "shape", msg);
}

// inertia = a number (kg m^2 about the centre of mass) or the name of a textbook body. The name
// is checked against the shape (a sphere is a circle, a rod a box); its value needs the mass.
struct GivenInertia {
    std::optional<double> value;  // kg m^2
    std::string name;             // "" for a number
};
GivenInertia readInertia(const TableReader& r, const std::optional<Shape>& shape, bool isStatic,
                         const std::optional<double>& mass) {
    GivenInertia out;
    const toml::node* n = r.node("inertia");
    if (!n) return out;
    if (isStatic) r.fail(n, "inertia", "a static body has infinite inertia: remove 'inertia' or set static = false");
    if (n->is_string()) {
        out.name = *r.text("inertia");
        const auto& names = lessonInertiaNames();
        if (!isOneOf(out.name, names)) {
            std::string msg = "unknown inertia \"" + out.name + "\" (use a number in kg m^2 or " + listed(names) + ")";
            if (auto sug = closestMatch(out.name, names)) msg += "; did you mean \"" + *sug + "\"?";
            r.fail(n, "inertia", msg);
        }
        if (!shape || !mass) return out;  // reported already
        // In the order of lessonInertiaNames().
        const InertiaModel models[] = {InertiaModel::Disc, InertiaModel::SolidSphere, InertiaModel::HollowSphere,
                                       InertiaModel::Ring, InertiaModel::Plate,       InertiaModel::ThinRod};
        const InertiaModel model = models[std::find(names.begin(), names.end(), out.name) - names.begin()];
        const auto perMass = modelInertiaPerUnitMass(model, *shape);
        if (!perMass) {
            const std::string kind = isCircle(*shape) ? "circle" : isBox(*shape) ? "box" : "polygon";
            const std::string fits = isCircle(*shape) ? "\"disc\", \"solid-sphere\", \"hollow-sphere\" or \"ring\""
                                     : isBox(*shape)  ? "\"plate\" or \"thin-rod\""
                                                      : "\"plate\"";
            r.fail(n, "inertia", "\"" + out.name + "\" does not fit a " + kind + " (a " + kind + " takes " + fits +
                                     ", or a number in kg m^2)");
        }
        out.value = *mass * *perMass;
        return out;
    }
    const double I = r.numberAt(*n, "inertia", " (kg m^2) or a name such as \"solid-sphere\"");
    if (I <= 0) r.fail(n, "inertia", "must be greater than 0 kg m^2, found " + show(I));
    // The ranges of mass and size, squared.
    const double lo = kMinMass * kMinLength * kMinLength, hi = kMaxMass * kMaxLength * kMaxLength;
    if (I < lo || I > hi) r.fail(n, "inertia", "must be " + rangeText(lo, hi, "kg m^2") + ", found " + show(I));
    out.value = I;
    return out;
}

// velocity = [vx, vy], or speed and direction (degrees counter-clockwise from +x).
std::optional<Vec2> readVelocity(const TableReader& r) {
    const toml::node* speedNode = r.node("speed");
    const toml::node* directionNode = r.node("direction");
    if (r.node("velocity") && (speedNode || directionNode)) {
        const std::string other = speedNode ? "speed" : "direction";
        r.fail(r.node(other), other,
               "give either 'velocity' = [vx, vy] or 'speed' and 'direction', not both ('velocity' is set too)");
    }
    if (!speedNode && !directionNode) {
        const auto v = r.pair("velocity", "[vx, vy] in m/s");
        if (v && v->norm() > kMaxSpeed) r.fail(r.node("velocity"), "velocity", "must be at most " + show(kMaxSpeed) + " m/s");
        return v;
    }
    if (!speedNode) r.fail(nullptr, "speed", "missing 'speed' (m/s): 'direction' gives only the direction of the velocity");
    if (!directionNode)
        r.fail(nullptr, "direction", "missing 'direction' (degrees counter-clockwise from +x) to go with 'speed'");
    const double speed = *r.number("speed", "m/s");
    const double direction = *r.number("direction", "degrees");
    warnIfRadians(r, directionNode, "direction", direction);
    if (speed < 0)
        r.fail(speedNode, "speed", "must be 0 or more m/s, found " + show(speed) + " (turn 'direction' by 180 instead)");
    if (speed > kMaxSpeed) r.fail(speedNode, "speed", "must be at most " + show(kMaxSpeed) + " m/s, found " + show(speed));
    return speed * Vec2(std::cos(direction * kDegree), std::sin(direction * kDegree));
}

// The body that `touching` or `contact` names: an earlier [[body]].
const Body* namedEarlierBody(const TableReader& r, const std::string& key, const EarlierBodies& earlier,
                             bool& hasErrors) {
    const auto name = r.text("body");
    if (!name) r.fail(nullptr, "body", "missing 'body': the name of the body to place this one against");
    const auto& names = earlier.names;
    const auto it = std::find(names.begin(), names.end(), *name);
    if (it == names.end()) {
        std::string msg = "no body named \"" + *name + "\" before this one (" + key +
                          " places a body against one listed earlier)";
        if (auto s = closestMatch(*name, names)) msg += "; did you mean \"" + *s + "\"?";
        r.fail(r.node("body"), "body", msg);
    }
    const auto& body = earlier.bodies[it - names.begin()];
    hasErrors = !body;
    return body ? &*body : nullptr;
}

// position = [x, y], or touching = { body, angle }, or contact = { body, face, at }. Returns
// nullopt without an error when the named body has errors of its own.
std::optional<Vec2> readPlacement(const TableReader& r, const Shape& shape, double angle, const EarlierBodies& earlier) {
    std::vector<std::string> given;
    for (const char* key : {"position", "touching", "contact"})
        if (r.node(key)) given.push_back(key);
    if (given.empty())
        r.fail(nullptr, "position",
               "missing required key 'position' ([x, y] in m, the centre of mass; or place the body with "
               "'touching' or 'contact')");
    if (given.size() > 1)
        r.fail(r.node(given[1]), given[1],
               "give only one of 'position', 'touching' and 'contact' ('" + given[0] + "' is set too)");
    if (given[0] == "position") {
        const auto position = r.pair("position", "[x, y] in m");
        if (position->norm() > kMaxPosition)
            r.fail(r.node("position"), "position", "must be within " + show(kMaxPosition) + " m of the origin");
        return position;
    }
    bool hasErrors = false;
    if (given[0] == "touching") {
        const TableReader t = r.inlineTable("touching", lessonTouchingKeys(), "{ body = \"ball 1\", angle = 30 }");
        // The name and the angle are checked apart: a misspelt name is named with its suggestion
        // even when the angle is wrong too. A problem is recorded, and nullopt returned.
        const Body* anchor = nullptr;
        std::optional<double> degrees;
        const bool nameOk = r.diags().attempt([&] { anchor = namedEarlierBody(t, "touching", earlier, hasErrors); });
        const bool angleOk = r.diags().attempt([&] {
            degrees = t.number("angle", "degrees");
            if (!degrees)
                t.fail(nullptr, "angle",
                       "missing 'angle' (degrees): the direction of the line of centres from the named body to this one");
            warnIfRadians(t, t.node("angle"), "angle", *degrees);
        });
        if (!nameOk || !angleOk || hasErrors) return std::nullopt;
        const double a = *degrees * kDegree;
        return touchingPosition(*anchor, shape, angle, Vec2(std::cos(a), std::sin(a)));
    }
    const TableReader c = r.inlineTable("contact", lessonContactKeys(), "{ body = \"box 1\", face = \"right\", at = 0.25 }");
    const Body* anchor = nullptr;
    std::optional<std::string> face;
    double at = 0.5;
    Diagnostics& d = r.diags();
    const bool nameOk = d.attempt([&] { anchor = namedEarlierBody(c, "contact", earlier, hasErrors); });
    const bool faceOk = d.attempt([&] {
        face = c.choice("face", lessonFaceNames(), "face");
        if (!face) c.fail(nullptr, "face", "missing 'face': " + listed(lessonFaceNames()) + ", of the named box");
    });
    const bool atOk = d.attempt([&] {
        at = c.number("at").value_or(0.5);
        if (!(at >= 0 && at <= 1))
            c.fail(c.node("at"), "at", "must be between 0 and 1 (the fraction along the face), found " + show(at));
    });
    if (!nameOk || !faceOk || !atOk || hasErrors) return std::nullopt;
    if (!isBox(anchor->shape))
        c.fail(c.node("body"), "body",
               "'contact' places a body on a face of a box, and \"" + *c.text("body") + "\" is a " +
                   (isCircle(anchor->shape) ? "circle" : "polygon") + "; use touching = { body = ..., angle = ... } for a " +
                   (isCircle(anchor->shape) ? "circle" : "polygon"));
    return faceContactPosition(*anchor, *boxFaceNamed(*face), at, shape, angle);
}

BodyEntry readBody(const std::string& file, const toml::table& t, int index, Diagnostics& diags,
                   const std::map<std::string, Template>& templates, const EarlierBodies& earlier) {
    const std::string prefix = "body[" + std::to_string(index) + "].";
    BodyEntry e;
    e.at = where(t);
    TableReader pre(file, t, prefix, "", diags);
    std::optional<std::string> name;
    const bool nameOk = diags.attempt([&] { name = pre.text("name"); });
    const std::string owner = name && !name->empty() ? " (body \"" + *name + "\")" : "";

    // like = "NAME": the template's keys are the defaults of this body's.
    const toml::table* inherited = nullptr;
    std::string inheritedFrom;
    bool ok = nameOk;
    const bool likeOk = diags.attempt([&] {
        const TableReader own(file, t, prefix, owner, diags);
        const auto like = own.text("like");
        if (!like) return;
        const auto found = templates.find(*like);
        if (found == templates.end()) {
            std::vector<std::string> names;
            for (const auto& [n, tmpl] : templates) names.push_back(n);
            std::string msg = "no template named \"" + *like + "\"";
            if (auto s = closestMatch(*like, names)) msg += "; did you mean \"" + *s + "\"?";
            else if (names.empty()) msg += " (define one with a [template." + *like + "] table)";
            own.fail(own.node("like"), "like", msg);
        }
        inherited = found->second.table;
        inheritedFrom = "[template." + *like + "] at line " + std::to_string(found->second.at.line);
    });

    TableReader r(file, t, prefix, owner, diags, inherited, inheritedFrom);
    r.rejectUnknownKeys(lessonBodyKeys(), "[[body]]");
    if (!likeOk) return e;  // without its template, every key it would give would be missing
    if (nameOk) ok &= diags.attempt([&] {
        if (!name) r.fail(nullptr, "name", "missing required key 'name' (each body needs a unique name)");
        if (name->empty()) r.fail(r.node("name"), "name", "must not be empty");
        e.name = *name;
    });

    std::optional<Shape> shape;
    bool isStatic = false;
    double angle = 0;
    std::optional<Vec2> velocity;
    std::optional<double> spin, mass;
    const bool shapeOk = diags.attempt([&] { shape = readShape(r, e.givenCentroid); });
    const bool staticOk = diags.attempt([&] { isStatic = r.flag("static").value_or(false); });
    const bool angleOk = diags.attempt([&] {
        const double degrees = r.number("angle", "degrees").value_or(0.0);
        warnIfRadians(r, r.node("angle"), "angle", degrees);
        angle = degrees * kDegree;
    });
    ok &= shapeOk && staticOk && angleOk;
    ok &= diags.attempt([&] {
        e.restitution = r.number("restitution");
        if (e.restitution && (*e.restitution < 0 || *e.restitution > 1))
            r.fail(r.node("restitution"), "restitution", restitutionRangeMessage(*e.restitution));
    });
    ok &= diags.attempt([&] {
        velocity = readVelocity(r);
        if (staticOk && isStatic && velocity && *velocity != Vec2::Zero()) {
            const std::string key = r.node("velocity") ? "velocity" : "speed";
            r.fail(r.node(key), key, "a static body never moves: remove '" + key + "' or set static = false");
        }
    });
    ok &= diags.attempt([&] {
        spin = r.number("angular_velocity", "rad/s");
        if (spin && std::abs(*spin) > kMaxSpeed)
            r.fail(r.node("angular_velocity"), "angular_velocity", "must be at most " + show(kMaxSpeed) + " rad/s");
        if (staticOk && isStatic && spin && *spin != 0)
            r.fail(r.node("angular_velocity"), "angular_velocity", "a static body never moves: remove 'angular_velocity'");
        if (spin) warnIfDegreesPerSecond(r, *spin);
    });
    ok &= diags.attempt([&] {
        mass = r.number("mass", "kg");
        if (!staticOk) return;
        if (isStatic) {
            if (mass) r.fail(r.node("mass"), "mass", "a static body has infinite mass: remove 'mass' or set static = false");
            return;
        }
        if (!mass) r.fail(nullptr, "mass", "missing required key 'mass' (kg); or set static = true for a wall or floor");
        if (*mass <= 0) r.fail(r.node("mass"), "mass", "must be greater than 0 kg, found " + show(*mass));
        if (*mass < kMinMass || *mass > kMaxMass)
            r.fail(r.node("mass"), "mass", "must be " + rangeText(kMinMass, kMaxMass, "kg") + ", found " + show(*mass));
    });
    GivenInertia inertia;
    ok &= diags.attempt([&] {
        inertia = readInertia(r, shapeOk ? shape : std::nullopt, staticOk && isStatic, mass);
        e.inertiaName = inertia.name;
    });
    std::optional<Vec2> position;
    if (shapeOk && angleOk) {
        ok &= diags.attempt([&] {
            position = readPlacement(r, *shape, angle, earlier);
            for (const char* key : {"position", "touching", "contact"})
                if (r.node(key)) e.positionNode = r.node(key);
        });
        ok &= position.has_value();  // nullopt without an error: the named body has errors
    }
    if (!ok) return e;
    e.body = isStatic ? makeStaticBody(*shape, *position, angle)
                      : makeDynamicBody(*shape, *mass, *position, angle, velocity.value_or(Vec2::Zero()), spin.value_or(0.0));
    if (inertia.value) e.body = withInertia(*e.body, *inertia.value);
    return e;
}

LessonRender readRender(const TableReader& r) {
    Diagnostics& d = r.diags();
    r.rejectUnknownKeys(lessonRenderKeys(), "[render]");
    LessonRender out;
    d.attempt([&] { out.from = r.number("from", "s"); });
    d.attempt([&] {
        out.to = r.number("to", "s");
        if (out.from && out.to && !(*out.to > *out.from))
            r.fail(r.node("to"), "to", "must be after 'from' (" + show(*out.from) + " s), found " + show(*out.to));
    });
    d.attempt([&] {
        if ((out.fps = r.number("fps")) && !(*out.fps > 0 && *out.fps <= 1000))
            r.fail(r.node("fps"), "fps", "must be greater than 0 and at most 1000, found " + show(*out.fps));
    });
    d.attempt([&] {
        if ((out.slowMotion = r.number("slow_motion")) && !(*out.slowMotion >= 1 && *out.slowMotion <= 1000))
            r.fail(r.node("slow_motion"), "slow_motion",
                   "must be between 1 (normal speed) and 1000, found " + show(*out.slowMotion));
    });
    d.attempt([&] {
        if ((out.slowWindow = r.number("slow_window", "s")) && !(*out.slowWindow > 0))
            r.fail(r.node("slow_window"), "slow_window", "must be greater than 0 s, found " + show(*out.slowWindow));
    });
    d.attempt([&] {
        const toml::node* n = r.node("camera");
        if (!n) return;
        const toml::array* a = n->as_array();
        if (!a || a->size() != 4) r.fail(n, "camera", "expected 4 numbers [xmin, ymin, xmax, ymax] in m");
        std::array<double, 4> c{};
        for (int k = 0; k < 4; ++k) c[k] = r.numberAt(*a->get(k), "camera", "");
        if (!(c[2] > c[0] && c[3] > c[1])) r.fail(n, "camera", "needs xmin < xmax and ymin < ymax");
        out.camera = c;
    });
    d.attempt([&] {
        out.frame = r.text("frame");
        if (out.frame && *out.frame != "motion" && *out.frame != "impact")
            r.fail(r.node("frame"), "frame", "expected \"motion\" or \"impact\", found \"" + *out.frame + "\"");
    });
    d.attempt([&] { out.theme = r.text("theme"); });
    for (const char* key : {"show", "hide"}) {
        d.attempt([&] {
            const toml::node* n = r.node(key);
            if (!n) return;
            const toml::array* a = n->as_array();
            if (!a) r.fail(n, key, "expected a list of overlay names, e.g. [\"momentum\", \"centre_of_mass\"]");
            for (size_t k = 0; k < a->size(); ++k) {
                d.attempt([&] {
                    const auto name = a->get(k)->value<std::string>();
                    if (!name) r.fail(a->get(k), key, "expected overlay names in quotes");
                    const auto& names = lessonOverlayNames();
                    if (!isOneOf(*name, names)) {
                        std::string msg = "unknown overlay \"" + *name + "\" (use " + listed(names) + ")";
                        if (auto sug = closestMatch(*name, names)) msg += "; did you mean \"" + *sug + "\"?";
                        r.fail(a->get(k), key, msg);
                    }
                    (std::string(key) == "show" ? out.show : out.hide).push_back(*name);
                });
            }
        });
    }
    return out;
}

LessonSheet readSheet(const TableReader& r) {
    r.rejectUnknownKeys(lessonSheetKeys(), "[sheet]");
    LessonSheet out;
    r.diags().attempt([&] {
        if ((out.figureTime = r.number("figure_time", "s")) && !(*out.figureTime >= 0 && *out.figureTime <= 1e9))
            r.fail(r.node("figure_time"), "figure_time", "must be between 0 and 1e9 s, found " + show(*out.figureTime));
    });
    return out;
}

LessonSolver readSolver(const TableReader& r) {
    Diagnostics& d = r.diags();
    r.rejectUnknownKeys(lessonSolverKeys(), "[solver]");
    LessonSolver out;
    d.attempt([&] { out.mode = r.choice("mode", lessonSolverModes(), "solver mode").value_or("auto"); });
    d.attempt([&] {
        if ((out.rate = r.number("rate", "Hz")) && !(*out.rate > 0 && *out.rate <= 1e6))
            r.fail(r.node("rate"), "rate", "must be greater than 0 and at most 1e6 Hz, found " + show(*out.rate));
    });
    d.attempt([&] { out.substeps = r.integer("substeps", 1, 1000); });
    d.attempt([&] { out.iterations = r.integer("iterations", 1, 1000); });
    d.attempt([&] { out.integrator = r.choice("integrator", lessonIntegrators(), "integrator"); });
    d.attempt([&] { out.warmStart = r.flag("warm_start"); });
    d.attempt([&] { out.continuous = r.choice("continuous", lessonContinuousModes(), "continuous collision mode"); });
    return out;
}

// [template.NAME] tables: checked for unknown keys here; their values are checked in each body
// that is `like` them (an error there names the template's line).
std::map<std::string, Template> readTemplates(const TableReader& top, const toml::node* node) {
    std::map<std::string, Template> out;
    if (!node) return out;
    Diagnostics& d = top.diags();
    const toml::table* all = node->as_table();
    if (!all) {
        d.attempt([&] { top.fail(node, "template", "expected [template.NAME] tables, found " + typeName(*node)); });
        return out;
    }
    for (auto&& entry : *all) {  // not a structured binding: clang 14 cannot capture one
        const std::string name(entry.first.str());
        const toml::node& v = entry.second;
        const toml::table* t = v.as_table();
        if (!t) {
            d.attempt([&] {
                top.fail(&v, "template." + name, "expected a table [template." + name + "] of body keys, found " + typeName(v));
            });
            continue;
        }
        out[name] = Template{t, where(*t)};
    }
    return out;
}

// Bodies that overlap by less than the touching tolerance are taken as touching; by more than
// round-off (1e-12 of the scene), that is likely a hand-typed position a hair too close.
void warnNearTouching(const std::string& path, const Lesson& lesson, const toml::array* bodies,
                      const std::vector<const toml::node*>& positionNodes, Diagnostics& d) {
    const double size = sceneSize(lesson.bodies), tol = 1e-9 * size;
    for (const Overlap& o : findOverlaps(lesson.bodies, 1e-12 * size)) {
        if (o.depth > tol || jointedPair(lesson, o.body1, o.body2)) continue;
        std::string keyName = "position";
        for (const char* k : {"position", "touching", "contact"})
            if (bodies->get(size_t(o.body2))->as_table()->get(k)) keyName = k;
        const toml::node* at = positionNodes[size_t(o.body2)];
        std::ostringstream msg;
        msg << "bodies \"" << lesson.names[size_t(o.body1)] << "\" and \"" << lesson.names[size_t(o.body2)]
            << "\" overlap by " << o.depth << " m, less than the touching tolerance (" << tol
            << " m): they are taken as touching; if they should touch, place the second with touching = { body = \""
            << lesson.names[size_t(o.body1)] << "\", angle = ... } or contact, or move it apart";
        d.warn({path, at ? where(*at) : lesson.bodyLocations[size_t(o.body2)],
                "body[" + std::to_string(o.body2 + 1) + "]." + keyName, msg.str()});
    }
}

// The warnings, once per place: a template's key warns once, not once per body like it.
void keepWarnings(Lesson& lesson, const Diagnostics& d) {
    for (const LessonWarning& w : d.warnings()) {
        const bool seen = std::any_of(lesson.warnings.begin(), lesson.warnings.end(), [&](const LessonWarning& x) {
            return x.where.line == w.where.line && x.where.column == w.where.column;
        });
        if (!seen) lesson.warnings.push_back(w);
    }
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
        throw LessonError(path, {int(b.line), int(b.column)}, "",
                          "TOML syntax: " + plainSyntaxMessage(std::string(err.description()), lineOf(text, int(b.line)), int(b.column)));
    }

    Diagnostics d;
    TableReader top(path, root, "", "", d);
    top.rejectUnknownKeys(lessonTopLevelKeys(), "the lesson");
    Lesson lesson;
    lesson.path = path;
    d.attempt([&] {
        const auto title = top.text("title");
        if (!title) throw LessonError(path, {1, 1}, "title", "missing required key 'title'");
        lesson.title = *title;
    });
    d.attempt([&] { lesson.question = top.text("question").value_or(""); });
    d.attempt([&] {
        if (auto e = top.number("restitution")) {
            if (*e < 0 || *e > 1) top.fail(top.node("restitution"), "restitution", restitutionRangeMessage(*e));
            lesson.settings.restitution = *e;
            lesson.restitutionGiven = true;
        }
    });
    d.attempt([&] {
        const auto rule = top.choice("restitution_rule", lessonRestitutionRules(), "restitution rule");
        if (!rule) return;
        const RestitutionRule rules[] = {RestitutionRule::Min, RestitutionRule::Max, RestitutionRule::Mean,
                                         RestitutionRule::Product};
        const auto& names = lessonRestitutionRules();
        lesson.settings.restitutionRule = rules[std::find(names.begin(), names.end(), *rule) - names.begin()];
        lesson.restitutionRuleGiven = true;
    });
    d.attempt([&] {
        if (auto g = top.pair("gravity", "[gx, gy] in m/s^2")) {
            if (g->norm() > kMaxSpeed) top.fail(top.node("gravity"), "gravity", "must be at most " + show(kMaxSpeed) + " m/s^2");
            lesson.settings.gravity = *g;
        }
    });
    d.attempt([&] {
        if (auto mu = top.number("friction")) {
            if (*mu < 0) top.fail(top.node("friction"), "friction", "must be 0 or more, found " + show(*mu));
            lesson.settings.friction = *mu;
        }
    });
    d.attempt([&] {
        if (auto dur = top.number("duration", "s")) {
            if (*dur <= 0) top.fail(top.node("duration"), "duration", "must be greater than 0 s, found " + show(*dur));
            lesson.settings.duration = *dur;
            lesson.durationAt = where(*top.node("duration"));
        }
    });
    for (const auto& table : {std::pair<std::string, std::string>{"render", "[render]"}, {"solver", "[solver]"},
                              {"sheet", "[sheet]"}}) {
        const std::string& key = table.first;  // not a structured binding: clang 14 cannot capture one
        const std::string& what = table.second;
        const toml::node* n = root.get(key);
        if (!n) continue;
        const toml::table* t = n->as_table();
        if (!t) {
            d.attempt([&] { top.fail(n, key, "expected a " + what + " table, found " + typeName(*n)); });
            continue;
        }
        const TableReader r(path, *t, key + ".", "", d);
        if (key == "render") lesson.render = readRender(r);
        else if (key == "sheet") lesson.sheet = readSheet(r);
        else lesson.solver = readSolver(r);
    }

    std::map<std::string, Template> templates = readTemplates(top, root.get("template"));
    for (const auto& [name, tmpl] : templates) {
        const TableReader r(path, *tmpl.table, "template." + name + ".", "", d);
        r.rejectUnknownKeys(lessonTemplateKeys(), "[template." + name + "] (a template holds body keys but "
                                                  "'name' and 'like')");
    }

    const toml::node* bodiesNode = root.get("body");
    if (!bodiesNode) {
        d.add(LessonError(path, {}, "body", "no [[body]] tables: a lesson needs at least two bodies"));
        d.throwIfAny();
    }
    const toml::array* bodies = bodiesNode->as_array();
    if (!bodies || !bodies->is_array_of_tables()) {
        d.attempt([&] { top.fail(bodiesNode, "body", "expected [[body]] tables, found " + typeName(*bodiesNode)); });
        d.throwIfAny();
    }

    EarlierBodies earlier;
    std::vector<const toml::node*> positionNodes;
    bool allBodiesRead = true;
    for (size_t i = 0; i < bodies->size(); ++i) {
        const toml::table& t = *bodies->get(i)->as_table();
        BodyEntry e = readBody(path, t, int(i + 1), d, templates, earlier);
        for (size_t k = 0; k < earlier.names.size(); ++k)
            if (!e.name.empty() && earlier.names[k] == e.name) {
                d.add(LessonError(path, where(*t.get("name")), "body[" + std::to_string(i + 1) + "].name",
                                  "duplicate body name \"" + e.name + "\" (already used by body[" +
                                      std::to_string(k + 1) + "] at line " +
                                      std::to_string(lesson.bodyLocations[k].line) + ")"));
                break;
            }
        earlier.names.push_back(e.name);
        earlier.bodies.push_back(e.body);
        allBodiesRead &= e.body.has_value();
        lesson.names.push_back(e.name);
        if (e.body) lesson.bodies.push_back(*e.body);
        lesson.ownRestitution.push_back(e.restitution);
        lesson.inertiaNames.push_back(e.inertiaName);
        lesson.givenCentroids.push_back(e.givenCentroid);
        lesson.bodyLocations.push_back(e.at);
        positionNodes.push_back(e.positionNode);
    }
    if (bodies->size() < 2 && !root.get("blow"))
        d.add(LessonError(path, lesson.bodyLocations.front(), "body",
                          "only one body: a collision needs at least two (add a [[body]], e.g. a static wall), or strike it with a [[blow]]"));
    // Overlaps need every body in place; with errors elsewhere they would only add noise.
    d.throwIfAny();
    if (!allBodiesRead) throw LessonError(path, {}, "", "internal: a body failed without an error");

    if (std::any_of(lesson.ownRestitution.begin(), lesson.ownRestitution.end(), [](auto& e) { return e.has_value(); }))
        lesson.settings.bodyRestitution = lesson.ownRestitution;
    lesson.inertiaNames.resize(lesson.bodies.size());

    readLessonLinks(path, root, lesson, d);
    d.throwIfAny();

    const double tol = 1e-9 * sceneSize(lesson.bodies);
    for (const Overlap& o : findOverlaps(lesson.bodies, tol)) {
        if (jointedPair(lesson, o.body1, o.body2)) continue;  // a glued puck on a rod, rods at a hinge
        std::ostringstream msg;
        msg << "bodies \"" << lesson.names[o.body1] << "\" and \"" << lesson.names[o.body2] << "\" overlap by "
            << o.depth << " m at the start; move them apart (or exactly into contact)";
        const toml::node* at = positionNodes[o.body2];
        std::string keyName = "position";
        for (const char* k : {"position", "touching", "contact"})
            if (bodies->get(o.body2)->as_table()->get(k)) keyName = k;
        d.add(LessonError(path, at ? where(*at) : lesson.bodyLocations[o.body2],
                          "body[" + std::to_string(o.body2 + 1) + "]." + keyName, msg.str()));
    }
    warnNearTouching(path, lesson, bodies, positionNodes, d);
    lesson.find = readFindQuestion(root.get("find"), lesson, d);
    d.throwIfAny();
    keepWarnings(lesson, d);
    return lesson;
}

Lesson loadLesson(const std::string& path) { return parseLesson(readFile(path), path); }

SimulationResult solveLessonExact(const Lesson& lesson) {
    if (auto limit = exactSolverLimit(lesson.bodies, lesson.settings))
        throw LessonError(lesson.path, {}, "", "the exact solver cannot solve this lesson: " + *limit +
                                                   " (the time-stepped solver can: --mode stepped)");
    SimulationResult result = simulate(lesson.bodies, lesson.settings);
    requireExactSolution(lesson, result);
    return result;
}

void requireExactSolution(const Lesson& lesson, const SimulationResult& result, bool requireCollision) {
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
    // A body on a pin or a rope has a motion worth solving (a pendulum) without any collision.
    const bool swings = std::any_of(lesson.settings.joints.begin(), lesson.settings.joints.end(),
                                    [](const Joint& j) { return j.type != JointType::Weld; });
    if (requireCollision && result.collisions.empty() && !(swings && lesson.settings.duration)) {
        throw LessonError(lesson.path, lesson.durationAt, lesson.settings.duration ? "duration" : "",
                          nothingCollidesMessage(lesson));
    }
}

}  // namespace impulse
