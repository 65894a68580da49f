// The renderer's joints and blows: hinge symbols, ropes, weld seams, a blow's J, a pin's reaction
// impulse and the swing traced. Frames are painted straight into memory (FramePainter on an
// offscreen context) from lessons and results built here, so a test can hand the painter the
// records a solver will write (a pin's reaction, a blow, a stuck pair) before that solver exists.
// Expected pixels come from the closed forms of the motion given, the fixed camera window, the
// sizes the painter documents (pixels at 720 lines: these frames are 720 lines high) and the
// theme file's colours.
#include <doctest/doctest.h>

#include <unistd.h>

#include "joint_builders.hpp"
#include "paint_frame.hpp"
#include "png_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lesson/lesson.hpp"
#include "physics/world.hpp"
#include "render/camera.hpp"
#include "render/canvas.hpp"
#include "render/frame_painter.hpp"
#include "render/hanging_rope.hpp"
#include "render/joint_painter.hpp"
#include "render/offscreen_context.hpp"
#include "render/render_job.hpp"
#include "render/render_settings.hpp"

using namespace impulse;
using impulse_tests::pinJoint;
using impulse_tests::distance;
using impulse_tests::cameraFor;
using impulse_tests::Image;
using impulse_tests::paintFrame;
using impulse_tests::quietSettings;
const auto& nearest = impulse_tests::nearestInNeighbourhood;
using impulse_tests::Palette;
using impulse_tests::readPalette;
using impulse_tests::Rgb;
using impulse_tests::show;

namespace {

const std::string kAssets = std::string(IMPULSE_LESSONS_DIR) + "/../assets";

const Palette& palette() {
    static const Palette p = readPalette(kAssets + "/theme-light.toml");
    return p;
}

SimulationResult run(const Lesson& lesson, double duration) {
    WorldSettings ws = lesson.settings;
    ws.duration = duration;
    return simulate(lesson.bodies, ws);
}

// The background, a grid line, or an anti-aliased blend of them (nothing drawn there).
bool empty(const Image& img, const Vec2& q) {
    const Palette& p = palette();
    const Rgb c = img.at(q);
    const auto between = [&](const Rgb& a, const Rgb& b) {
        for (double f = 0; f <= 1.0001; f += 0.05) {
            const Rgb m{int(std::lround(a.r + f * (b.r - a.r))), int(std::lround(a.g + f * (b.g - a.g))),
                        int(std::lround(a.b + f * (b.b - a.b)))};
            if (distance(c, m) <= 4) return true;
        }
        return false;
    };
    return between(p["background"], p["grid"]) || between(p["background"], p["grid_major"]) ||
           between(p["grid"], p["grid_major"]);
}

// A colour at opacity a over another (the canvas blends premultiplied: src a + dst (1 - a)).
Rgb over(const Rgb& src, double a, const Rgb& dst) {
    return {int(std::lround(src.r * a + dst.r * (1 - a))), int(std::lround(src.g * a + dst.g * (1 - a))),
            int(std::lround(src.b * a + dst.b * (1 - a)))};
}

// A lesson of these bodies and a far static wall (a lesson needs two bodies; the wall stays out
// of every frame here).
Lesson lessonOf(const std::string& bodies) {
    const std::string wall = "[[body]]\nname = \"far wall\"\nshape = \"box\"\nsize = [0.2, 1.0]\n"
                             "position = [50.0, 0.0]\nstatic = true\n";
    return parseLesson("title = \"joints\"\nrestitution = 0.5\n" + bodies + wall, "joints.toml");
}

// A rod 2 m long hanging from a pin at its top, P = (0.3, 0.3) (clear of the grid lines, which
// fall every 0.2 m at this scale), and a ball that strikes its lower part from the left.
const Vec2 kPin(0.3, 0.3);
Lesson hangingRod() {
    Lesson l = lessonOf(R"(
[[body]]
name = "ball"
shape = "circle"
radius = 0.1
mass = 0.5
position = [-0.6, -1.3]
velocity = [4.0, 0.0]
[[body]]
name = "rod"
shape = "box"
size = [0.1, 2.0]
mass = 2.0
position = [0.3, -0.7]
)");
    l.settings.joints.push_back(pinJoint(1, kWorld, kPin));
    return l;
}
const std::array<double, 4> kRodWindow{-1.5, -2.0, 1.5, 0.8};

}  // namespace

// =============================================================================================
TEST_CASE("a pin to the world: an open circle at the pin on a hatched support triangle, on the side away "
          "from the body, and the joints overlay removes it") {
    // The painter's sizes: the circle of radius 6 px (ring 2.4 px wide, filled with the
    // background), the triangle from the pin to its base 24 px away (half base 13 px), the ground
    // line through the base (half length 22 px), hatched 12 px behind it.
    const Palette& pal = palette();
    const Rgb joint = pal["joint"], background = pal["background"];
    for (bool horizontal : {false, true}) {
        CAPTURE(horizontal);
        Lesson l = hangingRod();
        if (horizontal) {
            // The rod lies to the left of its pin (at its right end): the support is a wall on the right.
            l.bodies[1].position = Vec2(-0.7, 0.3);
            l.bodies[1].angle = M_PI / 2;
        }
        const SimulationResult r = run(l, 0.5);
        RenderSettings s = quietSettings(kRodWindow);
        const Vec2 P = cameraFor(r, s).toPixel(kPin);
        const Vec2 dir = horizontal ? Vec2(1, 0) : Vec2(0, -1), across(-dir.y(), dir.x());
        for (bool shown : {true, false}) {
            CAPTURE(shown);
            s.overlays.joints = shown;
            const Image img = paintFrame(l, r, s, 0.0);
            // The ring, where it crosses the support's axis (between the pin and the triangle) and
            // beside it; the pin's own pixel is the open circle's inside.
            const std::vector<Vec2> ring = {P + 6 * dir, P + 6 * across, P - 6 * across};
            const std::vector<Vec2> ground = {P + 24 * dir + 18 * across, P + 24 * dir - 18 * across};
            const std::vector<Vec2> edges = {P + 12 * dir + 6.5 * across, P + 12 * dir - 6.5 * across};
            const Vec2 hatch = P + 30 * dir;  // 6 px behind the ground line
            if (shown) {
                for (const Vec2& q : ring) CHECK_MESSAGE(nearest(img, q, joint) <= 25, show(img.at(q)));
                for (const Vec2& q : ground) CHECK_MESSAGE(nearest(img, q, joint) <= 25, show(img.at(q)));
                for (const Vec2& q : edges) CHECK_MESSAGE(nearest(img, q, joint) <= 25, show(img.at(q)));
                CHECK(distance(img.at(P + 18 * dir), background) <= 3);  // the triangle is filled
                CHECK(distance(img.at(P), background) <= 3);
                int hatched = 0;  // stripes of the static colour, full and at 45%, along the hatch
                for (double a = -16; a <= 16; a += 1) hatched += empty(img, hatch + a * across) ? 0 : 1;
                CHECK(hatched >= 28);
            } else {
                for (const Vec2& q : ground) CHECK(empty(img, q));
                for (const Vec2& q : edges) CHECK(empty(img, q));
                CHECK(empty(img, hatch));
            }
        }
        // The support is on one side only: nothing where the other orientation would put it.
        s.overlays.joints = true;
        const Image img = paintFrame(l, r, s, 0.0);
        const Vec2 other = horizontal ? Vec2(0, -1) : Vec2(-1, 0), otherAcross(-other.y(), other.x());
        CHECK(empty(img, P + 24 * other + 18 * otherAcross));
        CHECK(empty(img, P + 24 * other - 18 * otherAcross));
    }
}

TEST_CASE("a hinge between two bodies moves with them: its point is fixed in the frame of body 1") {
    // A free rod (1 m, no gravity) with v = (0.5, 0.2) m/s and omega = 1 rad/s, hinged at its
    // right end to a ball: at time t the hinge is at x0 + v t + R(omega t) (0.5, 0).
    Lesson l = lessonOf(R"(
[[body]]
name = "rod"
shape = "box"
size = [1.0, 0.08]
mass = 1.0
position = [0.0, 0.0]
velocity = [0.5, 0.2]
angular_velocity = 1.0
[[body]]
name = "ball"
shape = "circle"
radius = 0.1
mass = 0.5
position = [1.5, 1.2]
)");
    l.settings.joints.push_back(pinJoint(0, 1, Vec2(0.5, 0.0)));
    const SimulationResult r = run(l, 1.0);
    RenderSettings s = quietSettings({-1.0, -1.0, 2.0, 1.6});
    s.overlays.joints = true;
    const Camera cam = cameraFor(r, s);
    const Rgb joint = palette()["joint"], background = palette()["background"];
    for (double t : {0.0, 0.6, 1.0}) {
        CAPTURE(t);
        const Image img = paintFrame(l, r, s, t);
        // The hinge is the rod's point (0.5, 0) in its own frame (the exact solver moves the rod
        // and the ball as a hinged chain).
        const Vec2 hinge = stateAt(r, t)[0].toWorld(Vec2(0.5, 0.0));
        const Vec2 H = cam.toPixel(hinge);
        for (double a = 0; a < 2 * M_PI - 1e-9; a += M_PI / 4) {
            const Vec2 q = H + 6 * Vec2(std::cos(a), std::sin(a));
            CHECK_MESSAGE(nearest(img, q, joint) <= 25, "ring at angle " << a << ": " << show(img.at(q)));
        }
        CHECK(distance(img.at(H), background) <= 3);
        // No support: a hinge between bodies has no ground.
        CHECK(nearest(img, H + Vec2(0, 24), joint) > 25);
        if (t > 0) CHECK(nearest(img, cam.toPixel(Vec2(0.5, 0.0)), joint) > 25);  // not left behind
    }
}

TEST_CASE("a taut rope is straight from its anchor to the tied point, a slack one hangs as a catenary of its length") {
    // Anchor A = (-0.6, 0.9), tied at the bob's centre B = (0.4, 0.9): a span of h = 1 m. Taut:
    // length 1 m, the chord. Slack: L = 1.25 m hangs (down the frame, as drawn on paper, without
    // gravity) on the catenary y = a cosh((x - xm) / a) through both ends, with
    // L = 2 a sinh(h / 2a) (solved here by bisection) and xm the middle of the span.
    const double h = 1.0, L = 1.25, xm = -0.1, y0 = 0.9;
    double lo = 0.01, hi = 100;
    for (int k = 0; k < 200; ++k) {
        const double a = 0.5 * (lo + hi);
        (2 * a * std::sinh(h / (2 * a)) > L ? lo : hi) = a;
    }
    const double a = 0.5 * (lo + hi);
    const auto sagged = [&](double x) { return y0 - a * (std::cosh(h / (2 * a)) - std::cosh((x - xm) / a)); };
    REQUIRE(y0 - sagged(xm) > 0.3);  // a visible sag: 0.35 m, some 70 px

    const Rgb rope = palette()["rope"];
    for (double length : {1.0, L}) {
        CAPTURE(length);
        Lesson l = lessonOf(R"(
[[body]]
name = "bob"
shape = "circle"
radius = 0.1
mass = 1.0
position = [0.4, 0.9]
)");
        Joint j;
        j.type = JointType::Rope, j.body1 = 0, j.body2 = kWorld, j.at = Vec2(0.4, 0.9), j.anchor = Vec2(-0.6, 0.9);
        j.length = length;
        l.settings.joints.push_back(j);
        const SimulationResult r = run(l, 1.0);
        RenderSettings s = quietSettings({-1.2, -0.2, 1.0, 1.3});
        const Camera cam = cameraFor(r, s);
        for (bool shown : {true, false}) {
            CAPTURE(shown);
            s.overlays.joints = shown;
            const Image img = paintFrame(l, r, s, 0.0);
            for (double x : {-0.4, -0.2, 0.0, 0.2}) {
                CAPTURE(x);
                const Vec2 chord = cam.toPixel(Vec2(x, y0)), curve = cam.toPixel(Vec2(x, sagged(x)));
                const bool taut = length == 1.0;
                if (shown && taut) CHECK(nearest(img, chord, rope) <= 25);
                if (shown && !taut) {
                    CHECK(nearest(img, curve, rope) <= 25);
                    CHECK(empty(img, chord));
                }
                if (!shown) CHECK((empty(img, chord) && empty(img, curve)));
            }
        }
    }
}

TEST_CASE("under gravity a rope's anchor is a ceiling above it, whatever the rope's slant") {
    // A bob 0.5 m right of and 0.4 m below its anchor: without gravity the anchor's support is
    // drawn on the side away from the bob along the nearer axis (a wall on the left); under
    // gravity it is the ceiling a pendulum hangs from. The support's ground line is 28 px to
    // either side of the anchor, its hatching 6 px behind it.
    const Rgb joint = palette()["joint"];
    for (bool gravity : {false, true}) {
        CAPTURE(gravity);
        Lesson l = lessonOf(R"(
[[body]]
name = "bob"
shape = "circle"
radius = 0.1
mass = 1.0
position = [0.5, 0.5]
)");
        if (gravity) l.settings.gravity = Vec2(0, -9.81);
        Joint j;
        j.type = JointType::Rope, j.body1 = 0, j.body2 = kWorld, j.at = Vec2(0.5, 0.5), j.anchor = Vec2(0.0, 0.9);
        j.length = std::hypot(0.5, 0.4);
        l.settings.joints.push_back(j);
        const SimulationResult r = run(l, 0.5);
        RenderSettings s = quietSettings({-1.0, -0.5, 1.5, 1.3});
        s.overlays.joints = true;
        const Vec2 A = cameraFor(r, s).toPixel(j.anchor);
        const Image img = paintFrame(l, r, s, 0.0);
        const bool ceiling = nearest(img, A + Vec2(20, 0), joint) <= 25 && nearest(img, A + Vec2(-20, 0), joint) <= 25;
        const bool wall = nearest(img, A + Vec2(0, 20), joint) <= 25 && nearest(img, A + Vec2(0, -20), joint) <= 25;
        CHECK(ceiling == gravity);
        CHECK(wall == !gravity);
    }
}

TEST_CASE("a blow: J as an arrow ending at its point, pointing into the body, for as long as an impact's vectors") {
    // A ball (r = 0.3 m, 0.5 kg) moving up at 0.5 m/s takes J = (1, 0) N s at t = 0.2 s at the
    // point of its surface up and to the left of its centre (0, 0.1) then. Its centre then moves
    // at v' = v + J / m = (2, 0.5) m/s, and the arrow's tip moves with it: at t it is at that
    // point + v' (t - 0.2). J is the only impulse, so it is drawn 0.16 of the frame height long
    // (115 px); its head is about 26 px long. It shows from 0.2 s for a fifth of the 1 s
    // animation (0.2 s), as the impact overlay does.
    Lesson l = lessonOf(R"(
[[body]]
name = "ball"
shape = "circle"
radius = 0.3
mass = 0.5
position = [0.0, 0.0]
velocity = [0.0, 0.5]
)");
    const Vec2 at = Vec2(0, 0.1) + 0.3 * Vec2(-std::cos(M_PI / 6), std::sin(M_PI / 6));
    Blow b;
    b.body = 0, b.impulse = Vec2(1.0, 0.0), b.at = at, b.time = 0.2;
    const Rgb blow = palette()["blow"];
    RenderSettings s = quietSettings({-1.5, -1.0, 1.0, 1.0});

    SUBCASE("from the lesson's [[blow]]") {
        l.settings.blows.push_back(b);
        const SimulationResult r = run(l, 1.0);
        const Camera cam = cameraFor(r, s);
        for (bool shown : {true, false}) {
            s.overlays.blows = shown;
            for (double t : {0.19, 0.21, 0.35, 0.45}) {
                CAPTURE(shown);
                CAPTURE(t);
                const Image img = paintFrame(l, r, s, t);
                const Vec2 vAfter = Vec2(0, 0.5) + b.impulse / 0.5;
                const Vec2 tip = cam.toPixel(at + vAfter * (t - 0.2));
                int hits = 0;
                for (double d = 35; d <= 105; d += 10) hits += nearest(img, tip - Vec2(d, 0), blow) <= 25 ? 1 : 0;
                const bool expected = shown && t >= 0.2 && t < 0.4;
                CHECK(hits == (expected ? 8 : 0));
                if (expected) {
                    // Where the blow acted at 0.2 s, now 0.5 (t - 0.2) m below the tip: not the arrow.
                    CAPTURE(vAfter.x());
                    const Vec2 left = cam.toPixel(at) - Vec2(60, 0);
                    if (t > 0.3) CHECK(nearest(img, left, blow) > 25);
                }
            }
        }
    }
    SUBCASE("from the solver's blow record, which the impact overlay leaves alone") {
        SimulationResult r = run(l, 1.0);
        CollisionRecord& rec = r.collisions.emplace_back();
        rec.kind = RecordKind::Blow, rec.time = 0.2, rec.body1 = 0, rec.body2 = -1;
        rec.blowImpulse = b.impulse, rec.blowPoint = at, rec.impulse = 1.0, rec.impulseCentre = at;
        s.overlays.blows = s.overlays.impulse = s.overlays.normal = s.overlays.contact = true;
        const Camera cam = cameraFor(r, s);
        const Image img = paintFrame(l, r, s, 0.21);
        const Vec2 tip = cam.toPixel(at + Vec2(0, 0.005));
        for (double d = 35; d <= 105; d += 10) CHECK(nearest(img, tip - Vec2(d, 0), blow) <= 25);
        // No j n, n or p of a collision at the blow's point: into the ball is the ball's colour.
        for (double d = 20; d <= 40; d += 10) CHECK(distance(img.at(tip + Vec2(d, 0)), palette().bodies[0]) <= 3);
    }
}

TEST_CASE("at an impact on a pinned body: the pin's reaction impulse as an arrow from the pin") {
    const Lesson l = hangingRod();
    SimulationResult r = run(l, 1.0);
    REQUIRE_FALSE(r.collisions.empty());
    CollisionRecord& rec = r.collisions.front();
    RenderSettings s = quietSettings(kRodWindow);
    const Vec2 P = cameraFor(r, s).toPixel(kPin);
    const auto brightness = [](const Rgb& c) { return c.r + c.g + c.b; };
    // The frames with the impulse overlay off and on, just after the impact.
    const auto frames = [&]() {
        std::array<Image, 2> img;
        for (int shown = 0; shown < 2; ++shown) {
            s.overlays.impulse = shown == 1;
            img[size_t(shown)] = paintFrame(l, r, s, rec.time + 0.01);
        }
        return img;
    };
    const auto darker = [&](const std::array<Image, 2>& img, const Vec2& q) {
        return brightness(img[1].at(q)) < brightness(img[0].at(q)) - 150;
    };

    SUBCASE("as the solver records it") {
        // The ball (0.5 kg, 4 m/s, e = 0.5) strikes the rod (2 kg, 2 m x 0.1 m) d = 1.6 m below
        // the pin. Angular momentum about the pin and restitution at the contact give the rod's
        // omega and the contact impulse j = m (v - v'); the rod's centre, 1 m below the pin, then
        // moves at (omega, 0), so the pin's reaction is R = M (omega, 0) - (j, 0): along +x,
        // drawn at 115 px per largest impulse (here j): R / j 115 px long.
        const double m = 0.5, v = 4, d = 1.6, e = 0.5, M = 2;
        const double IO = M * (4 + 0.01) / 12 + M;
        const double vBall = (d * d * m / IO - e) * v / (1 + d * d * m / IO), omega = d * m * (v - vBall) / IO;
        const double j = m * (v - vBall), R = M * omega - j;
        REQUIRE(R > 0);
        const double length = R / j * 0.16 * 720;
        REQUIRE(length > 18);
        const auto img = frames();
        // Clear of the circle (7.2 px) and of the rod's top face (10.3 px either side of the pin).
        for (double q = 13; q <= length - 3; q += 3) {
            CAPTURE(q);
            CHECK(darker(img, P + Vec2(q, 0)));
        }
        CHECK_FALSE(darker(img, P - Vec2(16, 0)));
    }
    SUBCASE("a reaction larger than the contact's impulse sets the one scale") {
        // A record with the reaction (-3, 0) N s, larger than the contact's j: 115 px long,
        // leftwards from the pin, while the impact's vectors show.
        REQUIRE(std::abs(rec.impulse) < 3.0);
        rec.sides[1].pin = kPin;
        rec.sides[1].pinImpulse = Vec2(-3.0, 0.0);
        const auto img = frames();
        for (double q = 40; q <= 100; q += 10) {
            CAPTURE(q);
            CHECK(darker(img, P - Vec2(q, 0)));
        }
        for (double side : {-1.0, 1.0}) CHECK(empty(img[1], P - Vec2(70, 12 * side)));  // along the arrow only
        s.overlays.impulse = true;
        const Image before = paintFrame(l, r, s, rec.time - 0.01);
        for (double q = 40; q <= 100; q += 20) CHECK(empty(before, P - Vec2(q, 0)));
    }
}

TEST_CASE("welded bodies are drawn as one: a dashed seam where they meet, one outline around the whole") {
    // Two 0.6 m boxes side by side, touching along x = 0, and a puck (r = 0.15 m) glued over the
    // right box's top edge: drawn apart, each has its outline (2 px inside its edge); welded, the
    // left box's band along the shared face takes its own colour, the right box's band there is
    // dashed (6 px of outline every 10 px, round-capped: some 40% of a pixel column is the
    // outline's own colour), and so is the puck's lower half inside the box. The
    // outline around the whole stays.
    Lesson l = lessonOf(R"(
[[body]]
name = "left"
shape = "box"
size = [0.6, 0.6]
mass = 1.0
position = [-0.3, 0.2]
[[body]]
name = "right"
shape = "box"
size = [0.6, 0.6]
mass = 1.0
position = [0.3, 0.2]
)");
    l.bodies.push_back(makeDynamicBody(Circle{0.15}, 0.2, Vec2(0.3, 0.5), 0, Vec2::Zero(), 0));
    l.names.push_back("puck");
    const int puckIndex = int(l.bodies.size()) - 1;  // after the far wall: the third moving body
    const Palette& pal = palette();
    const Rgb outline = pal["outline"], leftFill = pal.bodies[0], rightFill = pal.bodies[1], puckFill = pal.bodies[2];
    const SimulationResult plain = run(l, 1.0);
    RenderSettings s = quietSettings({-1.0, -0.6, 1.0, 1.0});
    s.overlays.joints = true;
    const Camera cam = cameraFor(plain, s);
    const double face = cam.toPixel(Vec2(0, 0)).x();
    // The shared face's ends on screen (y down): its top at y = 0.5 m, its bottom at y = -0.1 m.
    const double faceTop = cam.toPixel(Vec2(0, 0.5)).y(), faceBottom = cam.toPixel(Vec2(0, -0.1)).y();
    const Vec2 puck = cam.toPixel(Vec2(0.3, 0.5));
    const double puckR = cam.toPixels(0.15);
    struct Counts {
        int outline = 0, fill = 0, total = 0;
    };
    const auto along = [&](const Image& img, double x, const Rgb& fill) {
        Counts c;
        for (double y = faceTop + 8; y <= faceBottom - 8; y += 1) {
            const Rgb p = img.at(Vec2(x, y));
            c.outline += distance(p, outline) <= 40 ? 1 : 0, c.fill += distance(p, fill) <= 40 ? 1 : 0, ++c.total;
        }
        return c;
    };
    const auto aroundPuck = [&](const Image& img, double from, double to) {
        Counts c;
        for (double a = from; a <= to; a += 0.01) {
            // Screen angle: y points down, so the lower half is 0 < a < pi.
            const Rgb p = img.at(puck + (puckR - 1) * Vec2(std::cos(a), std::sin(a)));
            c.outline += distance(p, outline) <= 40 ? 1 : 0, c.fill += distance(p, puckFill) <= 40 ? 1 : 0, ++c.total;
        }
        return c;
    };
    const auto checkApart = [&](const Image& img) {
        CHECK(along(img, face - 1, leftFill).outline == along(img, face - 1, leftFill).total);
        CHECK(along(img, face + 1, rightFill).outline == along(img, face + 1, rightFill).total);
        const Counts lower = aroundPuck(img, 0.3, M_PI - 0.3);
        CHECK(lower.outline == lower.total);
    };
    const auto checkWelded = [&](const Image& img) {
        const Counts left = along(img, face - 1, leftFill), right = along(img, face + 1, rightFill);
        CHECK(left.fill == left.total);
        CHECK(right.outline >= int(0.3 * right.total));
        CHECK(right.outline <= int(0.75 * right.total));
        CHECK(right.fill >= int(0.2 * right.total));
        const Counts lower = aroundPuck(img, 0.3, M_PI - 0.3), upper = aroundPuck(img, -M_PI + 0.3, -0.3);
        CHECK(lower.outline >= int(0.3 * lower.total));
        CHECK(lower.fill >= int(0.2 * lower.total));
        CHECK(upper.outline == upper.total);  // outside the box: the outline of the whole
        // The outline around the whole: the boxes' outer faces.
        for (double y = faceTop + 8; y <= faceBottom - 8; y += 7) {
            CHECK(distance(img.at(Vec2(cam.toPixel(Vec2(-0.6, 0)).x() + 1, y)), outline) <= 40);
            CHECK(distance(img.at(Vec2(cam.toPixel(Vec2(0.6, 0)).x() - 1, y)), outline) <= 40);
        }
    };

    SUBCASE("a weld from the start, and the joints overlay") {
        for (int b : {1, puckIndex}) {
            Joint j;
            j.type = JointType::Weld, j.body1 = 0, j.body2 = b;
            l.settings.joints.push_back(j);
        }
        const SimulationResult r = run(l, 1.0);
        checkWelded(paintFrame(l, r, s, 0.0));
        s.overlays.joints = false;
        checkApart(paintFrame(l, r, s, 0.0));
    }
    SUBCASE("a pair that sticks at an impact is one body from its instant") {
        SimulationResult r = plain;
        for (const auto& [a, b] : {std::pair{0, 1}, std::pair{1, puckIndex}}) {
            r.collisions.emplace_back();
            CollisionRecord& stuck = r.collisions.back();
            stuck.time = 0.5, stuck.body1 = a, stuck.body2 = b;
            stuck.stick.emplace();
        }
        checkApart(paintFrame(l, r, s, 0.4));
        checkWelded(paintFrame(l, r, s, 0.6));
    }
}

TEST_CASE("parts welded at a point (a ball glued on a face) are joined by three short stitches across it") {
    // A ball (r = 0.2 m) resting on the top face of a box (0.8 m x 0.4 m, top at y = 0.2): they
    // touch at (0, 0.2) only. Welded, three strokes of the outline's width (2 px), 18 px long,
    // 6 px apart, cross that point along the normal; the middle one covers the points 6 px above
    // and below it, which are the ball's and the box's fill when they are not welded.
    Lesson l = lessonOf(R"(
[[body]]
name = "box"
shape = "box"
size = [0.8, 0.4]
mass = 1.0
position = [0.0, 0.0]
[[body]]
name = "ball"
shape = "circle"
radius = 0.2
mass = 0.5
position = [0.0, 0.4]
)");
    const Palette& pal = palette();
    RenderSettings s = quietSettings({-1.0, -0.6, 1.0, 1.0});
    s.overlays.joints = true;
    for (bool welded : {false, true}) {
        CAPTURE(welded);
        if (welded) {
            Joint j;
            j.type = JointType::Weld, j.body1 = 0, j.body2 = 1;
            l.settings.joints.push_back(j);
        }
        const SimulationResult r = run(l, 1.0);
        const Vec2 contact = cameraFor(r, s).toPixel(Vec2(0, 0.2));
        const Image img = paintFrame(l, r, s, 0.0);
        const Vec2 intoBall = contact + Vec2(0, -6), intoBox = contact + Vec2(0, 6);
        if (welded) {
            CHECK(nearest(img, intoBall, pal["outline"]) <= 40);
            CHECK(nearest(img, intoBox, pal["outline"]) <= 40);
            for (double side : {-6.0, 6.0}) CHECK(nearest(img, contact + Vec2(side, -6), pal["outline"]) <= 40);
        } else {
            CHECK(distance(img.at(intoBall), pal.bodies[1]) <= 3);
            CHECK(distance(img.at(intoBox), pal.bodies[0]) <= 3);
        }
    }
}

TEST_CASE("a lesson whose only event is a blow renders, its arrow and label in the frame") {
    // The camera frames the motion, and a blow's arrow (0.16 of the height long, its label beyond)
    // is framed once the scale is known: struck at t = 0.1 s near the left of the motion, the
    // arrow's tail and the label "J" stay inside the frame.
    const Lesson l = parseLesson(R"(
title = "A cue strikes a ball"
duration = 1.0
[[body]]
name = "ball"
shape = "circle"
radius = 0.1
mass = 0.17
position = [0.0, 0.0]
[[blow]]
body = "ball"
impulse = [0.5, 0.0]
at = [-0.0866, 0.05]
time = 0.1
)",
                                 "cue.toml");
    RenderSettings s = settingsFromLesson(l);
    s.width = 640, s.height = 360;
    Overlays& o = s.overlays;
    o.velocity = o.spin = o.labels = o.time = o.energy = o.contact = o.normal = o.impulse = false;
    RenderJob job;
    job.outDir = (std::filesystem::temp_directory_path() / ("impulse-render-joints-" + std::to_string(getpid()))).string();
    job.still = "0.1";
    const RenderSummary sum = renderLesson(l, s, job);
    const Image img = impulse_tests::loadPng(sum.files.at(0));
    std::filesystem::remove_all(job.outDir);
    const Rgb blow = palette()["blow"];
    int leftmost = img.width, count = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (distance(img.raw(x, y), blow) <= 40) leftmost = std::min(leftmost, x), ++count;
    CHECK(count > 100);      // the arrow and its label
    CHECK(leftmost >= 10);   // nothing cut at the left edge
}

TEST_CASE("the swing of a pinned body: its centre's path from its first impact, faded, drawn up to the frame") {
    // The hanging rod (M = 2 kg, L = 2 m, 0.1 m thick, no gravity) struck 1.6 m below its pin by
    // the ball (m = 0.5 kg, v = 4 m/s, e = 0.5) at t_c = 0.75 / 4 s. Angular momentum about the
    // pin and the restitution condition at the contact give the ball's v' and the rod's omega:
    //   m v d = m v' d + I_O omega,   d omega - v' = e v,   I_O = M (L^2 + t^2) / 12 + M (L/2)^2;
    // then the rod turns about its pin at constant omega, its centre at P + R(omega (t - t_c)) (0, -1).
    // Drawn 0.8 s after the impact, the path so far is dashed (5 px on, 4 off) in the rod's colour
    // at 45% over the background; where the centre will go later, nothing yet.
    const Lesson l = hangingRod();
    const SimulationResult r = run(l, 2.0);
    REQUIRE_FALSE(r.collisions.empty());
    const double m = 0.5, v = 4, d = 1.6, e = 0.5, M = 2, L = 2, th = 0.1;
    const double IO = M * (L * L + th * th) / 12 + M * (L / 2) * (L / 2);
    const double vBall = (d * d * m / IO - e) * v / (1 + d * d * m / IO), omega = d * m * (v - vBall) / IO;
    const double tc = 0.75 / 4;
    REQUIRE(r.collisions.front().time == doctest::Approx(tc));
    const auto centre = [&](double t) -> Vec2 { return kPin + rotate(Vec2(0, -1), omega * (t - tc)); };
    RenderSettings s = quietSettings(kRodWindow);
    s.to = 2.0;
    const Camera cam = cameraFor(r, s);
    const double frame = tc + 0.8;
    const Rgb faded = over(palette().bodies[1], 0.45, palette()["background"]);
    const auto hits = [&](const Image& img, double from, double to) {
        int n = 0, total = 0;
        for (double t = from; t <= to; t += 0.02, ++total) n += nearest(img, cam.toPixel(centre(t)), faded) <= 14;
        return std::pair{n, total};
    };
    s.overlays.joints = true;
    const Image img = paintFrame(l, r, s, frame);
    const auto [shownHits, total] = hits(img, tc + 0.05, frame - 0.15);
    CHECK(shownHits >= int(0.6 * total));
    CHECK(hits(img, frame + 0.2, frame + 0.5).first == 0);  // not yet
    CHECK(hits(paintFrame(l, r, s, tc - 0.01), tc + 0.05, frame).first == 0);  // before the first impact: no path
    s.overlays.joints = false;
    CHECK(hits(paintFrame(l, r, s, frame), tc + 0.05, frame).first == 0);
}

TEST_CASE("joints and blows are overlay names of --show/--hide and of [render]") {
    Overlays o;
    CHECK(o.joints);
    CHECK(o.blows);
    CHECK(setOverlay(o, "joints", false));
    CHECK(setOverlay(o, "blows", false));
    CHECK_FALSE(o.joints);
    CHECK_FALSE(o.blows);
    for (const std::string name : {"joints", "blows"})
        CHECK(std::find(lessonOverlayNames().begin(), lessonOverlayNames().end(), name) != lessonOverlayNames().end());
    const Lesson l = lessonOf(R"(
[[body]]
name = "ball"
shape = "circle"
radius = 0.1
mass = 1.0
position = [0.0, 0.0]
[render]
hide = ["joints", "blows"]
)");
    const RenderSettings s = settingsFromLesson(l);
    CHECK_FALSE(s.overlays.joints);
    CHECK_FALSE(s.overlays.blows);
}

TEST_CASE("the camera frames a pendulum's pin and a rope's anchor with the motion") {
    // A bob swinging 2 m below an anchor: framed on the bob alone, the anchor would be far above
    // the frame; JointPainter::fixedPoints gives it to frameMotion, which then shows it.
    Lesson l = lessonOf(R"(
[[body]]
name = "bob"
shape = "circle"
radius = 0.1
mass = 1.0
position = [0.0, 0.0]
velocity = [0.3, 0.0]
)");
    Joint rope;
    rope.type = JointType::Rope, rope.body1 = 0, rope.at = Vec2(0, 0), rope.anchor = Vec2(0, 2.0), rope.length = 2.0;
    l.settings.joints = {rope, pinJoint(0, kWorld, Vec2(-1.5, 0.0))};
    const std::vector<Vec2> fixed = JointPainter::fixedPoints(l);
    REQUIRE(fixed.size() == 2);
    CHECK(fixed[0] == Vec2(0, 2.0));
    CHECK(fixed[1] == Vec2(-1.5, 0.0));
    const SimulationResult r = run(l, 1.0);
    const Camera alone = frameMotion(r, {0.0, 0.5, 1.0}, 1280, 720, std::nullopt);
    const Camera framed = frameMotion(r, {0.0, 0.5, 1.0}, 1280, 720, std::nullopt, fixed);
    CHECK(alone.toPixel(Vec2(0, 2.0)).y() < 0);
    for (const Vec2& p : fixed) {
        const Vec2 q = framed.toPixel(p);
        CHECK(q.x() > 0);
        CHECK(q.x() < 1280);
        CHECK(q.y() > 0.1 * 720);  // below the title's band
        CHECK(q.y() < 0.9 * 720);
    }
}

TEST_CASE("hangingRope: the catenary of the rope's length through both ends, straight when taut") {
    const Vec2 down(0, -1);
    const auto length = [](const std::vector<Vec2>& p) {
        double s = 0;
        for (size_t k = 1; k < p.size(); ++k) s += (p[k] - p[k - 1]).norm();
        return s;
    };
    SUBCASE("level ends: length L, lowest point at the closed-form sag") {
        // Span h = 2, L = 3: 3 = 2 a sinh(1 / a); sag = a (cosh(1 / a) - 1).
        double lo = 0.05, hi = 50;
        for (int k = 0; k < 200; ++k) {
            const double a = 0.5 * (lo + hi);
            (2 * a * std::sinh(1 / a) > 3 ? lo : hi) = a;
        }
        const double a = 0.5 * (lo + hi), sag = a * (std::cosh(1 / a) - 1);
        const std::vector<Vec2> p = hangingRope(Vec2(-1, 0), Vec2(1, 0), 3.0, down, 4000);
        CHECK(p.front() == Vec2(-1, 0));
        CHECK(p.back() == Vec2(1, 0));
        CHECK(length(p) == doctest::Approx(3.0).epsilon(1e-6));
        double lowest = 0;
        for (const Vec2& q : p) lowest = std::min(lowest, q.y());
        CHECK(-lowest == doctest::Approx(sag).epsilon(1e-6));
        // Symmetric about the middle of the span.
        CHECK(p[2000].x() == doctest::Approx(0.0).scale(1));
    }
    SUBCASE("ends at different heights: still length L, through both ends") {
        const std::vector<Vec2> p = hangingRope(Vec2(0, 0), Vec2(1, -0.5), 2.0, down, 4000);
        CHECK(length(p) == doctest::Approx(2.0).epsilon(1e-6));
        CHECK((p.back() - Vec2(1, -0.5)).norm() < 1e-12);
    }
    SUBCASE("one end above the other: the rope hangs double, its fold (L + v) / 2 below the upper end") {
        const std::vector<Vec2> p = hangingRope(Vec2(0, 0), Vec2(0, -0.4), 1.0, down, 4000);
        double lowest = 0;
        for (const Vec2& q : p) lowest = std::min(lowest, q.y());
        CHECK(-lowest == doctest::Approx(0.7).epsilon(1e-6));
        CHECK(length(p) == doctest::Approx(1.0).epsilon(1e-6));
    }
    SUBCASE("gravity along another direction: the sag follows it") {
        const std::vector<Vec2> p = hangingRope(Vec2(0, -1), Vec2(0, 1), 3.0, Vec2(1, 0), 400);
        double furthest = 0;
        for (const Vec2& q : p) furthest = std::max(furthest, q.x());
        CHECK(furthest > 0.5);
    }
    SUBCASE("taut or stretched: the straight segment") {
        for (double L : {1.0, 0.8}) {
            const std::vector<Vec2> p = hangingRope(Vec2(0, 0), Vec2(0.6, 0.8), L, down, 10);
            for (const Vec2& q : p) CHECK(std::abs(q.x() * 0.8 - q.y() * 0.6) < 1e-12);
        }
    }
}
