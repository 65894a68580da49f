#include "contact_solver.hpp"

#include <algorithm>
#include <cmath>

namespace impulse {

Softness makeSoft(double hertz, double zeta, double h) {
    if (hertz == 0) return Softness{0, 1, 0};
    const double omega = 2 * M_PI * hertz;
    const double a1 = 2 * zeta + h * omega;
    const double a2 = h * omega * a1;
    const double a3 = 1 / (1 + a2);
    return Softness{omega / a1, a2 * a3, a3};
}

namespace {

// The tangent t = n rotated -90 degrees, so (n, t) is right-handed as in Box2D.
Vec2 tangentOf(const Vec2& n) { return Vec2(n.y(), -n.x()); }

// Relative velocity of B's material point over A's at the contact.
Vec2 relativeVelocity(const SolverBody& A, const SolverBody& B, const ContactPointConstraint& cp) {
    return (B.v + cross(B.w, cp.rB)) - (A.v + cross(A.w, cp.rA));
}

// Impulse P on B and -P on A, at the arms of the point.
void applyImpulse(SolverBody& A, SolverBody& B, const ContactPointConstraint& cp, const Vec2& P, bool rotation) {
    A.v -= A.invMass * P;
    B.v += B.invMass * P;
    if (rotation) {
        A.w -= A.invI * cross(cp.rA, P);
        B.w += B.invI * cross(cp.rB, P);
    }
}

double effectiveMass(const SolverBody& A, const SolverBody& B, const ContactPointConstraint& cp, const Vec2& dir,
                     bool rotation) {
    double k = A.invMass + B.invMass;
    if (rotation) {
        const double ra = cross(cp.rA, dir), rb = cross(cp.rB, dir);
        k += A.invI * ra * ra + B.invI * rb * rb;
    }
    return k > 0 ? 1 / k : 0;
}

// Separation of a point now: the start-of-step separation plus how far the two material points
// moved apart along n since: the centres' displacement (dCentres) plus the turn of the arms,
// (R(q) r - r) . n = (cos q - 1)(r . n) + sin q (r x n).
inline double currentSeparation(const SolverBody& A, const SolverBody& B, const ContactPointConstraint& cp,
                                double dCentres) {
    const double shiftA = (A.cosDq - 1) * cp.rdA + A.sinDq * cp.rnA;
    const double shiftB = (B.cosDq - 1) * cp.rdB + B.sinDq * cp.rnB;
    return cp.baseSeparation + dCentres + shiftB - shiftA;
}

// How a normal row is solved at separation sep: a speculative point (still apart) may close the
// gap within this sub-step and no more, rigidly; an overlapping one, with the bias on, is pushed
// out softly (at most pushoutSpeed); without the bias (relax) it is rigid. As in Box2D v3 the
// whole overlap is pushed out, with no slop left alone: a slop lets every resting contact sink
// to its edge (a pyramid 20 boxes high sank 0.157 m, 21 contacts times the 7 mm slop), where
// without it a contact sinks only by its spring's give under the load (0.012 m).
struct RowBias {
    double bias = 0, massScale = 1, impulseScale = 0;
};
inline RowBias rowBias(double sep, const ContactConstraint& c, const ContactSolveSettings& s, bool useBias) {
    if (sep > 0) return {sep * s.invH, 1, 0};
    if (!useBias) return {};
    return {std::max(c.softness.biasRate * sep, -s.pushoutSpeed), c.softness.massScale, c.softness.impulseScale};
}

// The block solve of a two-point contact's normal rows: Box2D 2.4's block solver (the 2x2 linear
// complementarity problem solved by enumerating its four cases) with the soft step's scaling per
// row. With K the 2x2 effective-mass matrix, vn the normal velocities and b the rows' biases, a
// row that pushes gets the soft update x_i = (1 - impulseScale_i) lambda_i - massScale_i d_i,
// where d solves K d = vn + b over the pushing rows; a row that does not push gets x_i = 0 and
// must be left separating (vn_i + b_i >= 0 once the other row's change is in). The cases, in
// Box2D's order: both push; only point 1; only point 2; neither. For a rigid row
// (massScale 1, impulseScale 0) this is the exact LCP, which has exactly one solution: so two
// points mirrored about the centre get mirrored impulses, where solving them one after the other
// (or falling back to it on a round-off case) gives one point the other's impulse first and
// leans the body, which then walks sideways. The same holds with one point speculative (apart)
// and one overlapping (a box tilted by a hair): each row keeps its own bias and scaling.
// Returns false only when no case fits (the soft scaling makes the problem not quite an LCP):
// then the points are solved one by one. Updates the velocities in place.
bool solveBlock(ContactConstraint& c, const SolverBody& A, const SolverBody& B, const ContactSolveSettings& s,
                bool useBias, double (&v)[6], double dCentres) {
    double &vAx = v[0], &vAy = v[1], &wA = v[2], &vBx = v[3], &vBy = v[4], &wB = v[5];
    const double nx = c.normal.x(), ny = c.normal.y();
    const double mA = A.invMass, iA = s.rotation ? A.invI : 0.0;
    const double mB = B.invMass, iB = s.rotation ? B.invI : 0.0;
    ContactPointConstraint& p1 = c.points[0];
    ContactPointConstraint& p2 = c.points[1];
    const RowBias r1 = rowBias(currentSeparation(A, B, p1, dCentres), c, s, useBias);
    const RowBias r2 = rowBias(currentSeparation(A, B, p2, dCentres), c, s, useBias);
    const double k11 = c.k11, k12 = c.k12, k22 = c.k22;
    const double l1 = p1.normalImpulse, l2 = p2.normalImpulse;
    const double vn1 = (vBx - vAx) * nx + (vBy - vAy) * ny + wB * p1.rnB - wA * p1.rnA;
    const double vn2 = (vBx - vAx) * nx + (vBy - vAy) * ny + wB * p2.rnB - wA * p2.rnA;
    const double b1 = vn1 + r1.bias, b2 = vn2 + r2.bias;
    double x1 = -1, x2 = -1;
    // Case 1, both push: d = K^-1 b.
    {
        const double d1 = (k22 * b1 - k12 * b2) * c.invDet, d2 = (k11 * b2 - k12 * b1) * c.invDet;
        x1 = (1 - r1.impulseScale) * l1 - r1.massScale * d1;
        x2 = (1 - r2.impulseScale) * l2 - r2.massScale * d2;
    }
    if (!(x1 >= 0 && x2 >= 0)) {
        // Case 2, only point 1 pushes: point 2's impulse is taken back (its change -l2 moves
        // row 1 by -k12 l2), then row 1 alone; point 2 must then be left separating.
        x2 = 0;
        x1 = (1 - r1.impulseScale) * l1 - r1.massScale * (b1 - k12 * l2) / k11;
        if (!(x1 >= 0 && b2 + k12 * (x1 - l1) - k22 * l2 >= 0)) {
            // Case 3, only point 2 pushes.
            x1 = 0;
            x2 = (1 - r2.impulseScale) * l2 - r2.massScale * (b2 - k12 * l1) / k22;
            if (!(x2 >= 0 && b1 + k12 * (x2 - l2) - k11 * l1 >= 0)) {
                // Case 4, neither pushes: both must be left separating.
                x2 = 0;
                if (!(b1 - k11 * l1 - k12 * l2 >= 0 && b2 - k12 * l1 - k22 * l2 >= 0)) return false;
            }
        }
    }
    const double j1 = x1 - l1, j2 = x2 - l2;
    p1.normalImpulse = x1, p2.normalImpulse = x2;
    p1.maxNormalImpulse = std::max(p1.maxNormalImpulse, j1);
    p2.maxNormalImpulse = std::max(p2.maxNormalImpulse, j2);
    const double P = j1 + j2;
    vAx -= mA * P * nx, vAy -= mA * P * ny, wA -= iA * (j1 * p1.rnA + j2 * p2.rnA);
    vBx += mB * P * nx, vBy += mB * P * ny, wB += iB * (j1 * p1.rnB + j2 * p2.rnB);
    return true;
}

}  // namespace

void prepareContact(ContactConstraint& c, const SolverBody& A, const SolverBody& B, bool rotation, bool warmStart) {
    const Vec2 t = tangentOf(c.normal);
    for (int i = 0; i < c.pointCount; ++i) {
        ContactPointConstraint& cp = c.points[i];
        cp.normalMass = effectiveMass(A, B, cp, c.normal, rotation);
        cp.tangentMass = effectiveMass(A, B, cp, t, rotation);
        cp.maxNormalImpulse = 0;
        cp.rnA = cross(cp.rA, c.normal), cp.rnB = cross(cp.rB, c.normal);
        cp.rtA = cross(cp.rA, t), cp.rtB = cross(cp.rB, t);
        cp.rdA = cp.rA.dot(c.normal), cp.rdB = cp.rB.dot(c.normal);
        // Saved before gravity acts in this step, so the bounce does not gain the speed
        // gravity adds during the step (the cause of Box2D 2.4's growing bounces).
        cp.relativeVelocity = relativeVelocity(A, B, cp).dot(c.normal);
        if (!warmStart) cp.normalImpulse = cp.tangentImpulse = 0;
    }
    c.block = false;
    if (c.pointCount == 2) {
        const double mA = A.invMass, iA = rotation ? A.invI : 0.0;
        const double mB = B.invMass, iB = rotation ? B.invI : 0.0;
        const ContactPointConstraint &p1 = c.points[0], &p2 = c.points[1];
        c.k11 = mA + mB + iA * p1.rnA * p1.rnA + iB * p1.rnB * p1.rnB;
        c.k22 = mA + mB + iA * p2.rnA * p2.rnA + iB * p2.rnB * p2.rnB;
        c.k12 = mA + mB + iA * p1.rnA * p2.rnA + iB * p1.rnB * p2.rnB;
        const double det = c.k11 * c.k22 - c.k12 * c.k12;
        c.block = c.k11 * c.k11 < 1000 * det;  // else the two rows are nearly one
        c.invDet = c.block ? 1 / det : 0.0;
    }
}

void prepareContacts(std::vector<ContactConstraint>& contacts, const std::vector<SolverBody>& bodies,
                     bool rotation, bool warmStart) {
    for (ContactConstraint& c : contacts) prepareContact(c, bodies[c.a], bodies[c.b], rotation, warmStart);
}

void prepareContacts(std::vector<ContactConstraint>& contacts, std::span<const int> order,
                     const std::vector<SolverBody>& bodies, bool rotation, bool warmStart) {
    for (const int i : order) prepareContact(contacts[i], bodies[contacts[i].a], bodies[contacts[i].b], rotation, warmStart);
}

namespace {
void warmStartContact(const ContactConstraint& c, std::vector<SolverBody>& bodies, bool rotation) {
    SolverBody& A = bodies[c.a];
    SolverBody& B = bodies[c.b];
    const Vec2 t = tangentOf(c.normal);
    for (int i = 0; i < c.pointCount; ++i) {
        const ContactPointConstraint& cp = c.points[i];
        const double nI = cp.normalImpulse, tI = cp.tangentImpulse;
        if (nI == 0 && tI == 0) continue;
        // P = lambda n + tau t at the arms, whose moments r x P are lambda (r x n) + tau (r x t).
        const Vec2 P = nI * c.normal + tI * t;
        A.v -= A.invMass * P;
        B.v += B.invMass * P;
        if (rotation) {
            A.w -= A.invI * (nI * cp.rnA + tI * cp.rtA);
            B.w += B.invI * (nI * cp.rnB + tI * cp.rtB);
        }
        A.pushed = B.pushed = true;
    }
}
}  // namespace

void warmStartContacts(const std::vector<ContactConstraint>& contacts, std::vector<SolverBody>& bodies,
                       bool rotation) {
    for (const ContactConstraint& c : contacts) warmStartContact(c, bodies, rotation);
}

void warmStartContacts(const std::vector<ContactConstraint>& contacts, std::span<const int> order,
                       std::vector<SolverBody>& bodies, bool rotation) {
    for (const int i : order) warmStartContact(contacts[i], bodies, rotation);
}

namespace {
// The innermost loop of the stepped solver, written out in scalars with the arms' cross and
// dot products taken once per step (prepareContacts): the two bodies' velocities live in
// locals for the whole contact and are written back once.
inline void solveContact(ContactConstraint& c, std::vector<SolverBody>& bodies, const ContactSolveSettings& s,
                         bool useBias) {
    {
        SolverBody& A = bodies[c.a];
        SolverBody& B = bodies[c.b];
        const double mA = A.invMass, iA = s.rotation ? A.invI : 0.0;
        const double mB = B.invMass, iB = s.rotation ? B.invI : 0.0;
        double vAx = A.v.x(), vAy = A.v.y(), wA = A.w;
        double vBx = B.v.x(), vBy = B.v.y(), wB = B.w;
        const double nx = c.normal.x(), ny = c.normal.y();
        // Displacement of the centres since the start of the step, along n.
        const double dCentres = (B.dp.x() - A.dp.x()) * nx + (B.dp.y() - A.dp.y()) * ny;
        bool pushed = false;
        // A two-point contact's normal rows are solved together (block solve): the 2x2
        // effective-mass matrix K gives both impulses from one velocity state, so neither point
        // is solved with the other's impulse already in. A fixed order would lean a box resting
        // flat, which then spins or slides.
        // (The velocities go in and out by copy, so that the locals above stay in registers.)
        bool blocked = false;
        if (c.block) {
            double v[6] = {vAx, vAy, wA, vBx, vBy, wB};
            const double before1 = c.points[0].normalImpulse, before2 = c.points[1].normalImpulse;
            if ((blocked = solveBlock(c, A, B, s, useBias, v, dCentres))) {
                vAx = v[0], vAy = v[1], wA = v[2], vBx = v[3], vBy = v[4], wB = v[5];
                pushed = c.points[0].normalImpulse != before1 || c.points[1].normalImpulse != before2;
            }
        }
        for (int k = 0; k < (blocked ? 0 : c.pointCount); ++k) {
            ContactPointConstraint& cp = c.points[s.reverse ? c.pointCount - 1 - k : k];
            const RowBias r = rowBias(currentSeparation(A, B, cp, dCentres), c, s, useBias);
            const double bias = r.bias, massScale = r.massScale, impulseScale = r.impulseScale;
            // Normal velocity of B's material point relative to A's: (vB - vA) . n + wB (rB x n) - wA (rA x n)
            const double vn = (vBx - vAx) * nx + (vBy - vAy) * ny + wB * cp.rnB - wA * cp.rnA;
            const double newImpulse =
                std::max(cp.normalImpulse - cp.normalMass * massScale * (vn + bias) - impulseScale * cp.normalImpulse, 0.0);
            const double impulse = newImpulse - cp.normalImpulse;
            cp.normalImpulse = newImpulse;
            cp.maxNormalImpulse = std::max(cp.maxNormalImpulse, impulse);
            if (impulse == 0) continue;
            vAx -= mA * impulse * nx, vAy -= mA * impulse * ny, wA -= iA * impulse * cp.rnA;
            vBx += mB * impulse * nx, vBy += mB * impulse * ny, wB += iB * impulse * cp.rnB;
            pushed = true;
        }
        if (s.friction && c.friction != 0 && !useBias) {
            // Coulomb friction, clamped to the cone mu lambda of each point's normal impulse.
            // Only in the relax pass, as Box2D v3 does: there the normal impulses are the rigid
            // ones the step ends with, not the biased push-out's, and one friction pass per
            // sub-step instead of two (pyramid-20: 13% faster, drift 0.0119 -> 0.0131 m).
            const double tx = ny, ty = -nx;
            for (int k = 0; k < c.pointCount; ++k) {
                ContactPointConstraint& cp = c.points[s.reverse ? c.pointCount - 1 - k : k];
                const double vt = (vBx - vAx) * tx + (vBy - vAy) * ty + wB * cp.rtB - wA * cp.rtA;
                const double limit = c.friction * cp.normalImpulse;
                const double newImpulse = std::clamp(cp.tangentImpulse - cp.tangentMass * vt, -limit, limit);
                const double impulse = newImpulse - cp.tangentImpulse;
                cp.tangentImpulse = newImpulse;
                if (impulse == 0) continue;
                vAx -= mA * impulse * tx, vAy -= mA * impulse * ty, wA -= iA * impulse * cp.rtA;
                vBx += mB * impulse * tx, vBy += mB * impulse * ty, wB += iB * impulse * cp.rtB;
                pushed = true;
            }
        }
        A.v = Vec2(vAx, vAy), A.w = wA;
        B.v = Vec2(vBx, vBy), B.w = wB;
        // Only integratePositions reads the mark, between the biased pass and the relax pass.
        if (pushed && useBias) A.pushed = B.pushed = true;
    }
}
}  // namespace

void solveContacts(std::vector<ContactConstraint>& contacts, std::vector<SolverBody>& bodies,
                   const ContactSolveSettings& s, bool useBias) {
    for (ContactConstraint& c : contacts) solveContact(c, bodies, s, useBias);
}

void solveContacts(std::vector<ContactConstraint>& contacts, std::span<const int> order,
                   std::vector<SolverBody>& bodies, const ContactSolveSettings& s, bool useBias) {
    for (const int i : order) solveContact(contacts[i], bodies, s, useBias);
}

void applyRestitution(std::vector<ContactConstraint>& contacts, std::vector<SolverBody>& bodies,
                      double threshold, bool rotation) {
    for (ContactConstraint& c : contacts) {
        if (c.restitution == 0) continue;
        SolverBody& A = bodies[c.a];
        SolverBody& B = bodies[c.b];
        for (int i = 0; i < c.pointCount; ++i) {
            ContactPointConstraint& cp = c.points[i];
            // Only points that were approaching and actually pushed this step bounce.
            if (cp.relativeVelocity > -threshold || cp.maxNormalImpulse == 0) continue;
            const double vn = relativeVelocity(A, B, cp).dot(c.normal);
            double impulse = -cp.normalMass * (vn + c.restitution * cp.relativeVelocity);
            const double newImpulse = std::max(cp.normalImpulse + impulse, 0.0);
            impulse = newImpulse - cp.normalImpulse;
            cp.normalImpulse = newImpulse;
            cp.maxNormalImpulse = std::max(cp.maxNormalImpulse, impulse);
            applyImpulse(A, B, cp, impulse * c.normal, rotation);
        }
    }
}

}  // namespace impulse
