#include "world_polygon.hpp"

#include <algorithm>
#include <cmath>

#include <emmintrin.h>

namespace impulse {
namespace {

struct FaceSeparation {
    double separation;
    int edge;
};

// Separating-axis test over the faces of `ref`: for each face, how far the deepest vertex of
// `other` lies outside it. The largest of these is > 0 exactly when the convex shapes are apart
// (in 2D a separating axis, if any, is a face normal of one of them), and never exceeds their
// distance (a gap measured along one axis).
//
// Two faces at a time, one in each lane of an SSE2 register, so the two faces' min chains run
// side by side. Each lane does what the one-face loop did, in the same order, so the same bits:
//   deepest_i = std::min(deepest_i, (o_k - r_i).dot(n_i)) for k = 0, 1, ... in turn,
// with (o - r).dot(n) = (o.x - r.x) * n.x + (o.y - r.y) * n.y (Eigen's 2-vector dot: the x
// product plus the y product), and std::min(a, b) = (b < a ? b : a) = MINPD(b, a) lane by lane
// (MINPD(x, y) is x < y ? x : y: on a tie of +0 and -0 or on a NaN it keeps y, as std::min keeps
// a). A polygon of an odd count puts its last face in both lanes and ignores the second.
// kCount: the count of both polygons when the caller knows it (4: two boxes), 0 otherwise.
template <int kCount>
[[gnu::always_inline]] inline FaceSeparation maxFaceSeparation(const WorldPolygon& ref, const WorldPolygon& other) {
    const int refCount = kCount ? kCount : ref.count;
    const int otherCount = kCount ? kCount : other.count;
    double deepest[Polygon::kMaxVertices + 1];
    for (int i = 0; i < refCount; i += 2) {
        const int j = i + 1 < refCount ? i + 1 : i;
        const __m128d ri = _mm_loadu_pd(ref.vertex[i].data()), rj = _mm_loadu_pd(ref.vertex[j].data());
        const __m128d ni = _mm_loadu_pd(ref.normal[i].data()), nj = _mm_loadu_pd(ref.normal[j].data());
        const __m128d rx = _mm_unpacklo_pd(ri, rj), ry = _mm_unpackhi_pd(ri, rj);
        const __m128d nx = _mm_unpacklo_pd(ni, nj), ny = _mm_unpackhi_pd(ni, nj);
        __m128d d = _mm_set1_pd(INFINITY);
        for (int k = 0; k < otherCount; ++k) {
            const __m128d o = _mm_loadu_pd(other.vertex[k].data());
            const __m128d ox = _mm_unpacklo_pd(o, o), oy = _mm_unpackhi_pd(o, o);
            const __m128d s = _mm_add_pd(_mm_mul_pd(_mm_sub_pd(ox, rx), nx), _mm_mul_pd(_mm_sub_pd(oy, ry), ny));
            d = _mm_min_pd(s, d);
        }
        _mm_storeu_pd(&deepest[i], d);
    }
    FaceSeparation best{-INFINITY, 0};
    for (int i = 0; i < refCount; ++i)
        if (deepest[i] > best.separation) best = {deepest[i], i};  // strict: the first face wins ties
    return best;
}

struct ClipVertex {
    Vec2 x;
    bool isIncidentCorner;  // true: an original vertex of the incident edge
};

// Keeps the part of segment [in0, in1] on the side dot(n, x) <= offset (Sutherland-Hodgman).
int clipSegment(std::array<ClipVertex, 2>& out, const std::array<ClipVertex, 2>& in, const Vec2& n,
                double offset) {
    int count = 0;
    const double d0 = n.dot(in[0].x) - offset;
    const double d1 = n.dot(in[1].x) - offset;
    if (d0 <= 0) out[count++] = in[0];
    if (d1 <= 0) out[count++] = in[1];
    if (d0 * d1 < 0 && count < 2) {
        const double s = d0 / (d0 - d1);
        out[count++] = {in[0].x + s * (in[1].x - in[0].x), false};  // a corner of the reference face
    }
    return count;
}

// How well the outward normal n of a body points at the other body, d away (centre to centre),
// len = |d|: the two bodies' alignments share len (|-d| is |d| to the bit), one sqrt for both.
double alignment(const Vec2& n, const Vec2& d, double len) { return len > 0 ? n.dot(d) / len : 0.0; }

// The edge after k of a polygon of `count` edges (no integer division: it took two per pair).
int nextEdge(int k, int count) { return k + 1 == count ? 0 : k + 1; }

}  // namespace

WorldPolygon worldPolygon(const Body& body, const Rotation& q) {
    WorldPolygon g;
    if (const auto* box = std::get_if<Box>(&body.shape)) {
        const std::array<Vec2, 4> local = box->corners();
        const std::array<Vec2, 4> localNormal = {Vec2(0, -1), Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0)};
        g.count = 4;
        for (int k = 0; k < 4; ++k) {
            g.vertex[k] = body.position + q.apply(local[k]);
            g.normal[k] = q.apply(localNormal[k]);
        }
    } else {
        const Polygon& p = std::get<Polygon>(body.shape);
        g.count = p.count();
        for (int k = 0; k < g.count; ++k) {
            g.vertex[k] = body.position + q.apply(p.vertices()[k]);
            g.normal[k] = q.apply(p.normals()[k]);
        }
    }
    g.centre = body.position;
    return g;
}

namespace {

// collidePolygons for polygons of kCount vertices each (4: two boxes, the common case, so the
// loops have fixed counts), or of any counts (kCount 0): the same code, so the same bits.
template <int kCount>
Manifold collidePair(const WorldPolygon& ga, const WorldPolygon& gb, double tolerance) {
    // The tie rule's centre-to-centre distance, taken before the SAT (whose outcome it does not
    // depend on) so its square root runs alongside; unused when the faces do not tie.
    const Vec2 d = gb.centre - ga.centre;
    const double len = d.norm();
    const FaceSeparation sa = maxFaceSeparation<kCount>(ga, gb);
    const FaceSeparation sb = maxFaceSeparation<kCount>(gb, ga);

    // The reference face's unit tangent, (v2 - v1).normalized(), for both candidate faces (sa's
    // of a, sb's of b) at once, before the choice between them: the square root and the division
    // then run alongside the choice instead of after it. Eigen's normalized() is
    // v / sqrt(x * x + y * y) when x * x + y * y > 0, else v: the same operations lane by lane.
    const int countA = kCount ? kCount : ga.count;
    const int countB = kCount ? kCount : gb.count;
    const Vec2 edgeA = ga.vertex[nextEdge(sa.edge, countA)] - ga.vertex[sa.edge];
    const Vec2 edgeB = gb.vertex[nextEdge(sb.edge, countB)] - gb.vertex[sb.edge];
    Vec2 tangentA, tangentB;
    {
        const __m128d ex = _mm_set_pd(edgeB.x(), edgeA.x()), ey = _mm_set_pd(edgeB.y(), edgeA.y());
        const __m128d n2 = _mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey));
        const __m128d norms = _mm_sqrt_pd(n2);
        const __m128d positive = _mm_cmpgt_pd(n2, _mm_setzero_pd());
        const __m128d tx = _mm_or_pd(_mm_and_pd(positive, _mm_div_pd(ex, norms)), _mm_andnot_pd(positive, ex));
        const __m128d ty = _mm_or_pd(_mm_and_pd(positive, _mm_div_pd(ey, norms)), _mm_andnot_pd(positive, ey));
        _mm_storeu_pd(tangentA.data(), _mm_unpacklo_pd(tx, ty));
        _mm_storeu_pd(tangentB.data(), _mm_unpackhi_pd(tx, ty));
    }

    // The reference face is the face of least penetration (largest separation). When the two
    // bodies' best faces tie within the tolerance (corner on corner, or two equal faces flush),
    // the face whose normal points most nearly at the other body's centre is taken; on an exact
    // tie of that too, the normal nearer the x axis. Both rules ignore which body is listed
    // first, so swapping the bodies only flips the normal.
    bool refIsB;
    if (sb.separation > sa.separation + tolerance) refIsB = true;
    else if (sa.separation > sb.separation + tolerance) refIsB = false;
    else {
        const double alignA = alignment(ga.normal[sa.edge], d, len);
        const double alignB = alignment(gb.normal[sb.edge], Vec2(-d), len);
        if (std::abs(alignA - alignB) > 1e-12) refIsB = alignB > alignA;
        else refIsB = std::abs(gb.normal[sb.edge].x()) > std::abs(ga.normal[sa.edge].x()) + 1e-12;
    }

    const WorldPolygon& ref = refIsB ? gb : ga;
    const WorldPolygon& inc = refIsB ? ga : gb;
    const int refEdge = refIsB ? sb.edge : sa.edge;
    const Vec2 nRef = ref.normal[refEdge];

    // The incident edge is the edge of the other body most anti-parallel to the reference normal.
    int incEdge = 0;
    double minDot = INFINITY;
    const int incCount = kCount ? kCount : inc.count;
    const int refCount = kCount ? kCount : ref.count;
    for (int k = 0; k < incCount; ++k) {
        const double d = inc.normal[k].dot(nRef);
        if (d < minDot - 1e-12) minDot = d, incEdge = k;
    }
    std::array<ClipVertex, 2> incident = {ClipVertex{inc.vertex[incEdge], true},
                                          ClipVertex{inc.vertex[nextEdge(incEdge, incCount)], true}};

    // Clip the incident edge to the side planes of the reference face.
    const Vec2 v1 = ref.vertex[refEdge], v2 = ref.vertex[nextEdge(refEdge, refCount)];
    const Vec2 t = refIsB ? tangentB : tangentA;
    std::array<ClipVertex, 2> c1{}, c2{};
    Manifold m;
    m.normal = refIsB ? Vec2(-nRef) : nRef;
    m.separation = std::max(sa.separation, sb.separation);
    if (clipSegment(c1, incident, -t, -t.dot(v1)) < 2 || clipSegment(c2, c1, t, t.dot(v2)) < 2) {
        // The incident edge lies wholly beside the reference face (corner near corner): the
        // contact is the incident edge's end nearest the reference face segment.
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
        if (sep[i] > minSep + tolerance) continue;  // this end of the edge is not touching
        ContactPoint& p = m.points[m.pointCount++];
        p.point = c2[i].x - 0.5 * sep[i] * nRef;
        p.separation = sep[i];
        // An incident vertex is a corner of the incident body on the reference face; a clipped
        // point is a corner of the reference body on the incident face.
        const bool cornerOfB = (c2[i].isIncidentCorner != refIsB);
        p.feature = cornerOfB ? ContactFeature::CornerOfBody2 : ContactFeature::CornerOfBody1;
    }
    // Face on face (two points): the incident face lies along the reference face, so the normal
    // is a face normal of both bodies.
    m.faceNormalOfBody1 = !refIsB || m.pointCount == 2;
    m.faceNormalOfBody2 = refIsB || m.pointCount == 2;
    return m;
}

}  // namespace

// Two boxes or convex polygons: SAT for the reference face, the incident edge clipped to its side
// planes (Box2D's b2ClipPolygons), 1 or 2 points.
Manifold collidePolygons(const WorldPolygon& ga, const WorldPolygon& gb, double tolerance) {
    if (ga.count == 4 && gb.count == 4) return collidePair<4>(ga, gb, tolerance);
    return collidePair<0>(ga, gb, tolerance);
}

}  // namespace impulse
