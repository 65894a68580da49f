#include "page_data.hpp"

#include <cmath>
#include <cstdio>

#include "explain/exercise_sheet.hpp"
#include "explain/json_report.hpp"
#include "explain/quiz_questions.hpp"
#include "explain/solution_steps.hpp"
#include "explain/time_series.hpp"
#include "render/render_job.hpp"
#include "render/theme.hpp"
#include "render/timeline.hpp"

namespace impulse {
namespace {
using json = nlohmann::ordered_json;

// Nine significant figures: a micrometre in a metre, far below a pixel, at half the text of
// round-trip precision (the page's size limit counts).
double sig9(double x) {
    if (!std::isfinite(x) || x == 0) return 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return std::strtod(buf, nullptr);
}
json xy(const Vec2& v) { return json::array({sig9(v.x()), sig9(v.y())}); }

std::string hex(const Rgba& c) {
    const auto byte = [](float f) { return int(std::lround(std::clamp(f, 0.0f, 1.0f) * 255)); };
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b), byte(c.a));
    return buf;
}

json themeJson(const Theme& t, const std::vector<Body>& bodies) {
    json bodyColors = json::array();
    for (size_t i = 0; i < bodies.size(); ++i) bodyColors.push_back(hex(movingBodyColor(t, bodies, int(i))));
    return {{"background", hex(t.background)}, {"grid", hex(t.grid)},         {"grid_major", hex(t.gridMajor)},
            {"text", hex(t.text)},             {"muted_text", hex(t.mutedText)}, {"static_body", hex(t.staticBody)},
            {"outline", hex(t.outline)},       {"velocity", hex(t.velocity)}, {"momentum", hex(t.momentum)},
            {"spin", hex(t.spin)},             {"normal", hex(t.normal)},     {"tangent", hex(t.tangent)},
            {"impulse", hex(t.impulse)},       {"contact", hex(t.contact)},   {"centre_of_mass", hex(t.centreOfMass)},
            {"joint", hex(t.joint)},           {"rope", hex(t.rope)},         {"blow", hex(t.blow)},
            {"bodies", bodyColors}};
}

json shapeJson(const Shape& shape) {
    if (const auto* c = std::get_if<Circle>(&shape)) return {{"kind", "circle"}, {"radius", c->radius}};
    if (const auto* b = std::get_if<Box>(&shape)) return {{"kind", "box"}, {"width", b->width}, {"height", b->height}};
    if (const auto* p = std::get_if<Polygon>(&shape)) {
        json v = json::array();
        for (const Vec2& q : p->vertices()) v.push_back(xy(q));
        return {{"kind", "polygon"}, {"vertices", v}};
    }
    return {{"kind", "compound"}};  // only the solver builds compounds; lesson bodies are never one
}

json bodiesJson(const Lesson& lesson) {
    json out = json::array();
    for (size_t i = 0; i < lesson.bodies.size(); ++i) {
        const Body& b = lesson.bodies[i];
        out.push_back({{"name", lesson.names[i]},
                       {"static", b.isStatic},
                       {"mass", b.isStatic ? json(nullptr) : json(b.mass)},
                       {"inertia", b.isStatic ? json(nullptr) : json(b.inertia)},
                       {"shape", shapeJson(b.shape)}});
    }
    return out;
}

// Pins and ropes as the page draws them: a rope's tied point in its body's own frame.
json jointsJson(const Lesson& lesson) {
    json out = json::array();
    for (const Joint& j : lesson.settings.joints) {
        if (j.type == JointType::Weld) continue;
        const Body& b = lesson.bodies[size_t(j.body1)];
        json one = {{"type", j.type == JointType::Pin ? "pin" : "rope"}, {"body", j.body1}};
        if (j.type == JointType::Pin) one["at"] = xy(j.at);
        else {
            one["tied"] = xy(rotate(j.at - b.position, -b.angle));
            one["to_body"] = j.body2 == kWorld ? json(nullptr) : json(j.body2);
            const Vec2 anchor = j.body2 == kWorld ? j.anchor
                                                  : rotate(j.anchor - lesson.bodies[size_t(j.body2)].position,
                                                           -lesson.bodies[size_t(j.body2)].angle);
            one["anchor"] = xy(anchor);  // fixed, or in body 2's frame
            one["length"] = j.length;
        }
        out.push_back(one);
    }
    return out;
}

json impactsJson(const SimulationResult& r) {
    json out = json::array();
    for (const CollisionRecord& c : r.collisions) {
        json j = {{"time", c.time}};
        if (c.kind == RecordKind::Blow) {
            j["kind"] = "blow";
            j["bodies"] = {c.body1};
            j["point"] = xy(c.blowPoint);
            j["blow_impulse"] = xy(c.blowImpulse);
        } else if (c.kind == RecordKind::RopeJerk) {
            j["kind"] = "rope";
            j["bodies"] = {c.body1};
        } else {
            j["kind"] = "collision";
            j["bodies"] = {c.body1, c.body2};
            j["point"] = xy(c.impulseCentre);
            j["normal"] = xy(c.normal);
            j["tangent"] = xy(c.tangent);
            j["impulse"] = sig9(c.impulse);
        }
        out.push_back(j);
    }
    return out;
}

// Each sample: [t, kind, per body x, y, angle, vx, vy, w], kind 0 sample, 1 just before an
// impact, 2 just after it (the same instant).
json samplesJson(const std::vector<TimeSample>& samples) {
    json out = json::array();
    for (const TimeSample& s : samples) {
        json row = json::array({s.time, s.kind == SampleKind::Sample ? 0 : s.kind == SampleKind::BeforeImpact ? 1 : 2});
        for (const Body& b : s.bodies)
            for (double v : {b.position.x(), b.position.y(), b.angle, b.velocity.x(), b.velocity.y(), b.angularVelocity})
                row.push_back(sig9(v));
        out.push_back(row);
    }
    return out;
}

json spansJson(const SheetLine& line) {
    json out = json::array();
    for (const SheetSpan& s : line) out.push_back({{s.math ? "math" : "text", s.text}});
    return out;
}

json blockJson(const SheetBlock& b) {
    switch (b.kind) {
        case SheetBlock::Kind::Paragraph: return {{"paragraph", spansJson(b.text)}};
        case SheetBlock::Kind::Equation: return {{"equation", b.latex}};
        case SheetBlock::Kind::Table: {
            json header = json::array(), rows = json::array();
            for (const SheetLine& h : b.header) header.push_back(spansJson(h));
            for (const auto& r : b.rows) {
                json cells = json::array();
                for (const SheetLine& c : r) cells.push_back(spansJson(c));
                rows.push_back(cells);
            }
            return {{"table", {{"header", header}, {"rows", rows}}}};
        }
        case SheetBlock::Kind::Heading: return {{"heading", spansJson(b.text)}};
        case SheetBlock::Kind::Figure: break;
    }
    return nullptr;
}

std::string plain(const SheetLine& line) {
    std::string s;
    for (const SheetSpan& span : line) s += span.text;
    return s;
}

// The sheet's solution (exercise_sheet.cpp) split at its subsection headings: one step each,
// of the record its heading works out (SheetBlock::record). `record` -1: a step of no instant
// (the inverse question's search, the ropes' events, the summary).
json solutionJson(const Lesson& lesson, const SimulationResult& r, const FindAnswer* find) {
    SheetSettings ss;
    ss.find = find;
    const SheetDocument doc = exerciseSheet(lesson, r, ss);
    json steps = json::array(), given = json::array();
    bool inSolution = false;
    for (const SheetBlock& b : doc.blocks) {
        if (b.kind == SheetBlock::Kind::Heading && b.level == 2) {
            inSolution = plain(b.text) == "Solution";
            if (!inSolution) given.push_back(blockJson(b));
            continue;
        }
        if (!inSolution) {
            if (b.kind != SheetBlock::Kind::Figure) given.push_back(blockJson(b));
            continue;
        }
        if (b.kind == SheetBlock::Kind::Heading) {
            const std::string title = plain(b.text);
            const int record = b.record;
            json step = {{"title", title}, {"record", record}};
            step["time"] = record >= 0 && size_t(record) < r.collisions.size() ? json(r.collisions[size_t(record)].time)
                                                                              : json(nullptr);
            step["blocks"] = json::array();
            steps.push_back(step);
            continue;
        }
        if (steps.empty()) steps.push_back({{"title", ""}, {"record", -1}, {"time", nullptr}, {"blocks", json::array()}});
        if (b.kind != SheetBlock::Kind::Figure) steps.back()["blocks"].push_back(blockJson(b));
    }
    return {{"given", given}, {"steps", steps}};
}

json quizJson(const Lesson& lesson, const SimulationResult& r, const FindAnswer* find, double tolerance) {
    json qs = json::array();
    for (const QuizQuestion& q : quizQuestions(lesson, r, find))
        qs.push_back({{"prompt", q.prompt},
                      {"components", q.components},
                      {"answers", q.answers},
                      {"unit", q.unit},
                      {"unknown", q.unknown}});
    return {{"tolerance", tolerance}, {"questions", qs}};
}

json overlaysJson(const Overlays& o) {
    return {{"velocity", o.velocity}, {"momentum", o.momentum}, {"spin", o.spin},
            {"contact", o.contact},   {"normal", o.normal},     {"impulse", o.impulse},
            {"centre_of_mass", o.centreOfMass}, {"labels", o.labels}, {"time", o.time},
            {"energy", o.energy},     {"joints", o.joints},     {"blows", o.blows}};
}

}  // namespace

json pageData(const Lesson& lesson, const SimulationResult& first, const PageSettings& settings, const FindAnswer* find) {
    const RenderSettings render = settingsFromLesson(lesson);
    // The range and motion `impulse render` shows (timeline.hpp decides it for both).
    const LessonMotion shown = lessonMotion(lesson, render.from, render.to);
    const double from = shown.range.from, to = shown.range.to;
    const SimulationResult& motion = shown.result;
    TimeSeriesSettings ts;
    ts.from = from;
    ts.to = to;
    ts.rate = settings.sampleRate;

    json out;
    out["format"] = "impulse-page 1";
    out["title"] = lesson.title;
    out["question"] = lesson.question;
    out["models"] = {{"gravity", motion.models.gravity}, {"rotation", motion.models.rotation}};
    out["gravity"] = xy(lesson.settings.gravity);
    out["bodies"] = bodiesJson(lesson);
    out["joints"] = jointsJson(lesson);
    out["from"] = from;
    out["to"] = to;
    // The lesson's own slow motion, else the one that makes each impact visible at 30 fps (as render's default).
    const SlowMotion slow = defaultSlowMotion(motion, 30);
    out["slow_motion"] = {{"factor", std::max(render.slowMotion.value_or(slow.factor), 1.0)},
                          {"window", render.slowWindow.value_or(slow.window)}};
    out["overlays"] = overlaysJson(render.overlays);
    out["theme"] = settings.theme;
    out["themes"] = {{"light", themeJson(loadTheme("light"), lesson.bodies)},
                     {"dark", themeJson(loadTheme("dark"), lesson.bodies)}};
    out["impacts"] = impactsJson(motion);
    out["samples"] = samplesJson(sampleMotion(motion, ts));
    out["solution"] = solutionJson(lesson, first, find);
    json text = json::array();
    for (const SolutionStep& s : workedSolution(lesson, first)) text.push_back({{"title", s.title}, {"lines", s.lines}});
    out["text_steps"] = text;
    out["quiz"] = quizJson(lesson, first, find, settings.tolerance);
    out["report"] = jsonReport(lesson, motion);
    return out;
}

}  // namespace impulse
