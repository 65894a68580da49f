// The vector back ends: the SVG and PDF writers read the same Drawing the OpenGL canvas draws,
// and the sheet's question figure is the lesson as given. SVG is parsed with expat (an XML
// parser independent of the writer); PNGs are decoded by stb_image.
#include <doctest/doctest.h>

#include <expat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lesson/lesson.hpp"
#include "png_image.hpp"
#include "render/drawing.hpp"
#include "render/font_atlas.hpp"
#include "render/pdf_writer.hpp"
#include "render/render_job.hpp"
#include "render/render_settings.hpp"
#include "render/svg_writer.hpp"
#include "render/theme.hpp"
#include "cli_support.hpp"

namespace fs = std::filesystem;
using namespace impulse;
using impulse_tests::Image;
using impulse_tests::loadPng;
using impulse_tests::cli::fileText;
using impulse_tests::cli::Scratch;

namespace {

const std::string kLessons = IMPULSE_LESSONS_DIR;

// An SVG document as expat reads it: every element with its attributes, and each <text>'s
// characters.
struct SvgElement {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string text;  // character data directly inside (for <text>)
};
struct ParsedSvg {
    bool wellFormed = false;
    std::string error;
    std::vector<SvgElement> elements;  // in document order
    int count(const std::string& name) const {
        int n = 0;
        for (const auto& e : elements) n += e.name == name;
        return n;
    }
    int countClass(const std::string& cls) const {
        int n = 0;
        for (const auto& e : elements) n += e.attributes.count("class") && e.attributes.at("class") == cls;
        return n;
    }
    std::vector<std::string> texts() const {
        std::vector<std::string> out;
        for (const auto& e : elements)
            if (e.name == "text") out.push_back(e.text);
        return out;
    }
};

ParsedSvg parseSvg(const std::string& xml) {
    struct State {
        ParsedSvg svg;
        std::vector<size_t> open;
    } st;
    XML_Parser p = XML_ParserCreate("UTF-8");
    XML_SetUserData(p, &st);
    XML_SetElementHandler(
        p,
        [](void* data, const XML_Char* name, const XML_Char** attrs) {
            auto* s = static_cast<State*>(data);
            SvgElement e;
            e.name = name;
            for (int k = 0; attrs[k]; k += 2) e.attributes[attrs[k]] = attrs[k + 1];
            s->open.push_back(s->svg.elements.size());
            s->svg.elements.push_back(e);
        },
        [](void* data, const XML_Char*) { static_cast<State*>(data)->open.pop_back(); });
    XML_SetCharacterDataHandler(p, [](void* data, const XML_Char* chars, int len) {
        auto* s = static_cast<State*>(data);
        if (!s->open.empty()) s->svg.elements[s->open.back()].text.append(chars, size_t(len));
    });
    st.svg.wellFormed = XML_Parse(p, xml.data(), int(xml.size()), 1) == XML_STATUS_OK;
    if (!st.svg.wellFormed) st.svg.error = XML_ErrorString(XML_GetErrorCode(p));
    XML_ParserFree(p);
    return st.svg;
}

// "translate(x y) rotate(a)" of a shape's group: its centre.
Vec2 translation(const std::string& transform) {
    double x = 0, y = 0;
    REQUIRE(std::sscanf(transform.c_str(), "translate(%lf %lf)", &x, &y) == 2);
    return Vec2(x, y);
}

impulse_tests::Rgb hexRgb(const std::string& s) { return impulse_tests::hexColour(s); }

RenderSummary renderStill(const Lesson& lesson, const RenderSettings& s, const fs::path& dir, const std::string& t,
                          const std::string& format) {
    RenderJob job;
    job.outDir = dir.string();
    job.still = t;
    job.format = format;
    return renderLesson(lesson, s, job);
}

bool samePixels(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgb == b.rgb;
}

}  // namespace

TEST_CASE("the SVG writer writes each item of a drawing as its element, well-formed, text as text") {
    const Theme theme = loadTheme("light");
    const FontAtlas font(theme.fontPath);
    Drawing d(200, 100, font);
    d.clear(Rgba{1, 1, 1, 1});
    d.disc(Vec2(20, 20), 10, Rgba{1, 0, 0, 1});
    d.ring(Vec2(20, 20), 12, 2, Rgba{0, 0, 0, 0.5f});
    d.hatchedBox(Vec2(100, 80), Vec2(90, 10), 0, 12, Rgba{0.5f, 0.5f, 0.5f, 1});
    d.arrow(Vec2(50, 50), Vec2(150, 50), 4, Rgba{0, 0, 1, 1});
    d.arrow(Vec2(50, 50), Vec2(50.5, 50), 4, Rgba{0, 0, 1, 1});  // under a pixel long: not drawn
    d.arcArrow(Vec2(100, 50), 30, 0, 2, 3, Rgba{1, 0.5f, 0, 1});
    d.text(Vec2(10, 60), "ω = 5 & <v>", 17, Rgba{0, 0, 0, 1});
    const ParsedSvg svg = parseSvg(svgDocument(d, screenFrame(d)));
    INFO(svg.error);
    REQUIRE(svg.wellFormed);
    REQUIRE(!svg.elements.empty());
    CHECK(svg.elements[0].name == "svg");
    CHECK(svg.elements[0].attributes.at("version") == "1.1");
    CHECK(svg.elements[0].attributes.at("xmlns") == "http://www.w3.org/2000/svg");
    CHECK(svg.elements[0].attributes.at("viewBox") == "0 0 200 100");
    CHECK(svg.count("circle") == 2);  // the disc and the ring
    CHECK(svg.countClass("arrow") == 1);
    CHECK(svg.countClass("arc-arrow") == 1);
    CHECK(svg.count("clipPath") == 1);  // the hatching, clipped to its box
    REQUIRE(svg.texts() == std::vector<std::string>{"ω = 5 & <v>"});  // escaped and read back as written
    // The arrow's head ends at b: the head's polygon has a corner at (150, 50).
    bool tip = false;
    for (size_t k = 0; k + 2 < svg.elements.size(); ++k)
        if (svg.elements[k].attributes.count("class") && svg.elements[k].attributes.at("class") == "arrow")
            tip = svg.elements[k + 2].name == "polygon" && svg.elements[k + 2].attributes.at("points").rfind("150,50 ", 0) == 0;
    CHECK(tip);
}

TEST_CASE("the vector back ends' font (metrics only, no glyph texture) lays text out as the canvas's does") {
    const Theme theme = loadTheme("light");
    const FontAtlas full(theme.fontPath), metrics(theme.fontPath, 48.0f, false);
    CHECK(full.pixels().size() == size_t(full.size()) * size_t(full.size()));
    CHECK(metrics.pixels().empty());
    CHECK(metrics.ascent() == full.ascent());
    CHECK(metrics.lineHeight() == full.lineHeight());
    for (char32_t cp : decodeUtf8("Ab 1|v| = 0.782 m/s ω −j n ₁ ² ·×?")) {
        CAPTURE(int(cp));
        CHECK(metrics.glyph(cp).advance == full.glyph(cp).advance);
    }
    CHECK(full.family() == "DejaVu Sans");  // the theme's font, asked for by name in the SVG
}

TEST_CASE("SVG and PNG of the same still show the same bodies, labels and arrows (7.2 at its impact)") {
    const Lesson lesson = loadLesson(kLessons + "/7.2-spinning-boxes.toml");
    const RenderSettings s = settingsFromLesson(lesson);
    const Scratch scratch("vector-same-still");
    const fs::path& dir = scratch.dir;
    const RenderSummary png = renderStill(lesson, s, dir, "0", "png");
    const RenderSummary svgRun = renderStill(lesson, s, dir, "0", "svg");
    REQUIRE(png.files.size() == 1);
    REQUIRE(svgRun.files.size() == 1);
    CHECK(fs::path(svgRun.files[0]).filename() == "still_t0.0000.svg");
    const ParsedSvg svg = parseSvg(fileText(svgRun.files[0]));
    INFO(svg.error);
    REQUIRE(svg.wellFormed);

    // What the lesson says must show at its impact (t = 0, drawn after it): two boxes named as in
    // the lesson, each moving and spinning (velocity arrows, spin arcs), the normal n, the
    // tangent p and the impulses j n and -j n: 2 + 2 + 2 = 6 straight arrows, 2 arcs.
    const std::vector<std::string> texts = svg.texts();
    const auto has = [&](const std::string& t) { return std::find(texts.begin(), texts.end(), t) != texts.end(); };
    CHECK(has(lesson.title));
    CHECK(has(lesson.names[0]));
    CHECK(has(lesson.names[1]));
    CHECK(has("n"));
    CHECK(has("p"));
    CHECK(has("j n"));
    CHECK(has("−j n"));
    CHECK(has("t = 0.000 s"));
    CHECK(svg.countClass("arrow") == 6);
    CHECK(svg.countClass("arc-arrow") == 2);

    // The bodies: a filled rect per box in its theme colour, at a place where the PNG shows that
    // colour too (inside the box, away from its centre's marker and arrows).
    const impulse_tests::Palette palette =
        impulse_tests::readPalette((fs::path(kLessons).parent_path() / "assets" / "theme-light.toml").string());
    const Image img = loadPng(png.files[0]);
    int boxes = 0;
    for (size_t k = 0; k + 1 < svg.elements.size(); ++k) {
        const SvgElement& g = svg.elements[k];
        const SvgElement& r = svg.elements[k + 1];
        if (g.name != "g" || r.name != "rect" || !r.attributes.count("fill") || r.attributes.count("stroke")) continue;
        const impulse_tests::Rgb fill = hexRgb(r.attributes.at("fill"));
        const bool bodyColour = impulse_tests::distance(fill, palette.bodies[0]) == 0 ||
                                impulse_tests::distance(fill, palette.bodies[1]) == 0;
        if (!bodyColour) continue;
        ++boxes;
        // Half-way from the centre toward each corner, turned as the group is: at least two of
        // the four are clear of the arrows, arcs and labels drawn over the box.
        const double hx = -std::stod(r.attributes.at("x")), hy = -std::stod(r.attributes.at("y"));
        double angle = 0;
        const std::string& tr = g.attributes.at("transform");
        if (const size_t at = tr.find("rotate("); at != std::string::npos) angle = std::stod(tr.substr(at + 7)) * M_PI / 180;
        int matching = 0;
        for (const Vec2& local : {Vec2(-0.5 * hx, -0.5 * hy), Vec2(0.5 * hx, -0.5 * hy), Vec2(0.5 * hx, 0.5 * hy),
                                  Vec2(-0.5 * hx, 0.5 * hy)}) {
            const Vec2 q = translation(tr) + Vec2(std::cos(angle) * local.x() - std::sin(angle) * local.y(),
                                                  std::sin(angle) * local.x() + std::cos(angle) * local.y());
            matching += impulse_tests::nearestInNeighbourhood(img, q, fill) <= 3;
        }
        CAPTURE(r.attributes.at("fill"));
        CHECK(matching >= 2);
    }
    CHECK(boxes == 2);
}

TEST_CASE("SVG and PNG of a crowded still place every label alike (7.2 at its impact, every overlay on)") {
    // One Drawing per frame, its labels placed before either back end sees it: each SVG <text>
    // (its top-left from the baseline less the font's ascent, its measured width) holds, in the
    // PNG, pixels of its own colour. With every overlay on, most labels are moved by the placer,
    // so a back end that placed them on its own would miss.
    const Lesson lesson = loadLesson(kLessons + "/7.2-spinning-boxes.toml");
    RenderSettings s = settingsFromLesson(lesson);
    for (const std::string& name : lessonOverlayNames()) REQUIRE(setOverlay(s.overlays, name, true));
    const Scratch scratch("vector-same-labels");
    const RenderSummary png = renderStill(lesson, s, scratch.dir, "impact", "png");
    const RenderSummary svgRun = renderStill(lesson, s, scratch.dir, "impact", "svg");
    REQUIRE(png.files.size() == 3);
    REQUIRE(svgRun.files.size() == 3);
    const Image img = loadPng(png.files[1]);  // impact1_at
    const ParsedSvg svg = parseSvg(fileText(svgRun.files[1]));
    REQUIRE(svg.wellFormed);
    const Theme theme = loadTheme("light");
    const FontAtlas font(theme.fontPath, 48.0f, false);
    int texts = 0, found = 0;
    for (const SvgElement& e : svg.elements) {
        if (e.name != "text" || e.attributes.count("transform")) continue;  // the chart's turned y label aside
        const double emPx = std::stod(e.attributes.at("font-size")), size = emPx / font.emPerSize();
        const double x = std::stod(e.attributes.at("x")), top = std::stod(e.attributes.at("y")) - font.ascent() * size / font.bakeSize();
        const double w = std::stod(e.attributes.at("textLength")), h = font.lineHeight() * size / font.bakeSize();
        const impulse_tests::Rgb colour = hexRgb(e.attributes.at("fill"));
        ++texts;
        int best = 1 << 20;
        for (int py = int(top); py < int(top + h); ++py)
            for (int px = int(x); px < int(x + w); ++px)
                if (img.inside(px, py)) best = std::min(best, impulse_tests::distance(img.raw(px, py), colour));
        CAPTURE(e.text);
        CHECK(best <= 90);
        found += best <= 90;
    }
    CHECK(texts >= 20);
    CHECK(found == texts);
}

TEST_CASE("an SVG still needs no OpenGL context and a PDF figure is a one-page PDF sized for print") {
    const Lesson lesson = loadLesson(kLessons + "/ball-on-wall.toml");
    RenderSettings s = settingsFromLesson(lesson);
    s.print = PrintFigure{};
    const Scratch scratch("vector-pdf");
    const fs::path& dir = scratch.dir;
    const RenderSummary r = renderStill(lesson, s, dir, "0", "pdf");
    REQUIRE(r.files.size() == 1);
    const std::string pdf = fileText(r.files[0]);
    CHECK(pdf.rfind("%PDF-1.4\n", 0) == 0);
    CHECK(pdf.find("%%EOF") != std::string::npos);
    CHECK(pdf.find("/Count 1") != std::string::npos);
    // The page: at most the print width and height (pt), cropped from the 1280x720 frame.
    const size_t box = pdf.find("/MediaBox [0 0 ");
    REQUIRE(box != std::string::npos);
    double w = 0, h = 0;
    REQUIRE(std::sscanf(pdf.c_str() + box, "/MediaBox [0 0 %lf %lf]", &w, &h) == 2);
    CHECK(w <= s.print->widthPt + 1e-6);
    CHECK(h <= s.print->heightPt + 1e-6);
    CHECK(std::max(w / s.print->widthPt, h / s.print->heightPt) == doctest::Approx(1).epsilon(1e-3));
    // The xref table's offsets point at the objects they name.
    const size_t xref = std::stoul(pdf.substr(pdf.rfind("startxref\n") + 10));
    REQUIRE(pdf.compare(xref, 4, "xref") == 0);
    for (int k = 1; k <= 5; ++k) {
        const size_t off = std::stoul(pdf.substr(xref + 4 + 5 + 20 * size_t(k), 10));  // "xref\n0 6\n" then 20-byte rows
        CHECK(pdf.compare(off, std::to_string(k).size() + 6, std::to_string(k) + " 0 obj") == 0);
    }
}

TEST_CASE("the question figure of a lesson that starts apart is the still at t = 0, not the impact") {
    // ball-on-wall: the ball starts 1 m from the wall and meets it at t = 0.1732 s.
    const Lesson lesson = loadLesson(kLessons + "/ball-on-wall.toml");
    const double impact = solveLesson(lesson).collisions.front().time;
    REQUIRE(impact > 0.1);
    const Scratch scratch("vector-question");
    const fs::path& dir = scratch.dir;
    const auto run = impulse_tests::cli::impulse({"sheet", "ball-on-wall", "--no-solution", "--out", (dir / "sheet").string()});
    INFO(run.err);
    REQUIRE(run.code == 0);
    // The sheet's options on the command line: motion, spin and names, nothing of the impact.
    const std::vector<std::string> options = {"--show", "velocity,spin,labels", "--hide",
                                              "contact,normal,impulse,momentum,centre_of_mass,time,energy"};
    const auto still = [&](const std::string& t, const std::string& sub) {
        std::vector<std::string> args = {"render", "ball-on-wall", "--out", (dir / sub).string(), "--still", t, "--quiet"};
        args.insert(args.end(), options.begin(), options.end());
        const auto r = impulse_tests::cli::impulse(args);
        INFO(r.err);
        REQUIRE(r.code == 0);
        for (const auto& e : fs::directory_iterator(dir / sub)) return loadPng(e.path().string());
        FAIL("no still written");
        return Image{};
    };
    const Image question = loadPng((dir / "sheet" / "ball-on-wall-question.png").string());
    CHECK(samePixels(question, still("0", "at0")));
    char t[32];
    std::snprintf(t, sizeof t, "%.17g", impact);
    CHECK_FALSE(samePixels(question, still(t, "atImpact")));
    // The sheet shows it as SVG, and says which instant it is.
    const std::string md = fileText(dir / "sheet" / "ball-on-wall-handout.md");
    CHECK(md.find("(ball-on-wall-question.svg)") != std::string::npos);
    CHECK(md.find("$t = 0$ s, as given") != std::string::npos);
    CHECK(parseSvg(fileText(dir / "sheet" / "ball-on-wall-question.svg")).wellFormed);

    // [sheet] figure_time moves it: the still at that time.
    std::string text = fileText(fs::path(kLessons) / "ball-on-wall.toml");
    text += "\n[sheet]\nfigure_time = 0.1\n";
    { std::ofstream(dir / "ball-later.toml") << text; }
    const auto later = impulse_tests::cli::impulse({"sheet", (dir / "ball-later.toml").string(), "--no-solution", "--out", (dir / "later").string()});
    INFO(later.err);
    REQUIRE(later.code == 0);
    std::vector<std::string> args = {"render", (dir / "ball-later.toml").string(), "--out", (dir / "at01").string(),
                                     "--still", "0.1", "--quiet"};
    args.insert(args.end(), options.begin(), options.end());
    REQUIRE(impulse_tests::cli::impulse(args).code == 0);
    CHECK(samePixels(loadPng((dir / "later" / "ball-later-question.png").string()),
                     loadPng((dir / "at01" / "still_t0.1000.png").string())));
    CHECK(fileText(dir / "later" / "ball-later-handout.md").find("$t = 0.1$ s, with their velocities then") !=
          std::string::npos);
}

TEST_CASE("render --format: svg frames by name, and a clear error for what SVG cannot do") {
    const Scratch scratch("vector-cli");
    const auto frames = impulse_tests::cli::impulse(
        {"render", "7.1", "--out", (scratch.dir / "f").string(), "--format", "svg", "--from", "0", "--to", "0.1",
         "--fps", "20", "--quiet"});
    INFO(frames.err);
    REQUIRE(frames.code == 0);
    // floor((0.1 - 0) 20) + 1 = 3 frames.
    for (const char* name : {"frame_00000.svg", "frame_00001.svg", "frame_00002.svg"})
        CHECK(parseSvg(fileText(scratch.dir / "f" / name)).wellFormed);
    CHECK_FALSE(fs::exists(scratch.dir / "f" / "frame_00003.svg"));
    const auto video = impulse_tests::cli::impulse(
        {"render", "7.1", "--out", (scratch.dir / "v").string(), "--format", "svg", "--video", "x.mp4"});
    CHECK(video.code == 1);
    CHECK(video.err.find("--video needs --format png") != std::string::npos);
    const auto bad = impulse_tests::cli::impulse({"render", "7.1", "--out", (scratch.dir / "b").string(), "--format", "jpg"});
    CHECK(bad.code == 2);
    CHECK(bad.err.find("--format") != std::string::npos);
}
