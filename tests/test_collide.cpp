// Contact geometry (collide.hpp, manifold.hpp) against hand-computed configurations.
#include <doctest/doctest.h>

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <vector>

#include "physics/collide.hpp"
#include "physics/world_polygon.hpp"
#include "test_support.hpp"

using namespace impulse;


#define CHECK_VEC(actual, expected, tol)                  \
    do {                                                  \
        const Vec2 av_ = (actual), ev_ = (expected);      \
        CHECK_NEAR(av_.x(), ev_.x(), tol);                \
        CHECK_NEAR(av_.y(), ev_.y(), tol);                \
    } while (0)

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kTol = 1e-9;  // touching tolerance passed to collide()

Body circle(double r, const Vec2& x) { return makeDynamicBody(Circle{r}, 1, x, 0, Vec2::Zero(), 0); }
Body box(double w, double h, const Vec2& x, double angle) {
    return makeDynamicBody(Box{w, h}, 1, x, angle, Vec2::Zero(), 0);
}

// True when the manifold has a point within tol of x.
bool hasPoint(const Manifold& m, const Vec2& x, double tol) {
    for (int k = 0; k < m.pointCount; ++k)
        if ((m.points[k].point - x).norm() <= tol) return true;
    return false;
}

// collide(a, b) and collide(b, a) describe the same contact: the normal flips (it always points
// from body 1 to body 2), the separation and the points stay.
void checkSwapFlips(const Body& a, const Body& b) {
    const Manifold ab = collide(a, b, kTol), ba = collide(b, a, kTol);
    CHECK_VEC(ba.normal, -ab.normal, 1e-14);
    CHECK_NEAR(ba.separation, ab.separation, 1e-14);
    REQUIRE(ba.pointCount == ab.pointCount);
    for (int k = 0; k < ab.pointCount; ++k) CHECK(hasPoint(ba, ab.points[k].point, 1e-14));
    // From 1 towards 2: the normal has a positive component along the line of centres here.
    CHECK(ab.normal.dot(b.position - a.position) > 0);
    CHECK(ba.normal.dot(a.position - b.position) > 0);
    CHECK_NEAR(ab.normal.norm(), 1.0, 1e-15);
}

}  // namespace

TEST_CASE("circle-circle: normal on the line of centres, point midway, separation") {
    // Centres 3 apart at 40 deg, r = 1 and 0.5: n = (cos 40, sin 40), separation 3 - 1.5 = 1.5,
    // point midway between the surfaces: a + n (1 + 1.5/2).
    const Vec2 ca(1, 2), n(std::cos(40 * kDeg), std::sin(40 * kDeg));
    const Body a = circle(1.0, ca), b = circle(0.5, ca + 3 * n);
    const Manifold m = collide(a, b, kTol);
    REQUIRE(m.pointCount == 1);
    CHECK_VEC(m.normal, n, 1e-15);
    CHECK_NEAR(m.separation, 1.5, 1e-14);
    CHECK_NEAR(m.points[0].separation, 1.5, 1e-14);
    CHECK_VEC(m.points[0].point, ca + 1.75 * n, 1e-14);
    CHECK(m.points[0].feature == ContactFeature::CircleCircle);
    CHECK_NEAR(separation(a, b), 1.5, 1e-14);
    checkSwapFlips(a, b);

    // Overlapping by 0.3 (centres 1.2 apart): separation -0.3, point a + n (1 - 0.15).
    const Body c = circle(0.5, ca + 1.2 * n);
    const Manifold mo = collide(a, c, kTol);
    CHECK_NEAR(mo.separation, -0.3, 1e-14);
    CHECK_VEC(mo.points[0].point, ca + 0.85 * n, 1e-14);
    // Touching exactly: separation 0, point on both surfaces.
    const Body d = circle(0.5, ca + 1.5 * n);
    const Manifold mt = collide(a, d, kTol);
    CHECK_NEAR(mt.separation, 0.0, 1e-15);
    CHECK_VEC(mt.points[0].point, ca + n, 1e-14);
}

TEST_CASE("circle-box: face and corner contacts") {
    // Box 4 x 2 at (1, 1) turned 30 deg; R = rotation by 30 deg.
    const double th = 30 * kDeg;
    const Vec2 cb(1, 1);
    const Body b = box(4, 2, cb, th);
    SUBCASE("face") {
        // Circle r = 0.5 centred at local (1, 1 + 0.5 + 0.2): 0.2 above the top face y = 1.
        // Normal from box to circle = R (0, 1); point = surface point R (1, 1) + 0.1 n.
        const Vec2 n = rotate(Vec2(0, 1), th);
        const Body c = circle(0.5, cb + rotate(Vec2(1, 1.7), th));
        const Manifold m = collide(b, c, kTol);
        REQUIRE(m.pointCount == 1);
        CHECK_VEC(m.normal, n, 1e-15);
        CHECK_NEAR(m.separation, 0.2, 1e-14);
        CHECK_VEC(m.points[0].point, cb + rotate(Vec2(1, 1), th) + 0.1 * n, 1e-14);
        CHECK(m.points[0].feature == ContactFeature::CircleOnFace);
        CHECK(m.faceNormalOfBody1);  // the box's face normal, box is body 1
        CHECK_FALSE(m.faceNormalOfBody2);
        // Circle first: the normal flips, the face normal is body 2's.
        const Manifold mc = collide(c, b, kTol);
        CHECK_VEC(mc.normal, -n, 1e-15);
        CHECK(mc.faceNormalOfBody2);
        CHECK_FALSE(mc.faceNormalOfBody1);
        checkSwapFlips(b, c);
    }
    SUBCASE("corner") {
        // Circle r = 0.2 centred at local (2.3, 1.4): (0.3, 0.4) beyond corner v2 = (2, 1),
        // distance 0.5: separation 0.3, normal R (0.6, 0.8), point corner + 0.15 n.
        const Vec2 n = rotate(Vec2(0.6, 0.8), th);
        const Body c = circle(0.2, cb + rotate(Vec2(2.3, 1.4), th));
        const Manifold m = collide(b, c, kTol);
        REQUIRE(m.pointCount == 1);
        CHECK_VEC(m.normal, n, 1e-14);
        CHECK_NEAR(m.separation, 0.3, 1e-14);
        CHECK_VEC(m.points[0].point, cb + rotate(Vec2(2, 1), th) + 0.15 * n, 1e-14);
        CHECK(m.points[0].feature == ContactFeature::CircleOnCorner);
        CHECK_FALSE(m.faceNormalOfBody1);  // a corner normal is no face normal
        checkSwapFlips(b, c);
    }
    SUBCASE("touching a face exactly") {
        // Circle r = 0.5 at local (-2.5, 0.3): touching face e3 (x = -2): normal R (-1, 0).
        const Body c = circle(0.5, cb + rotate(Vec2(-2.5, 0.3), th));
        const Manifold m = collide(b, c, kTol);
        CHECK_NEAR(m.separation, 0.0, 1e-14);
        CHECK_VEC(m.normal, rotate(Vec2(-1, 0), th), 1e-15);
        CHECK_VEC(m.points[0].point, cb + rotate(Vec2(-2, 0.3), th), 1e-14);
    }
}

TEST_CASE("box-box: corner of a 45-degree box on a face, single point") {
    // A: 2 x 2 at the origin. B: 1 x 1 turned 45 deg; its left corner (centre - (sqrt2/2, 0))
    // at (1.1, 0.3): 0.1 from A's right face x = 1. n = (1, 0), separation 0.1, one point midway
    // between corner and face: (1.05, 0.3), a corner of body 2.
    const double s2 = std::sqrt(2.0);
    const Body a = box(2, 2, Vec2(0, 0), 0);
    const Body b = box(1, 1, Vec2(1.1 + s2 / 2, 0.3), 45 * kDeg);
    const Manifold m = collide(a, b, kTol);
    REQUIRE(m.pointCount == 1);
    CHECK_VEC(m.normal, Vec2(1, 0), 1e-15);
    CHECK_NEAR(m.separation, 0.1, 1e-14);
    CHECK_VEC(m.points[0].point, Vec2(1.05, 0.3), 1e-14);
    CHECK_NEAR(m.points[0].separation, 0.1, 1e-14);
    CHECK(m.points[0].feature == ContactFeature::CornerOfBody2);
    CHECK(m.faceNormalOfBody1);
    CHECK_FALSE(m.faceNormalOfBody2);
    const Manifold r = collide(b, a, kTol);
    CHECK(r.points[0].feature == ContactFeature::CornerOfBody1);
    CHECK(r.faceNormalOfBody2);
    checkSwapFlips(a, b);
    // Overlapping by 0.05: separation -0.05, point midway (1 - 0.025, 0.3).
    const Body c = box(1, 1, Vec2(0.95 + s2 / 2, 0.3), 45 * kDeg);
    const Manifold mo = collide(a, c, kTol);
    REQUIRE(mo.pointCount == 1);
    CHECK_NEAR(mo.separation, -0.05, 1e-14);
    CHECK_VEC(mo.points[0].point, Vec2(0.975, 0.3), 1e-14);
}

TEST_CASE("box-box: a tilted box's lowest corner on a floor box") {
    // Floor A: 4 x 2 at the origin (top y = 1). B: 1 x 1 turned 20 deg; its lowest corner is
    // v0 = R(20)(-0.5, -0.5) (y = -0.5 (sin 20 + cos 20), the other bottom corner is at
    // 0.5 (sin 20 - cos 20), higher). Put v0 at (0.4, 1 + 0.02): n = (0, 1), separation 0.02,
    // point (0.4, 1.01).
    const double th = 20 * kDeg;
    const Vec2 v0Local = rotate(Vec2(-0.5, -0.5), th);
    const Body a = box(4, 2, Vec2(0, 0), 0);
    const Body b = box(1, 1, Vec2(0.4, 1.02) - v0Local, th);
    const Manifold m = collide(a, b, kTol);
    REQUIRE(m.pointCount == 1);
    CHECK_VEC(m.normal, Vec2(0, 1), 1e-15);
    CHECK_NEAR(m.separation, 0.02, 1e-14);
    CHECK_VEC(m.points[0].point, Vec2(0.4, 1.01), 1e-14);
    CHECK(m.points[0].feature == ContactFeature::CornerOfBody2);
    checkSwapFlips(a, b);
    // A tilted reference: the same pair turned rigidly by 65 deg about the origin gives the
    // turned normal and point.
    const double q = 65 * kDeg;
    const Body a2 = box(4, 2, Vec2(0, 0), q);
    const Body b2 = box(1, 1, rotate(b.position, q), th + q);
    const Manifold m2 = collide(a2, b2, kTol);
    REQUIRE(m2.pointCount == 1);
    CHECK_VEC(m2.normal, rotate(Vec2(0, 1), q), 1e-14);
    CHECK_NEAR(m2.separation, 0.02, 1e-14);
    CHECK_VEC(m2.points[0].point, rotate(Vec2(0.4, 1.01), q), 1e-14);
}

TEST_CASE("box-box: face on face flush gives two points at the expected corners") {
    const Body a = box(2, 2, Vec2(0, 0), 0);
    SUBCASE("shorter face on a longer one: the two corners of the shorter") {
        // B: 1 x 0.6 at (1.5, 0.2): its left face x = 1 lies on A's right face, spanning
        // y in [-0.1, 0.5]. Points: B's corners (1, -0.1) and (1, 0.5), separation 0, n = (1, 0).
        const Body b = box(1, 0.6, Vec2(1.5, 0.2), 0);
        const Manifold m = collide(a, b, kTol);
        REQUIRE(m.pointCount == 2);
        CHECK_VEC(m.normal, Vec2(1, 0), 1e-15);
        CHECK_NEAR(m.separation, 0.0, 1e-15);
        CHECK(hasPoint(m, Vec2(1, -0.1), 1e-14));
        CHECK(hasPoint(m, Vec2(1, 0.5), 1e-14));
        for (int k = 0; k < 2; ++k) CHECK_NEAR(m.points[k].separation, 0.0, 1e-15);
        checkSwapFlips(a, b);
    }
    SUBCASE("longer face on a shorter one: the two corners of the shorter, now body 1") {
        // B: 1 x 3 at (1.5, 0.2): its left face spans y in [-1.3, 1.7] and covers A's whole
        // right face: the points are A's corners (1, -1) and (1, 1), corners of body 1.
        const Body b = box(1, 3, Vec2(1.5, 0.2), 0);
        const Manifold m = collide(a, b, kTol);
        REQUIRE(m.pointCount == 2);
        CHECK_VEC(m.normal, Vec2(1, 0), 1e-15);
        CHECK(hasPoint(m, Vec2(1, -1), 1e-14));
        CHECK(hasPoint(m, Vec2(1, 1), 1e-14));
        for (int k = 0; k < 2; ++k) CHECK(m.points[k].feature == ContactFeature::CornerOfBody1);
        checkSwapFlips(a, b);
    }
    SUBCASE("flush with a gap, and partly overlapping faces") {
        // B: 2 x 2 at (2.05, 1.2): gap 0.05, faces overlap for y in [0.2, 1]: one point is A's
        // corner (1, 1) (body 1), the other B's corner (1.05, 0.2) (body 2); both midway.
        const Body b = box(2, 2, Vec2(2.05, 1.2), 0);
        const Manifold m = collide(a, b, kTol);
        REQUIRE(m.pointCount == 2);
        CHECK_VEC(m.normal, Vec2(1, 0), 1e-15);
        CHECK_NEAR(m.separation, 0.05, 1e-14);
        CHECK(hasPoint(m, Vec2(1.025, 1), 1e-14));
        CHECK(hasPoint(m, Vec2(1.025, 0.2), 1e-14));
        for (int k = 0; k < 2; ++k) {
            CHECK_NEAR(m.points[k].separation, 0.05, 1e-14);
            const bool atA = std::abs(m.points[k].point.y() - 1) < 1e-12;
            CHECK(m.points[k].feature == (atA ? ContactFeature::CornerOfBody1 : ContactFeature::CornerOfBody2));
        }
        checkSwapFlips(a, b);
    }
    SUBCASE("tilted within the tolerance: still two points; tilted beyond it: one corner") {
        // B: 1 x 0.6 turned by 1e-12 rad: its two left corners differ in x by 0.6e-12 m, far
        // below the 1e-9 m tolerance -> two points (header: "a box that lands flat to within
        // round-off gets a two-point manifold").
        const Body b = box(1, 0.6, Vec2(1.5, 0.2), 1e-12);
        const Manifold m = collide(a, b, kTol);
        CHECK(m.pointCount == 2);
        // Turned by 1e-3 rad (CCW): the left corners differ by 0.6e-3 m; the upper-left corner
        // (-0.5, 0.3) is the leftmost: x = cx - 0.5 cos(1e-3) - 0.3 sin(1e-3). Put it on x = 1:
        const double t = 1e-3;
        const double cx = 1 + 0.5 * std::cos(t) + 0.3 * std::sin(t);
        const Body c = box(1, 0.6, Vec2(cx, 0.2), t);
        const Manifold mc = collide(a, c, kTol);
        REQUIRE(mc.pointCount == 1);
        CHECK_VEC(mc.points[0].point, c.toWorld(Vec2(-0.5, 0.3)), 1e-14);
        CHECK_NEAR(mc.points[0].point.x(), 1.0, 1e-14);
        CHECK_NEAR(mc.separation, 0.0, 1e-14);
        CHECK(mc.points[0].feature == ContactFeature::CornerOfBody2);
    }
}

TEST_CASE("box-box: corner on corner is deterministic with a documented-only contract") {
    // A: 2 x 2 at the origin, B: 2 x 2 at (2 + g, 2 + g): corner (1, 1) of A and corner
    // (1 + g, 1 + g) of B, with every face axis giving the same gap g. The header promises a unit
    // normal from body 1 to body 2, one separation "along the normal" (the separating-axis gap,
    // which never exceeds the Euclidean distance g sqrt 2) and nothing about which of the tied
    // faces is chosen. Observed (not asserted): collide(A, B) takes A's face e1, n = (1, 0), and
    // collide(B, A) takes B's face e0, n = (0, -1); so for this exact tie the normal does not
    // simply flip with the order, but each call is deterministic.
    const double g = 0.04;
    const Body a = box(2, 2, Vec2(0, 0), 0);
    const Body b = box(2, 2, Vec2(2 + g, 2 + g), 0);
    const Manifold ab = collide(a, b, kTol), ba = collide(b, a, kTol);
    for (const Manifold* m : {&ab, &ba}) {
        REQUIRE(m->pointCount == 1);
        CHECK_NEAR(m->normal.norm(), 1.0, 1e-15);
        CHECK_NEAR(m->separation, g, 1e-14);
        CHECK(m->separation <= g * std::sqrt(2.0));
        // A face normal (axis-aligned here).
        CHECK(std::abs(m->normal.x() * m->normal.y()) < 1e-15);
    }
    // Each from body 1 to body 2.
    CHECK(ab.normal.dot(b.position - a.position) > 0);
    CHECK(ba.normal.dot(a.position - b.position) > 0);
    CHECK_NEAR(separation(a, b), g, 1e-14);
    CHECK_NEAR(separation(b, a), g, 1e-14);
    // Deterministic: the same call gives the same bits.
    const Manifold again = collide(a, b, kTol);
    CHECK(again.normal == ab.normal);
    CHECK(again.points[0].point == ab.points[0].point);
    CHECK(again.separation == ab.separation);
    // manifold.hpp: the point is "midway between the two surfaces", so it lies within the
    // corner gap g sqrt 2 of both touching corners. (Observed: collide(A, B) returns B's far
    // corner (1 + g/2, 3 + g), 2 m away: see the corner-on-corner impact in test_closed_forms.)
    CHECK((ab.points[0].point - Vec2(1, 1)).norm() <= g * std::sqrt(2.0) + 1e-14);
    CHECK((ab.points[0].point - Vec2(1 + g, 1 + g)).norm() <= g * std::sqrt(2.0) + 1e-14);

    // Not an exact tie of axes (offset (2 + g, 2 + 2g)): the y axis has the larger gap 2g for
    // both bodies, so n = (0, 1) from A to B and (0, -1) from B to A: the normal flips.
    const Body c = box(2, 2, Vec2(2 + g, 2 + 2 * g), 0);
    const Manifold ac = collide(a, c, kTol);
    CHECK_VEC(ac.normal, Vec2(0, 1), 1e-15);
    CHECK_NEAR(ac.separation, 2 * g, 1e-14);
    const Manifold ca = collide(c, a, kTol);
    CHECK_VEC(ca.normal, Vec2(0, -1), 1e-15);
    CHECK_NEAR(ca.separation, 2 * g, 1e-14);
    // (Where the single point lies is not documented for corner on corner: not asserted.)
}

TEST_CASE("the normal always points from body 1 to body 2: swapping flips it") {
    // A mixed set of generic (non-tied) pairs at several orientations.
    const double s2 = std::sqrt(2.0);
    for (const double q : {0.0, 17.0, 90.0, 200.0, -33.0}) {
        CAPTURE(q);
        const double r = q * kDeg;
        auto turned = [&](Body b) {
            b.position = rotate(b.position, r);
            b.angle += r;
            return b;
        };
        const std::vector<std::pair<Body, Body>> pairs = {
            {turned(circle(1, Vec2(0, 0))), turned(circle(0.5, Vec2(1.2, 0.9)))},
            {turned(box(2, 1, Vec2(0, 0), 0)), turned(circle(0.3, Vec2(0.4, 0.9)))},
            {turned(box(2, 1, Vec2(0, 0), 0)), turned(circle(0.3, Vec2(1.2, 0.7)))},
            {turned(box(2, 2, Vec2(0, 0), 0)), turned(box(1, 1, Vec2(1.1 + s2 / 2, 0.3), 45 * kDeg))},
            {turned(box(2, 2, Vec2(0, 0), 0)), turned(box(1, 0.6, Vec2(1.5, 0.2), 0))},
            {turned(box(3, 1, Vec2(0, 0), 0.3)), turned(box(1, 2, Vec2(0.5, 1.9), -0.4))},
        };
        for (size_t k = 0; k < pairs.size(); ++k) {
            CAPTURE(k);
            checkSwapFlips(pairs[k].first, pairs[k].second);
        }
    }
}

TEST_CASE("separation() is the manifold's separation and never exceeds the distance") {
    // Boxes apart diagonally: A 2 x 2 at the origin, B 2 x 2 at (2.3, 2.4): Euclidean distance
    // of the corners |(0.3, 0.4)| = 0.5; separating-axis gap max(0.3, 0.4) = 0.4 <= 0.5.
    const Body a = box(2, 2, Vec2(0, 0), 0);
    const Body b = box(2, 2, Vec2(2.3, 2.4), 0);
    CHECK_NEAR(separation(a, b), 0.4, 1e-14);
    CHECK(separation(a, b) <= 0.5);
    CHECK(separation(a, b) == collide(a, b, 0.0).separation);
    // Overlapping boxes: negative (A 2 x 2, B 2 x 2 at (1.7, 0.2): depth 0.3 along x).
    const Body c = box(2, 2, Vec2(1.7, 0.2), 0);
    CHECK_NEAR(separation(a, c), -0.3, 1e-14);
    // Circle near a box corner: the Euclidean distance exactly (0.5 - 0.2).
    const Body d = circle(0.2, Vec2(1.3, 1.4));
    CHECK_NEAR(separation(a, d), 0.3, 1e-14);
}

TEST_CASE("collide: world polygons built once per body give collide()'s bits on every pair") {
    // The stepped solver's cache: each body's world polygon made once, then used for all of its
    // pairs, in both orders. Boxes and hexagons at random poses in a small square (many overlap,
    // some touch, some are apart); every field of every manifold must be collide()'s exactly.
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Vec2> hexagon;
    for (int k = 0; k < 6; ++k) hexagon.push_back(0.4 * Vec2(std::cos(M_PI * k / 3), std::sin(M_PI * k / 3)));
    std::vector<Body> bodies;
    for (int i = 0; i < 24; ++i) {
        const Vec2 x(1.5 * u(rng), 1.5 * u(rng));
        const double angle = 4 * u(rng);
        if (i % 3 == 2) bodies.push_back(makeDynamicBody(makePolygon(hexagon), 1, x, angle, Vec2::Zero(), 0));
        else bodies.push_back(box(0.6 + 0.3 * u(rng), 0.5 + 0.2 * u(rng), x, i % 4 == 0 ? 0.0 : angle));
    }
    // A flush stack and a floor, for the two-point face-on-face contacts.
    bodies.push_back(box(4, 0.5, Vec2(0, -2.25), 0));
    bodies.push_back(box(1, 1, Vec2(0.3, -1.5), 0));
    bodies.push_back(box(1, 1, Vec2(0.3, -0.5), 0));
    std::vector<WorldPolygon> cache;
    for (const Body& b : bodies) cache.push_back(worldPolygon(b, Rotation(b.angle)));
    int touching = 0, twoPoint = 0;
    for (size_t i = 0; i < bodies.size(); ++i)
        for (size_t j = 0; j < bodies.size(); ++j) {
            if (i == j) continue;
            CAPTURE(i);
            CAPTURE(j);
            for (const double tolerance : {0.0, 1e-9, 0.05}) {
                const Manifold expected = collide(bodies[i], bodies[j], tolerance);
                const Manifold got = collidePolygons(cache[i], cache[j], tolerance);
                REQUIRE(got.pointCount == expected.pointCount);
                CHECK(got.normal == expected.normal);
                CHECK(got.separation == expected.separation);
                CHECK(got.faceNormalOfBody1 == expected.faceNormalOfBody1);
                CHECK(got.faceNormalOfBody2 == expected.faceNormalOfBody2);
                CHECK(got.part1 == expected.part1);
                CHECK(got.part2 == expected.part2);
                for (int k = 0; k < got.pointCount; ++k) {
                    CHECK(got.points[k].point == expected.points[k].point);
                    CHECK(got.points[k].separation == expected.points[k].separation);
                    CHECK(got.points[k].feature == expected.points[k].feature);
                }
                touching += expected.separation <= tolerance;
                twoPoint += expected.pointCount == 2;
            }
        }
    CHECK(touching > 50);  // the poses do exercise contacts, not only pairs far apart
    CHECK(twoPoint > 0);
}
