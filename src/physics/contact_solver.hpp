// Contact constraints of the time-stepped solver: sequential impulses on soft contacts.
//
// The method is Box2D v3's "soft step" (Catto, Solver2D, 2024: the best of the eight solvers
// compared there): per step, the contacts are prepared once; then per sub-step, velocities are
// integrated, the contacts are solved with a soft (spring-damper) position bias, positions are
// integrated, and the contacts are solved again without the bias ("relax"), which removes the
// velocity the bias added so that pushing an overlap out injects no energy. Restitution is
// applied once at the end of the step, from the normal velocity saved before it.
//
// Sign convention (as in Box2D): the normal n points from body A to body B, lambda >= 0 is the
// normal impulse magnitude, A receives -lambda n and B receives +lambda n. In the lecture's
// notation (body 1 = A, body 2 = B) the impulse on body 1 is j n with j = -lambda.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "contact_recycling.hpp"
#include "vec.hpp"

namespace impulse {

// The soft constraint of a damped spring of frequency `hertz` and damping ratio zeta, solved
// implicitly over a sub-step h (Catto, "Soft constraints", GDC 2011):
//   omega = 2 pi hertz,  a1 = 2 zeta + h omega,  a2 = h omega a1,  a3 = 1 / (1 + a2),
//   biasRate = omega / a1,  massScale = a2 a3,  impulseScale = a3.
// hertz = 0 gives a rigid constraint.
struct Softness {
    double biasRate = 0;      // 1/s: position error to velocity
    double massScale = 1;     // share of the rigid impulse applied
    double impulseScale = 0;  // share of the accumulated impulse given back (the spring's softness)
};
Softness makeSoft(double hertz, double zeta, double h);

// What the contact solver needs of a body during a step. Laid out as two rows of four doubles,
// the velocity (v, w) and the pose (dp, cos dq, sin dq), each 32-byte aligned, so that the wide
// solver (contact_solver_wide.hpp) reads and writes four bodies' rows as four vector loads.
struct alignas(32) SolverBody {
    Vec2 v = Vec2::Zero();   // m/s
    double w = 0;            // rad/s
    double unused = 0;       // fills the velocity row
    Vec2 dp = Vec2::Zero();  // m, displacement since the start of the step
    double cosDq = 1, sinDq = 0;  // of dq
    double dq = 0;           // rad, rotation since the start of the step
    double invMass = 0, invI = 0;
    // Took a contact impulse in this sub-step's warm start or biased pass (integratePositions
    // reads it, before the relax pass, which does not mark it).
    bool pushed = false;
};
static_assert(sizeof(Vec2) == 16 && offsetof(SolverBody, w) == 16 && offsetof(SolverBody, dp) == 32 &&
                  offsetof(SolverBody, cosDq) == 48 && offsetof(SolverBody, sinDq) == 56,
              "the wide solver reads SolverBody as rows of four doubles");

struct ContactPointConstraint {
    Vec2 rA = Vec2::Zero(), rB = Vec2::Zero();  // arms from each centre (fixed during the step)
    double baseSeparation = 0;   // m, separation at the start of the step
    double normalMass = 0;       // 1 / (invMassA + invMassB + (rA x n)^2 invIA + (rB x n)^2 invIB)
    double tangentMass = 0;      // the same along the tangent
    double normalImpulse = 0;    // accumulated lambda (N s, >= 0)
    double tangentImpulse = 0;   // accumulated friction impulse (N s)
    double maxNormalImpulse = 0; // largest single normal impulse this step (did it ever push?)
    double relativeVelocity = 0; // m/s, normal velocity before the step
    Vec2 localAnchorA = Vec2::Zero();  // in A's frame, to match the point next step (warm start)
    // Fixed for the step, so the inner loop only multiplies (prepareContacts):
    double rnA = 0, rnB = 0;   // rA x n, rB x n: (w x r) . n = w (r x n)
    double rtA = 0, rtB = 0;   // rA x t, rB x t
    double rdA = 0, rdB = 0;   // rA . n, rB . n: the turned arm R(q) r gives (R r) . n = cos q (r . n) + sin q (r x n)
};

struct ContactConstraint {
    int a = 0, b = 0;            // body indices, a < b
    Vec2 normal = Vec2(1, 0);    // from A to B
    double friction = 0;         // Coulomb mu (0: the friction rows are never touched)
    double restitution = 0;      // e
    int pointCount = 0;
    std::array<ContactPointConstraint, 2> points{};
    Softness softness;
    // Two points: the 2x2 effective-mass matrix K of the normal rows and 1 / det K, fixed for
    // the step (the arms are); block = false when K is too badly conditioned for the block
    // solve (the two points nearly one), which then solves them one by one.
    double k11 = 0, k12 = 0, k22 = 0, invDet = 0;
    bool block = false;
    // The full collision's manifold, kept for contact recycling (contact_recycling.hpp).
    KeptManifold kept;
};

struct ContactSolveSettings {
    double invH = 0;            // 1 / sub-step
    double pushoutSpeed = 3;    // m/s, fastest the bias pushes an overlap out
    bool friction = false;
    bool rotation = true;       // spin terms (off for frictionless circles: the arm lies along n)
    // Solve a two-point contact's points last-first. Alternated from pass to pass, so that
    // neither point is always solved with the other's impulse already in: a fixed order leans a
    // box resting on a face, which then slides or spins.
    bool reverse = false;
};

// Effective masses and saved normal velocities; impulses are kept (warm start) or zeroed.
void prepareContact(ContactConstraint& c, const SolverBody& A, const SolverBody& B, bool rotation, bool warmStart);
void prepareContacts(std::vector<ContactConstraint>& contacts, const std::vector<SolverBody>& bodies,
                     bool rotation, bool warmStart);
void prepareContacts(std::vector<ContactConstraint>& contacts, std::span<const int> order,
                     const std::vector<SolverBody>& bodies, bool rotation, bool warmStart);
// Applies the impulses carried over from the last step.
void warmStartContacts(const std::vector<ContactConstraint>& contacts, std::vector<SolverBody>& bodies,
                       bool rotation);
void warmStartContacts(const std::vector<ContactConstraint>& contacts, std::span<const int> order,
                       std::vector<SolverBody>& bodies, bool rotation);
// One Gauss-Seidel pass over every point. useBias: soft position correction on (the solve) or
// off (the relax pass, which alone solves friction). Speculative points (still apart) always allow the gap to close exactly.
void solveContacts(std::vector<ContactConstraint>& contacts, std::vector<SolverBody>& bodies,
                   const ContactSolveSettings& s, bool useBias);
// The same pass over the contacts of the given indices, in that order (the contacts the graph
// colouring could not colour: contact_colouring.hpp).
void solveContacts(std::vector<ContactConstraint>& contacts, std::span<const int> order,
                   std::vector<SolverBody>& bodies, const ContactSolveSettings& s, bool useBias);
// Newton's restitution law on every point that pushed this step and approached faster than
// `threshold`: the normal velocity becomes -e times the saved one.
void applyRestitution(std::vector<ContactConstraint>& contacts, std::vector<SolverBody>& bodies,
                      double threshold, bool rotation);

}  // namespace impulse
