// The time-stepped solver: many bodies and lasting contacts, at a fixed step rate.
//
// Where the event-driven solver (world.hpp) finds every collision at its exact instant, this one
// advances all bodies by a fixed step and resolves whatever touches within it: cheaper per unit
// of simulated time when contacts are many and lasting (a pile, a stack), at the price of errors
// of the order of the step. SteppedWorld::step reads as the algorithm's table of contents.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "body.hpp"
#include "broad_phase.hpp"
#include "contact_colouring.hpp"
#include "contact_solver.hpp"
#include "contact_solver_wide.hpp"
#include "models.hpp"
#include "soft_joints.hpp"
#include "step_profile.hpp"
#include "stepped_settings.hpp"
#include "time_of_impact.hpp"
#include "trace.hpp"
#include "world_polygon.hpp"
#include "world.hpp"

namespace impulse {

// A quantity that stopped being finite: which body, when, what.
struct SteppedFailure {
    int body = -1;
    double time = 0;         // s, the end of the step that produced it
    std::string quantity;    // "position", "angle", "velocity" or "angular velocity"
};

// What the last step found and did (for the benchmark and the tests).
struct SteppedStepStats {
    int candidatePairs = 0;     // from the broad phase
    int contacts = 0;           // pairs with a contact constraint
    int points = 0;
    int impacts = 0;            // resolved at their time of impact (Continuous::TimeOfImpact)
    int recycled = 0;           // pairs whose manifold was carried on, not collided (contact_recycling.hpp)
    double maxPenetration = 0;  // m, deepest overlap at the start of the step (>= 0)
};

// The state right after a blow that fell inside a step (the step was split there).
struct SteppedSplit {
    double time = 0;  // s
    std::vector<Body> bodies;
};

class SteppedWorld {
public:
    // Bodies must not overlap deeply at the start (the soft contacts would push them apart,
    // but that is not the scene the lesson describes: check with findOverlaps). Throws
    // std::invalid_argument for a rate that is not positive and finite, or no sub-steps.
    SteppedWorld(std::vector<Body> bodies, const WorldSettings& world, const SteppedSettings& settings);

    // Advances by one step of 1 / rate seconds. Returns false, leaving the bodies as they were
    // before the step (a step split by a blow: before its part that failed), if the step
    // produced a non-finite value (see failure()).
    //
    // Blows (WorldSettings::blows) act at their exact instant: a blow inside a step splits it
    // there (the phases run over each part, the second ending where the step would have), and
    // a blow at the step's start (within 1e-9 of a step, which absorbs the round-off of summed
    // steps) is given before the step. Each is recorded in lastImpacts() (RecordKind::Blow).
    bool step();
    // Gives every blow due by time() (those at t = 0 before the first step, so that the
    // state "after t = 0" has them); step() calls it first.
    void applyDueBlows();

    const std::vector<Body>& bodies() const { return bodies_; }
    double time() const { return time_; }
    double stepLength() const { return h_; }
    double linearSlop() const { return slop_; }
    double restitutionThreshold() const { return threshold_; }
    const Models& models() const { return models_; }
    const SteppedStepStats& lastStep() const { return stats_; }
    // Where the last step spent its time, phase by phase (s; all 0 unless SteppedSettings::profile).
    const StepProfile& lastProfile() const { return profile_; }
    // The impacts of the last step, each with the record the event-driven solver would write.
    const std::vector<CollisionRecord>& lastImpacts() const { return impacts_; }
    const SteppedFailure& failure() const { return failure_; }
    // The states right after the blows inside the last step, in time order.
    const std::vector<SteppedSplit>& lastSplits() const { return splits_; }
    const SoftJoints& joints() const { return joints_; }

private:
    // One step, or the part of a step between blows: dt long, ending at time `end`.
    bool advance(double dt, double end);
    // The phases of a step, in order.
    void findCandidatePairs();
    void updateContacts();
    void loadSolverBodies();
    void integrateVelocities(double h);
    void integratePositions(double h);
    bool storeBodies(double end);
    // Joints, pair rules and blows (only in scenes that have them).
    void resolveRopeJerks();
    std::vector<CollisionRecord> findSoftSticks();
    void weldSoftSticks(const std::vector<CollisionRecord>& sticks);
    CollisionRecord stickImpact(Body& A, Body& B, int a, int b, const Manifold& m);
    bool bouncedOnJoints() const;
    void sumContactImpulses(bool ofStep);
    void recordJointedImpacts();
    static constexpr int kImpulsivePasses = 8;
    int ruleOf(int a, int b) const;  // index into world_.pairs, or -1
    bool sticksOnImpact(int a, int b) const;  // a stick pair not yet stuck
    // A body held by a joint takes its impacts through the contact solver, with its joints.
    bool constrained(int i) const { return inContact_[i] || (!jointed_.empty() && jointed_[i]); }

    Vec2 gravityOn(int i) const { return bodies_[i].isStatic ? Vec2::Zero() : gravity_; }
    double reachOverStep(int i) const;
    double closingOverStep(int a, int b) const;  // closingBound over the step, at its start
    double approachTolerance(const Body& A, int a, const Body& B, int b) const;
    std::optional<double> meetingTime(const Body& A, int a, const Body& B, int b, double horizon,
                                      const ToiSettings& toi) const;
    // Separations below this count as touching for the time of impact (resting bodies sit at
    // or below 0, inside the slop).
    double toiTolerance() const { return 1e-3 * slop_; }
    // Adds the pair's contact unless none of m's points is within `margin`; `previous` is the
    // pair's contact of the last step (previousContact), or null.
    // `kept`: the manifold m was recycled from (the pair's last contact's), or null when m is fresh.
    bool addContact(int a, int b, const Manifold& m, double margin, const ContactConstraint* previous,
                    const KeptManifold* kept);
    void setContact(ContactConstraint& c, int a, int b, const Manifold& m, double margin);
    void setPair(ContactConstraint& c, int a, int b, const Vec2& normal);
    void setPoint(ContactPointConstraint& cp, int a, int b, double x, double y, double separation);
    void markInContact(size_t pair, int a, int b);
    void carryImpulsesInOrder(ContactConstraint& c, const ContactConstraint& previous);
    bool refreshRestingContact(size_t pair, int a, int b, const ContactConstraint& previous);
    void updatePair(size_t pair, int a, int b, const ContactConstraint* previous);
    bool updateCirclePair(size_t pair, int a, int b, const ContactConstraint* previous);
    double marginOf(int a, int b) const;  // the pair's speculative margin (m)
    Pose poseOf(int i) const;             // at the step's start
    double extentOf(int a, int b) const;  // the larger moving body's bounding radius
    Manifold collidePair(int a, int b, double tolerance);
    const WorldPolygon& worldPolygonOf(int i);  // this step's, made on first use
    void resolveImpacts();
    void warmStartAllContacts();
    void solveAllContacts(const ContactSolveSettings& solve, bool useBias);
    Body virtualStart(int i) const;
    void setVirtualStart(int i, const Body& atImpact, double t);

    struct ImpactEvent {
        double t;  // s after the start of the step
        int a, b;
    };
    void carryImpulses(ContactConstraint& fresh, const ContactConstraint* old);  // sets every point's impulses
    double carryDistance(int a, int b) const;  // m: an old point this near a new one warm-starts it
    ContactConstraint& nextContact();          // a slot of contacts_ for the next contact of the step
    ContactConstraint& slotForContact();       // the same slot, not yet taken
    Manifold recycledOrCollided(int a, int b, double margin, const KeptManifold& kept, bool& recycled);
    size_t contactCount_ = 0;                  // contacts_'s slots written in this step
    std::uint64_t keptCount_ = 0;              // kept manifolds made so far (each one's KeptManifold::id)
    bool hasContactNow(int a, int b) const;  // the pair has one in this step
    const ContactConstraint* previousContact(int a, int b) const;
    mutable size_t cursor_ = 0;          // previousContact's place in previous_

    std::vector<Body> bodies_;
    SteppedSettings settings_;
    Models models_;
    Vec2 gravity_;
    WorldSettings world_;    // gravity, friction, each body's restitution, the rule and the pairs (pairRestitution)
    double h_, slop_, threshold_;
    double recycleLimit_ = 0;  // m, SteppedSettings::recycleDistance (0: off)
    double sceneSize_ = 1;  // m (world.hpp's sceneSize): sets the speed below which approach is round-off
    double time_ = 0;
    std::vector<double> radius_;             // bounding radius of each body
    // What the narrow phase reads of a body for each of its pairs, side by side (a Body is 272
    // bytes, these fields of it far apart): the step's start, as findCandidatePairs found it.
    struct PairBody {
        Vec2 position, velocity;
        double angularVelocity;
        double spin;  // |w| rho, the term of its reach that pairs share (closingOverStep)
        double angle;   // rad
        double extent;  // its bounding radius, 0 for a static body (extentOf)
        bool isStatic, circle;
        Vec2 pointVelocity(const Vec2& x) const { return velocity + cross(angularVelocity, x - position); }  // Body's, to the bit
    };
    std::vector<PairBody> pairBody_;
    double fall_ = 0;                        // |g| dt^2 / 2 for the step (findCandidatePairs)
    std::vector<bool> isStatic_;
    std::vector<Aabb> boxes_;
    std::vector<Rotation> turn_;             // each body's angle at the step's start, as cos and sin
    std::vector<WorldPolygon> polygons_;     // each box or polygon in world coordinates at the step's start
    std::vector<char> polygonDone_;          // per body: polygons_ holds this step's (worldPolygonOf)
    BroadPhase broadPhase_;
    std::vector<std::pair<int, int>> pairs_;
    std::vector<Aabb> fat_;                      // the boxes the grid last saw (findCandidatePairs)
    std::vector<std::pair<int, int>> fatPairs_;  // its pairs
    std::vector<char> pairHasContact_;  // per candidate pair: has a soft contact this step
    std::vector<char> inContact_;       // per body: a moving body with a lasting contact this step
    std::vector<int> nearby_;           // resolveImpacts' broad-phase query
    struct Approach {                   // a pair apart at the step's start (updateContacts)
        size_t pair;
        Manifold m;
        double margin;
        bool atStart;  // touching already, met right at the end of the last step
        const ContactConstraint* previous;  // the pair's contact in the last step (in previous_), or null
        const KeptManifold* kept;           // what m was recycled from (in previous_), or null
    };
    std::vector<Approach> approaching_;
    std::vector<ContactConstraint> contacts_, previous_;
    bool anyRestitution_ = false;  // some contact of the step has e > 0 (else applyRestitution has nothing to do)
    bool uniformRules_ = true;     // no pair rules or bodies' own e: every pair has the scene's mu and e (setPair)
    Softness softness_, staticSoftness_;  // the contacts' springs for this step (updateContacts)
    std::vector<SolverBody> solver_;
    std::vector<char> moving_;               // per body: not static (colourContacts)
    ContactColours colours_;                 // the contacts' solve order, colour by colour
    std::vector<std::uint64_t> colourUsed_;  // colourContacts' scratch
    std::vector<std::uint64_t> colourKeys_;  // each contact's pair and point count, as last coloured
    WideContacts wide_;                      // the coloured contacts, four to a block
    bool wideOn_ = false;                    // settings_.wideContacts, where the CPU has AVX2
    std::vector<ImpactEvent> impactEvents_;
    std::vector<CollisionRecord> impacts_;
    SteppedStepStats stats_;
    StepProfile profile_;
    SteppedFailure failure_;
    double dt_ = 0;  // the length of the step (or of its part between blows) being taken

    SoftJoints joints_;
    std::vector<char> jointed_;          // per body: held by a joint (empty without joints, pairs, blows)
    std::vector<char> stuck_;            // per rule of world_.pairs: its pair has stuck
    std::vector<Blow> blows_;            // in time order
    size_t nextBlow_ = 0;
    std::vector<SteppedSplit> splits_;
    std::vector<double> stepImpulse_, lastSubStepImpulse_;  // per contact point (2 per contact)
    int subStepsSummed_ = 0;
};

// Runs the scene for world.duration (required) and records a keyframe after every step (and
// after each blow inside one), so the renderer and stateAt() serve both solvers. `collisions`
// holds the impacts resolved at their time of impact, the blows and the sticking impacts (the
// first kMaxRecordedImpacts), each recorded as the exact solver records its collisions; what the
// soft contacts and joints do between steps has no such record. A non-finite step
// stops the run with StopReason::NonFinite and `problem` naming the body, time and quantity.
constexpr size_t kMaxRecordedImpacts = 10000;
SimulationResult simulateStepped(const std::vector<Body>& bodies, const WorldSettings& world,
                                 const SteppedSettings& settings);

}  // namespace impulse
