// collidePolygons (world_polygon.cpp) is written for speed: its separating-axis test runs two faces
// at a time in SSE2 lanes, two boxes take loops of fixed count 4, and the reference face's tangent
// is worked out for both candidate faces before the choice. All of that must change no bit of any
// result. Here the plain loops it replaced, their code as it was, are the reference, against it
// on many inputs: random boxes and polygons, flush stacks, corners on corners, a body against its
// own copy, signed zeros, and raw polygons of made-up numbers (ties everywhere, infinities, NaNs).
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "physics/world_polygon.hpp"

using namespace impulse;

namespace {

// ---- The reference: collidePolygons before it was made faster, unchanged. ----

struct FaceSeparation {
    double separation;
    int edge;
};

FaceSeparation maxFaceSeparation(const WorldPolygon& ref, const WorldPolygon& other) {
    FaceSeparation best{-INFINITY, 0};
    for (int i = 0; i < ref.count; ++i) {
        double deepest = INFINITY;
        for (int k = 0; k < other.count; ++k)
            deepest = std::min(deepest, (other.vertex[k] - ref.vertex[i]).dot(ref.normal[i]));
        if (deepest > best.separation) best = {deepest, i};  // strict: the first face wins ties
    }
    return best;
}

struct ClipVertex {
    Vec2 x;
    bool isIncidentCorner;
};

int clipSegment(std::array<ClipVertex, 2>& out, const std::array<ClipVertex, 2>& in, const Vec2& n,
                double offset) {
    int count = 0;
    const double d0 = n.dot(in[0].x) - offset;
    const double d1 = n.dot(in[1].x) - offset;
    if (d0 <= 0) out[count++] = in[0];
    if (d1 <= 0) out[count++] = in[1];
    if (d0 * d1 < 0 && count < 2) {
        const double s = d0 / (d0 - d1);
        out[count++] = {in[0].x + s * (in[1].x - in[0].x), false};
    }
    return count;
}

double alignment(const Vec2& n, const Vec2& d, double len) { return len > 0 ? n.dot(d) / len : 0.0; }

int nextEdge(int k, int count) { return k + 1 == count ? 0 : k + 1; }

Manifold referenceCollidePolygons(const WorldPolygon& ga, const WorldPolygon& gb, double tolerance) {
    const FaceSeparation sa = maxFaceSeparation(ga, gb);
    const FaceSeparation sb = maxFaceSeparation(gb, ga);
    bool refIsB;
    if (sb.separation > sa.separation + tolerance) refIsB = true;
    else if (sa.separation > sb.separation + tolerance) refIsB = false;
    else {
        const Vec2 d = gb.centre - ga.centre;
        const double len = d.norm();
        const double alignA = alignment(ga.normal[sa.edge], d, len);
        const double alignB = alignment(gb.normal[sb.edge], Vec2(-d), len);
        if (std::abs(alignA - alignB) > 1e-12) refIsB = alignB > alignA;
        else refIsB = std::abs(gb.normal[sb.edge].x()) > std::abs(ga.normal[sa.edge].x()) + 1e-12;
    }

    const WorldPolygon& ref = refIsB ? gb : ga;
    const WorldPolygon& inc = refIsB ? ga : gb;
    const int refEdge = refIsB ? sb.edge : sa.edge;
    const Vec2 nRef = ref.normal[refEdge];

    int incEdge = 0;
    double minDot = INFINITY;
    for (int k = 0; k < inc.count; ++k) {
        const double d = inc.normal[k].dot(nRef);
        if (d < minDot - 1e-12) minDot = d, incEdge = k;
    }
    std::array<ClipVertex, 2> incident = {ClipVertex{inc.vertex[incEdge], true},
                                          ClipVertex{inc.vertex[nextEdge(incEdge, inc.count)], true}};

    const Vec2 v1 = ref.vertex[refEdge], v2 = ref.vertex[nextEdge(refEdge, ref.count)];
    const Vec2 t = (v2 - v1).normalized();
    std::array<ClipVertex, 2> c1{}, c2{};
    Manifold m;
    m.normal = refIsB ? Vec2(-nRef) : nRef;
    m.separation = std::max(sa.separation, sb.separation);
    if (clipSegment(c1, incident, -t, -t.dot(v1)) < 2 || clipSegment(c2, c1, t, t.dot(v2)) < 2) {
        auto distanceToFace = [&](const Vec2& x) {
            const double s = std::clamp((x - v1).dot(t), 0.0, (v2 - v1).norm());
            return (x - (v1 + s * t)).norm();
        };
        const int k = distanceToFace(incident[0].x) <= distanceToFace(incident[1].x) ? 0 : 1;
        c2 = {incident[k], incident[k]};
    }

    double sep[2];
    for (int i = 0; i < 2; ++i) sep[i] = (c2[i].x - v1).dot(nRef);
    const double minSep = std::min(sep[0], sep[1]);
    const int candidates = (c2[0].x == c2[1].x) ? 1 : 2;
    for (int i = 0; i < candidates; ++i) {
        if (sep[i] > minSep + tolerance) continue;
        ContactPoint& p = m.points[m.pointCount++];
        p.point = c2[i].x - 0.5 * sep[i] * nRef;
        p.separation = sep[i];
        const bool cornerOfB = (c2[i].isIncidentCorner != refIsB);
        p.feature = cornerOfB ? ContactFeature::CornerOfBody2 : ContactFeature::CornerOfBody1;
    }
    m.faceNormalOfBody1 = !refIsB || m.pointCount == 2;
    m.faceNormalOfBody2 = refIsB || m.pointCount == 2;
    return m;
}

// ---- The comparison. ----

// A double's bits, every NaN as one: which NaN comes out of an operation on two NaNs depends on
// the order of its operands, which the compiler may swap (to it a * b is b * a), so the old code
// itself gave no particular NaN; whether the result is a NaN, and everything else, is compared.
std::uint64_t bits(double x) { return std::isnan(x) ? 0x7ff8000000000000ull : std::bit_cast<std::uint64_t>(x); }

// Every field, bit for bit (so +0 is not -0), unused points too.
bool sameBits(const Manifold& a, const Manifold& b) {
    if (bits(a.normal.x()) != bits(b.normal.x()) || bits(a.normal.y()) != bits(b.normal.y())) return false;
    if (a.pointCount != b.pointCount || bits(a.separation) != bits(b.separation)) return false;
    if (a.faceNormalOfBody1 != b.faceNormalOfBody1 || a.faceNormalOfBody2 != b.faceNormalOfBody2) return false;
    if (a.part1 != b.part1 || a.part2 != b.part2) return false;
    for (int k = 0; k < 2; ++k) {
        const ContactPoint &p = a.points[k], &q = b.points[k];
        if (bits(p.point.x()) != bits(q.point.x()) || bits(p.point.y()) != bits(q.point.y())) return false;
        if (bits(p.separation) != bits(q.separation) || p.feature != q.feature) return false;
    }
    return true;
}

struct Tally {
    int pairs = 0, touching = 0, twoPoint = 0;
};

// Both orders, several tolerances (0, tiny, the stepped solver's slop and margins, huge).
void checkPair(const WorldPolygon& a, const WorldPolygon& b, Tally& tally) {
    for (const double tolerance : {0.0, 1e-12, 1e-9, 0.005, 0.02, 0.05, 1.0}) {
        for (int order = 0; order < 2; ++order) {
            const WorldPolygon& p = order ? b : a;
            const WorldPolygon& q = order ? a : b;
            const Manifold expected = referenceCollidePolygons(p, q, tolerance);
            const Manifold got = collidePolygons(p, q, tolerance);
            ++tally.pairs;
            tally.touching += expected.separation <= tolerance;
            tally.twoPoint += expected.pointCount == 2;
            if (!sameBits(got, expected)) {
                CAPTURE(p.count);
                CAPTURE(q.count);
                CAPTURE(tolerance);
                FAIL("collidePolygons differs from the reference in some bit");
            }
        }
    }
}

Body boxBody(double w, double h, const Vec2& x, double angle) {
    return makeDynamicBody(Box{w, h}, 1, x, angle, Vec2::Zero(), 0);
}

// A convex polygon of n vertices on a circle of radius r (about the origin, counter-clockwise),
// its vertex angles jittered by `jitter` of a step.
Polygon ngon(int n, double r, double jitter, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::vector<Vec2> v;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * (k + jitter * u(rng)) / n;
        v.push_back(r * Vec2(std::cos(a), std::sin(a)));
    }
    return makePolygon(v);
}

}  // namespace

TEST_CASE("collidePolygons: the same bits as the plain loops on random boxes and polygons") {
    std::mt19937 rng(20261224);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Body> bodies;
    for (int i = 0; i < 60; ++i) {
        const Vec2 x(1.2 * u(rng), 1.2 * u(rng));
        const double angle = i % 5 == 0 ? 0.0 : i % 5 == 1 ? M_PI / 2 * std::round(2 * u(rng)) : 4 * u(rng);
        switch (i % 4) {
            case 0:
            case 1: bodies.push_back(boxBody(0.5 + 0.4 * (u(rng) + 1), 0.4 + 0.3 * (u(rng) + 1), x, angle)); break;
            case 2: bodies.push_back(makeDynamicBody(ngon(3 + i % 14, 0.5, 0.6, rng), 1, x, angle, Vec2::Zero(), 0)); break;
            default: bodies.push_back(makeDynamicBody(boxAsPolygon(Box{0.7, 0.5}), 1, x, angle, Vec2::Zero(), 0));
        }
    }
    std::vector<WorldPolygon> world;
    for (const Body& b : bodies) world.push_back(worldPolygon(b));
    Tally tally;
    for (size_t i = 0; i < world.size(); ++i)
        for (size_t j = i; j < world.size(); ++j) checkPair(world[i], world[j], tally);  // j == i: itself
    CHECK(tally.touching > 1000);
    CHECK(tally.twoPoint > 0);
}

TEST_CASE("collidePolygons: the same bits on flush stacks, corners on corners and equal boxes") {
    // Exact contacts: faces flush (separation exactly 0), corners meeting exactly, boxes equal in
    // size and place, side by side with a gap of 0, at angles 0, pi/2, pi and others, near the
    // origin (signed zeros) and far from it.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Tally tally;
    const double angles[] = {0.0, -0.0, M_PI / 2, M_PI, -M_PI / 2, M_PI / 4, 0.3, 1e-17};
    for (const Vec2& base : {Vec2(0, 0), Vec2(-0.0, -0.0), Vec2(0.5, 0.25), Vec2(1e3, -7.5), Vec2(-3, 1e-300)}) {
        for (const double angle : angles) {
            const Rotation q(angle);
            const double w = 1.0, h = 0.5;
            const Body a = boxBody(w, h, base, angle);
            // Offsets in a's frame: on top, beside, corner to corner, equal, half over, inside.
            const Vec2 offsets[] = {Vec2(0, h),       Vec2(w, 0),        Vec2(w, h),      Vec2(-w, h),
                                    Vec2(0, 0),       Vec2(0.5 * w, h),  Vec2(0.25, 0.1), Vec2(w, -h),
                                    Vec2(0, -h),      Vec2(-w, 0),       Vec2(0, h + 1e-12), Vec2(w - 1e-12, h)};
            for (const Vec2& off : offsets) {
                const Vec2 xb = base + q.apply(off);
                for (const double turn : {0.0, M_PI / 2, M_PI, 0.5, -1e-9}) {
                    const Body b = boxBody(w, h, xb, angle + turn);
                    checkPair(worldPolygon(a), worldPolygon(b), tally);
                    const Body c = boxBody(0.5 * w, 2 * h, xb, angle + turn);
                    checkPair(worldPolygon(a), worldPolygon(c), tally);
                    const Body d = makeDynamicBody(boxAsPolygon(Box{w, h}), 1, xb, angle + turn, Vec2::Zero(), 0);
                    checkPair(worldPolygon(a), worldPolygon(d), tally);
                    const Body e = makeDynamicBody(ngon(6, 0.4, 0.0, rng), 1, xb, angle + turn, Vec2::Zero(), 0);
                    checkPair(worldPolygon(a), worldPolygon(e), tally);
                }
            }
        }
    }
    CHECK(tally.touching > 1000);
    CHECK(tally.twoPoint > 1000);
}

TEST_CASE("collidePolygons: the same bits on raw polygons of made-up numbers") {
    // Not shapes at all: vertices and normals from a few values, so that separations tie, zeros
    // of both signs meet, and infinities and NaNs go through every comparison, at every count
    // from 1 to 16. What collidePolygons does with them does not matter; that it does exactly
    // what the plain loops did does.
    std::mt19937 rng(99);
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double tame[] = {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 0.6, -0.8, 2.0, 1e-300};
    const double wild[] = {0.0, -0.0, 0.5, -1.0, inf, -inf, nan, 1e308, -1e308, 4.9e-324};
    Tally tally;
    for (int round = 0; round < 6000; ++round) {
        const bool isWild = round % 3 == 2;
        const double* values = isWild ? wild : tame;
        std::uniform_int_distribution<int> pick(0, 9);
        auto make = [&](int count) {
            WorldPolygon g;
            g.count = count;
            for (int k = 0; k < Polygon::kMaxVertices; ++k) {
                g.vertex[k] = Vec2(values[pick(rng)], values[pick(rng)]);
                g.normal[k] = Vec2(values[pick(rng)], values[pick(rng)]);
            }
            g.centre = Vec2(values[pick(rng)], values[pick(rng)]);
            return g;
        };
        std::uniform_int_distribution<int> count(1, Polygon::kMaxVertices);
        const int na = round % 2 ? 4 : count(rng), nb = round % 4 < 2 ? 4 : count(rng);
        const WorldPolygon a = make(na), b = make(nb);
        checkPair(a, b, tally);
        checkPair(a, a, tally);
    }
    CHECK(tally.pairs == 6000 * 2 * 7 * 2);
}
