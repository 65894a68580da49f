// What the solver computed for each collision. The worked-solution text, the JSON output
// and the tests read these records; nothing downstream recomputes physics.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "manifold.hpp"
#include "models.hpp"
#include "vec.hpp"

namespace impulse {

struct BodyState {
    Vec2 velocity = Vec2::Zero();  // m/s
    double angularVelocity = 0.0;  // rad/s
};

// One contact point of the collision, in the lecture's notation.
struct PointTrace {
    Vec2 point = Vec2::Zero();     // contact point, world
    ContactFeature feature = ContactFeature::CircleCircle;
    Vec2 r1 = Vec2::Zero(), r2 = Vec2::Zero();    // arms from each centre of mass (or pin) to the point
    Vec2 vp1 = Vec2::Zero(), vp2 = Vec2::Zero();  // velocity of each body's material point there
    double vn1 = 0, vn2 = 0;       // n . vp1, n . vp2
    double vn = 0;                 // (vp1 - vp2) . n   (> 0: approaching)
    double vt = 0;                 // (vp1 - vp2) . p
    // The impulse formula j = numerator / (invMass1 + invMass2 + angular1 + angular2):
    double numerator = 0;          // -(1 + e) (vp1 - vp2) . n
    double invMass1 = 0, invMass2 = 0;
    double angular1 = 0, angular2 = 0;  // [(I^-1 (r x n)) x r] . n = (r x n)^2 / I
    double denominator = 0;
    double j = 0;                  // normal impulse on body 1 along n (N s; < 0 pushes 1 back)
    double jt = 0;                 // friction impulse on body 1 along p (N s)
    double vnAfter = 0, vtAfter = 0;       // relative point velocity components after
    double measuredRestitution = 0;        // -vnAfter / vn
};

// Two points solved together: K lambda = b with lambda >= 0 and complementarity, where
// lambda = -j (impulse magnitudes) and K is the 2x2 effective-mass matrix of the normal rows.
struct JointSolve {
    std::array<std::array<double, 2>, 2> K{};
    std::array<double, 2> b{};     // (1 + e) vn_k for approaching points, vn_k otherwise
    std::array<bool, 2> active{};  // which points carry impulse (the other separates freely)
};

// Coulomb friction at the contact (only when the friction model is active).
struct FrictionTrace {
    double mu = 0;
    bool sticking = false;         // true: tangential relative velocity brought to zero
    double stickingImpulse = 0;    // the tangential impulse sticking would need (N s)
    double limit = 0;              // mu |j|
    bool energyCapped = false;     // the friction impulse was reduced so that no energy is gained
    bool converged = true;         // two points: the Gauss-Seidel solve reached its tolerance
};

// The lecture's first method for two frictionless balls: momentum and restitution along n in
// the local (n, p) frame, with the p components unchanged.
struct LocalFrameSolution {
    double v1n = 0, v1p = 0, v2n = 0, v2p = 0;              // before
    double v1nAfter = 0, v1pAfter = 0, v2nAfter = 0, v2pAfter = 0;
    Vec2 v1After = Vec2::Zero(), v2After = Vec2::Zero();    // back in the world frame
    double maxDifference = 0;  // largest |difference| from the impulse method's velocities (m/s)
};

struct ConservationAudit {
    Vec2 referencePoint = Vec2::Zero();      // angular momentum is taken about this fixed point
    Vec2 momentumBefore = Vec2::Zero(), momentumAfter = Vec2::Zero();  // kg m/s, moving bodies
    Vec2 externalImpulse = Vec2::Zero();     // impulse from static bodies (0 if none): expected dP
    double angularMomentumBefore = 0, angularMomentumAfter = 0;         // kg m^2/s
    double externalAngularImpulse = 0;       // expected dL from static bodies
    double energyBefore = 0, energyAfter = 0, energyLost = 0;           // J
    double momentumError = 0;                // |dP - external|
    double angularMomentumError = 0;         // |dL - external|
    // Each moving body's own change against the impulses it received (m dv = P, I dw = r x P),
    // relative to that body's scale: catches a wrong j even when the totals balance (a heavy
    // body's momentum would hide a light one's error).
    double impulseError = 0;
    // At every point that took impulse without friction: |vn' + e vn| / |vn| (Newton's law).
    double restitutionError = 0;
    bool conserved = false;                  // all within round-off, and no energy gained
};

// One body of a side that moves as one rigid body (a weld, or a stuck pair).
struct PartTrace {
    int body = 0;                  // index into the scene's bodies
    double mass = 0;               // m_i, kg
    double inertia = 0;            // I_i about its own centre of mass, kg m^2
    Vec2 centre = Vec2::Zero();    // c_i, its own centre of mass (world, at the instant)
};

// A hinged chain struck at one of its members (hinged_chain.hpp): how every member and every pin
// took the impact. The impulse formula's term for this side is the chain's inverse mass along n
// at the contact, n . K n, in place of 1/m + (r x n)^2 / I.
struct ChainMemberTrace {
    int body = 0;                   // the lesson body (a welded member: its first body)
    double mass = 0, inertia = 0;   // kg, kg m^2 about its own centre
    Vec2 centre = Vec2::Zero();     // m, world
    BodyState before, after;
    Vec2 impulse = Vec2::Zero();    // N s, all it received: m (v' - v)
    double angularImpulse = 0;      // N m s about its centre: I (w' - w)
};

struct HingeTrace {
    int joint = -1;                 // the lesson's [[joint]]
    int body1 = 0, body2 = -1;      // -1: the fixed world
    Vec2 point = Vec2::Zero();      // m, world
    Vec2 impulse = Vec2::Zero();    // N s, the pin's reaction on body1 (body2 takes the opposite)
};

struct ChainTrace {
    std::vector<ChainMemberTrace> members;
    std::vector<HingeTrace> hinges;
    int struck = 0;                 // index into members
    std::array<std::array<double, 2>, 2> inverseMass{};  // K at the contact, world axes, 1/kg
    double normalInverseMass = 0;   // n . K n, 1/kg
    // The chain's angular momentum about the world pin (a chain pinned to the world) or the
    // contact point, before and after: it changes by the contact impulse's moment about that
    // point only (the world pin has none), and with the other body's is kept.
    std::optional<Vec2> worldPin;
    double angularMomentumBefore = 0, angularMomentumAfter = 0;
};

// How one side of an impact or blow moves: a body alone, several welded bodies (combined mass,
// centre and inertia by the parallel-axis theorem), or a body turning about a fixed pin. The
// solve used the side's mass properties below; the arms r1, r2 of the points run from `centre`,
// or from `pin` when there is one (the textbook's "angular momentum about the pin").
struct SideTrace {
    std::vector<PartTrace> parts;  // one entry for a body alone
    double mass = 0;               // M = sum m_i (inf: static)
    Vec2 centre = Vec2::Zero();    // C = sum m_i c_i / M
    double inertia = 0;            // I_C = sum (I_i + m_i |c_i - C|^2)
    std::optional<Vec2> pin;       // O: the side turns about this fixed point
    double pinInertia = 0;         // I_O = I_C + M |C - O|^2
    Vec2 pinImpulse = Vec2::Zero();  // the pin's reaction impulse on the side (N s): M dV - J
    std::optional<ChainTrace> chain;  // the side is a member of a hinged chain
    bool welded() const { return parts.size() > 1; }
};

// A sticking impact (a bullet embeds, putty sticks): perfectly plastic with no slip, after which
// the two sides move as one. Solved as the textbook does: linear momentum and angular momentum
// about `reference` (the combined centre of mass, or the pin) are conserved.
struct StickTrace {
    Vec2 reference = Vec2::Zero();
    Vec2 momentum = Vec2::Zero();     // kg m/s, before = after (free sides)
    double angularMomentum = 0;       // kg m^2/s about the reference, before = after
    SideTrace combined;               // the welded body after (mass, centre, inertia, pin)
    Vec2 velocity = Vec2::Zero();     // its centre's velocity after
    double angularVelocity = 0;       // its spin after
    Vec2 impulse = Vec2::Zero();      // on body 1, N s: m1-side's change of momentum
    bool stopsDead = false;           // stuck to a static body
};

// Collision: two bodies meet. Blow: an impulse given directly. RopeJerk: a rope goes taut (an
// impulse along the rope, with the lesson's e; body2 = -1, the normal points from the anchor to
// the body's centre).
enum class RecordKind { Collision, Blow, RopeJerk };

struct CollisionRecord {
    RecordKind kind = RecordKind::Collision;
    double time = 0;                 // s
    int body1 = 0, body2 = 0;        // indices into the scene's bodies; n points from 1 to 2
                                     // (a blow: body2 = -1, and before/after[1] are unused)
    Models models;                   // the models this collision used
    Vec2 normal = Vec2(1, 0);        // n
    Vec2 tangent = Vec2(0, 1);       // p = n rotated +90 degrees
    double restitution = 0;          // e used
    bool restingContact = false;     // rebound below the touching tolerance: e taken as 0
    // Another contact sharing a body approached exactly as fast at this instant: the sequence of
    // impacts (and so the result) follows the bodies' order in the lesson.
    bool orderDependent = false;
    int pointCount = 1;
    std::array<PointTrace, 2> points{};
    std::optional<JointSolve> joint;               // two-point manifolds
    std::optional<FrictionTrace> friction;
    std::optional<LocalFrameSolution> localFrame;  // two frictionless balls
    double impulse = 0;              // total normal impulse on body 1 along n (sum of points)
    Vec2 impulseCentre = Vec2::Zero();  // where the total impulse acts: the contact point, or for
                                        // two points their impulse-weighted centre
    std::array<BodyState, 2> before{}, after{};
    ConservationAudit audit;
    // Empty sides (parts empty) mean plain bodies, as before welds and pins existed.
    std::array<SideTrace, 2> sides{};
    std::optional<StickTrace> stick;          // a sticking impact
    Vec2 blowImpulse = Vec2::Zero();          // a blow: J (N s) and where it acts
    Vec2 blowPoint = Vec2::Zero();
};

}  // namespace impulse
