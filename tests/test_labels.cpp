// Readable at any scale: placed labels, small bodies, the impact framing, coinciding arrows and the
// inset at small sizes. Frames are painted into a Drawing (no OpenGL) and read back by role; the
// checks here are plain geometry written for the test (point in disc, box, polygon or triangle),
// not the placer's own tests, and every crowded scene is also checked unplaced, where the same
// checks must find the overlaps the placer removes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "lesson/lesson.hpp"
#include "render/camera.hpp"
#include "render/coincident_arrows.hpp"
#include "render/drawing.hpp"
#include "render/frame_painter.hpp"
#include "render/render_job.hpp"
#include "render/render_settings.hpp"
#include "render/theme.hpp"
#include "render/timeline.hpp"

using namespace impulse;
namespace fs = std::filesystem;

namespace {

Lesson lessonNamed(const std::string& file) { return loadLesson(std::string(IMPULSE_LESSONS_DIR) + "/" + file); }

// A lesson's motion as `impulse render` runs it, and the settings with every overlay on.
struct Scene {
    Lesson lesson;
    SimulationResult result;
    RenderSettings settings;
};

Scene sceneOf(const std::string& file, bool allOverlays, int width = 1280, int height = 720) {
    Scene sc{lessonNamed(file), {}, {}};
    sc.settings = settingsFromLesson(sc.lesson);
    sc.settings.width = width, sc.settings.height = height;
    if (allOverlays)
        for (const std::string& name : lessonOverlayNames()) REQUIRE(setOverlay(sc.settings.overlays, name, true));
    LessonMotion m = lessonMotion(sc.lesson, sc.settings.from, sc.settings.to);
    sc.result = std::move(m.result);
    sc.settings.from = m.range.from, sc.settings.to = m.range.to;
    return sc;
}

struct Painted {
    Theme theme;
    FontAtlas font;
    Drawing drawing;
    explicit Painted(const RenderSettings& s)
        : theme(loadTheme(s.theme)), font(theme.fontPath, 48.0f, false), drawing(s.width, s.height, font) {}
};

void paint(Painted& p, const Scene& sc, const RenderSettings& s, const Camera& camera, double t) {
    FramePainter(sc.lesson, sc.result, p.theme, camera, s).paint(p.drawing, t, false);
}

// --- The geometry of the checks -------------------------------------------------------------

bool insideConvex(const std::vector<Vec2>& poly, const Vec2& p) {
    int sign = 0;
    for (size_t k = 0; k < poly.size(); ++k) {
        const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
        const double c = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
        if (std::abs(c) < 1e-12) continue;
        const int s = c > 0 ? 1 : -1;
        if (sign != 0 && s != sign) return false;
        sign = s;
    }
    return true;
}

// Is p (px) inside the shape of a body item as drawn?
bool insideBody(const DrawItem& item, const Vec2& p) {
    if (const auto* d = std::get_if<DiscShape>(&item)) return (p - d->c).norm() < d->radius;
    if (const auto* r = std::get_if<RingShape>(&item)) return (p - r->c).norm() < r->radius + 0.5 * r->width;
    if (const auto* b = std::get_if<BoxShape>(&item)) {
        const Vec2 local = turnedOnScreen(p - b->c, -b->angle);
        return std::abs(local.x()) < b->half.x() && std::abs(local.y()) < b->half.y();
    }
    if (const auto* g = std::get_if<PolygonShape>(&item)) return insideConvex(g->vertices, turnedOnScreen(p - g->c, -g->angle));
    return false;
}

std::vector<Vec2> headCorners(const TriangleShape& t) {
    const Vec2 d = (t.tip - t.base).normalized();
    const Vec2 across(-d.y(), d.x());
    return {t.tip, t.base + t.halfWidth * across, t.base - t.halfWidth * across};
}

// Every arrow head drawn (straight and curved arrows), as triangles.
std::vector<std::vector<Vec2>> arrowHeads(const Drawing& d) {
    std::vector<std::vector<Vec2>> out;
    for (const DrawItem& item : d.items()) {
        if (const auto* a = std::get_if<ArrowShape>(&item)) {
            const ArrowParts parts = arrowParts(*a);
            if (parts.drawn) out.push_back(headCorners(parts.head));
        } else if (const auto* a = std::get_if<ArcArrowShape>(&item)) {
            const ArcArrowParts parts = arcArrowParts(*a);
            if (parts.drawn) out.push_back(headCorners(parts.head));
        }
    }
    return out;
}

// A static body's hatching, or an outline (a moving body's fill is checked instead).
bool hatched(const DrawItem& item) {
    if (const auto* b = std::get_if<BoxShape>(&item)) return b->fill != Fill::Solid;
    if (const auto* g = std::get_if<PolygonShape>(&item)) return g->fill != Fill::Solid;
    return false;
}

struct TextBox {
    std::string text;
    PixelBox box;
};

std::vector<TextBox> textsOf(const Drawing& d, Role role) {
    std::vector<TextBox> out;
    for (size_t k = 0; k < d.items().size(); ++k)
        if (const auto* t = std::get_if<TextShape>(&d.items()[k]); t && d.roles()[k] == role)
            out.push_back({t->utf8, PixelBox::at(t->topLeft, t->extent)});
    return out;
}

// What is wrong with a frame's labels: two that overlap, one over a body or an arrow head (tested
// on a 1 px grid over each label's text), one off the frame.
std::vector<std::string> labelProblems(const Drawing& d) {
    std::vector<std::string> out;
    const std::vector<TextBox> labels = textsOf(d, Role::Label);
    for (size_t i = 0; i < labels.size(); ++i)
        for (size_t j = i + 1; j < labels.size(); ++j)
            if (labels[i].box.overlaps(labels[j].box)) out.push_back("'" + labels[i].text + "' overlaps '" + labels[j].text + "'");
    const auto heads = arrowHeads(d);
    for (const TextBox& l : labels) {
        const PixelBox& b = l.box;
        if (b.x0 < 0 || b.y0 < 0 || b.x1 > d.width() || b.y1 > d.height()) out.push_back("'" + l.text + "' leaves the frame");
        bool onBody = false, onHead = false;
        for (double y = b.y0 + 0.5; y < b.y1; y += 1)
            for (double x = b.x0 + 0.5; x < b.x1; x += 1) {
                const Vec2 p(x, y);
                for (size_t k = 0; k < d.items().size() && !onBody; ++k)
                    onBody = d.roles()[k] == Role::Body && insideBody(d.items()[k], p);
                for (size_t k = 0; k < heads.size() && !onHead; ++k) onHead = insideConvex(heads[k], p);
            }
        if (onBody) out.push_back("'" + l.text + "' covers a body");
        if (onHead) out.push_back("'" + l.text + "' covers an arrow head");
    }
    return out;
}

// Readouts (title, time, energy, the inset's texts and plate) that cover a moving body. A static
// body (hatched) may run under them: a wall framed by its puck runs off the frame at some edge.
std::vector<std::string> readoutProblems(const Drawing& d) {
    std::vector<std::string> out;
    for (size_t r = 0; r < d.items().size(); ++r) {
        if (d.roles()[r] != Role::Readout) continue;
        const DrawItem& item = d.items()[r];
        if (!std::holds_alternative<TextShape>(item) && !std::holds_alternative<BoxShape>(item)) continue;
        const PixelBox b = itemBounds(item);
        bool covers = false;
        for (double y = b.y0 + 0.5; y < b.y1 && !covers; y += 2)
            for (double x = b.x0 + 0.5; x < b.x1 && !covers; x += 2)
                for (size_t k = 0; k < d.items().size() && !covers; ++k)
                    covers = d.roles()[k] == Role::Body && !hatched(d.items()[k]) && insideBody(d.items()[k], Vec2(x, y));
        if (covers) out.push_back(std::holds_alternative<TextShape>(item) ? "'" + std::get<TextShape>(item).utf8 + "'" : "the inset");
    }
    return out;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : "; ") + x;
    return s;
}

// The instants of a crowded impact: at it, and a frame after.
std::vector<double> impactInstants(const Scene& sc) { return {sc.result.collisions.at(0).time, sc.result.collisions.at(0).time + 1.0 / 30}; }

}  // namespace

TEST_CASE("labels never overlap each other, a body or an arrow head, with every overlay on (7.2 and a hinged rod)") {
    for (const std::string file : {"7.2-spinning-boxes.toml", "ball-strikes-hinged-rod.toml", "ball-on-wall.toml"}) {
        const Scene sc = sceneOf(file, true);
        for (const bool impactFraming : {true, false}) {
            const Camera camera = impactFraming ? frameImpacts(sc.result, {0}, 1280, 720)
                                                : frameMotion(sc.result, makeTimeline(sc.result, sc.settings, sc.lesson.settings.duration).times,
                                                              1280, 720, std::nullopt);
            for (double t : impactInstants(sc)) {
                CAPTURE(file);
                CAPTURE(impactFraming);
                CAPTURE(t);
                RenderSettings s = sc.settings;
                s.still = true;
                Painted placed(s);
                paint(placed, sc, s, camera, t);
                CHECK(joined(labelProblems(placed.drawing)) == "");
                CHECK(textsOf(placed.drawing, Role::Label).size() >= 8);  // crowded: names, n, p, j n, r1, ...
                CHECK(joined(readoutProblems(placed.drawing)) == "");
                if (!impactFraming) continue;
                // The same frame with the labels where their painters put them (the layout before
                // the placer): the checks above find what was wrong there.
                s.placeLabels = false;
                Painted unplaced(s);
                paint(unplaced, sc, s, camera, t);
                CHECK_FALSE(labelProblems(unplaced.drawing).empty());
            }
        }
    }
}

TEST_CASE("a label that had to move away from what it names gets a leader line to it") {
    // 7.1 at its impact, framed on it: ball 1's j n points into ball 1, so its label cannot sit at the
    // arrow's tip (inside the ball) and is drawn outside with a line back to the tip.
    const Scene sc = sceneOf("7.1-oblique-balls.toml", false);
    RenderSettings s = sc.settings;
    s.still = true;
    const Camera camera = frameImpacts(sc.result, {0}, 1280, 720);
    Painted p(s);
    paint(p, sc, s, camera, 0.0);
    const CollisionRecord& rec = sc.result.collisions.at(0);
    // j < 0: body 1 gets j n, pointing from the contact back into ball 1 (0.16 of the height long).
    const Vec2 tip = camera.toPixel(rec.impulseCentre) + 0.16 * 720 * Vec2(-rec.normal.x(), rec.normal.y());
    int leaders = 0;
    for (size_t k = 0; k < p.drawing.items().size(); ++k)
        if (const auto* l = std::get_if<LineShape>(&p.drawing.items()[k]); l && p.drawing.roles()[k] == Role::Label)
            leaders += (l->b - tip).norm() < 1.5;
    CHECK(leaders == 1);
    CHECK(labelProblems(p.drawing).empty());
}

TEST_CASE("a body is never drawn smaller than 16 px across, and the frame says so (the ballistic pendulum)") {
    // Framed on the whole motion, the bullet's approach (it starts touching: a lead of about
    // 0.05 s at ~900 m/s) makes a ~100 m view: the 0.2 m block would be a few pixels wide and the
    // 6 mm bullet under one. Each is drawn 16 px across (at 720 lines), and the legend names them.
    const Scene sc = sceneOf("ballistic-pendulum.toml", false);
    const std::vector<double> times = makeTimeline(sc.result, sc.settings, sc.lesson.settings.duration).times;
    const Camera camera = frameMotion(sc.result, times, 1280, 720, std::nullopt);
    REQUIRE(camera.toPixels(0.2) < 8);  // the block at its true size: under half the minimum
    RenderSettings s = sc.settings;
    s.still = true;
    for (double minimum : {16.0, 0.0}) {
        CAPTURE(minimum);
        s.minBodyPx = minimum;
        Painted p(s);
        paint(p, sc, s, camera, 0.2);
        double block = 0, bullet = 0;
        for (size_t k = 0; k < p.drawing.items().size(); ++k) {
            if (p.drawing.roles()[k] != Role::Body) continue;
            const DrawItem& item = p.drawing.items()[k];
            if (const auto* b = std::get_if<BoxShape>(&item); b && b->fill == Fill::Solid) block = 2 * b->half.x();
            if (const auto* d = std::get_if<DiscShape>(&item)) bullet = 2 * d->radius;
        }
        std::string note;
        for (const TextBox& t : textsOf(p.drawing, Role::Readout))
            if (t.text.rfind("not to scale", 0) == 0) note = t.text;
        if (minimum > 0) {
            // The block is square: across its bounding circle is its diagonal, so its side is 16/sqrt 2.
            CHECK(block == doctest::Approx(16 / std::sqrt(2.0)).epsilon(1e-6));
            CHECK(bullet == doctest::Approx(16).epsilon(1e-6));
            CHECK(note.find("block drawn") != std::string::npos);
            CHECK(note.find("bullet drawn") != std::string::npos);
        } else {
            CHECK(block == doctest::Approx(camera.toPixels(0.2)).epsilon(1e-9));
            CHECK(bullet == doctest::Approx(camera.toPixels(0.006)).epsilon(1e-9));
            CHECK(note.empty());
        }
    }
}

TEST_CASE("--frame impact: the contact and the bodies in it are in view and fill half the frame") {
    // 7.1 at t = 0: ball 1 (r = 1) at the origin, ball 2 touching it at 30 degrees, their
    // centres 2 m apart. The box around both balls is [-1, 2 cos30 + 1] x [-1, 2 sin30 + 1]; it
    // fills half the width or half of the 80% of the height kept for the scene, whichever is tighter.
    {
        const Scene sc = sceneOf("7.1-oblique-balls.toml", false);
        const Camera cam = frameImpacts(sc.result, {0}, 1280, 720);
        const double c30 = std::cos(M_PI / 6);
        const Vec2 lo(-1, -1), hi(2 * c30 + 1, 2 * 0.5 + 1);
        const Vec2 a = cam.toPixel(Vec2(lo.x(), hi.y())), b = cam.toPixel(Vec2(hi.x(), lo.y()));  // top-left, bottom-right
        CHECK(a.x() >= 0);
        CHECK(a.y() >= 0);
        CHECK(b.x() <= 1280);
        CHECK(b.y() <= 720);
        CHECK(std::max((b.x() - a.x()) / 1280, (b.y() - a.y()) / (0.8 * 720)) == doctest::Approx(kImpactFill));
        const Vec2 contact = cam.toPixel(sc.result.collisions[0].points[0].point);
        CHECK(std::abs(contact.x() - 640) < 0.5 * kImpactFill * 1280);
        CHECK(std::abs(contact.y() - 360) < 0.5 * kImpactFill * 720);
    }
    {
        // The ballistic pendulum: the bullet (r = 3 mm, its centre at x = -0.103) and the block
        // (0.2 m square at the origin) at the impact: [-0.106, 0.1] x [-0.1, 0.1], height-bound.
        const Scene sc = sceneOf("ballistic-pendulum.toml", false);
        const Camera cam = frameImpacts(sc.result, {0}, 1280, 720);
        CHECK(cam.toPixels(0.2) == doctest::Approx(kImpactFill * 0.8 * 720));
        CHECK(cam.toPixel(Vec2(-0.106, 0.1)).x() >= 0);
        CHECK(cam.toPixel(Vec2(0.1, -0.1)).y() <= 720);
    }
}

TEST_CASE("render --frame and [render] frame: impact by default for --still impact, checked names") {
    using impulse_tests::cli::Scratch;
    const Scratch scratch("frame-impact");
    const Lesson lesson = lessonNamed("ballistic-pendulum.toml");
    RenderSettings s = settingsFromLesson(lesson);
    s.width = 320, s.height = 180;
    RenderJob job;
    job.outDir = (scratch.dir / "svg").string();
    job.still = "impact";
    job.format = "svg";
    const auto blockWidth = [&](const RenderSettings& settings) {
        const RenderSummary r = renderLesson(lesson, settings, job);
        const std::string svg = impulse_tests::cli::fileText(r.files.at(1));  // impact1_at
        // The block: the first filled rect of a body colour (the theme's first body colour is #e4572e).
        const size_t at = svg.find("fill=\"#e4572e\"");
        REQUIRE(at != std::string::npos);
        const size_t w = svg.rfind("width=\"", at);
        return std::stod(svg.substr(w + 7));
    };
    // Framed on the impact the 0.2 m block is half of the 144 px kept for the scene; framed on the
    // motion (~100 m) it is the legible minimum's square, 16 px across its diagonal at 720 lines.
    CHECK(blockWidth(s) == doctest::Approx(0.5 * 0.8 * 180).epsilon(1e-3));
    s.frame = Framing::Motion;
    CHECK(blockWidth(s) == doctest::Approx(16 * 180 / 720.0 / std::sqrt(2.0)).epsilon(1e-3));
    CHECK(framingNamed("impact") == Framing::Impact);
    CHECK(framingNamed("motion") == Framing::Motion);
    CHECK_FALSE(framingNamed("contact").has_value());
    const std::string ball = "[[body]]\nshape = \"circle\"\nradius = 0.1\nmass = 1\n";
    const std::string bad = "title = \"t\"\n" + ball + "name = \"a\"\nposition = [0, 0]\nspeed = 1\n" + ball +
                            "name = \"b\"\nposition = [1, 0]\n[render]\nframe = \"contact\"\n";
    try {
        parseLesson(bad, "bad-frame.toml");
        FAIL("a bad [render] frame must be rejected");
    } catch (const LessonError& e) {
        const std::string what = e.what();
        INFO(what);
        CHECK(what.find("bad-frame.toml:16:") != std::string::npos);
        CHECK(what.find("frame") != std::string::npos);
        CHECK(what.find("\"motion\" or \"impact\"") != std::string::npos);
    }
}

TEST_CASE("coinciding arrows: equal widths are set apart sideways, a wide one under a narrow one stays merged") {
    const Theme theme = loadTheme("light");
    const FontAtlas font(theme.fontPath, 48.0f, false);
    Drawing d(400, 200, font);
    d.clear(theme.background);
    d.arrow(Vec2(100, 100), Vec2(200, 100), 4, theme.impulse);    // 0
    d.arrow(Vec2(100, 100), Vec2(160, 101), 4, theme.normal);     // 1: same tail, under 1 degree off, same width
    d.arrow(Vec2(100, 100), Vec2(100, 20), 4, theme.tangent);     // 2: same tail, another direction
    d.arrow(Vec2(300, 100), Vec2(380, 100), 8, theme.impulse);    // 3
    d.arrow(Vec2(300, 100), Vec2(350, 100), 3, theme.normal);     // 4: narrow on wide (8/3 > 1.6): merged
    CHECK(separateCoincidentArrows(d, 2) == 1);
    const auto arrow = [&](int k) { return std::get<ArrowShape>(d.items()[size_t(k) + 0]); };
    // Arrow 1 moved perpendicular to itself by half of each width plus the gap: 4 + 2 = 6 px.
    const Vec2 u = (Vec2(160, 101) - Vec2(100, 100)).normalized();
    const Vec2 moved = arrow(1).a - Vec2(100, 100);
    CHECK(moved.norm() == doctest::Approx(6));
    CHECK(std::abs(moved.dot(u)) < 1e-9);
    CHECK((arrow(1).b - arrow(1).a - Vec2(60, 1)).norm() < 1e-9);  // same length and direction
    CHECK(arrow(0).a == Vec2(100, 100));
    CHECK(arrow(2).a == Vec2(100, 100));
    CHECK(arrow(4).a == Vec2(300, 100));

    // At 7.1's impact n runs under -j n (both from the contact along n): merged, n the narrower on
    // top, and both labels shown clear of each other.
    const Scene sc = sceneOf("7.1-oblique-balls.toml", false);
    RenderSettings s = sc.settings;
    s.still = true;
    Painted p(s);
    paint(p, sc, s, frameImpacts(sc.result, {0}, 1280, 720), 0.0);
    const std::vector<TextBox> labels = textsOf(p.drawing, Role::Label);
    const auto find = [&](const std::string& t) {
        return std::find_if(labels.begin(), labels.end(), [&](const TextBox& b) { return b.text == t; });
    };
    REQUIRE(find("n") != labels.end());
    REQUIRE(find("−j n") != labels.end());
    CHECK_FALSE(find("n")->box.overlaps(find("−j n")->box));
    CHECK(labelProblems(p.drawing).empty());
}

TEST_CASE("the energy inset at 320x180: drawn legibly (text at least 8 px) in a corner clear of the bodies") {
    // Before, the inset was 0.36 x 0.34 of the frame with text at 0.8 of the frame's scale: at
    // 320x180, 115x61 px, too small for its axes (the render failed), and 3 px text.
    Scene sc = sceneOf("7.2-spinning-boxes.toml", false, 320, 180);
    sc.settings.overlays.energyPlot = true;
    const std::vector<double> times = makeTimeline(sc.result, sc.settings, sc.lesson.settings.duration).times;
    const Camera camera = frameMotion(sc.result, times, 320, 180, std::nullopt);
    for (bool still : {true, false}) {
        CAPTURE(still);
        RenderSettings s = sc.settings;
        s.still = still;
        Painted p(s);
        paint(p, sc, s, camera, 0.0);
        int insetTexts = 0;
        for (size_t k = 0; k < p.drawing.items().size(); ++k)
            if (const auto* t = std::get_if<TextShape>(&p.drawing.items()[k]); t && p.drawing.roles()[k] == Role::Readout) {
                if (t->utf8 == "KE (J)" || t->utf8 == "px (kg m/s)" || t->utf8 == "0") {
                    ++insetTexts;
                    CHECK(t->size >= 8 - 1e-9);
                }
            }
        CHECK(insetTexts >= 3);
        CHECK(readoutProblems(p.drawing).empty());
    }
    // And through the whole render (the error it gave before).
    const impulse_tests::cli::Scratch scratch("inset-320");
    RenderJob job;
    job.outDir = scratch.dir.string();
    job.still = "impact";
    RenderSettings s = sc.settings;
    CHECK_NOTHROW(renderLesson(sc.lesson, s, job));
}

TEST_CASE("a struck hinged chain shows each pin's reaction at the impact: J pin at A, J hinge at B, and not before") {
    // double-pendulum-struck: A gives the upper rod -5/29 N s and B gives it -10/29 N s, both
    // along -x (the hinged chain's record). Framed on the whole motion, so that A is in view.
    const Scene sc = sceneOf("double-pendulum-struck.toml", false);
    const Camera camera =
        frameMotion(sc.result, makeTimeline(sc.result, sc.settings, sc.lesson.settings.duration).times, 1280, 720, std::nullopt);
    const double t0 = sc.result.collisions.at(0).time;
    const auto labelled = [&](double t) {
        RenderSettings s = sc.settings;
        s.still = true;
        Painted p(s);
        paint(p, sc, s, camera, t);
        std::vector<std::string> names;
        for (const TextBox& b : textsOf(p.drawing, Role::Label)) names.push_back(b.text);
        return names;
    };
    const auto has = [](const std::vector<std::string>& v, const std::string& x) {
        return std::find(v.begin(), v.end(), x) != v.end();
    };
    const std::vector<std::string> at = labelled(t0 + 1e-9), before = labelled(t0 - 0.01);
    CHECK(has(at, "J pin"));
    CHECK(has(at, "J hinge"));
    CHECK_FALSE(has(before, "J hinge"));
}
