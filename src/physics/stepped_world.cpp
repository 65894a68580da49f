#include "stepped_world.hpp"

#include <algorithm>
#include <queue>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "audit.hpp"
#include "collide.hpp"
#include "collision_response.hpp"
#include "motion.hpp"
#include "rigid_group.hpp"
#include "stepped_rope_jerk.hpp"
#include "time_of_impact.hpp"

namespace impulse {

const char* integratorName(Integrator i) {
    return i == Integrator::SymplecticEuler ? "symplectic-euler" : "ballistic";
}

const char* continuousName(Continuous c) {
    switch (c) {
        case Continuous::Off: return "off";
        case Continuous::Speculative: return "speculative";
        case Continuous::TimeOfImpact: return "toi";
    }
    return "?";
}

std::optional<Integrator> integratorFromName(const std::string& name) {
    if (name == "symplectic-euler") return Integrator::SymplecticEuler;
    if (name == "ballistic") return Integrator::Ballistic;
    return std::nullopt;
}

std::optional<Continuous> continuousFromName(const std::string& name) {
    if (name == "off") return Continuous::Off;
    if (name == "speculative") return Continuous::Speculative;
    if (name == "toi") return Continuous::TimeOfImpact;
    return std::nullopt;
}

SteppedWorld::SteppedWorld(std::vector<Body> bodies, const WorldSettings& world, const SteppedSettings& settings)
    : bodies_(std::move(bodies)), settings_(settings) {
    // A step must be a positive, finite time, split into at least one sub-step.
    if (!(settings_.rate > 0) || !std::isfinite(settings_.rate))
        throw std::invalid_argument("the step rate must be a positive, finite number of steps per second");
    if (settings_.substeps < 1 || settings_.iterations < 1)
        throw std::invalid_argument("sub-steps and iterations must be at least 1");
    models_ = modelsFor(bodies_, world);
    gravity_ = world.gravity;
    world_ = world;
    h_ = 1.0 / settings_.rate;
    // The slop scales with the smallest moving body: 0.5% of its diameter (Box2D's 5 mm for
    // its 1 m bodies), so millimetre and kilometre scenes behave alike.
    double smallest = INFINITY;
    for (const Body& b : bodies_) {
        radius_.push_back(boundingRadius(b.shape));
        isStatic_.push_back(b.isStatic);
        moving_.push_back(!b.isStatic);
        if (!b.isStatic) smallest = std::min(smallest, radius_.back());
    }
    wideOn_ = settings_.wideContacts && WideContacts::available();
    sceneSize_ = sceneSize(bodies_);
    slop_ = settings_.linearSlop.value_or(std::isfinite(smallest) ? 0.01 * smallest : 0.005);
    threshold_ = settings_.restitutionThreshold.value_or(2 * gravity_.norm() * h_);
    recycleLimit_ = settings_.recycleDistance.value_or(0.1 * slop_);
    boxes_.resize(bodies_.size());
    solver_.resize(bodies_.size());
    dt_ = h_;
    if (world.joints.empty() && world.pairs.empty() && world.blows.empty()) return;

    // Joints, pair rules and blows: modelsFor turns rotation on for welds, pins, sticking and
    // blows off the centre; a rope tied off a body's centre turns it too.
    const bool anyMoving = std::any_of(bodies_.begin(), bodies_.end(), [](const Body& b) { return !b.isStatic; });
    for (const Joint& jt : world.joints) {
        const bool offCentre = jt.type == JointType::Rope &&
                               (jt.at != bodies_[jt.body1].position || (jt.body2 != kWorld && jt.anchor != bodies_[jt.body2].position));
        if (anyMoving && offCentre) models_.rotation = true;
    }
    stuck_.assign(world.pairs.size(), 0);
    // A rope's jerk takes the rope's own e (the lesson's restitution, 0 when it gives none: the
    // plastic string), as in the exact solver.
    std::vector<double> ropeE;
    for (const Joint& jt : world.joints) ropeE.push_back(jt.restitution);
    joints_ = SoftJoints(bodies_, world.joints, ropeE);
    jointed_.assign(bodies_.size(), 0);
    for (size_t i = 0; i < bodies_.size(); ++i) jointed_[i] = joints_.jointCount(int(i)) > 0;
    blows_ = world.blows;
    std::stable_sort(blows_.begin(), blows_.end(), [](const Blow& x, const Blow& y) { return x.time < y.time; });
}

bool SteppedWorld::step() {
    stats_ = SteppedStepStats{};
    profile_ = StepProfile{};
    impacts_.clear();
    splits_.clear();
    const double start = time_, end = time_ + h_;
    if (blows_.empty()) return advance(h_, end);
    // The step split at each blow inside it, so the blow acts at its instant exactly.
    applyDueBlows();
    while (nextBlow_ < blows_.size() && blows_[nextBlow_].time < end - 1e-9 * h_) {
        const double at = blows_[nextBlow_].time;
        if (!advance(at - time_, at)) return false;
        applyDueBlows();
        splits_.push_back(SteppedSplit{time_, bodies_});
    }
    return advance(time_ == start ? h_ : end - time_, end);
}

void SteppedWorld::applyDueBlows() {
    while (nextBlow_ < blows_.size() && blows_[nextBlow_].time <= time_ + 1e-9 * h_) {
        const Blow& blow = blows_[nextBlow_++];
        // A welded body takes the blow as one rigid body (its welds hold at once, as welds do);
        // a pin or rope reacts in the sub-steps that follow, with the rest of the constraints.
        const RigidGroup group = rigidGroupOf(bodies_, joints_.weldedWith(blow.body));
        // Without `at` (NaN), at the struck body's centre of mass at the instant.
        const Vec2 x = std::isfinite(blow.at.x()) ? blow.at : bodies_[blow.body].position;
        CollisionRecord r;
        r.kind = RecordKind::Blow;
        r.time = std::max(blow.time, 0.0);
        r.body1 = blow.body;
        r.body2 = -1;
        r.models = models_;
        r.blowImpulse = blow.impulse;
        r.blowPoint = r.impulseCentre = x;
        r.sides[0] = sideTraceOf(bodies_, group);
        const Body& b = bodies_[blow.body];
        r.before[0] = BodyState{b.velocity, b.angularVelocity};
        applyGroupImpulse(bodies_, group, blow.impulse, x);
        r.after[0] = BodyState{b.velocity, b.angularVelocity};
        impacts_.push_back(std::move(r));  // (a copy: GCC 12 warns of the empty optional's payload)
    }
}

bool SteppedWorld::advance(double dt, double end) {
    dt_ = dt;
    const int n = settings_.substeps;
    const double hs = dt_ / n;
    ContactSolveSettings solve;
    solve.invH = 1 / hs;
    solve.pushoutSpeed = settings_.pushoutSpeed;
    solve.friction = models_.friction;
    solve.rotation = models_.rotation;
    // The joints' spring, at most an eighth of the sub-step rate as Box2D v3 caps it (stiffer
    // would ring at the sub-step rate).
    const bool joints = !joints_.empty();
    JointSolveStep jointStep;
    const double jointHertz = std::min(settings_.jointHertz.value_or(INFINITY), 0.125 / hs);
    jointStep.softness = makeSoft(jointHertz, settings_.jointDampingRatio, hs);
    jointStep.invH = 1 / hs;

    PhaseClock clock(settings_.profile);  // profile_: the time of each phase (reads the clock, nothing else)
    findCandidatePairs();
    clock.lap(profile_.broadPhase);
    updateContacts();
    loadSolverBodies();
    clock.lap(profile_.narrowPhase);
    resolveImpacts();
    if (joints) resolveRopeJerks();
    clock.lap(profile_.impacts);
    // The contacts in colours of independent contacts, prepared and solved four at a time; the
    // few left over (the overflow) one by one after them.
    // The colouring is a function of each contact's pair and whether it has two points: a step
    // with the same contacts as the last (a resting pile) keeps the last step's colours.
    bool sameContacts = !colours_.start.empty() && colourKeys_.size() == contacts_.size();
    colourKeys_.resize(contacts_.size());
    for (size_t i = 0; i < contacts_.size(); ++i) {
        const ContactConstraint& c = contacts_[i];
        const std::uint64_t key = std::uint64_t(c.a) << 33 | std::uint64_t(c.b) << 1 | (c.pointCount == 2);
        sameContacts = sameContacts && colourKeys_[i] == key;
        colourKeys_[i] = key;
    }
    if (!sameContacts) colourContacts(contacts_, moving_, colours_, colourUsed_);
    if (wideOn_) {
        wide_.load(contacts_, colours_, solver_, moving_, models_.rotation, settings_.warmStart);
        prepareContacts(contacts_, wide_.overflow(), solver_, models_.rotation, settings_.warmStart);
    } else {
        prepareContacts(contacts_, solver_, models_.rotation, settings_.warmStart);
    }
    if (joints) joints_.prepare(bodies_, solver_, slop_, settings_.warmStart);
    clock.lap(profile_.prepare);
    for (int k = 0; k < n; ++k) {
        for (SolverBody& b : solver_) b.pushed = false;
        integrateVelocities(hs);
        if (settings_.warmStart) {
            if (joints) joints_.warmStart(solver_);
            warmStartAllContacts();
        }
        // Joints first, then the contacts, which keep the last word on overlap.
        for (int i = 0; i < settings_.iterations; ++i) {
            solve.reverse = !solve.reverse;
            if (joints) joints_.solve(solver_, jointStep);
            solveAllContacts(solve, true);
        }
        clock.lap(profile_.solve);
        integratePositions(hs);
        jointStep.useBias = false;
        for (int i = 0; i < settings_.iterations; ++i) {
            solve.reverse = !solve.reverse;
            if (joints) joints_.solve(solver_, jointStep);
            solveAllContacts(solve, false);
        }
        jointStep.useBias = true;
        if (joints) {
            if (wideOn_) wide_.store(contacts_);
            sumContactImpulses(false);
        }
        clock.lap(profile_.relax);
    }
    if (wideOn_) wide_.store(contacts_);
    if (anyRestitution_) applyRestitution(contacts_, solver_, threshold_, models_.rotation);
    clock.lap(profile_.restitution);
    if (joints) {
        joints_.applyRestitution(solver_, threshold_);
        // A bounce of a body held by joints moves the joints too, impulsively (the pin's reaction
        // impulse in the exact solver's terms): the bounce and the joints' rigid rows, solved
        // in turn until they agree (Gauss-Seidel on the impulsive problem), the bounce last.
        jointStep.useBias = false;
        if (bouncedOnJoints())
            for (int i = 0; i < kImpulsivePasses; ++i) {
                joints_.solveImpulsive(solver_, jointStep);
                applyRestitution(contacts_, solver_, threshold_, models_.rotation);
                joints_.applyRestitution(solver_, threshold_);
            }
    }
    if (joints) {
        sumContactImpulses(true);
        recordJointedImpacts();
        clock.lap(profile_.joints);
    }
    if (stuck_.empty()) {
        const bool stored = storeBodies(end);
        clock.lap(profile_.store);
        return stored;
    }
    const std::vector<CollisionRecord> sticks = findSoftSticks();
    if (!storeBodies(end)) return false;
    weldSoftSticks(sticks);
    clock.lap(profile_.store);
    return true;
}

// The contacts' warm start and one pass of their rows, colour by colour: four at a time where the
// CPU can (WideContacts), else one by one in the same order, which gives the same bits.
void SteppedWorld::warmStartAllContacts() {
    if (!wideOn_) return warmStartContacts(contacts_, colours_.order, solver_, models_.rotation);
    wide_.warmStart(solver_);
    warmStartContacts(contacts_, wide_.overflow(), solver_, models_.rotation);
}

void SteppedWorld::solveAllContacts(const ContactSolveSettings& solve, bool useBias) {
    if (!wideOn_) return solveContacts(contacts_, colours_.order, solver_, solve, useBias);
    wide_.solve(solver_, solve, useBias);
    solveContacts(contacts_, wide_.overflow(), solver_, solve, useBias);
}

// The normal impulse each contact point gave over the step, for the records of impacts on jointed
// bodies. With warm starting a point's accumulated impulse at the end of a sub-step is what it
// gave in that sub-step (the warm start applies the last sub-step's again, the rows add to it);
// without, it accumulates over the step. Called after each sub-step (ofStep false), then around
// the restitution passes (ofStep true: what they add, the final less the last sub-step's).
void SteppedWorld::sumContactImpulses(bool ofStep) {
    const size_t n = 2 * contacts_.size();
    if (stepImpulse_.size() != n || (!ofStep && subStepsSummed_ == 0)) {
        stepImpulse_.assign(n, 0);
        lastSubStepImpulse_.assign(n, 0);
    }
    for (size_t i = 0; i < contacts_.size(); ++i)
        for (int k = 0; k < contacts_[i].pointCount; ++k) {
            const double now = contacts_[i].points[k].normalImpulse;
            double& total = stepImpulse_[2 * i + k];
            double& last = lastSubStepImpulse_[2 * i + k];
            if (!ofStep) total = settings_.warmStart ? total + now : now;
            else total += now - last;
            last = now;
        }
    subStepsSummed_ = ofStep ? 0 : subStepsSummed_ + 1;
}

// An impact on a body held by joints goes through the contact solver (with the joints, so that a
// hinged chain answers as one): a contact new in this step (the pair had none in the last) that
// pushed on an approach faster than the restitution threshold. Recorded as the exact solver
// records a collision, as far as the step tells it: before = the state at the step's start, after
// = at its end (the joints' reactions included), the normal and arms of the step's start, the
// impulse each point gave over the step, and the time the pair would meet in free flight.
void SteppedWorld::recordJointedImpacts() {
    ToiSettings toi;
    toi.tolerance = toiTolerance();
    for (size_t i = 0; i < contacts_.size(); ++i) {
        const ContactConstraint& c = contacts_[i];
        if (!(jointed_[c.a] || jointed_[c.b]) || sticksOnImpact(c.a, c.b) || previousContact(c.a, c.b)) continue;
        bool impact = false;
        for (int k = 0; k < c.pointCount; ++k)
            impact |= c.points[k].maxNormalImpulse > 0 && c.points[k].relativeVelocity < -threshold_ &&
                      c.points[k].relativeVelocity < 0;
        if (!impact) continue;
        const Body &A = bodies_[c.a], &B = bodies_[c.b];
        const SolverBody &sa = solver_[c.a], &sb = solver_[c.b];
        CollisionRecord r;
        const std::optional<double> meet = meetingTime(A, c.a, B, c.b, dt_, toi);
        r.time = time_ + meet.value_or(0.0);
        r.body1 = c.a;
        r.body2 = c.b;
        r.models = models_;
        r.normal = c.normal;
        r.tangent = perp(c.normal);
        r.restitution = c.restitution;
        r.pointCount = c.pointCount;
        r.before = {BodyState{A.velocity, A.angularVelocity}, BodyState{B.velocity, B.angularVelocity}};
        r.after = {BodyState{sa.v, sa.w}, BodyState{sb.v, sb.w}};
        Vec2 centre = Vec2::Zero();
        for (int k = 0; k < c.pointCount; ++k) {
            const ContactPointConstraint& cp = c.points[k];
            PointTrace& pt = r.points[k];
            pt.point = A.position + cp.rA;
            pt.r1 = cp.rA;
            pt.r2 = cp.rB;
            // The lecture's signs: n from 1 to 2, vn > 0 approaching, j < 0 pushing body 1 back.
            pt.vn = -cp.relativeVelocity;
            pt.vnAfter = -((sb.v + cross(sb.w, cp.rB)) - (sa.v + cross(sa.w, cp.rA))).dot(c.normal);
            pt.measuredRestitution = pt.vn > 0 ? -pt.vnAfter / pt.vn : 0.0;
            pt.j = -stepImpulse_[2 * i + k];
            r.impulse += pt.j;
            centre += pt.j * pt.point;
        }
        r.impulseCentre = r.impulse != 0 ? Vec2(centre / r.impulse) : r.points[0].point;
        const auto withMotion = [](Body b, const SolverBody& s) {
            b.velocity = s.v;
            b.angularVelocity = s.w;
            return b;
        };
        for (int k = 0; k < c.pointCount; ++k) {
            r.points[k].vp1 = A.velocity + cross(A.angularVelocity, c.points[k].rA);
            r.points[k].vp2 = B.velocity + cross(B.angularVelocity, c.points[k].rB);
        }
        r.audit = auditJointedImpact(A, B, withMotion(A, sa), withMotion(B, sb), r, jointed_[c.a], jointed_[c.b],
                                     gravityOn(c.a) * dt_, gravityOn(c.b) * dt_);
        impacts_.push_back(std::move(r));
    }
}

// How far any point of body i can move in one step: |v| h + |w| rho h + |g| h^2 / 2, from the
// per-step terms of findCandidatePairs (PairBody::spin, fall_).
double SteppedWorld::reachOverStep(int i) const {
    const PairBody& b = pairBody_[i];
    if (b.isStatic) return 0;
    return (b.velocity.norm() + b.spin) * dt_ + fall_;
}

namespace {
// How much the gap between two bodies can close in time dt, from their relative motion:
// |va - vb| dt + (|wa| rho_a + |wb| rho_b) dt + |ga - gb| dt^2 / 2 (gravity cancels between two
// moving bodies, so a column falling together is not a column of impacts waiting to happen).
double closingBound(const Vec2& va, double wa, double rhoA, const Vec2& ga, const Vec2& vb, double wb, double rhoB,
                    const Vec2& gb, double dt) {
    return ((va - vb).norm() + std::abs(wa) * rhoA + std::abs(wb) * rhoB) * dt + 0.5 * (ga - gb).norm() * dt * dt;
}
}  // namespace

// closingBound at the step's start, from the per-body terms of findCandidatePairs, to the bit:
// PairBody::spin holds each |w| rho and fall_ |g| dt^2 / 2 as closingBound computes them; ga - gb is
// exactly 0 between two moving bodies (and two static ones), whose term 0.5 * 0 * dt * dt = +0
// leaves the sum as it is, and +-g between a moving and a static one, whose norm is |g|'s.
[[gnu::always_inline]] inline double SteppedWorld::closingOverStep(int a, int b) const {
    const PairBody& A = pairBody_[a];
    const PairBody& B = pairBody_[b];
    const double closing = ((A.velocity - B.velocity).norm() + A.spin + B.spin) * dt_;
    return A.isStatic != B.isStatic ? closing + fall_ : closing;
}

// Relative speeds below this are round-off (m/s): 1e-9 of the pair's own speeds at the instant,
// never below 1e-9 of sqrt(|g| L) for the scene's size L (world.cpp's pairVelocityTolerance).
double SteppedWorld::approachTolerance(const Body& A, int a, const Body& B, int b) const {
    auto speed = [&](const Body& x, int i) {
        return x.isStatic ? 0.0 : x.velocity.norm() + std::abs(x.angularVelocity) * radius_[i];
    };
    return 1e-9 * std::max({speed(A, a), speed(B, b), std::sqrt(gravity_.norm() * sceneSize_)});
}

// When two bodies, moving freely, first touch within `horizon`. Two circles under the same
// acceleration close along a straight line, so the time has a closed form: the smaller root of
// |d + v t| = R (stable form t = 2c / (-b + sqrt(b^2 - 4ac)), no cancellation). Everything else
// goes to the event-driven solver's conservative advancement.
std::optional<double> SteppedWorld::meetingTime(const Body& A, int a, const Body& B, int b, double horizon,
                                                const ToiSettings& toi) const {
    if (isCircle(A.shape) && isCircle(B.shape) && gravityOn(a) == gravityOn(b)) {
        const double R = std::get<Circle>(A.shape).radius + std::get<Circle>(B.shape).radius;
        const Vec2 d = B.position - A.position, v = B.velocity - A.velocity;
        const double qa = v.squaredNorm(), qb = 2 * d.dot(v), qc = d.squaredNorm() - R * R;
        if (qc <= 0 || qb >= 0 || qa == 0) return std::nullopt;  // touching already, or not closing
        const double disc = qb * qb - 4 * qa * qc;
        if (disc < 0) return std::nullopt;  // the paths pass by
        const double t = 2 * qc / (-qb + std::sqrt(disc));
        if (t > horizon) return std::nullopt;
        return t;
    }
    return timeOfImpact(A, gravityOn(a), B, gravityOn(b), horizon, toi);
}

// Broad phase on boxes grown by each body's reach over the step (plus the speculative margin),
// so a pair that could touch before the step ends is never missed, however fast.
void SteppedWorld::findCandidatePairs() {
    const double margin = settings_.continuous == Continuous::Off ? slop_ : 4 * slop_;
    turn_.assign(bodies_.size(), Rotation(0.0));
    // The terms of each body's reach that pairs share (reachOverStep, closingOverStep), once per
    // step: the fall under gravity, and each body's |w| rho.
    fall_ = 0.5 * gravity_.norm() * dt_ * dt_;
    pairBody_.resize(bodies_.size());
    for (size_t i = 0; i < bodies_.size(); ++i) {
        const Body& b = bodies_[i];
        turn_[i] = Rotation(b.angle);
        pairBody_[i] = {b.position, b.velocity, b.angularVelocity, std::abs(b.angularVelocity) * radius_[i],
                        b.angle, b.isStatic ? 0.0 : radius_[i], b.isStatic, isCircle(b.shape)};
        // The shape's own box (a long wall is not a square the size of its length), grown.
        Vec2 half;
        if (const Box* box = std::get_if<Box>(&b.shape)) {
            const double c = std::abs(turn_[i].c), s = std::abs(turn_[i].s);
            const Vec2 e = box->halfExtents();
            half = Vec2(c * e.x() + s * e.y(), s * e.x() + c * e.y());
        } else if (const Polygon* poly = std::get_if<Polygon>(&b.shape)) {
            // The turned vertices' bounds, made symmetric about the centroid (the grid takes a
            // centre and half-size).
            half = Vec2::Zero();
            for (const Vec2& v : poly->vertices()) half = half.cwiseMax(turn_[i].apply(v).cwiseAbs());
        } else {
            const double r = std::get<Circle>(b.shape).radius;
            half = Vec2(r, r);
        }
        const double grow = reachOverStep(int(i)) + margin;
        half += Vec2(grow, grow);
        boxes_[i] = Aabb{b.position - half, b.position + half};
    }
    // Fat boxes (Box2D's enlarged AABBs): each body's box grown by a quarter of its bounding
    // radius, and the grid's pairs of those kept while every body's box of this step stays
    // inside its fat box. Any pair whose boxes overlap now has overlapping fat boxes, so the
    // kept pairs hold every pair the step needs (the few extra ones the narrow phase finds
    // apart): the same contacts, without rebuilding the grid while a pile rests.
    bool inside = fat_.size() == boxes_.size();
    for (size_t i = 0; inside && i < boxes_.size(); ++i)
        inside = fat_[i].lo.x() <= boxes_[i].lo.x() && fat_[i].lo.y() <= boxes_[i].lo.y() &&
                 boxes_[i].hi.x() <= fat_[i].hi.x() && boxes_[i].hi.y() <= fat_[i].hi.y();
    if (!inside) {
        fat_.resize(boxes_.size());
        for (size_t i = 0; i < boxes_.size(); ++i) {
            const double grow = isStatic_[i] ? 0.0 : 0.25 * radius_[i];
            fat_[i] = Aabb{boxes_[i].lo - Vec2(grow, grow), boxes_[i].hi + Vec2(grow, grow)};
        }
        broadPhase_.findPairs(fat_, isStatic_, settings_.allPairsBelow, fatPairs_);
    }
    pairs_ = fatPairs_;
    // Welded or pinned bodies do not collide (Box2D's collideConnected = false): welded parts
    // may overlap, and a hinge's rods touch at the hinge.
    if (!joints_.empty())
        pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                                    [&](const std::pair<int, int>& p) { return joints_.connected(p.first, p.second); }),
                     pairs_.end());
    stats_.candidatePairs = int(pairs_.size());
}

// Narrow phase: a contact constraint for each pair that is touching or could touch within the
// step, with impulses carried over from the last step where the same points persist.
void SteppedWorld::updateContacts() {
    // The contacts' two springs (addContact), once per step.
    const double hertz = std::min(settings_.contactHertz, 0.25 * settings_.rate * settings_.substeps);
    softness_ = makeSoft(hertz, settings_.dampingRatio, dt_ / settings_.substeps);
    staticSoftness_ = makeSoft(2 * hertz, settings_.dampingRatio, dt_ / settings_.substeps);
    // Each box's or polygon's world vertices and normals, once per step rather than once per pair,
    // and only for those a pair collides (collidePair): most resting pairs recycle their manifold.
    polygons_.resize(bodies_.size());
    polygonDone_.assign(bodies_.size(), 0);
    std::swap(previous_, contacts_);
    cursor_ = 0;
    contactCount_ = 0;  // contacts_'s elements are slots to write over (nextContact)
    anyRestitution_ = false;
    uniformRules_ = world_.pairs.empty() && world_.bodyRestitution.empty();
    impactEvents_.clear();
    ToiSettings toi;
    toi.tolerance = toiTolerance();
    pairHasContact_.assign(pairs_.size(), 0);
    // First the lasting contacts, which mark the moving bodies that have one; then the pairs
    // coming from apart, which are impacts unless they run into a marked body (below).
    inContact_.assign(bodies_.size(), 0);
    approaching_.clear();  // kept between steps: no allocation once grown
    for (size_t pair = 0; pair < pairs_.size(); ++pair) {
        const auto [a, b] = pairs_[pair];
        // The last step's contact of the pair, looked up once: it may hold a manifold to recycle,
        // it sets the touching band, rules out an impact at t = 0 and warm-starts the new contact.
        const ContactConstraint* const previous = previousContact(a, b);
        // The last step's contacts are read in order, 624 bytes each, faster than the hardware
        // fetches them unasked: those two ahead are asked for (pyramid-20's narrow phase 24 us
        // against 21). Asked once, when the pair before them is found.
        if (previous && cursor_ + 2 < previous_.size()) {
            const char* ahead = reinterpret_cast<const char*>(&previous_[cursor_ + 2]);
            for (size_t line = 0; line < sizeof(ContactConstraint); line += 64) __builtin_prefetch(ahead + line);
        }
        // Most pairs of a pile or a stack are resting ones whose contact stays what it was.
        if (previous && recycleLimit_ > 0 && refreshRestingContact(pair, a, b, *previous)) continue;
        // Two circles, a pile of balls': apart beyond the margin, or a lasting contact.
        if (pairBody_[a].circle && pairBody_[b].circle && updateCirclePair(pair, a, b, previous)) continue;
        updatePair(pair, a, b, previous);
    }
    // A pair apart at the start meets in this step: an exact event (resolveImpacts) between
    // bodies that are free. A body already in lasting contact (part of a pile or a stack) passes
    // an impact on through its contacts within the same step, which only the contact solver can
    // do: such a pair gets a speculative contact instead. A pair that does not meet gets nothing:
    // a speculative contact's straight-line prediction would push too early, along the wrong
    // normal.
    const size_t lasting = contactCount_;
    for (const Approach& p : approaching_) {
        const auto [a, b] = pairs_[p.pair];
        if (constrained(a) || constrained(b)) {
            pairHasContact_[p.pair] = addContact(a, b, p.m, p.margin, p.previous, p.kept);
            continue;
        }
        if (p.atStart) {
            impactEvents_.push_back({0.0, a, b});
            continue;
        }
        const std::optional<double> t = meetingTime(bodies_[a], a, bodies_[b], b, dt_, toi);
        if (t) impactEvents_.push_back({*t, a, b});
    }
    contacts_.resize(contactCount_);
    // Both runs are in (a, b) order; merged, so the next step can look contacts up by pair.
    std::inplace_merge(contacts_.begin(), contacts_.begin() + long(lasting), contacts_.end(),
                       [](const ContactConstraint& x, const ContactConstraint& y) {
                           return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
                       });
    stats_.contacts = int(contacts_.size());
    for (const ContactConstraint& c : contacts_) stats_.points += c.pointCount;
}

// A pair's narrow phase, but for a resting one (refreshRestingContact): its manifold, recycled or
// collided; then an approach for the time of impact (updateContacts' second loop), a contact, or
// nothing. Out of line, so that the resting pairs' loop has the registers to itself (inlined,
// it slowed that loop by a sixth, its values spilled to the stack).
[[gnu::noinline]] void SteppedWorld::updatePair(size_t pair, int a, int b, const ContactConstraint* previous) {
    const double margin = marginOf(a, b);
    // A pair with a kept manifold (two polygons) may recycle it; others (a circle) are collided.
    bool recycled = false;
    const Manifold m = previous && recycleLimit_ > 0 && previous->kept.pointCount > 0
                           ? recycledOrCollided(a, b, margin, previous->kept, recycled)
                           : collidePair(a, b, std::max(margin, slop_));
    const KeptManifold* const kept = recycled ? &previous->kept : nullptr;
    stats_.recycled += recycled;
    if (m.separation > margin) return;
    stats_.maxPenetration = std::max(stats_.maxPenetration, -m.separation);
    // A contact that already existed last step stays with the soft solver while it is within
    // the slop (resting bodies hover there); only pairs coming from apart are impacts.
    // So does a pair that is near and closing too slowly to bounce (a pile settling; with
    // gravity, near pairs moving apart too, which the pushes of others bring back): as
    // impacts they would only be resolved again and again with e = 0. Without gravity the
    // threshold is 0 and every impact stays exact.
    // Two circles meet in closed form (meetingTime), to any closeness; other pairs count as
    // touching within conservative advancement's tolerance.
    const PairBody &A = pairBody_[a], &B = pairBody_[b];
    // A lasting contact within the slop stays a contact whatever its approach (below): the
    // resting pairs, most of a pile's, skip the rest of the test.
    const bool lasting = previous && m.separation <= slop_;
    if (settings_.continuous == Continuous::TimeOfImpact && !lasting) {
        // gravityOn(a) == gravityOn(b): both static, both moving, or no gravity.
        const bool closedForm = A.circle && B.circle && (A.isStatic == B.isStatic || gravity_ == Vec2::Zero());
        const double band = closedForm ? 0.0 : toiTolerance();
        const double touching = previous ? slop_ : band;
        const Vec2 x = m.points[0].point;
        const double approach = (A.pointVelocity(x) - B.pointVelocity(x)).dot(m.normal);
        const bool settling = m.separation <= 4 * slop_ && approach < threshold_ && (approach > 0 || threshold_ > 0);
        // A new pair that starts the step touching and closing met right at the end of the
        // last step: an impact at t = 0.
        const bool atStart = !previous && m.separation <= band && m.separation >= -toiTolerance() && approach > 0;
        if (!settling && (atStart || m.separation > touching)) {
            approaching_.push_back({pair, m, margin, atStart, previous, kept});
            return;
        }
    }
    if (addContact(a, b, m, margin, previous, kept)) markInContact(pair, a, b);
}

// The pair has a lasting contact this step: its moving bodies are in contact (constrained).
[[gnu::always_inline]] inline void SteppedWorld::markInContact(size_t pair, int a, int b) {
    pairHasContact_[pair] = 1;
    inContact_[a] |= !pairBody_[a].isStatic;
    inContact_[b] |= !pairBody_[b].isStatic;
}

// Two circles' path through updateContacts where it is short: collide()'s circle sums
// (collideCircles) from the step's start, then, as updatePair, nothing for a pair apart beyond
// the margin, or a lasting contact (addContact's fresh path: a circle keeps no manifold). The
// same bits as updatePair, without the Manifold, the shape dispatch and the 272-byte Bodies.
// False, having changed nothing the step keeps, for a pair within the margin that is no lasting
// contact (updatePair weighs its approach for the time of impact).
[[gnu::always_inline]] inline bool SteppedWorld::updateCirclePair(size_t pair, int a, int b,
                                                                  const ContactConstraint* previous) {
    const PairBody &A = pairBody_[a], &B = pairBody_[b];
    const double ra = radius_[a], rb = radius_[b];  // boundingRadius: a circle's radius
    const Vec2 d = B.position - A.position;
    const double dist = d.norm();
    const double separation = dist - ra - rb;
    const double margin = marginOf(a, b);
    if (separation > margin) return true;  // apart: no contact
    if (!(previous && separation <= slop_)) return false;
    // Coincident centres have no line of centres; +x is a deterministic choice.
    const Vec2 normal = dist > 0 ? Vec2(d / dist) : Vec2(1.0, 0.0);
    stats_.maxPenetration = std::max(stats_.maxPenetration, -separation);
    ContactConstraint& c = nextContact();
    setPair(c, a, b, normal);
    c.pointCount = 1;
    const Vec2 point = A.position + normal * (ra + 0.5 * separation);
    setPoint(c.points[0], a, b, point.x(), point.y(), separation);
    c.kept.pointCount = 0;
    c.kept.id = 0;
    carryImpulses(c, previous);
    markInContact(pair, a, b);
    return true;
}

// The speculative margin: the most the pair can close in one step, and 4 slops (0 without
// time of impact).
[[gnu::always_inline]] inline double SteppedWorld::marginOf(int a, int b) const {
    return settings_.continuous == Continuous::Off ? 0.0 : closingOverStep(a, b) + 4 * slop_;
}

[[gnu::always_inline]] inline Pose SteppedWorld::poseOf(int i) const {
    return Pose{pairBody_[i].position, pairBody_[i].angle, turn_[i]};
}

// How far a point of a pair's moving bodies can be from its centre (Box2D v3's maxExtent; a
// static body does not turn).
[[gnu::always_inline]] inline double SteppedWorld::extentOf(int a, int b) const {
    return std::max(pairBody_[a].extent, pairBody_[b].extent);
}

// collide() at the step's start, from each body's world polygon of this step: the same bits.
Manifold SteppedWorld::collidePair(int a, int b, double tolerance) {
    if (isConvexPolygon(bodies_[a].shape) && isConvexPolygon(bodies_[b].shape))
        return collidePolygons(worldPolygonOf(a), worldPolygonOf(b), tolerance);
    return collide(bodies_[a], bodies_[b], tolerance);
}

const WorldPolygon& SteppedWorld::worldPolygonOf(int i) {
    if (!polygonDone_[i]) {
        polygons_[i] = worldPolygon(bodies_[i], turn_[i]);
        polygonDone_[i] = 1;
    }
    return polygons_[i];
}

// The narrow phase's per-pair helpers are inlined into updateContacts (always_inline): they run
// for every pair of every step, and their calls took 3% of pyramid-20's instructions.
[[gnu::always_inline]] inline bool SteppedWorld::addContact(int a, int b, const Manifold& m, double margin,
                                                            const ContactConstraint* previous, const KeptManifold* kept) {
    // A recycled manifold whose points all stay within the margin, as they did last step: the
    // contact is written over a slot of contacts_ (usually the same pair's, of two steps ago,
    // whose kept manifold is then already the one), gets the new geometry, and keeps the last
    // step's impulses point for point, which is what carryImpulses gives a new contact when every
    // point is still near its old self (it tries the old points in order); else carryImpulses is
    // asked. The prepare rewrites every other field; a slot's points past pointCount are never
    // read. The same bits as building the contact anew, without building or copying 600 bytes.
    bool same = kept && previous->pointCount == m.pointCount;
    for (int i = 0; same && i < m.pointCount; ++i) same = m.points[i].separation <= margin;
    if (same) {
        ContactConstraint& c = nextContact();
        if (c.kept.id != kept->id) c.kept = *kept;
        setContact(c, a, b, m, margin);
        carryImpulsesInOrder(c, *previous);
        return true;
    }
    // Written over the next slot, taken only if some point is within the margin: neither built
    // on the stack and copied in (624 bytes) nor built anew (zeroed), as setContact and the
    // impulses below write every field that is read before the prepare rewrites the rest.
    ContactConstraint& c = slotForContact();
    setContact(c, a, b, m, margin);
    if (c.pointCount == 0) return false;
    ++contactCount_;
    // A recycled manifold stays kept as it was found; a fresh one of two polygons is kept now,
    // with a number of its own (the slots above tell kept manifolds apart by it); with any other
    // pair, nothing is.
    if (kept) {
        if (c.kept.id != kept->id) c.kept = *kept;
    } else if (recycleLimit_ > 0 && isConvexPolygon(bodies_[a].shape) && isConvexPolygon(bodies_[b].shape)) {
        c.kept = keepManifold(m, poseOf(a), poseOf(b));
        c.kept.id = ++keptCount_;
    } else {
        c.kept.pointCount = 0;
        c.kept.id = 0;
    }
    carryImpulses(c, previous);
    return true;
}

// The pair's kept manifold carried on (recycled set), or, where it may not be, a full collision.
[[gnu::always_inline]] inline Manifold SteppedWorld::recycledOrCollided(int a, int b, double margin,
                                                                        const KeptManifold& kept, bool& recycled) {
    Manifold m;
    recycled = recycleManifold(kept, poseOf(a), poseOf(b), extentOf(a, b), recycleLimit_, m);
    if (!recycled) m = collidePair(a, b, std::max(margin, slop_));
    return m;
}

// The next of contacts_'s slots: its elements stay from step to step (updateContacts trims
// them to the contacts it made), so that a contact can be written over the one that was there.
[[gnu::always_inline]] inline ContactConstraint& SteppedWorld::nextContact() {
    ContactConstraint& c = slotForContact();
    ++contactCount_;
    return c;
}

// The next slot, not yet taken (nextContact takes it).
[[gnu::always_inline]] inline ContactConstraint& SteppedWorld::slotForContact() {
    if (contactCount_ == contacts_.size()) contacts_.emplace_back();
    return contacts_[contactCount_];
}

// A Vec2 written with one 16-byte store rather than two 8-byte ones. Read back whole soon after
// (the impulse carry reads localAnchorA at once), two halves cannot be forwarded from the store
// buffer, and the load waits for them to reach the cache: that stall alone was a sixth of
// pyramid-20's narrow phase.
[[gnu::always_inline]] inline void storeWhole(Vec2& to, double x, double y) {
    typedef double Pair __attribute__((vector_size(16)));
    const Pair both = {x, y};
    __builtin_memcpy(to.data(), &both, sizeof both);
}

// The pair's mu, e and spring, and m's points within the margin (pointCount 0: none is).
[[gnu::always_inline]] inline void SteppedWorld::setContact(ContactConstraint& c, int a, int b, const Manifold& m,
                                                            double margin) {
    setPair(c, a, b, m.normal);
    c.pointCount = 0;
    for (int i = 0; i < m.pointCount; ++i) {
        if (m.points[i].separation > margin) continue;
        setPoint(c.points[c.pointCount++], a, b, m.points[i].point.x(), m.points[i].point.y(), m.points[i].separation);
    }
}

// The contact's bodies, normal, mu, e and spring.
[[gnu::always_inline]] inline void SteppedWorld::setPair(ContactConstraint& c, int a, int b, const Vec2& normal) {
    c.a = a;
    c.b = b;
    c.normal = normal;
    // Without pair rules or bodies' own e (the benchmark's scenes) every pair has the scene's mu
    // and e, which is what pairFriction and pairRestitution return then: no search per pair.
    const bool uniform = uniformRules_;
    c.friction = uniform ? world_.friction : pairFriction(world_, a, b);
    // A pair that sticks meets perfectly plastically (then a weld holds it: findSoftSticks).
    c.restitution = uniform ? world_.restitution : sticksOnImpact(a, b) ? 0.0 : pairRestitution(world_, a, b);
    anyRestitution_ |= c.restitution != 0;
    // Against a static body the spring is twice as stiff (Box2D v3's static softness): there is
    // only one body's mass in it, so the same frequency would be half as firm.
    c.softness = (pairBody_[a].isStatic || pairBody_[b].isStatic) ? staticSoftness_ : softness_;
}

// A contact point at (x, y) (world, m), `separation` apart at the step's start: the arms from
// the centres and the anchor on A (rotate(rA, -angle), Rotation::applyInverse's sums), coordinate
// by coordinate and each written whole (storeWhole; carryImpulses reads localAnchorA at once).
[[gnu::always_inline]] inline void SteppedWorld::setPoint(ContactPointConstraint& cp, int a, int b, double x, double y,
                                                          double separation) {
    const Vec2 &pa = pairBody_[a].position, &pb = pairBody_[b].position;
    const Rotation& turn = turn_[a];
    const double rAx = x - pa.x(), rAy = y - pa.y();
    storeWhole(cp.rA, rAx, rAy);
    storeWhole(cp.rB, x - pb.x(), y - pb.y());
    cp.baseSeparation = separation;
    storeWhole(cp.localAnchorA, turn.c * rAx + turn.s * rAy, -turn.s * rAx + turn.c * rAy);
}

// The last step's impulses point for point, which is what carryImpulses gives a contact when
// every point is still near its old self (it tries the old points in order); else carryImpulses
// is asked. For a contact with as many points as `previous`, each point the same kept one.
[[gnu::always_inline]] inline void SteppedWorld::carryImpulsesInOrder(ContactConstraint& c,
                                                                      const ContactConstraint& previous) {
    bool inPlace = settings_.warmStart && previous.normal.dot(c.normal) >= 0.95;
    const double near = carryDistance(c.a, c.b);
    for (int i = 0; i < c.pointCount; ++i) {
        ContactPointConstraint& cp = c.points[i];
        const ContactPointConstraint& old = previous.points[i];
        inPlace = inPlace && (old.localAnchorA - cp.localAnchorA).squaredNorm() <= near * near;
        cp.normalImpulse = old.normalImpulse;
        cp.tangentImpulse = old.tangentImpulse;
    }
    if (!inPlace) carryImpulses(c, &previous);
}


// The resting pair's path through updateContacts, taken in one go: the pair's last contact has a
// kept manifold, which recycles (recycleManifold), every point of which stays within the margin
// and the manifold within the slop, so that the general path would find it a lasting contact,
// add it (addContact's recycled path) and count the bodies as in contact. The contact is written
// straight from the kept manifold, without a Manifold in between: the same bits. False, having
// changed nothing the step keeps, where any of that does not hold (the general path decides).
[[gnu::always_inline]] inline bool SteppedWorld::refreshRestingContact(size_t pair, int a, int b,
                                                                       const ContactConstraint& previous) {
    const KeptManifold& k = previous.kept;
    if (k.pointCount == 0 || k.pointCount != previous.pointCount) return false;
    const Pose A = poseOf(a), B = poseOf(b);
    if (!withinRecycleLimit(k, A, B, extentOf(a, b), recycleLimit_)) return false;
    const Vec2 normal = carriedNormal(k, A, B);
    std::array<double, 2> x{}, y{}, separation{};  // each carried point and its separation
    // The pair's speculative margin is worked out only for a point beyond its least value, which
    // the resting pairs' points seldom are: its square root was a tenth of this path's time.
    // (marginOf(a, b) >= floor: the bodies are finite at a step's start, their closing >= 0.)
    const double floor = settings_.continuous == Continuous::Off ? 0.0 : 4 * slop_;
    double margin = -INFINITY;  // not yet worked out
    auto withinMargin = [&](double separation) [[gnu::always_inline]] {
        if (separation <= floor) return true;
        if (margin == -INFINITY) margin = marginOf(a, b);
        return separation <= margin;
    };
    double change = INFINITY;  // as recycleManifold finds the manifold's separation
    for (int i = 0; i < k.pointCount; ++i) {
        carriedPoint(k, i, A, B, normal, x[i], y[i], separation[i]);
        if (!withinMargin(separation[i])) return false;
        change = std::min(change, separation[i] - k.separation[i]);
    }
    const double manifoldSeparation = k.manifoldSeparation + change;
    if (!(manifoldSeparation <= slop_ && withinMargin(manifoldSeparation))) return false;
    ContactConstraint& c = nextContact();
    if (c.kept.id != k.id) c.kept = k;
    setPair(c, a, b, normal);
    c.pointCount = k.pointCount;
    for (int i = 0; i < k.pointCount; ++i) setPoint(c.points[i], a, b, x[i], y[i], separation[i]);
    carryImpulsesInOrder(c, previous);
    stats_.recycled += 1;
    stats_.maxPenetration = std::max(stats_.maxPenetration, -manifoldSeparation);
    markInContact(pair, a, b);
    return true;
}

// Impacts within the step, in time order, each resolved exactly as the event-driven solver does
// (resolveCollision: the lecture's formula, with friction when the scene has it) at its exact
// time of impact, from the bodies' motion as earlier impacts of this step left it. A body that
// took an impact is then given the start-of-step state that its new motion implies (its
// "virtual start"): v0' = v+ - g t and x0' = x(t) - v+ t + g t^2 / 2, so that the rest of the
// step, done by the sub-steps like any other, carries it on from the impact along the exact
// path. Contacts that last are left to the soft contact solver.
void SteppedWorld::resolveImpacts() {
    if (impactEvents_.empty()) return;
    std::vector<int> version(bodies_.size(), 0);  // impacts taken so far, per body
    struct Queued {
        ImpactEvent e;
        int versionA, versionB;
        bool operator>(const Queued& o) const {
            return e.t > o.e.t || (e.t == o.e.t && std::make_pair(e.a, e.b) > std::make_pair(o.e.a, o.e.b));
        }
    };
    std::priority_queue<Queued, std::vector<Queued>, std::greater<Queued>> queue;
    for (const ImpactEvent& e : impactEvents_) queue.push({e, 0, 0});
    ToiSettings toi;
    toi.tolerance = toiTolerance();
    const int maxImpacts = 64 * int(bodies_.size()) + 64;  // guard against a pair that never lets go
    while (!queue.empty() && int(impacts_.size()) < maxImpacts) {
        const Queued q = queue.top();
        queue.pop();
        const ImpactEvent& e = q.e;
        if (q.versionA != version[e.a] || q.versionB != version[e.b]) continue;  // stale
        Body A = advanced(virtualStart(e.a), gravityOn(e.a), e.t);
        Body B = advanced(virtualStart(e.b), gravityOn(e.b), e.t);
        const Manifold m = collide(A, B, slop_);
        ResponseSettings response;
        response.models = models_;
        response.friction = pairFriction(world_, e.a, e.b);
        // An impact too slow to bounce visibly at this step rate is taken as perfectly inelastic,
        // so a ball bouncing to rest stops after finitely many bounces.
        const double approach = (A.pointVelocity(m.points[0].point) - B.pointVelocity(m.points[0].point)).dot(m.normal);
        response.restitution = approach < threshold_ ? 0.0 : pairRestitution(world_, e.a, e.b);
        // Approach slower than round-off is no impact (the exact solver's pairVelocityTolerance):
        // a plastic impact with friction leaves the pair closing at 1e-30 m/s, gravity brings it
        // straight back, and without this exit one ball landing in the pour was resolved (and
        // recorded) 64,320 times in one step, until the guard below stopped the step's impacts.
        double fastest = -INFINITY;
        for (int k = 0; k < m.pointCount; ++k)
            fastest = std::max(fastest, (A.pointVelocity(m.points[k].point) - B.pointVelocity(m.points[k].point)).dot(m.normal));
        if (!(fastest > approachTolerance(A, e.a, B, e.b))) continue;  // touching or separating: no impact
        CollisionRecord record;
        if (sticksOnImpact(e.a, e.b)) {
            record = stickImpact(A, B, e.a, e.b, m);
        } else {
            record = resolveCollision(A, B, m, response);
            if (record.impulse == 0) continue;  // already separating: no impact
        }
        record.time = time_ + e.t;
        record.body1 = e.a;
        record.body2 = e.b;
        impacts_.push_back(std::move(record));  // moved, not copied: a record is 1.6 kB
        setVirtualStart(e.a, A, e.t);
        setVirtualStart(e.b, B, e.t);
        for (int body : {e.a, e.b}) version[body] += bodies_[body].isStatic ? 0 : 1;  // a wall stays put
        // The two redirected bodies may now meet others (or each other again) later in the step:
        // any body, not only the broad phase's candidates, which were found from the velocities
        // before the impact (a ball knocked to 100 m/s must not pass through a wall). Bodies in
        // lasting contact are left to the contact solver (their start state must stay as it is).
        const double dt = dt_ - e.t;
        for (int body : {e.a, e.b}) {
            if (bodies_[body].isStatic || constrained(body)) continue;
            const Body atE = advanced(virtualStart(body), gravityOn(body), e.t);
            // Where it can reach in the rest of the step, grown by the largest reach any other
            // body was given in the broad phase (their boxes there hold them over the step).
            const double reachOut = radius_[body] + atE.velocity.norm() * dt + std::abs(atE.angularVelocity) * radius_[body] * dt +
                                    0.5 * gravityOn(body).norm() * dt * dt;
            broadPhase_.query(Aabb{atE.position - Vec2(reachOut, reachOut), atE.position + Vec2(reachOut, reachOut)},
                              nearby_);
            for (int other : nearby_) {
                if (other == body || constrained(other) || (bodies_[other].isStatic && bodies_[body].isStatic)) continue;
                // Bounding circles that cannot meet in the rest of the step need no search; the
                // other body's centre at e.t from its solver state, without building the body.
                const SolverBody& so = solver_[other];
                const Vec2 g = gravityOn(other);
                const Vec2 oAt = bodies_[other].position + so.dp + so.v * e.t + 0.5 * g * e.t * e.t;
                const Vec2 oV = so.v + g * e.t;
                const double reach = closingBound(atE.velocity, atE.angularVelocity, radius_[body], gravityOn(body), oV,
                                                  so.w, radius_[other], g, dt);
                if ((atE.position - oAt).norm() - radius_[body] - radius_[other] > reach) continue;
                if (hasContactNow(std::min(body, other), std::max(body, other))) continue;
                const Body oAtE = advanced(virtualStart(other), g, e.t);
                const std::optional<double> later =
                    meetingTime(atE, body, oAtE, other, dt_ - e.t, toi);
                if (!later) continue;
                const int a = std::min(body, other), b = std::max(body, other);
                queue.push({ImpactEvent{e.t + *later, a, b}, version[a], version[b]});
            }
        }
    }
    stats_.impacts = int(impacts_.size());
}

// A contact of a jointed body that bounced in this step (applyRestitution's condition), or a
// rope that jerked through its row.
bool SteppedWorld::bouncedOnJoints() const {
    for (const ContactConstraint& c : contacts_) {
        if (c.restitution == 0 || !(jointed_[c.a] || jointed_[c.b])) continue;
        for (int k = 0; k < c.pointCount; ++k)
            if (c.points[k].relativeVelocity <= -threshold_ && c.points[k].maxNormalImpulse > 0) return true;
    }
    for (const SoftRopeJoint& r : joints_.ropes())
        if (!r.skipped && r.restitution != 0 && r.slackAtStart && r.maxImpulse > 0 && r.stretchSpeed >= threshold_) return true;
    return false;
}

int SteppedWorld::ruleOf(int a, int b) const {
    const PairRule* rule = world_.pairs.empty() ? nullptr : pairRule(world_, a, b);
    return rule ? int(rule - world_.pairs.data()) : -1;
}

bool SteppedWorld::sticksOnImpact(int a, int b) const {
    const int k = ruleOf(a, b);
    return k >= 0 && world_.pairs[k].stick && !stuck_[k];
}

// A sticking impact between two free bodies (a bullet embeds, putty sticks): perfectly plastic
// with no slip, so the two leave as one rigid body. No impulse from outside acts on the pair, so
// its linear momentum P and its angular momentum L_C about the combined centre C are conserved:
//   V = P / M,   w = L_C / I_C,   I_C = sum (I_i + m_i |c_i - C|^2)   (parallel axes),
// and each body takes the rigid motion v_i = V + w x (c_i - C). Against a static body the
// moving one stops dead. A weld then holds them, from this instant on.
CollisionRecord SteppedWorld::stickImpact(Body& A, Body& B, int a, int b, const Manifold& m) {
    std::vector<Body> pair{A, B};
    const RigidGroup g = rigidGroupOf(pair, {0, 1});
    const Vec2 P = groupMomentum(pair, g);
    const double L = g.fixed ? 0.0 : groupAngularMomentum(pair, g);
    const Vec2 V = g.fixed ? Vec2::Zero() : Vec2(P / g.mass);
    const double w = g.fixed ? 0.0 : L / g.inertia;
    setGroupMotion(pair, g, V, w);

    CollisionRecord r;
    r.body1 = a;
    r.body2 = b;
    r.models = models_;
    r.normal = m.normal;
    r.tangent = perp(m.normal);
    r.restitution = 0;
    r.pointCount = m.pointCount;
    Vec2 at = Vec2::Zero();
    for (int k = 0; k < m.pointCount; ++k) {
        PointTrace& pt = r.points[k];
        pt.point = m.points[k].point;
        pt.feature = m.points[k].feature;
        pt.r1 = pt.point - A.position;
        pt.r2 = pt.point - B.position;
        at += pt.point / m.pointCount;
    }
    r.before = {BodyState{A.velocity, A.angularVelocity}, BodyState{B.velocity, B.angularVelocity}};
    // The impulse on body 1 is its change of momentum (or minus body 2's, when 1 is static).
    const Vec2 J1 = A.isStatic ? Vec2(-B.mass * (pair[1].velocity - B.velocity)) : Vec2(A.mass * (pair[0].velocity - A.velocity));
    A = pair[0];
    B = pair[1];
    r.after = {BodyState{A.velocity, A.angularVelocity}, BodyState{B.velocity, B.angularVelocity}};
    r.impulse = J1.dot(m.normal);
    r.impulseCentre = at;
    StickTrace st;
    st.reference = g.centre;
    st.momentum = P;
    st.angularMomentum = L;
    st.combined = sideTraceOf(pair, g);
    for (PartTrace& part : st.combined.parts) part.body = part.body == 0 ? a : b;
    st.velocity = V;
    st.angularVelocity = w;
    st.impulse = J1;
    st.stopsDead = g.fixed;
    r.stick = st;

    stuck_[ruleOf(a, b)] = 1;
    joints_.addWeld(a, A, b, B, at);
    jointed_[a] = jointed_[b] = 1;
    return r;
}

// A stick pair that met through the contact solver (one of them is held by a joint or rests on
// others, so the impact was not an isolated one): its contact took the impact plastically in
// this step; a weld made at the step's end then holds the two, and the joint solver brings them
// to one motion in the next step together with the joints they have. Recorded with the state at
// the step's start as `before`, at its end as `after`, and the combined body the weld makes.
std::vector<CollisionRecord> SteppedWorld::findSoftSticks() {
    std::vector<CollisionRecord> out;
    for (const ContactConstraint& c : contacts_) {
        if (!sticksOnImpact(c.a, c.b)) continue;
        int pushed = -1;
        for (int k = 0; k < c.pointCount; ++k)
            if (c.points[k].maxNormalImpulse > 0) pushed = k;
        if (pushed < 0) continue;
        CollisionRecord r;
        r.time = time_ + dt_;
        r.body1 = c.a;
        r.body2 = c.b;
        r.models = models_;
        r.normal = c.normal;
        r.tangent = perp(c.normal);
        r.restitution = 0;
        r.pointCount = 1;
        r.points[0].r1 = c.points[pushed].rA;
        r.points[0].r2 = c.points[pushed].rB;
        // The contact's material point on A at the step's end, where the weld is made.
        const SolverBody& sa = solver_[c.a];
        r.points[0].point = bodies_[c.a].position + sa.dp + rotate(c.points[pushed].localAnchorA, bodies_[c.a].angle + sa.dq);
        r.before = {BodyState{bodies_[c.a].velocity, bodies_[c.a].angularVelocity},
                    BodyState{bodies_[c.b].velocity, bodies_[c.b].angularVelocity}};
        r.after = {BodyState{solver_[c.a].v, solver_[c.a].w}, BodyState{solver_[c.b].v, solver_[c.b].w}};
        out.push_back(std::move(r));
        stuck_[ruleOf(c.a, c.b)] = 1;  // once, even if several contacts of the pair pushed
    }
    return out;
}

void SteppedWorld::weldSoftSticks(const std::vector<CollisionRecord>& sticks) {
    for (CollisionRecord r : sticks) {
        const int a = r.body1, b = r.body2;
        const Vec2 at = r.points[0].point;
        r.impulseCentre = at;
        const RigidGroup g = rigidGroupOf(bodies_, {a, b});
        StickTrace st;
        st.reference = g.centre;
        st.momentum = groupMomentum(bodies_, g);
        st.angularMomentum = g.fixed ? 0.0 : groupAngularMomentum(bodies_, g);
        st.combined = sideTraceOf(bodies_, g);
        st.velocity = g.fixed ? Vec2::Zero() : Vec2(st.momentum / g.mass);
        st.angularVelocity = g.fixed ? 0.0 : st.angularMomentum / g.inertia;
        st.stopsDead = g.fixed;
        const Vec2 J1 = bodies_[a].isStatic ? Vec2(-bodies_[b].mass * (r.after[1].velocity - r.before[1].velocity))
                                            : Vec2(bodies_[a].mass * (r.after[0].velocity - r.before[0].velocity));
        st.impulse = J1;  // includes what gravity and other constraints gave over the step
        r.impulse = J1.dot(r.normal);
        r.stick = st;
        joints_.addWeld(a, bodies_[a], b, bodies_[b], at);
        jointed_[a] = jointed_[b] = 1;
        impacts_.push_back(r);
    }
}

// A slack rope between bodies in free flight (no contact this step, no other joint, so nothing
// else acts on them at the instant) is the exact path's for the step, as a pair of free bodies
// coming from apart is: if it goes taut within the step, the jerk is found at its exact instant
// and resolved there (stepped_rope_jerk.hpp), the bodies continuing from their virtual start as
// after an impact. Its row rests for the step either way: its straight-line prediction would
// pull too early (the relax pass ending the step would see the rope about to go taut in the next
// sub-step) or on the virtual path. Other ropes are left to the row and its restitution.
void SteppedWorld::resolveRopeJerks() {
    std::vector<SoftRopeJoint>& ropes = joints_.ropes();
    for (SoftRopeJoint& r : ropes) r.skipped = false;
    if (settings_.continuous != Continuous::TimeOfImpact || ropes.empty()) return;
    std::vector<char> touching(bodies_.size(), 0);
    for (const ContactConstraint& c : contacts_) touching[c.a] = touching[c.b] = 1;
    const Body world = makeStaticBody(Circle{0}, Vec2::Zero(), 0);
    auto isFree = [&](int i) {
        return i == kWorld || bodies_[i].isStatic || (joints_.jointCount(i) == 1 && !touching[i]);
    };
    for (SoftRopeJoint& r : ropes) {
        const int a = r.frame.a, b = r.frame.b;
        if (!isFree(a) || !isFree(b)) continue;
        const Body A = bodies_[a], B = b == kWorld ? world : bodies_[b];
        const RopeAnchors tie{r.frame.localA, r.frame.localB, r.length};
        if ((B.toWorld(tie.localB) - A.toWorld(tie.localA)).norm() >= r.length - slop_) continue;  // taut: the row's
        const Vec2 gA = gravityOn(a), gB = b == kWorld ? Vec2::Zero() : gravityOn(b);
        r.skipped = true;
        const std::optional<double> t = ropeTautTime(A, gA, B, gB, tie, dt_);
        if (!t) continue;
        Body At = advanced(A, gA, *t), Bt = advanced(B, gB, *t);
        const Vec2 pA = At.toWorld(tie.localA), pB = Bt.toWorld(tie.localB);
        const double stretch = (pB - pA).normalized().dot(Bt.pointVelocity(pB) - At.pointVelocity(pA));
        // As for impacts: a jerk too slow to bounce visibly at this step rate is plastic.
        const double e = stretch < threshold_ ? 0.0 : r.restitution;
        const Body aBefore = At, bBefore = Bt;
        const double lambda = applyRopeJerk(At, Bt, tie, e);
        if (lambda == 0) continue;
        CollisionRecord rec = ropeJerkRecord(aBefore, bBefore, At, Bt, tie, lambda, e, a, b);
        rec.time = time_ + *t;
        rec.models = models_;
        impacts_.push_back(std::move(rec));
        setVirtualStart(a, At, *t);
        if (b != kWorld) setVirtualStart(b, Bt, *t);
    }
}

namespace {
// cos q and sin q of a body's turn since the step's start, where libm's cos and sin took a sixth
// of a step of the pyramid of boxes and 4% of the pour's (profiled). A resting body turns by
// micro-radians in a step: for |q| < 1e-3 the series to q^6 and q^5 is within round-off (the
// first terms left out, q^8 / 8! and q^7 / 7!, are below 1e-22 of the result). A rolling ball
// turns by up to a tenth of a radian: for |q| < 0.25 the series to q^16 and q^17 (terms left
// out below 1e-26) is within 1 ulp of the true values, as libm is (2 million draws against
// long double: cos 0.55 ulp, sin 1.0 ulp; libm 0.52). Beyond, libm.
[[gnu::always_inline]] inline void turnOf(double q, double& c, double& s) {  // inlined: once per moving body per sub-step
    const double q2 = q * q;
    if (std::abs(q) < 1e-3) {
        c = 1 - q2 * (0.5 - q2 * (1.0 / 24 - q2 * (1.0 / 720)));
        s = q * (1 - q2 * (1.0 / 6 - q2 * (1.0 / 120)));
        return;
    }
    if (std::abs(q) < 0.25) {
        c = 1 - q2 * (1.0 / 2 - q2 * (1.0 / 24 - q2 * (1.0 / 720 - q2 * (1.0 / 40320 - q2 * (1.0 / 3628800 -
            q2 * (1.0 / 479001600 - q2 * (1.0 / 87178291200 - q2 * (1.0 / 20922789888000))))))));
        s = q * (1 - q2 * (1.0 / 6 - q2 * (1.0 / 120 - q2 * (1.0 / 5040 - q2 * (1.0 / 362880 - q2 * (1.0 / 39916800 -
            q2 * (1.0 / 6227020800 - q2 * (1.0 / 1307674368000 - q2 * (1.0 / 355687428096000)))))))));
        return;
    }
    c = std::cos(q);
    s = std::sin(q);
}
}  // namespace

Body SteppedWorld::virtualStart(int i) const {
    Body b = bodies_[i];
    const SolverBody& s = solver_[i];
    b.position += s.dp;
    b.angle += s.dq;
    b.velocity = s.v;
    b.angularVelocity = s.w;
    return b;
}

void SteppedWorld::setVirtualStart(int i, const Body& atImpact, double t) {
    if (bodies_[i].isStatic) return;
    SolverBody& s = solver_[i];
    const Vec2 g = gravityOn(i);
    s.v = atImpact.velocity - g * t;
    s.dp = atImpact.position - atImpact.velocity * t + 0.5 * g * t * t - bodies_[i].position;
    s.w = models_.rotation ? atImpact.angularVelocity : 0.0;
    s.dq = atImpact.angle - s.w * t - bodies_[i].angle;
    turnOf(s.dq, s.cosDq, s.sinDq);
}

// The last step's contact of pair (a, b), or null. Pairs are asked for mostly in increasing
// order, so a cursor walks forward and falls back to a binary search when asked out of order.
[[gnu::always_inline]] inline const ContactConstraint* SteppedWorld::previousContact(int a, int b) const {
    const auto key = std::make_pair(a, b);
    auto before = [](const ContactConstraint& c, const std::pair<int, int>& k) { return std::make_pair(c.a, c.b) < k; };
    if (cursor_ > previous_.size() || (cursor_ > 0 && !before(previous_[cursor_ - 1], key)))
        cursor_ = size_t(std::lower_bound(previous_.begin(), previous_.end(), key, before) - previous_.begin());
    while (cursor_ < previous_.size() && before(previous_[cursor_], key)) ++cursor_;
    if (cursor_ < previous_.size() && previous_[cursor_].a == a && previous_[cursor_].b == b) return &previous_[cursor_];
    return nullptr;
}

bool SteppedWorld::hasContactNow(int a, int b) const {
    const auto key = std::make_pair(a, b);
    const auto it = std::lower_bound(contacts_.begin(), contacts_.end(), key, [](const ContactConstraint& c, const auto& k) {
        return std::make_pair(c.a, c.b) < k;
    });
    return it != contacts_.end() && it->a == a && it->b == b;
}

// Warm start: a point that persists from the last step (same pair, anchor on body A within a
// small distance) starts from the impulse it ended with. `old` is the pair's last contact
// (previousContact), or null.
double SteppedWorld::carryDistance(int a, int b) const { return 0.1 * std::min(radius_[a], radius_[b]) + 2 * slop_; }

void SteppedWorld::carryImpulses(ContactConstraint& fresh, const ContactConstraint* old) {
    // A contact is written over a slot (nextContact): every impulse starts at 0.
    for (ContactPointConstraint& cp : fresh.points) cp.normalImpulse = cp.tangentImpulse = 0;
    if (!settings_.warmStart || !old) return;
    if (old->normal.dot(fresh.normal) < 0.95) return;  // the contact turned: start afresh
    const double near = carryDistance(fresh.a, fresh.b);
    bool used[2] = {false, false};  // each old point warm-starts one new point at most
    for (int i = 0; i < fresh.pointCount; ++i) {
        ContactPointConstraint& cp = fresh.points[i];
        for (int k = 0; k < old->pointCount; ++k) {
            if (used[k] || (old->points[k].localAnchorA - cp.localAnchorA).squaredNorm() > near * near) continue;
            used[k] = true;
            cp.normalImpulse = old->points[k].normalImpulse;
            cp.tangentImpulse = old->points[k].tangentImpulse;
            break;
        }
    }
}

void SteppedWorld::loadSolverBodies() {
    for (size_t i = 0; i < bodies_.size(); ++i) {
        const Body& b = bodies_[i];
        SolverBody& s = solver_[i];
        s.v = b.velocity;
        s.w = models_.rotation ? b.angularVelocity : 0.0;
        s.dp = Vec2::Zero();
        s.dq = 0;
        s.cosDq = 1;
        s.sinDq = 0;
        s.invMass = b.invMass;
        s.invI = models_.rotation ? b.invInertia : 0.0;
    }
}

void SteppedWorld::integrateVelocities(double h) {
    if (!models_.gravity) return;
    for (size_t i = 0; i < bodies_.size(); ++i)
        if (moving_[i]) solver_[i].v += gravity_ * h;  // moving_: a byte per body, not a 272-byte Body per body
}

void SteppedWorld::integratePositions(double h) {
    const bool ballistic = settings_.integrator == Integrator::Ballistic && models_.gravity;
    for (size_t i = 0; i < bodies_.size(); ++i) {
        if (!moving_[i]) continue;
        SolverBody& s = solver_[i];
        // Ballistic: v already holds v0 + g h, so v0 h + g h^2 / 2 = v h - g h^2 / 2.
        s.dp += (ballistic && !s.pushed) ? Vec2(s.v * h - 0.5 * gravity_ * h * h) : Vec2(s.v * h);
        if (s.w != 0) {
            s.dq += s.w * h;
            turnOf(s.dq, s.cosDq, s.sinDq);
        }
    }
}

// Writes the step's motion back, unless something became NaN or infinite: then the bodies
// keep their state from before the step and failure() names the first bad value.
bool SteppedWorld::storeBodies(double end) {
    for (size_t i = 0; i < bodies_.size(); ++i) {
        if (bodies_[i].isStatic) continue;
        const SolverBody& s = solver_[i];
        const char* bad = nullptr;
        if (!(bodies_[i].position + s.dp).allFinite()) bad = "position";
        else if (!std::isfinite(bodies_[i].angle + s.dq)) bad = "angle";
        else if (!s.v.allFinite()) bad = "velocity";
        else if (!std::isfinite(s.w)) bad = "angular velocity";
        if (bad) {
            failure_ = SteppedFailure{int(i), end, bad};
            contacts_.clear();
            return false;
        }
    }
    for (size_t i = 0; i < bodies_.size(); ++i) {
        if (bodies_[i].isStatic) continue;
        Body& b = bodies_[i];
        const SolverBody& s = solver_[i];
        b.position += s.dp;
        b.angle += s.dq;
        b.velocity = s.v;
        if (models_.rotation) b.angularVelocity = s.w;
    }
    time_ = end;
    return true;
}

SimulationResult simulateStepped(const std::vector<Body>& bodies, const WorldSettings& world,
                                 const SteppedSettings& settings) {
    SimulationResult result;
    result.sceneSize = sceneSize(bodies);
    SteppedWorld sim(bodies, world, settings);
    result.models = sim.models();
    result.tolerance = sim.linearSlop();
    auto keyframe = [&](double t, const std::vector<Body>& state) {
        Keyframe k;
        k.time = t;
        k.bodies = state;
        for (const Body& b : k.bodies) k.accel.push_back(Acceleration{b.isStatic ? Vec2::Zero() : world.gravity, 0});
        k.restingOn.assign(k.bodies.size(), -1);
        result.keyframes.push_back(std::move(k));
    };
    // A step's records in time order (its impacts, then its ropes' jerks, were found in turn).
    auto record = [&](const std::vector<CollisionRecord>& records) {
        const size_t first = result.collisions.size();
        for (const CollisionRecord& r : records)
            if (result.collisions.size() < kMaxRecordedImpacts) result.collisions.push_back(r);
        std::stable_sort(result.collisions.begin() + long(first), result.collisions.end(),
                         [](const CollisionRecord& x, const CollisionRecord& y) { return x.time < y.time; });
    };
    keyframe(0, sim.bodies());
    // The same layout as the exact solver's: before and after t = 0 (with the blows at t = 0).
    sim.applyDueBlows();
    record(sim.lastImpacts());
    keyframe(0, sim.bodies());
    const double duration = world.duration.value_or(0);
    // Round to whole steps: the last step ends at or just past the duration.
    const long steps = long(std::ceil(duration * settings.rate - 1e-9));
    result.stop = StopReason::Duration;
    for (long k = 0; k < steps; ++k) {
        if (!sim.step()) {
            const SteppedFailure& f = sim.failure();
            std::ostringstream os;
            os << "the " << f.quantity << " of body " << f.body + 1 << " stopped being finite at t = " << f.time
               << " s (time-stepped solver, " << settings.rate << " Hz)";
            result.problem = os.str();
            result.problemBodies = {f.body, -1};
            result.stop = StopReason::NonFinite;
            break;
        }
        for (const SteppedSplit& split : sim.lastSplits()) keyframe(split.time, split.bodies);
        keyframe(sim.time(), sim.bodies());
        record(sim.lastImpacts());
    }
    if (result.stop == StopReason::Duration) {
        // A blow at the very end (time = duration) acts there: the state after it, as at t = 0.
        const size_t done = sim.lastImpacts().size();
        sim.applyDueBlows();
        if (sim.lastImpacts().size() > done) {
            record(std::vector<CollisionRecord>(sim.lastImpacts().begin() + long(done), sim.lastImpacts().end()));
            keyframe(sim.time(), sim.bodies());
        }
    }
    result.endTime = sim.time();
    return result;
}

}  // namespace impulse
