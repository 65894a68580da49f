// The renderer: real frames, small, checked for what they must show. No golden images: every
// expected value comes from the lesson's numbers (closed forms of the motion), the camera that
// frameMotion() returns for the same instants and size, and the theme files' hex colours.
//
// Pixel tests switch every overlay off (arrows and labels would cover the sample points),
// except the arrow test, which switches on the velocity overlay alone.
#include <doctest/doctest.h>

#include "png_image.hpp"
#include "run_process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "lesson/lesson.hpp"
#include "physics/shape.hpp"
#include "physics/world.hpp"
#include "render/camera.hpp"
#include "render/render_error.hpp"
#include "render/render_job.hpp"
#include "render/render_settings.hpp"
#include "render/timeline.hpp"

namespace fs = std::filesystem;
using namespace impulse;

namespace {

const std::string kExe = IMPULSE_EXE;
const std::string kLessons = IMPULSE_LESSONS_DIR;
const std::string kAssets = (fs::path(kLessons).parent_path() / "assets").string();

std::string lessonPath(const std::string& file) { return (fs::path(kLessons) / file).string(); }

// ---------------------------------------------------------------------------------------------
// A fresh temporary folder for everything the tests write, removed when the run ends.
struct TempRoot {
    fs::path root;
    int counter = 0;
    TempRoot() {
        root = fs::temp_directory_path() / ("impulse-render-tests-" + std::to_string(getpid()));
        fs::remove_all(root);
        fs::create_directories(root);
    }
    ~TempRoot() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    // A new, not yet existing path under the root.
    std::string fresh(const std::string& name) { return (root / (name + "-" + std::to_string(++counter))).string(); }
};
TempRoot& temp() {
    static TempRoot t;
    return t;
}

// Colours and PNG files (png_image.hpp).
using impulse_tests::distance;
using impulse_tests::hexColour;
using impulse_tests::Image;
using impulse_tests::loadPng;
using impulse_tests::nearestInNeighbourhood;
using impulse_tests::Palette;
using impulse_tests::readPalette;
using impulse_tests::Rgb;
using impulse_tests::show;

const Palette& lightPalette() {
    static const Palette p = readPalette(kAssets + "/theme-light.toml");
    return p;
}
const Palette& darkPalette() {
    static const Palette p = readPalette(kAssets + "/theme-dark.toml");
    return p;
}

// Distance from c to the segment of colours between a and b (anti-aliased blends of the two).
double distanceToBlend(const Rgb& c, const Rgb& a, const Rgb& b) {
    const double d[3] = {double(b.r - a.r), double(b.g - a.g), double(b.b - a.b)};
    const double v[3] = {double(c.r - a.r), double(c.g - a.g), double(c.b - a.b)};
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double t = dd > 0 ? std::clamp((v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) / dd, 0.0, 1.0) : 0.0;
    double worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(v[k] - t * d[k]));
    return worst;
}

// The background, a grid line, or an anti-aliased blend of them.
bool backgroundOrGrid(const Rgb& c, const Palette& p, double tol = 4) {
    return distanceToBlend(c, p["background"], p["grid"]) <= tol ||
           distanceToBlend(c, p["background"], p["grid_major"]) <= tol ||
           distanceToBlend(c, p["grid"], p["grid_major"]) <= tol;
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The files in a folder, by name (empty if the folder does not exist).
std::set<std::string> listing(const std::string& dir) {
    std::set<std::string> out;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
    return out;
}

std::set<std::string> framesIn(const std::string& dir) {
    std::set<std::string> out;
    for (const auto& name : listing(dir))
        if (name.rfind("frame_", 0) == 0 && name.size() > 4 && name.substr(name.size() - 4) == ".png") out.insert(name);
    return out;
}

std::string frameName(int k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%05d.png", k);
    return buf;
}

// Centroid (continuous pixel coordinates) of the pixels within `tol` of a colour.
struct Blob {
    Vec2 centroid = Vec2::Zero();
    int count = 0;
};
Blob blobOf(const Image& img, const Rgb& colour, int tol = 40) {
    Blob b;
    double sx = 0, sy = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (distance(img.raw(x, y), colour) <= tol) sx += x + 0.5, sy += y + 0.5, ++b.count;
    if (b.count) b.centroid = Vec2(sx / b.count, sy / b.count);
    return b;
}

// ---------------------------------------------------------------------------------------------
// What the renderer is asked to draw, computed here through the public pieces: the run that
// covers the rendered range (lessonMotion, the one decision of the range, as render_job.cpp
// uses it), the frame instants, and the camera
// frameMotion() gives for those instants and that size.
struct Scene {
    Lesson lesson;
    SimulationResult result;
    std::vector<double> times;
    Camera camera;
};

Scene sceneFor(const Lesson& lesson, const RenderSettings& s, std::optional<std::vector<double>> times = {}) {
    Scene sc{lesson, {}, {}, {}};
    LessonMotion m = lessonMotion(lesson, s.from, s.to);
    sc.result = std::move(m.result);
    RenderSettings framed = s;
    framed.from = m.range.from, framed.to = m.range.to;
    sc.times = times ? *times : makeTimeline(sc.result, framed, lesson.settings.duration).times;
    sc.camera = frameMotion(sc.result, sc.times, s.width, s.height, s.camera);
    return sc;
}

Overlays noOverlays() {
    Overlays o;
    o.velocity = o.momentum = o.spin = o.contact = o.normal = o.impulse = false;
    o.centreOfMass = o.labels = o.time = o.energy = false;
    return o;
}

RenderSettings smallSettings(const Lesson& lesson, int w, int h, double fps, std::optional<double> from,
                             std::optional<double> to) {
    RenderSettings s = settingsFromLesson(lesson);
    s.width = w, s.height = h, s.fps = fps, s.from = from, s.to = to;
    s.overlays = noOverlays();
    return s;
}

RenderJob jobIn(const std::string& dir) {
    RenderJob j;
    j.outDir = dir;
    return j;
}

RenderSummary render(const Lesson& lesson, const RenderSettings& s, const RenderJob& job) {
    return renderLesson(lesson, s, job);
}

// Runs a render that must fail with a RenderError; returns its message.
std::string renderError(const Lesson& lesson, const RenderSettings& s, const RenderJob& job) {
    try {
        render(lesson, s, job);
    } catch (const RenderError& e) {
        return e.what();
    } catch (const std::exception& e) {
        FAIL("expected a RenderError, got another exception: " << e.what());
        return "";
    }
    FAIL("expected a RenderError, but the render succeeded");
    return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---------------------------------------------------------------------------------------------
// The command line in a child process, with exit code, stdout and stderr (run_process.hpp).
using Run = impulse_tests::RunResult;

Run runImpulse(const std::vector<std::string>& args, double timeoutSeconds = 30) {
    impulse_tests::RunOptions opt;
    opt.lessonsDir = std::string(IMPULSE_LESSONS_DIR);
    opt.timeoutSeconds = timeoutSeconds;
    const Run r = impulse_tests::runProcess(kExe, args, opt);
    if (r.timedOut) FAIL("impulse timed out after " << timeoutSeconds << " s");
    return r;
}

std::string joined(const std::vector<std::string>& args) {
    std::string s = "impulse";
    for (const auto& a : args) s += " " + a;
    return s;
}

// ---------------------------------------------------------------------------------------------
// Closed forms of the lessons used below (from the lesson files' numbers).

// head-on-elastic: 2 kg at (-1, 0) with 2 m/s, 1 kg at (1, 0) with -1 m/s, radii 0.5, e = 1.
// The 1 m gap closes at 3 m/s: impact at t = 1/3 s. After it (1D elastic closed form):
// v1' = ((m1 - m2) v1 + 2 m2 v2) / (m1 + m2) = 0, v2' = ((m2 - m1) v2 + 2 m1 v1) / (m1 + m2) = 3.
constexpr double kHeadOnImpact = 1.0 / 3.0;
Vec2 headOnHeavy(double t) { return t <= kHeadOnImpact ? Vec2(-1 + 2 * t, 0) : Vec2(-1 + 2 * kHeadOnImpact, 0); }
Vec2 headOnLight(double t) {
    return t <= kHeadOnImpact ? Vec2(1 - t, 0) : Vec2(1 - kHeadOnImpact + 3 * (t - kHeadOnImpact), 0);
}

// ball-dropped-on-floor: released at rest from (0, 2.1) under g = 9.81; its lowest point
// (radius 0.1) reaches the floor's top (y = 0) at t = sqrt(2 * 2 / 9.81) = 0.639 s.
Vec2 droppedBall(double t) { return Vec2(0, 2.1 - 0.5 * 9.81 * t * t); }

// Every pixel of a grid in the frame's middle band (clear of the title at the top and the
// scale bar at the bottom) that is more than `clearance` px from every body's extent.
std::vector<Vec2> farPixels(const Scene& sc, double t, double clearance) {
    const std::vector<Body> state = stateAt(sc.result, t);
    std::vector<Vec2> out;
    const int w = sc.camera.width, h = sc.camera.height;
    for (int y = int(0.2 * h); y <= int(0.85 * h); y += 3)
        for (int x = int(0.03 * w); x <= int(0.97 * w); x += 3) {
            const Vec2 q(x + 0.5, y + 0.5);
            bool far = true;
            for (const Body& b : state) {
                const double reach = sc.camera.toPixels(boundingRadius(b.shape)) + clearance;
                far = far && (q - sc.camera.toPixel(b.position)).norm() > reach;
            }
            if (far) out.push_back(q);
        }
    return out;
}

void checkFarPixels(const Image& img, const Scene& sc, double t, const Palette& p) {
    const std::vector<Vec2> far = farPixels(sc, t, 6);
    REQUIRE_MESSAGE(far.size() >= 200, "too few pixels far from the bodies to test: " << far.size());
    int pure = 0, wrong = 0;
    for (const Vec2& q : far) {
        const Rgb c = img.at(q);
        if (distance(c, p["background"]) <= 3) ++pure;
        if (!backgroundOrGrid(c, p)) {
            if (++wrong <= 3)
                MESSAGE("pixel (" << int(q.x()) << ", " << int(q.y()) << ") far from every body is " << show(c)
                                  << ", not the background " << show(p["background"]) << " or a grid line");
        }
    }
    CHECK(wrong == 0);
    // Most of the empty frame is plain background (grid lines are thin and sparse).
    CHECK_MESSAGE(pure >= int(0.7 * far.size()),
                  pure << " of " << far.size() << " far pixels are the background " << show(p["background"]));
}

}  // namespace

// =============================================================================================
TEST_CASE("frame count, names and size follow --from, --to, --fps and --size") {
    const Lesson lesson = loadLesson(lessonPath("head-on-elastic.toml"));
    struct Case {
        int fromMs, toMs, fps, w, h;
    };
    // Expected count: floor((to - from) fps) + 1, both ends included, in exact integer arithmetic
    // (0.1 to 0.4 s at 10 fps is exactly 3 intervals, although (0.4 - 0.1) * 10 < 3 in doubles).
    for (const Case& c : {Case{50, 620, 12, 96, 54}, Case{100, 400, 10, 100, 37}, Case{0, 0, 30, 64, 64},
                         Case{-200, 250, 20, 80, 45}}) {
        CAPTURE(c.fromMs);
        CAPTURE(c.toMs);
        CAPTURE(c.fps);
        const int expected = int(((c.toMs - c.fromMs) * c.fps) / 1000) + 1;
        const std::string dir = temp().fresh("count");
        const RenderSettings s = smallSettings(lesson, c.w, c.h, c.fps, c.fromMs / 1000.0, c.toMs / 1000.0);
        const RenderSummary r = render(lesson, s, jobIn(dir));
        REQUIRE(int(r.files.size()) == expected);
        CHECK(r.width == c.w);
        CHECK(r.height == c.h);
        CHECK(r.from == doctest::Approx(c.fromMs / 1000.0));
        CHECK(r.to == doctest::Approx(c.toMs / 1000.0));
        std::set<std::string> names;
        for (int k = 0; k < expected; ++k) {
            CHECK(fs::path(r.files[size_t(k)]).filename().string() == frameName(k));
            CHECK(fs::path(r.files[size_t(k)]).parent_path() == fs::path(dir));
            names.insert(frameName(k));
        }
        CHECK(listing(dir) == names);  // nothing else written (no probe file left either)
        for (const auto& f : r.files) {
            int w = 0, h = 0, n = 0;
            REQUIRE(stbi_info(f.c_str(), &w, &h, &n) == 1);
            CHECK(w == c.w);
            CHECK(h == c.h);
        }
    }
}

TEST_CASE("the command line writes floor((to - from) fps) + 1 frames of --size") {
    const std::string dir = temp().fresh("cli-count");
    // 0.05 to 0.9 s at 7 fps: 5.95 intervals, so 5 + 1 = 6 frames.
    const std::vector<std::string> args = {"render", lessonPath("head-on-elastic.toml"), "--out", dir, "--size",
                                           "120x90", "--fps", "7", "--from", "0.05", "--to", "0.9"};
    const Run r = runImpulse(args);
    INFO(joined(args), "\nstderr: ", r.err);
    REQUIRE(r.code == 0);
    std::set<std::string> expected;
    for (int k = 0; k < 6; ++k) expected.insert(frameName(k));
    CHECK(listing(dir) == expected);
    CHECK(contains(r.out, "wrote 6 frames"));
    for (const auto& name : expected) {
        const Image img = loadPng(dir + "/" + name);
        CHECK(img.width == 120);
        CHECK(img.height == 90);
    }
}

TEST_CASE("bodies are drawn at their exact positions in their theme colours, and far pixels are background") {
    const Lesson lesson = loadLesson(lessonPath("head-on-elastic.toml"));
    REQUIRE(lesson.bodies.size() == 2);
    REQUIRE_FALSE(lesson.bodies[0].isStatic);
    REQUIRE_FALSE(lesson.bodies[1].isStatic);
    // Frames at t = 0, 0.2, 0.4, 0.6 s: two before the impact at 1/3 s, two after.
    const RenderSettings s = smallSettings(lesson, 320, 180, 5, 0.0, 0.6);
    const std::string dir = temp().fresh("pixels");
    const RenderSummary r = render(lesson, s, jobIn(dir));
    REQUIRE(r.files.size() == 4);
    const Scene sc = sceneFor(lesson, s);
    REQUIRE(sc.times.size() == 4);
    const Palette& p = lightPalette();
    const Rgb heavyColour = p.bodies[0], lightColour = p.bodies[1];  // moving bodies in lesson order
    const double radiusPx = sc.camera.toPixels(0.5);
    REQUIRE(radiusPx > 15);  // big enough to sample inside

    for (size_t k = 0; k < 4; ++k) {
        const double t = 0.2 * double(k);
        CAPTURE(t);
        const Image img = loadPng(r.files[k]);
        REQUIRE(img.width == 320);
        REQUIRE(img.height == 180);
        const Vec2 heavy = sc.camera.toPixel(headOnHeavy(t)), light = sc.camera.toPixel(headOnLight(t));
        // The camera frames the motion: both discs lie wholly inside the frame.
        for (const Vec2& c : {heavy, light}) {
            CHECK(c.x() - radiusPx >= 0);
            CHECK(c.x() + radiusPx <= 320);
            CHECK(c.y() - radiusPx >= 0);
            CHECK(c.y() + radiusPx <= 180);
        }
        // At the centre: the ball's colour. The balls do not spin (angle 0), so their spoke runs
        // from the centre along +x; the samples sit 2 px beside the centre, off the spoke.
        for (const Vec2& off : {Vec2(-2, 0), Vec2(0, -2), Vec2(0, 2)}) {
            CHECK_MESSAGE(distance(img.at(heavy + off), heavyColour) <= 3,
                          "heavy ball centre " << show(img.at(heavy + off)) << ", expected " << show(heavyColour));
            CHECK_MESSAGE(distance(img.at(light + off), lightColour) <= 3,
                          "light ball centre " << show(img.at(light + off)) << ", expected " << show(lightColour));
        }
        // Just outside each ball, on the side away from the other one: not the ball any more.
        CHECK(backgroundOrGrid(img.at(heavy - Vec2(radiusPx + 3, 0)), p));
        CHECK(backgroundOrGrid(img.at(light + Vec2(radiusPx + 3, 0)), p));
        checkFarPixels(img, sc, t, p);
    }
}

TEST_CASE("a ball moves the expected number of pixels between two frames") {
    SUBCASE("head-on-elastic: constant velocities before the impact, the elastic result after it") {
        const Lesson lesson = loadLesson(lessonPath("head-on-elastic.toml"));
        const RenderSettings s = smallSettings(lesson, 320, 180, 5, 0.0, 0.6);
        const RenderSummary r = render(lesson, s, jobIn(temp().fresh("move")));
        REQUIRE(r.files.size() == 4);
        const Scene sc = sceneFor(lesson, s);
        const Palette& p = lightPalette();
        std::vector<Blob> heavy, light;
        for (const auto& f : r.files) {
            const Image img = loadPng(f);
            heavy.push_back(blobOf(img, p.bodies[0]));
            light.push_back(blobOf(img, p.bodies[1]));
        }
        const double scale = sc.camera.scale;
        // The blobs are the discs: about pi (r - outline)^2 pixels each.
        const double area = M_PI * std::pow(sc.camera.toPixels(0.5), 2);
        for (size_t k = 0; k < 4; ++k) {
            CAPTURE(k);
            CHECK(heavy[k].count == doctest::Approx(area).epsilon(0.2));
            CHECK(light[k].count == doctest::Approx(area).epsilon(0.2));
            const double t = 0.2 * double(k);
            CHECK((heavy[k].centroid - sc.camera.toPixel(headOnHeavy(t))).norm() < 1.5);
            CHECK((light[k].centroid - sc.camera.toPixel(headOnLight(t))).norm() < 1.5);
        }
        // 0 -> 0.2 s: heavy +2 m/s, light -1 m/s (velocity * dt * scale).
        CHECK(std::abs(heavy[1].centroid.x() - heavy[0].centroid.x() - 2 * 0.2 * scale) < 1.0);
        CHECK(std::abs(light[1].centroid.x() - light[0].centroid.x() - (-1) * 0.2 * scale) < 1.0);
        CHECK(std::abs(heavy[1].centroid.y() - heavy[0].centroid.y()) < 1.0);
        // 0.4 -> 0.6 s, after the impact: heavy at rest, light at +3 m/s.
        CHECK(std::abs(heavy[3].centroid.x() - heavy[2].centroid.x()) < 1.0);
        CHECK(std::abs(light[3].centroid.x() - light[2].centroid.x() - 3 * 0.2 * scale) < 1.0);
    }
    SUBCASE("ball-dropped-on-floor: falling under gravity, downward on screen") {
        const Lesson lesson = loadLesson(lessonPath("ball-dropped-on-floor.toml"));
        // 0.1 to 0.5 s at 10 fps: 5 frames, all before the ball reaches the floor (0.639 s).
        const RenderSettings s = smallSettings(lesson, 320, 180, 10, 0.1, 0.5);
        const RenderSummary r = render(lesson, s, jobIn(temp().fresh("drop")));
        REQUIRE(r.files.size() == 5);
        const Scene sc = sceneFor(lesson, s);
        const Image first = loadPng(r.files.front()), last = loadPng(r.files.back());
        const Blob a = blobOf(first, lightPalette().bodies[0]), b = blobOf(last, lightPalette().bodies[0]);
        REQUIRE(a.count > 20);
        REQUIRE(b.count > 20);
        CHECK((a.centroid - sc.camera.toPixel(droppedBall(0.1))).norm() < 1.5);
        CHECK((b.centroid - sc.camera.toPixel(droppedBall(0.5))).norm() < 1.5);
        // y grows downward on screen: the ball falls 0.5 g (0.5^2 - 0.1^2) m = 1.177 m.
        const double expectedDown = 0.5 * 9.81 * (0.25 - 0.01) * sc.camera.scale;
        CHECK(expectedDown > 30);
        CHECK(std::abs((b.centroid.y() - a.centroid.y()) - expectedDown) < 1.5);
        CHECK(std::abs(b.centroid.x() - a.centroid.x()) < 1.0);
    }
}

TEST_CASE("velocity arrows point where the velocity says") {
    const Palette& p = lightPalette();
    const Rgb arrow = p["velocity"];
    struct Case {
        const char* file;
        Vec2 start;      // the moving ball at t = 0 (m)
        Vec2 velocity;   // its velocity (m/s)
        double vmax;     // the fastest speed in the whole run (m/s)
        int restingBody; // a body at rest at t = 0 (no arrow), or -1
    };
    // ball-on-wall: 8 m/s at 30 degrees, the fastest speed of the run (the wall takes some away).
    // off-centre-hit: a 1 kg ball at 5 m/s hits a 2 kg box at rest; 5 m/s is the fastest speed.
    for (const Case& c : {Case{"ball-on-wall.toml", Vec2(-1, 0), Vec2(6.928203230275509, 4.0), 8.0, -1},
                         Case{"off-centre-hit.toml", Vec2(-2, 0.3), Vec2(5, 0), 5.0, 1}}) {
        CAPTURE(c.file);
        const Lesson lesson = loadLesson(lessonPath(c.file));
        RenderSettings s = smallSettings(lesson, 1280, 720, 10, 0.0, 0.1);
        s.overlays.velocity = true;
        const RenderSummary r = render(lesson, s, jobIn(temp().fresh("arrows")));
        REQUIRE(r.files.size() == 2);
        const Scene sc = sceneFor(lesson, s);
        const Image img = loadPng(r.files[0]);
        const Vec2 centre = sc.camera.toPixel(c.start);
        // Screen direction: y flipped. Length: the fastest body's arrow is a fifth of the height.
        const Vec2 dir = Vec2(c.velocity.x(), -c.velocity.y()).normalized();
        const double length = 0.2 * 720 * c.velocity.norm() / c.vmax;
        for (double f : {0.15, 0.3, 0.45, 0.6, 0.75, 0.85}) {
            CAPTURE(f);
            const Vec2 along = centre + f * length * dir, against = centre - f * length * dir;
            CHECK_MESSAGE(nearestInNeighbourhood(img, along, arrow) <= 10,
                          "no velocity colour " << show(arrow) << " at " << show(img.at(along)) << " ahead of the ball");
            CHECK_MESSAGE(nearestInNeighbourhood(img, against, arrow) > 10,
                          "velocity colour behind the ball at (" << against.x() << ", " << against.y() << ")");
        }
        // Not past its tip either.
        CHECK(nearestInNeighbourhood(img, centre + 1.3 * length * dir, arrow) > 10);
        if (c.restingBody >= 0) {
            // A body at rest has no arrow: no velocity-coloured pixel anywhere on it.
            const Body& b = lesson.bodies[size_t(c.restingBody)];
            const Vec2 bc = sc.camera.toPixel(b.position);
            const double rad = sc.camera.toPixels(boundingRadius(b.shape)) * 0.7;
            int found = 0;
            for (int y = int(bc.y() - rad); y <= int(bc.y() + rad); ++y)
                for (int x = int(bc.x() - rad); x <= int(bc.x() + rad); ++x)
                    if (img.inside(x, y) && distance(img.raw(x, y), arrow) <= 10) ++found;
            CHECK(found == 0);
        }
    }
}

TEST_CASE("a velocity arrow stays visible where it crosses another body, in both themes") {
    // off-centre-hit at t = 0.25 s: the ball (radius 0.2) is at (-0.75, 0.3), 0.05 m short of the
    // resting box (x from -0.5 to 0.5, y from -0.5 to 0.5; impact at 0.26 s). Its 5 m/s arrow, a
    // fifth of the frame height long, reaches into the box: there the arrow must stand out.
    const Lesson lesson = loadLesson(lessonPath("off-centre-hit.toml"));
    for (const std::string themeName : {"light", "dark"}) {
        CAPTURE(themeName);
        const Palette& p = themeName == "dark" ? darkPalette() : lightPalette();
        RenderSettings s = smallSettings(lesson, 1280, 720, 10, 0.25, 0.25);
        s.overlays.velocity = true;
        s.theme = themeName;
        const RenderSummary r = render(lesson, s, jobIn(temp().fresh("arrow-over-body")));
        REQUIRE(r.files.size() == 1);
        const Scene sc = sceneFor(lesson, s);
        const Image img = loadPng(r.files[0]);
        const Vec2 centre = sc.camera.toPixel(Vec2(-0.75, 0.3));
        const double length = 0.2 * 720;
        const Rgb boxColour = p.bodies[1];
        int checked = 0;
        for (double f : {0.7, 0.75, 0.8}) {
            CAPTURE(f);
            const Vec2 q = centre + Vec2(f * length, 0);
            const double worldX = -0.75 + f * length / sc.camera.scale;
            if (!(worldX > -0.5 + 0.03 && worldX < 0.4)) continue;  // only where it is over the box
            ++checked;
            // Over the box: 12 px above the arrow is the box's own colour...
            REQUIRE(distance(img.at(q - Vec2(0, 12)), boxColour) <= 3);
            // ...and the arrow's pixels differ from it clearly (at least 40 in some channel).
            CHECK_MESSAGE(distance(img.at(q), boxColour) >= 40,
                          "the velocity arrow " << show(img.at(q)) << " over the box " << show(boxColour)
                                                << " cannot be told apart (theme velocity colour "
                                                << show(p["velocity"]) << ")");
        }
        CHECK(checked >= 2);
    }
}

TEST_CASE("a lesson that starts touching shows the straight approach before t = 0 (7.1)") {
    // 7.1: ball 1 at (0, 0) with (10, 0) m/s touches ball 2 at rest at (1.732, 1) at t = 0. At
    // t = -0.3 s (before the impact) ball 1 is at (-3, 0) and ball 2 still at (1.732, 1).
    const Lesson lesson = loadLesson(lessonPath("7.1-oblique-balls.toml"));
    RenderSettings s = smallSettings(lesson, 320, 180, 30, std::nullopt, std::nullopt);
    s.camera = std::array<double, 4>{-4.5, -1.5, 3.5, 2.5};  // a fixed window: the camera does not follow the motion
    RenderJob job = jobIn(temp().fresh("approach"));
    job.still = "-0.3";
    const RenderSummary r = render(lesson, s, job);
    REQUIRE(r.files.size() == 1);
    const Image img = loadPng(r.files[0]);
    const Scene sc = sceneFor(lesson, s, std::vector<double>{-0.3});
    const Vec2 ball1 = sc.camera.toPixel(Vec2(-3, 0)), ball2 = sc.camera.toPixel(Vec2(1.7320508075688772, 1));
    const Palette& p = lightPalette();
    for (const Vec2& off : {Vec2(-2, 0), Vec2(0, -2), Vec2(0, 2)}) {
        CHECK_MESSAGE(distance(img.at(ball1 + off), p.bodies[0]) <= 3,
                      "at ball 1's position before the impact: " << show(img.at(ball1 + off)) << ", expected "
                                                                 << show(p.bodies[0]));
        CHECK_MESSAGE(distance(img.at(ball2 + off), p.bodies[1]) <= 3,
                      "at ball 2's position before the impact: " << show(img.at(ball2 + off)) << ", expected "
                                                                 << show(p.bodies[1]));
    }
    // Between them, at (-0.6, 0.5), more than a radius from both: empty.
    CHECK(backgroundOrGrid(img.at(sc.camera.toPixel(Vec2(-0.6, 0.5))), p));
}

TEST_CASE("two renders of the same lesson give byte-identical PNG files") {
    // 7.2 with every default overlay (arrows, text, impact vectors), in two separate processes,
    // and a third time in this process.
    const std::string a = temp().fresh("same-a"), b = temp().fresh("same-b"), c = temp().fresh("same-c");
    for (const auto& dir : {a, b}) {
        const std::vector<std::string> args = {"render", lessonPath("7.2-spinning-boxes.toml"), "--out", dir,
                                               "--size", "320x180", "--fps", "12", "--quiet"};
        const Run r = runImpulse(args);
        INFO(joined(args), "\nstderr: ", r.err);
        REQUIRE(r.code == 0);
    }
    const Lesson lesson = loadLesson(lessonPath("7.2-spinning-boxes.toml"));
    RenderSettings s = settingsFromLesson(lesson);
    s.width = 320, s.height = 180, s.fps = 12;
    render(lesson, s, jobIn(c));
    const auto names = listing(a);
    REQUIRE(names.size() >= 3);
    CHECK(listing(b) == names);
    CHECK(listing(c) == names);
    std::set<std::string> distinct;
    for (const auto& name : names) {
        CAPTURE(name);
        const std::string bytes = readBytes(a + "/" + name);
        REQUIRE(bytes.size() > 100);
        CHECK(readBytes(b + "/" + name) == bytes);
        CHECK(readBytes(c + "/" + name) == bytes);
        distinct.insert(bytes);
    }
    CHECK(distinct.size() == names.size());  // the frames do differ from one another: it moves
}

TEST_CASE("--still impact writes impact1_before/at/after.png for 7.1") {
    const std::string dir = temp().fresh("still");
    const std::vector<std::string> args = {"render", lessonPath("7.1-oblique-balls.toml"), "--out", dir,
                                           "--still", "impact", "--size", "320x180", "--quiet"};
    const Run r = runImpulse(args);
    INFO(joined(args), "\nstderr: ", r.err);
    REQUIRE(r.code == 0);
    CHECK(listing(dir) == std::set<std::string>{"impact1_before.png", "impact1_at.png", "impact1_after.png"});
    std::set<std::string> distinct;
    for (const char* name : {"impact1_before.png", "impact1_at.png", "impact1_after.png"}) {
        if (!fs::exists(dir + "/" + name)) continue;
        const Image img = loadPng(dir + "/" + name);
        CHECK(img.width == 320);
        CHECK(img.height == 180);
        distinct.insert(readBytes(dir + "/" + name));
    }
    CHECK(distinct.size() == 3);
}

TEST_CASE("the dark theme paints the background at a far pixel (--theme dark)") {
    const std::string dir = temp().fresh("dark");
    const std::vector<std::string> args = {"render", lessonPath("head-on-elastic.toml"), "--out", dir, "--size",
                                           "320x180", "--fps", "5", "--from", "0", "--to", "0.2", "--theme", "dark",
                                           "--hide", "velocity,spin,contact,normal,impulse,labels,time,energy",
                                           "--quiet"};
    const Run r = runImpulse(args);
    INFO(joined(args), "\nstderr: ", r.err);
    REQUIRE(r.code == 0);
    REQUIRE(framesIn(dir).size() == 2);
    const Lesson lesson = loadLesson(lessonPath("head-on-elastic.toml"));
    const RenderSettings s = smallSettings(lesson, 320, 180, 5, 0.0, 0.2);
    const Scene sc = sceneFor(lesson, s);
    const Palette& dark = darkPalette();
    REQUIRE(distance(dark["background"], lightPalette()["background"]) > 100);  // the test can tell them apart
    for (int k = 0; k < 2; ++k) {
        const double t = 0.2 * k;
        const Image img = loadPng(dir + "/" + frameName(k));
        checkFarPixels(img, sc, t, dark);
        // The bodies in the dark theme's body colours.
        CHECK(distance(img.at(sc.camera.toPixel(headOnHeavy(t)) + Vec2(-2, 0)), dark.bodies[0]) <= 3);
        CHECK(distance(img.at(sc.camera.toPixel(headOnLight(t)) + Vec2(-2, 0)), dark.bodies[1]) <= 3);
    }
    // A theme given as a file path gives the same frames as the built-in name.
    const std::string viaFile = temp().fresh("dark-file");
    std::vector<std::string> args2 = args;
    *(std::find(args2.begin(), args2.end(), "--out") + 1) = viaFile;
    *(std::find(args2.begin(), args2.end(), "--theme") + 1) = kAssets + "/theme-dark.toml";
    const Run r2 = runImpulse(args2);
    INFO(joined(args2), "\nstderr: ", r2.err);
    REQUIRE(r2.code == 0);
    for (int k = 0; k < 2; ++k)
        CHECK(readBytes(viaFile + "/" + frameName(k)) == readBytes(dir + "/" + frameName(k)));
}

// =============================================================================================
// Bad input: a RenderError from the library, exit code 1 and a clear message from the command
// line, and no frame left behind.

TEST_CASE("bad render options are RenderErrors that name the problem, and leave no frames") {
    const Lesson lesson = loadLesson(lessonPath("head-on-elastic.toml"));
    const RenderSettings good = smallSettings(lesson, 64, 36, 5, 0.0, 0.4);
    const std::string aFile = temp().fresh("a-regular-file");
    { std::ofstream(aFile) << "not a folder\n"; }
    const bool haveFfmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;

    struct Case {
        std::string what;
        std::function<void(RenderSettings&, RenderJob&)> change;
        std::vector<std::string> expect;  // parts of the message
    };
    std::vector<Case> cases = {
        {"output folder under a regular file", [&](RenderSettings&, RenderJob& j) { j.outDir = aFile + "/frames"; },
         {aFile}},
        {"output folder is a regular file", [&](RenderSettings&, RenderJob& j) { j.outDir = aFile; }, {aFile}},
        {"width 0", [](RenderSettings& s, RenderJob&) { s.width = 0, s.height = 100; }, {"--size", "0x100"}},
        {"width 20000", [](RenderSettings& s, RenderJob&) { s.width = 20000, s.height = 100; }, {"--size", "16384"}},
        {"height 16385", [](RenderSettings& s, RenderJob&) { s.width = 100, s.height = 16385; }, {"--size"}},
        {"fps 0", [](RenderSettings& s, RenderJob&) { s.fps = 0; }, {"--fps"}},
        {"fps -5", [](RenderSettings& s, RenderJob&) { s.fps = -5; }, {"--fps"}},
        {"fps NaN", [](RenderSettings& s, RenderJob&) { s.fps = std::nan(""); }, {"--fps"}},
        {"from after to", [](RenderSettings& s, RenderJob&) { s.from = 0.5, s.to = 0.2; }, {"--from"}},
        {"video with a wrong extension", [](RenderSettings&, RenderJob& j) { j.video = "x.avi"; }, {"x.avi", ".mp4"}},
        {"theme file that does not exist",
         [](RenderSettings& s, RenderJob&) { s.theme = "/nonexistent/impulse-theme.toml"; },
         {"/nonexistent/impulse-theme.toml"}},
        {"a --still that is not a time", [](RenderSettings&, RenderJob& j) { j.still = "soon"; }, {"soon"}},
    };
    if (!haveFfmpeg)
        cases.push_back({"video without ffmpeg", [](RenderSettings&, RenderJob& j) { j.video = "x.mp4"; }, {"ffmpeg"}});
    else
        MESSAGE("ffmpeg is installed here: the missing-ffmpeg case is not run");

    // A theme whose font cannot be found.
    const std::string badFontTheme = temp().fresh("no-font-theme") + ".toml";
    {
        std::string text = readBytes(kAssets + "/theme-light.toml");
        const auto at = text.find("DejaVuSans.ttf");
        REQUIRE(at != std::string::npos);
        text.replace(at, std::string("DejaVuSans.ttf").size(), "NoSuchFont-impulse.ttf");
        std::ofstream(badFontTheme) << text;
    }
    cases.push_back({"font that cannot be found", [&](RenderSettings& s, RenderJob&) { s.theme = badFontTheme; },
                     {"NoSuchFont-impulse.ttf"}});

    for (const Case& c : cases) {
        CAPTURE(c.what);
        RenderSettings s = good;
        RenderJob job = jobIn(temp().fresh("bad"));
        c.change(s, job);
        const std::string msg = renderError(lesson, s, job);
        CAPTURE(msg);
        for (const auto& part : c.expect) CHECK(contains(msg, part));
        CHECK(framesIn(job.outDir).empty());
        if (job.outDir != aFile) CHECK_FALSE(fs::exists(fs::path(job.outDir) / ".impulse-write-test"));
    }
    CHECK(fs::is_regular_file(aFile));  // left alone
    CHECK(readBytes(aFile) == "not a folder\n");
}

TEST_CASE("the command line exits 1 with a clear message on bad input, and leaves no frames") {
    const std::string lesson = lessonPath("head-on-elastic.toml");
    const std::string aFile = temp().fresh("cli-regular-file");
    { std::ofstream(aFile) << "x\n"; }
    const bool haveFfmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
    struct Case {
        std::vector<std::string> options;
        std::vector<std::string> expect;
        std::string out;  // the --out folder; a fresh one when empty
    };
    std::vector<Case> cases = {
        {{}, {"cannot create the output folder", aFile}, aFile + "/frames"},
        {{"--size", "0x100"}, {"--size", "0x100"}, ""},
        {{"--size", "20000x100"}, {"--size", "20000x100", "16384"}, ""},
        {{"--size", "abc"}, {"--size", "abc", "WIDTHxHEIGHT"}, ""},
        {{"--fps", "0"}, {"--fps", "greater than 0"}, ""},
        {{"--fps", "-5"}, {"--fps", "greater than 0"}, ""},
        {{"--from", "0.5", "--to", "0.2"}, {"--from"}, ""},
        {{"--show", "velocty"}, {"velocty", "did you mean 'velocity'"}, ""},
        {{"--hide", "lables"}, {"lables", "did you mean 'labels'"}, ""},
        {{"--video", "x.avi"}, {"x.avi", ".mp4"}, ""},
        {{"--theme", "/nonexistent/impulse-theme.toml"}, {"/nonexistent/impulse-theme.toml"}, ""},
    };
    if (!haveFfmpeg) cases.push_back({{"--video", temp().fresh("video") + ".mp4"}, {"ffmpeg", "not installed"}, ""});
    for (const Case& c : cases) {
        const std::string out = c.out.empty() ? temp().fresh("cli-bad") : c.out;
        std::vector<std::string> args = {"render", lesson, "--out", out, "--fps", "5", "--from", "0", "--to", "0.4",
                                         "--size", "64x36"};
        // A later option of the same name replaces the default above.
        for (size_t k = 0; k + 1 < c.options.size(); k += 2) {
            auto it = std::find(args.begin(), args.end(), c.options[k]);
            if (it != args.end()) *(it + 1) = c.options[k + 1];
            else args.push_back(c.options[k]), args.push_back(c.options[k + 1]);
        }
        const Run r = runImpulse(args);
        INFO(joined(args), "\nstdout: ", r.out, "\nstderr: ", r.err);
        CHECK_FALSE(r.signalled);
        CHECK(r.code == 1);
        CHECK(contains(r.err, "error"));
        for (const auto& part : c.expect) CHECK(contains(r.err, part));
        CHECK(r.err.find('\n') == r.err.size() - 1);  // one line, not a stack of messages
        CHECK(framesIn(out).empty());
    }
    CHECK(readBytes(aFile) == "x\n");
}

TEST_CASE("a failure in the middle of a render removes its frames, unless --keep-partial") {
    // frame_00003.png is taken by a (non-empty) folder, so writing the fourth frame fails.
    const auto blocked = [](const std::string& dir) {
        fs::create_directories(fs::path(dir) / "frame_00003.png");
        std::ofstream(fs::path(dir) / "frame_00003.png" / "mine.txt") << "keep me\n";
    };
    const Lesson lesson = loadLesson(lessonPath("head-on-elastic.toml"));
    const RenderSettings s = smallSettings(lesson, 64, 36, 10, 0.0, 0.7);  // 8 frames

    SUBCASE("library, frames removed") {
        const std::string dir = temp().fresh("mid");
        blocked(dir);
        const std::string msg = renderError(lesson, s, jobIn(dir));
        CHECK(contains(msg, "frame_00003.png"));
        CHECK(framesIn(dir) == std::set<std::string>{"frame_00003.png"});  // only the folder that was there
        CHECK(readBytes(dir + "/frame_00003.png/mine.txt") == "keep me\n");
    }
    SUBCASE("library, --keep-partial keeps the frames written before the error") {
        const std::string dir = temp().fresh("mid-keep");
        blocked(dir);
        RenderJob job = jobIn(dir);
        job.keepPartial = true;
        renderError(lesson, s, job);
        for (int k = 0; k < 3; ++k) {
            CAPTURE(k);
            REQUIRE(fs::is_regular_file(dir + "/" + frameName(k)));
            const Image img = loadPng(dir + "/" + frameName(k));
            CHECK(img.width == 64);
        }
    }
    SUBCASE("command line: exit 1, frames removed; --keep-partial keeps them") {
        for (bool keep : {false, true}) {
            CAPTURE(keep);
            const std::string dir = temp().fresh("cli-mid");
            blocked(dir);
            std::vector<std::string> args = {"render", lessonPath("head-on-elastic.toml"), "--out", dir, "--size",
                                             "64x36", "--fps", "10", "--from", "0", "--to", "0.7"};
            if (keep) args.push_back("--keep-partial");
            const Run r = runImpulse(args);
            INFO(joined(args), "\nstderr: ", r.err);
            CHECK(r.code == 1);
            CHECK(contains(r.err, "frame_00003.png"));
            const auto frames = framesIn(dir);
            if (keep) {
                for (int k = 0; k < 3; ++k) CHECK(frames.count(frameName(k)) == 1);
            } else {
                CHECK(frames == std::set<std::string>{"frame_00003.png"});
            }
        }
    }
}

TEST_CASE("--video writes an H.264 file with one video frame per PNG frame (when ffmpeg is installed)") {
    if (std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") != 0) {
        MESSAGE("ffmpeg is not installed here: the video case is not run");
        return;
    }
    const std::string dir = temp().fresh("video");
    const std::string video = dir + ".mp4";
    // 0 to 0.5 s at 10 fps: floor(0.5 * 10) + 1 = 6 frames.
    const Run r = runImpulse({"render", std::string(IMPULSE_LESSONS_DIR) + "/head-on-elastic.toml", "--out", dir,
                              "--size", "160x90", "--fps", "10", "--from", "0", "--to", "0.5", "--video", video});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" + video + "'";
    FILE* p = popen(probe.c_str(), "r");
    REQUIRE(p);
    char line[256] = {0};
    const bool got = std::fgets(line, sizeof line, p) != nullptr;
    pclose(p);
    REQUIRE(got);
    CHECK(std::string(line).rfind("h264,160,90,6", 0) == 0);
}

TEST_CASE("at impact: the contact point, n and p are drawn where the collision record says, and only when asked") {
    // 7.1 just after its impact at t = 0 (the impact vectors stay on screen for a while): the
    // contact point is (cos 30, sin 30); n = (cos 30, sin 30), p = (-sin 30, cos 30). With a fixed
    // camera window, a world point maps to a pixel through frameMotion's camera; on screen y is
    // down, so n appears as (cos 30, -sin 30) and p as (-sin 30, -cos 30). The n and p arrows are
    // 52 px long at 720 lines: their pixels 12 to 40 px from the contact have the theme's colours.
    const Lesson lesson = loadLesson(lessonPath("7.1-oblique-balls.toml"));
    const Palette& pal = lightPalette();
    const double c30 = std::cos(M_PI / 6), s30 = 0.5;
    for (bool shown : {true, false}) {
        CAPTURE(shown);
        RenderSettings s = smallSettings(lesson, 1280, 720, 30, std::nullopt, std::nullopt);
        s.camera = std::array<double, 4>{-3.0, -2.0, 4.0, 3.0};
        s.overlays.normal = s.overlays.contact = shown;
        RenderJob job = jobIn(temp().fresh(shown ? "impact-on" : "impact-off"));
        job.still = "0.01";
        const RenderSummary r = render(lesson, s, job);
        const Image img = loadPng(r.files.at(0));
        const Scene sc = sceneFor(lesson, s, std::vector<double>{0.01});
        const Vec2 contact = sc.camera.toPixel(Vec2(c30, s30));
        const Vec2 nScreen(c30, -s30), pScreen(-s30, -c30);
        int normalHits = 0, tangentHits = 0;
        for (double d = 12; d <= 40; d += 4) {
            if (nearestInNeighbourhood(img, contact + d * nScreen, pal["normal"]) <= 60) ++normalHits;
            if (nearestInNeighbourhood(img, contact + d * pScreen, pal["tangent"]) <= 60) ++tangentHits;
        }
        // The contact dot (4 px, on a 5.5 px plate of background) covers the contact pixel exactly.
        const bool contactDot = distance(img.at(contact), pal["contact"]) <= 12;
        if (shown) {
            CHECK(normalHits == 8);
            CHECK(tangentHits == 8);
            CHECK(contactDot);
        } else {
            CHECK(normalHits == 0);
            CHECK(tangentHits == 0);
            CHECK_FALSE(contactDot);
        }
    }
}

TEST_CASE("at impact: the equal and opposite impulses are drawn along the line of action, both ways") {
    // Same 7.1 frame with only the impulse overlay, against the frame with none: the arrows j n and
    // -j n start at the contact and run along n in both directions, 0.16 of the height long for the
    // largest impulse of the lesson (7.1 has one): 115 px at 720 lines. Between 60 and 100 px from
    // the contact, on both sides, the frame must be darker than without them (the arrows are the
    // theme's dark impulse colour at 60% opacity); perpendicular to n nothing changes.
    const Lesson lesson = loadLesson(lessonPath("7.1-oblique-balls.toml"));
    const double c30 = std::cos(M_PI / 6), s30 = 0.5;
    std::array<Image, 2> img;
    Vec2 contact;
    for (int shown = 0; shown < 2; ++shown) {
        RenderSettings s = smallSettings(lesson, 1280, 720, 30, std::nullopt, std::nullopt);
        s.camera = std::array<double, 4>{-3.0, -2.0, 4.0, 3.0};
        s.overlays.impulse = shown == 1;
        RenderJob job = jobIn(temp().fresh(shown ? "impulse-on" : "impulse-off"));
        job.still = "0.01";
        img[shown] = loadPng(render(lesson, s, job).files.at(0));
        contact = sceneFor(lesson, s, std::vector<double>{0.01}).camera.toPixel(Vec2(c30, s30));
    }
    auto brightness = [](const Rgb& c) { return int(c.r) + int(c.g) + int(c.b); };
    const Vec2 nScreen(c30, -s30), pScreen(-s30, -c30);
    for (double side : {1.0, -1.0})
        for (double d = 60; d <= 100; d += 10) {
            CAPTURE(side);
            CAPTURE(d);
            const Vec2 q = contact + side * d * nScreen;
            CHECK(brightness(img[1].at(q)) < brightness(img[0].at(q)) - 60);
        }
    for (double d = 30; d <= 60; d += 10) {
        const Vec2 q = contact + d * pScreen;
        CHECK(img[1].at(q).r == img[0].at(q).r);
    }
}

TEST_CASE("a spinning body gets its curved spin arrow above it, a still one none") {
    // 7.2 before the impact (t = -0.05): box 2 spins at 5 rad/s, box 1 not at all. The arc is
    // centred on the body, 12 px (at 720 lines) outside its bounding circle (half-diagonal
    // sqrt 2 m), and its sweep is centred straight above it.
    const Lesson lesson = loadLesson(lessonPath("7.2-spinning-boxes.toml"));
    const Palette& pal = lightPalette();
    RenderSettings s = smallSettings(lesson, 1280, 720, 30, std::nullopt, std::nullopt);
    s.camera = std::array<double, 4>{-3.0, -2.5, 5.0, 3.0};
    s.overlays.spin = true;
    RenderJob job = jobIn(temp().fresh("spin"));
    job.still = "-0.05";
    const Image img = loadPng(render(lesson, s, job).files.at(0));
    const Scene sc = sceneFor(lesson, s, std::vector<double>{-0.05});
    const auto state = stateAt(sc.result, -0.05);
    for (int i = 0; i < 2; ++i) {
        CAPTURE(i);
        const Vec2 centre = sc.camera.toPixel(state[i].position);
        const double radius = sc.camera.toPixels(std::sqrt(2.0)) + 12;
        const int d = nearestInNeighbourhood(img, centre - Vec2(0, radius), pal["spin"]);
        if (i == 1) CHECK(d <= 60);  // box 2 spins
        else CHECK(d > 60);          // box 1 does not
    }
}

// =============================================================================================
TEST_CASE("the energy_plot inset draws kinetic energy up to the frame's time, flat for an elastic collision") {
    // head-on-elastic, rendered from 0 to 1 s: its kinetic energy is 2*2^2/2 + 1*1^2/2 = 4.5 J
    // before and after the impact (e = 1), so the inset's energy line is horizontal, and it
    // runs from t = 0 to the frame's time: about 4 times as long at 0.8 s as at 0.2 s.
    const Lesson lesson = loadLesson(lessonPath("head-on-elastic.toml"));
    RenderSettings s = smallSettings(lesson, 1280, 720, 30, 0.0, 1.0);
    // The balls low in the frame, clear of the top right corner at both instants: a body there would
    // send a still's inset to another corner or shrink it.
    s.camera = std::array<double, 4>{-3.0, -1.5, 6.0, 6.0};
    const Rgb energy = lightPalette()["spin"];  // the inset draws kinetic energy in the spin colour
    struct Run {
        int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
    };
    // Runs of columns holding that colour in the top right, where the inset sits, left to right:
    // the energy line, then the legend's sample of it.
    const auto runs = [&](const Image& img) {
        std::vector<Run> out;
        bool open = false;
        for (int x = int(0.6 * img.width); x < img.width; ++x) {
            bool any = false;
            for (int y = 0; y < int(0.4 * img.height); ++y)
                if (distance(img.raw(x, y), energy) <= 12) {
                    if (!open) out.push_back({}), open = true;
                    Run& r = out.back();
                    any = true, r.x0 = std::min(r.x0, x), r.x1 = std::max(r.x1, x);
                    r.y0 = std::min(r.y0, y), r.y1 = std::max(r.y1, y);
                }
            open = open && any;
        }
        return out;
    };
    const auto still = [&](double t) {
        RenderJob job = jobIn(temp().fresh("energy-plot"));
        job.still = std::to_string(t);
        return loadPng(render(lesson, s, job).files.at(0));
    };
    CHECK(runs(still(0.8)).empty());  // without the overlay nothing there has that colour
    s.overlays.energyPlot = true;
    const std::vector<Run> early = runs(still(0.2)), late = runs(still(0.8));
    REQUIRE(early.size() == 2);
    REQUIRE(late.size() == 2);
    for (const Run& line : {early[0], late[0]}) CHECK(line.y1 - line.y0 <= 3);  // flat
    CHECK(std::abs(early[0].y0 - late[0].y0) <= 1);                             // same energy
    CHECK(std::abs(early[0].x0 - late[0].x0) <= 1);                             // both from t = 0
    const double ratio = double(late[0].x1 - late[0].x0) / double(early[0].x1 - early[0].x0);
    CHECK(ratio == doctest::Approx(4.0).epsilon(0.1));
    CHECK(early[1].x0 == late[1].x0);  // the legend stays put
}

TEST_CASE("polygons are drawn where their vertices are: the body colour inside, background just outside each edge") {
    // A moving wedge (turned 10 degrees) and a static triangular ramp, at t = 0, both in view.
    const Lesson lesson = parseLesson(R"(title = "polygons"
[[body]]
name = "wedge"
shape = "polygon"
vertices = [[0.0, 0.0], [0.4, 0.0], [0.0, 0.3]]
mass = 1.5
position = [0.0, 0.0]
angle = 10.0
velocity = [2.0, 0.0]
[[body]]
name = "ramp"
shape = "polygon"
vertices = [[0.0, 0.0], [0.8, 0.0], [0.8, 0.4]]
static = true
position = [1.5, 0.0]
[render]
camera = [-0.5, -0.6, 2.5, 1.0]
)",
                                      "polygons.toml");
    const RenderSettings s = smallSettings(lesson, 480, 270, 1, 0.0, 0.0);
    const std::string dir = temp().fresh("polygons");
    const RenderSummary r = render(lesson, s, jobIn(dir));
    REQUIRE(r.files.size() == 1);
    const Scene sc = sceneFor(lesson, s, std::vector<double>{0.0});
    const Image img = loadPng(r.files[0]);
    const Palette& p = lightPalette();
    for (int i = 0; i < 2; ++i) {
        CAPTURE(i);
        const Body& b = lesson.bodies[i];
        const auto& v = std::get<Polygon>(b.shape).vertices();
        const auto& n = std::get<Polygon>(b.shape).normals();
        for (size_t k = 0; k < v.size(); ++k) {
            CAPTURE(k);
            // Inside, halfway from the centroid to each vertex (off the spin marker along +x).
            const Vec2 inside = sc.camera.toPixel(b.toWorld(0.5 * v[k]));
            if (i == 0) CHECK(distance(img.at(inside), p.bodies[0]) <= 3);
            else CHECK_FALSE(backgroundOrGrid(img.at(inside), p));
            // 4 px outside the middle of edge k.
            const Vec2 mid = b.toWorld(0.5 * (v[k] + v[(k + 1) % v.size()]));
            const Vec2 out = rotate(n[k], b.angle);
            const Vec2 q = sc.camera.toPixel(mid) + 4.0 * Vec2(out.x(), -out.y());
            CHECK(backgroundOrGrid(img.at(q), p));
            // And 3 px inside it, still the body (past the outline).
            if (i == 0) {
                const Vec2 in = sc.camera.toPixel(mid) - 5.0 * Vec2(out.x(), -out.y());
                CHECK(distance(img.at(in), p.bodies[0]) <= 3);
            }
        }
    }
}
