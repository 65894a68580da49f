#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

#include "audit.hpp"
#include "carrier.hpp"
#include "chain_impact.hpp"
#include "collide.hpp"
#include "collision_response.hpp"
#include "compound.hpp"
#include "energy.hpp"
#include "hinged_chain.hpp"
#include "impact_events.hpp"
#include "motion.hpp"
#include "corner_roll.hpp"
#include "pinned_motion.hpp"
#include "pivot_contact.hpp"
#include "resting_contact.hpp"
#include "restitution_impulse.hpp"
#include "time_of_impact.hpp"

namespace impulse {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Models modelsFor(const std::vector<Body>& bodies, const WorldSettings& settings) {
    Models m;
    const bool anyMoving = std::any_of(bodies.begin(), bodies.end(), [](const Body& b) { return !b.isStatic; });
    m.gravity = anyMoving && settings.gravity != Vec2::Zero();
    m.friction = settings.friction > 0;
    // A frictionless ball's arm lies along n (no torque), and a static box never turns: rotation is
    // needed only for a moving box or polygon, or when friction can spin a ball.
    m.rotation = anyMoving && (m.friction || std::any_of(bodies.begin(), bodies.end(), [](const Body& b) {
                                   return !b.isStatic && !isCircle(b.shape);
                               }));
    m.staticBodies = std::any_of(bodies.begin(), bodies.end(), [](const Body& b) { return b.isStatic; });
    // The textbook features that need more: a pair's own friction; spin for welded and pinned
    // bodies, sticking (no slip: the contact's arms matter), and a blow off a body's centre.
    m.friction = m.friction || std::any_of(settings.pairs.begin(), settings.pairs.end(),
                                           [](const PairRule& p) { return p.friction.value_or(0) > 0; });
    const bool jointed = std::any_of(settings.joints.begin(), settings.joints.end(),
                                     [](const Joint& j) { return j.type != JointType::Rope; });
    const bool sticks = std::any_of(settings.pairs.begin(), settings.pairs.end(), [](const PairRule& p) { return p.stick; });
    const bool offCentreBlow = std::any_of(settings.blows.begin(), settings.blows.end(), [&](const Blow& b) {
        return std::isfinite(b.at.x()) && cross(b.at - bodies.at(b.body).position, b.impulse) != 0;
    });
    m.rotation = m.rotation || (anyMoving && (jointed || sticks || offCentreBlow || m.friction));
    return m;
}

const PairRule* pairRule(const WorldSettings& settings, int i, int j) {
    for (const PairRule& p : settings.pairs)
        if ((p.body1 == i && p.body2 == j) || (p.body1 == j && p.body2 == i)) return &p;
    return nullptr;
}

double pairFriction(const WorldSettings& settings, int i, int j) {
    const PairRule* rule = pairRule(settings, i, j);
    return rule && rule->friction ? *rule->friction : settings.friction;
}

double pairRestitution(const WorldSettings& settings, int i, int j) {
    if (const PairRule* rule = pairRule(settings, i, j))
        if (rule->restitution) return *rule->restitution;
    const auto& own = settings.bodyRestitution;
    const std::optional<double> e1 = own.empty() ? std::nullopt : own.at(i);
    const std::optional<double> e2 = own.empty() ? std::nullopt : own.at(j);
    if (!e1 && !e2) return settings.restitution;
    return combinedRestitution(e1.value_or(settings.restitution), e2.value_or(settings.restitution),
                               settings.restitutionRule);
}

double sceneSize(const std::vector<Body>& bodies) {
    Vec2 lo = Vec2::Constant(kInf), hi = Vec2::Constant(-kInf);
    for (const Body& b : bodies) {
        const double r = boundingRadius(b.shape);
        lo = lo.cwiseMin(b.position - Vec2(r, r));
        hi = hi.cwiseMax(b.position + Vec2(r, r));
    }
    return bodies.empty() ? 1.0 : std::max((hi - lo).norm(), 1e-300);
}

std::vector<Overlap> findOverlaps(const std::vector<Body>& bodies, double tolerance) {
    std::vector<Overlap> out;
    for (size_t i = 0; i < bodies.size(); ++i)
        for (size_t j = i + 1; j < bodies.size(); ++j) {
            if (bodies[i].isStatic && bodies[j].isStatic) continue;
            const double s = separation(bodies[i], bodies[j]);
            if (s < -tolerance) out.push_back({int(i), int(j), -s});
        }
    return out;
}

namespace {

// A body resting on a flat face of a static body: flat on it, or a box pivoting on one corner.
struct Rest {
    int support = -1;
    Vec2 normal = Vec2::Zero();  // unit, out of the support's face, toward the resting body
    std::optional<PivotContact> pivot;
    std::optional<CornerContact> corner;  // a ball going over the support's corner
};

// Longest stretch of a pivot phase between keyframes: other pairs' times of impact treat the
// pivoting box as moving with its current acceleration over at most this long.
constexpr double kPivotChunk = 1.0 / 240.0;

class EventSimulation {
public:
    EventSimulation(const std::vector<Body>& bodies, const WorldSettings& settings)
        : bodies_(bodies), settings_(settings), rest_(bodies.size()), bodyCount_(int(bodies.size())) {
        const CarrierSet carriers = buildCarriers(bodies, settings.joints);
        const bool sticks = std::any_of(settings.pairs.begin(), settings.pairs.end(), [](const PairRule& p) { return p.stick; });
        const bool ropes = std::any_of(settings.joints.begin(), settings.joints.end(), [](const Joint& j) {
            return j.type == JointType::Rope && j.body2 == kWorld;
        });
        const bool hinges = std::any_of(settings.joints.begin(), settings.joints.end(), [](const Joint& j) {
            return j.type == JointType::Pin && j.body2 != kWorld;
        });
        plain_ = allPlain(carriers) && !sticks && !ropes && !hinges;
        if (!plain_) {
            bodies_ = carriers.carriers;
            plainBody_ = carriers.plainBody;
            rest_.assign(bodies_.size(), Rest{});
            for (size_t k = 0; k < settings.joints.size(); ++k) {
                const Joint& jt = settings.joints[k];
                if (jt.type != JointType::Rope || jt.body2 != kWorld) continue;
                const int c = carrierOfBody(jt.body1);
                if (c >= 0 && !bodies_[c].pin) bodies_[c].rope = RopeTie{jt.anchor, jt.length, false, int(k), jt.restitution};
            }
        } else {
            for (int i = 0; i < bodyCount_; ++i) plainBody_.push_back(i);
        }
        blows_ = settings.blows;
        std::stable_sort(blows_.begin(), blows_.end(), [](const Blow& a, const Blow& b) { return a.time < b.time; });
        result_.models = modelsFor(bodies, settings);
        result_.sceneSize = sceneSize(bodies);
        result_.tolerance = 1e-9 * result_.sceneSize;
        double speed = std::sqrt(settings.gravity.norm() * result_.sceneSize);
        for (const Body& b : bodies)
            speed = std::max(speed, b.velocity.norm() + std::abs(b.angularVelocity) * boundingRadius(b.shape));
        result_.velocityTolerance = 1e-9 * speed;
        toi_.tolerance = result_.tolerance;
        if (hinges) buildChains(settings.joints);
    }

    // The algorithm, phase by phase.
    SimulationResult run() {
        double t = 0;
        // The state as given, before anything at t = 0 is resolved: what came before the first
        // instant (stateAt(t < 0): the approach of bodies that start touching).
        if (!stateIsFinite(t)) return finish();
        pushKeyframe(t);
        // Ropes taut as given (a block hanging at rest) are taut for what meets them at t = 0: a
        // bullet that embeds then swings on the rope instead of leaving it slack by the shift of
        // the combined centre.
        updateRopes(t);
        applyBlowsAt(t);
        resolveContactsAt(t);
        updateRopes(t);
        updateCornerPivots();
        updateRests();
        if (!stateIsFinite(t)) return finish();
        pushKeyframe(t);
        const double end = settings_.duration.value_or(kInf);
        int sameInstant = 0;
        while (result_.stop != StopReason::Stalled) {
            if (!settings_.duration && collisionCount() > 0) {
                result_.stop = StopReason::FirstCollision;
                break;
            }
            const double next = nextEventTime(t, end);
            if (next == kInf || next >= end) {
                result_.stop = settings_.duration ? StopReason::Duration : StopReason::NoMoreCollisions;
                if (end < kInf) {
                    advanceAll(end - t), t = end;
                    if (!stateIsFinite(t)) return finish();
                }
                break;
            }
            sameInstant = (next - t <= 1e-15 * std::max(1.0, t)) ? sameInstant + 1 : 0;
            advanceAll(next - t);
            t = next;
            if (!stateIsFinite(t)) return finish();
            applyBlowsAt(t);
            resolveContactsAt(t);
            updateRopes(t);
            updateCornerPivots();
            updateRests();
            if (!stateIsFinite(t)) return finish();
            pushKeyframe(t);
            if (sameInstant > 1000) {
                stall(t, "a contact keeps recurring at one instant");
                result_.problemBodies = nextPair_;
            }
            if (int(result_.keyframes.size()) > settings_.maxEvents) {
                result_.stop = StopReason::TooManyEvents;
                result_.problem = "more than " + std::to_string(settings_.maxEvents) +
                                  " events before t = " + std::to_string(t) + " s";
                break;
            }
        }
        result_.endTime = t;
        if (result_.keyframes.back().time != t) pushKeyframe(t);
        return std::move(result_);
    }

private:
    int collisionCount() const {
        return int(std::count_if(result_.collisions.begin(), result_.collisions.end(),
                                 [](const CollisionRecord& r) { return r.kind == RecordKind::Collision; }));
    }

    // ---- carriers: welded bodies as one compound, pinned bodies (carrier.hpp)

    // A carrier that is one lesson body, not pinned: every phase treats it as before.
    bool plainCarrier(int c) const { return plainBody_[c] >= 0 && !bodies_[c].pin && !bodies_[c].rope && !bodies_[c].chain; }

    // ---- hinged chains: carriers pinned to each other (hinged_chain.hpp)
    struct ChainLink {
        std::vector<int> carriers;  // the members, in carrier order
        std::vector<ChainPin> pins;  // a, b index `carriers`
    };

    // Carriers joined by pins between bodies become chains; their pins to the world join the
    // chain too (the carrier no longer turns on a pin of its own).
    void buildChains(const std::vector<Joint>& joints) {
        const int n = int(bodies_.size());
        chainOf_.assign(n, -1);
        std::vector<int> group(n);
        std::iota(group.begin(), group.end(), 0);
        const auto root = [&](int i) {
            while (group[i] != i) i = group[i];
            return i;
        };
        std::vector<char> hinged(n, 0);
        for (const Joint& jt : joints) {
            if (jt.type != JointType::Pin || jt.body2 == kWorld) continue;
            const int a = carrierOfBody(jt.body1), b = carrierOfBody(jt.body2);
            if (a < 0 || b < 0 || a == b) continue;  // welded to each other already: one body
            hinged[a] = hinged[b] = 1;
            const int ra = root(a), rb = root(b);
            group[std::max(ra, rb)] = std::min(ra, rb);
        }
        const Vec2 g = result_.models.gravity ? settings_.gravity : Vec2(Vec2::Zero());
        for (int r = 0; r < n; ++r) {
            if (root(r) != r || !hinged[r]) continue;
            ChainLink link;
            std::vector<int> memberOf(n, -1);
            for (int c = 0; c < n; ++c)
                if (root(c) == r) memberOf[c] = int(link.carriers.size()), link.carriers.push_back(c);
            std::vector<ChainPin> pins;
            for (size_t k = 0; k < joints.size(); ++k) {
                const Joint& jt = joints[k];
                if (jt.type != JointType::Pin) continue;
                const int a = carrierOfBody(jt.body1);
                if (a < 0 || memberOf[a] < 0) continue;
                const int b = jt.body2 == kWorld ? -1 : carrierOfBody(jt.body2);
                if (b == a) continue;
                ChainPin p;
                p.a = memberOf[a];
                p.b = b < 0 ? kWorld : memberOf[b];
                p.world = jt.at;
                p.joint = int(k);
                pins.push_back(p);
            }
            std::vector<Body> members;
            for (int c : link.carriers) {
                Body m = bodies_[c];
                m.pin.reset();
                members.push_back(m);
            }
            const HingedChain chain = makeHingedChain(members, pins, g);
            link.pins = chain.pins;
            for (size_t m = 0; m < link.carriers.size(); ++m) {
                bodies_[link.carriers[m]] = chain.members[m];
                chainOf_[link.carriers[m]] = int(chains_.size());
            }
            chains_.push_back(link);
            chainGravity_ = g;
        }
        refreshChains();
    }

    // The chain of link `ch` as its members are now.
    HingedChain chainNow(int ch) const {
        HingedChain c;
        for (int k : chains_[ch].carriers) {
            Body m = bodies_[k];
            m.chain.reset();
            m.chainMember = -1;
            c.members.push_back(m);
        }
        c.pins = chains_[ch].pins;
        c.gravity = chainGravity_;
        return c;
    }

    // Every member carries its chain as it is now (motion.hpp moves it with the chain).
    void refreshChains() {
        for (int ch = 0; ch < int(chains_.size()); ++ch) {
            const auto shared = std::make_shared<const HingedChain>(chainNow(ch));
            for (int m = 0; m < int(chains_[ch].carriers.size()); ++m) {
                Body& b = bodies_[chains_[ch].carriers[m]];
                b.chain = shared;
                b.chainMember = m;
            }
        }
    }

    bool sameChain(int i, int j) const {
        return !chainOf_.empty() && chainOf_[i] >= 0 && chainOf_[i] == chainOf_[j];
    }

    // The lesson body of each member of chain ch (a welded member: its first body).
    std::vector<int> chainBodies(int ch) const {
        std::vector<int> out;
        for (int c : chains_[ch].carriers) out.push_back(bodyOf(c, 0));
        return out;
    }

    // A contact on a chain's member (chain_impact.hpp): the solve sees a stand-in with the
    // chain's inverse mass at the contact; its impulse then moves the chain and loads its pins.
    void resolveChainImpact(int bi, int bj, const Manifold& m, const ResponseSettings& rs, double t, bool tie) {
        if (m.pointCount != 1)
            return stall(t, "a two-point contact (an edge flat on an edge) on a hinged chain: the exact solver "
                            "resolves one-point contacts on chains only (try --mode stepped)");
        const Vec2 x = m.points[0].point;
        const std::array<int, 2> cs{bi, bj};
        const std::array<Body, 2> before{bodies_[bi], bodies_[bj]};
        std::array<Body, 2> proxy;
        std::array<std::optional<HingedChain>, 2> chainBefore;
        std::array<Eigen::Matrix2d, 2> K;
        for (int s = 0; s < 2; ++s) {
            const Body& b = bodies_[cs[s]];
            if (b.chain) {
                chainBefore[s] = chainNow(chainOf_[cs[s]]);
                K[s] = chainInverseMass(*chainBefore[s], b.chainMember, x);
                proxy[s] = chainImpactProxy(b, K[s], x);
            } else {
                proxy[s] = impactProxy(b);
            }
        }
        CollisionRecord rec = resolveCollision(proxy[0], proxy[1], m, rs);
        Vec2 J = rec.points[0].j * rec.normal + rec.points[0].jt * rec.tangent;  // on side 1
        std::array<std::optional<ChainImpulse>, 2> taken;
        for (int s = 0; s < 2; ++s) {
            const int c = cs[s];
            if (!chainBefore[s]) {
                takeFromProxy(bodies_[c], proxy[s]);
                continue;
            }
            taken[s] = applyChainImpulse(*chainBefore[s], before[s].chainMember, x, s == 0 ? J : Vec2(-J));
            const ChainLink& link = chains_[chainOf_[c]];
            for (size_t k = 0; k < link.carriers.size(); ++k) bodies_[link.carriers[k]] = taken[s]->members[k];
        }
        refreshChains();
        describeCarrierImpact(rec, bi, bj, m, before[0], before[1]);
        for (int s = 0; s < 2; ++s) {
            if (!chainBefore[s]) continue;
            const int ch = chainOf_[cs[s]];
            ChainTrace tr = chainTrace(*chainBefore[s], *taken[s], before[s].chainMember, K[s], x,
                                       s == 0 ? rec.normal : Vec2(-rec.normal), chainBodies(ch));
            PointTrace& pt = rec.points[0];
            // The side's term of the formula is the chain's n . K n (the stand-in's split of it
            // into 1/m and (r x n)^2 / I is not the member's), its arm the member's own.
            (s == 0 ? pt.invMass1 : pt.invMass2) = tr.normalInverseMass;
            (s == 0 ? pt.angular1 : pt.angular2) = 0;
            (s == 0 ? pt.r1 : pt.r2) = x - before[s].position;
            rec.sides[s].chain = std::move(tr);
        }
        auditChainImpact(rec, cs, before, chainBefore, taken);
        rec.time = t;
        rec.orderDependent = tie;
        result_.collisions.push_back(rec);
    }

    // The audit over whole chains: every member's momentum and energy, the world pins' reactions
    // as the external impulses (they have no moment about their own pin).
    void auditChainImpact(CollisionRecord& rec, const std::array<int, 2>& cs, const std::array<Body, 2>& before,
                          const std::array<std::optional<HingedChain>, 2>& chainBefore,
                          const std::array<std::optional<ChainImpulse>, 2>& taken) {
        ConservationAudit& au = rec.audit;
        const Vec2 x = rec.points[0].point;
        Vec2 O = x;
        for (int s = 0; s < 2; ++s)
            if (rec.sides[s].chain && rec.sides[s].chain->worldPin) O = *rec.sides[s].chain->worldPin;
            else if (rec.sides[s].pin) O = *rec.sides[s].pin;
        const Vec2 J = rec.points[0].j * rec.normal + rec.points[0].jt * rec.tangent;
        au = ConservationAudit{};
        au.referencePoint = O;
        double pScale = J.norm(), lScale = 0;
        for (int s = 0; s < 2; ++s) {
            const auto add = [&](const Body& b0, const Body& b1) {
                if (b0.isStatic) return;
                au.momentumBefore += momentum(b0);
                au.momentumAfter += momentum(b1);
                au.energyBefore += carrierEnergy(b0);
                au.energyAfter += carrierEnergy(b1);
                au.angularMomentumBefore += carrierAngularMomentum(b0, O);
                au.angularMomentumAfter += carrierAngularMomentum(b1, O);
                pScale = std::max(pScale, b0.mass * b0.velocity.norm());
                lScale = std::max(lScale, std::abs(b0.inertia * b0.angularVelocity) +
                                              b0.mass * b0.velocity.norm() * ((b0.position - O).norm() + boundingRadius(b0.shape)));
            };
            if (chainBefore[s]) {
                for (size_t k = 0; k < chainBefore[s]->members.size(); ++k)
                    add(chainBefore[s]->members[k], taken[s]->members[k]);
                for (size_t k = 0; k < chainBefore[s]->pins.size(); ++k) {
                    if (chainBefore[s]->pins[k].b != kWorld) continue;
                    const Vec2 R = taken[s]->pinImpulses[k];
                    au.externalImpulse += R;
                    au.externalAngularImpulse += cross(chainBefore[s]->pins[k].world - O, R);
                }
            } else {
                add(before[s], bodies_[cs[s]]);
                if (before[s].isStatic) {
                    const Vec2 P = s == 0 ? Vec2(-J) : J;  // what the static side gives the other
                    au.externalImpulse += P;
                    au.externalAngularImpulse += cross(x - O, P);
                }
                if (rec.sides[s].pin) {
                    au.externalImpulse += rec.sides[s].pinImpulse;
                    au.externalAngularImpulse += cross(*rec.sides[s].pin - O, rec.sides[s].pinImpulse);
                }
            }
        }
        au.energyLost = au.energyBefore - au.energyAfter;
        au.momentumError = (au.momentumAfter - au.momentumBefore - au.externalImpulse).norm();
        au.angularMomentumError = std::abs(au.angularMomentumAfter - au.angularMomentumBefore - au.externalAngularImpulse);
        // Newton's law at the contact, from the point velocities the stand-ins saw.
        const PointTrace& pt = rec.points[0];
        if (!rec.friction && std::abs(pt.vn) > 0) au.restitutionError = std::abs(pt.vnAfter + rec.restitution * pt.vn) / std::abs(pt.vn);
        const double eps = 1e-10;
        au.conserved = au.momentumError <= eps * std::max(pScale, 1e-300) &&
                       au.angularMomentumError <= eps * std::max(lScale, 1e-300) &&
                       au.energyLost >= -eps * std::max(au.energyBefore, 1e-300) && au.restitutionError <= 1e-9;
    }

    // ---- a wheel rolling over a step's edge without slipping (Hibbeler's wheel and step)
    //
    // After a plastic impact whose friction stuck (the point on the edge has no velocity), a
    // circle on a static box's corner turns about that corner like a body on a pin, with
    // I_A = I_G + m r^2, until its centre is over one of the corner's faces (it has climbed onto
    // the step, or rolled back to the riser) or the edge would have to pull (N < 0: it leaves).
    struct CornerPivot {
        int support = -1;
        std::array<Vec2, 2> faceNormals{};  // the corner's two faces, outward
        Vec2 start = Vec2::Zero();          // from the corner to the centre when it began
        double sense = 1;                   // the sign of its turn then (it climbs that way)
    };

    // Turned back past where it began (it did not get over): it falls back onto the floor.
    static bool swungBack(const CornerPivot& cp, const Body& b) {
        const Vec2 u = (b.position - b.pin->point).normalized();
        return cp.sense * cross(cp.start, u) < 0 || (cp.sense * cross(cp.start, u) <= 1e-12 && cp.sense * b.angularVelocity < 0);
    }

    bool pivotsOn(int i, int s) const {
        return cornerPivot_.size() > size_t(i) && cornerPivot_[i] && cornerPivot_[i]->support == s;
    }

    // The edge's push on the wheel, N = -m (g . u + |v|^2 / r), u from the corner to the centre.
    double edgeForce(const Body& b) const {
        const Vec2 d = b.position - b.pin->point;
        const double r = d.norm();
        return -b.mass * (settings_.gravity.dot(d / r) + b.velocity.squaredNorm() / r);
    }

    bool tryCornerPivot(int i, int s, const Manifold& m) {
        if (!isCircle(bodies_[i].shape) || !isBox(bodies_[s].shape) || !result_.models.friction) return false;
        const int bi = plainBody_[i], bs = plainBody_[s];
        if (!(pairFriction(settings_, bi, bs) > 0) || m.points[0].feature != ContactFeature::CircleOnCorner) return false;
        const Body& ball = bodies_[i];
        const double r = std::get<Circle>(ball.shape).radius;
        const auto corners = std::get<Box>(bodies_[s].shape).corners();
        for (int k = 0; k < 4; ++k) {
            const Vec2 corner = bodies_[s].toWorld(corners[k]);
            const Vec2 d = ball.position - corner;
            if (std::abs(d.norm() - r) > toi_.tolerance) continue;
            // Rolling on the edge: the wheel's point there is at rest (the impact's friction stuck).
            if (ball.pointVelocity(corner).norm() > 1e3 * result_.velocityTolerance) return false;
            Body pinned = ball;
            pinned.pin = FixedPin{corner, ball.inertia + ball.mass * d.squaredNorm()};
            pinned.angularVelocity = cross(d, ball.velocity) / d.squaredNorm();
            pinned.velocity = cross(pinned.angularVelocity, d);
            if (!(edgeForce(pinned) > 0)) return false;
            // The corner's faces: edges k-1 -> k and k -> k+1 (collide.hpp's numbering).
            const std::array<Vec2, 4> normals = {Vec2(0, -1), Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0)};
            CornerPivot cp{s, {rotate(normals[(k + 3) % 4], bodies_[s].angle), rotate(normals[k], bodies_[s].angle)},
                           d.normalized(), pinned.angularVelocity < 0 ? -1.0 : 1.0};
            bodies_[i] = pinned;
            if (cornerPivot_.size() < bodies_.size()) cornerPivot_.resize(bodies_.size());
            cornerPivot_[i] = cp;
            return true;
        }
        return false;
    }

    // When the pivot ends within h: the centre over a face (the sine of its angle to the face's
    // normal reaches 0) or the edge force reaching 0.
    double cornerPivotEnd(int i, double h) const {
        const Body& b = bodies_[i];
        const CornerPivot& cp = *cornerPivot_[i];
        const auto ended = [&](double s) {
            const Body x = advancedOnPin(b, settings_.gravity, s);
            if (!(edgeForce(x) > 0) || swungBack(cp, x)) return true;
            const Vec2 u = (x.position - x.pin->point).normalized();
            for (const Vec2& n : cp.faceNormals) {
                const Vec2 u0 = (b.position - b.pin->point).normalized();
                // Crossed the face normal: the sign of n x u changed from the start.
                if (cross(n, u) * cross(n, u0) <= 0 && u.dot(n) > 0) return true;
            }
            return false;
        };
        if (!ended(h)) return kInf;
        double lo = 0, hi = h;
        for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++k) {
            const double mid = 0.5 * (lo + hi);
            (ended(mid) ? hi : lo) = mid;
        }
        return hi;
    }

    // Carrier i turning on a corner leaves it to meet `other`, a body that is not the corner's:
    // it keeps its velocity and spin (v = w x (C - A)), now free. False if it was not pivoting.
    bool releasePivotAgainst(int i, int other) {
        if (cornerPivot_.size() <= size_t(i) || !cornerPivot_[i] || cornerPivot_[i]->support == other) return false;
        bodies_[i].pin.reset();
        cornerPivot_[i].reset();
        return true;
    }

    // Phase: wheels whose pivot has ended leave the corner: free flight, or resting on the face.
    void updateCornerPivots() {
        for (int i = 0; i < int(cornerPivot_.size()) && i < int(bodies_.size()); ++i) {
            if (!cornerPivot_[i]) continue;
            Body& b = bodies_[i];
            const Vec2 u = (b.position - b.pin->point).normalized();
            bool done = !(edgeForce(b) > 0) || swungBack(*cornerPivot_[i], b);
            for (const Vec2& n : cornerPivot_[i]->faceNormals) done = done || std::abs(cross(n, u)) <= 1e-12;
            if (!done) continue;
            b.pin.reset();  // the wheel keeps its velocity and its spin (it rolls: v = w x (C - A))
            cornerPivot_[i].reset();
        }
    }

    // ---- ropes to a fixed anchor, tied at the centre of mass (RopeTie in body.hpp)

    double ropeSpeedTolerance(const Body& b) const {
        return 1e-9 * std::max({b.velocity.norm(), std::sqrt(settings_.gravity.norm() * b.rope->length), 1e-300});
    }

    // Phase: ropes that reach their length go taut, with a jerk if the body was moving outward
    // (an impulse along the rope: v_r+ = -e v_r-); taut ropes whose tension would turn negative,
    // or whose body now moves inward, go slack.
    void updateRopes(double t) {
        for (int c = 0; c < int(bodies_.size()); ++c) {
            Body& b = bodies_[c];
            if (!b.rope || b.isStatic) continue;
            RopeTie& r = *b.rope;
            const Vec2 d = b.position - r.anchor;
            const double dist = d.norm();
            if (!(dist > 0)) continue;
            const Vec2 u = d / dist;
            const double tolV = ropeSpeedTolerance(b);
            if (!r.taut && dist < r.length - toi_.tolerance) continue;  // slack, and short of its length
            // A slack rope that reaches its length jerks, with the lesson's e; a rope already taut
            // when an impact or blow tried to stretch it reacted within that same instant:
            // inextensible, it takes the outward velocity (e = 0).
            if (b.velocity.dot(u) > tolV) ropeJerk(c, t, u, r.taut ? 0.0 : r.restitution);
            double vr = b.velocity.dot(u);
            // Zero tension still pulls: a body at rest level with the anchor starts its swing with T = 0.
            const bool pulls = ropeTension(b, settings_.gravity) >= 0;
            // A taut rope that still pulls keeps its body on the circle when an impact leaves a
            // trace of inward speed (below 1e-6 of its speed: the round-off of combining bodies,
            // or a grazing hit): a slack excursion that small would only come back as a train of
            // ever smaller jerks. A real push inward (a ball struck upward) slackens the rope.
            if (r.taut && pulls && vr < -tolV && vr >= -1e-6 * b.velocity.norm()) {
                b.velocity -= vr * u;
                vr = 0;
            }
            if (!r.taut && std::abs(vr) <= tolV && pulls) {
                b.velocity -= vr * u;                 // only round-off: exactly on the circle
                b.position = r.anchor + r.length * u;
                r.taut = true;
                result_.ropeEvents.push_back({t, r.joint, bodyOf(c, -1), true});
            } else if (r.taut && (vr < -tolV || !pulls)) {
                r.taut = false;
                result_.ropeEvents.push_back({t, r.joint, bodyOf(c, -1), false});
            }
        }
    }

    void ropeJerk(int c, double t, const Vec2& u, double e) {
        Body& b = bodies_[c];
        CollisionRecord rec;
        rec.kind = RecordKind::RopeJerk;
        rec.time = t;
        rec.models = result_.models;
        rec.body1 = bodyOf(c, -1);
        rec.body2 = -1;
        rec.normal = u;
        rec.tangent = perp(u);
        rec.restitution = e;
        rec.sides[0] = sideTrace(b, plainBody_[c]);
        rec.before[0] = {b.velocity, b.angularVelocity};
        rec.audit.energyBefore = carrierEnergy(b);
        const double vr = b.velocity.dot(u);
        const double J = -(1.0 + rec.restitution) * b.mass * vr;  // along u: the rope pulls inward
        b.velocity += (J / b.mass) * u;
        rec.after[0] = {b.velocity, b.angularVelocity};
        rec.audit.energyAfter = carrierEnergy(b);
        rec.audit.energyLost = rec.audit.energyBefore - rec.audit.energyAfter;
        rec.audit.conserved = rec.audit.energyLost >= -1e-10 * std::max(rec.audit.energyBefore, 1e-300);
        rec.impulse = J;
        rec.pointCount = 1;
        rec.points[0].point = b.position;
        rec.points[0].vn = vr;
        rec.points[0].j = J;
        rec.points[0].vnAfter = b.velocity.dot(u);
        rec.points[0].measuredRestitution = vr != 0 ? -rec.points[0].vnAfter / vr : 0.0;
        rec.impulseCentre = b.position;
        rest_[c] = Rest{};
        result_.collisions.push_back(rec);
    }

    // When a slack rope reaches its length (its body in free flight), within `horizon`.
    double ropeTautTime(int c, double horizon) const {
        const Body& b = bodies_[c];
        const RopeTie& r = *b.rope;
        const Acceleration acc = accelerationOf(c);
        const auto gap = [&](double s) { return r.length - (advanced(b, acc, s).position - r.anchor).norm(); };
        double s = 0, f = gap(0);
        // At the length already (just jerked back, or slack and falling inward): first get away.
        for (double step = 1e-12 * std::max(1.0, horizon); f <= toi_.tolerance && s < horizon; step *= 2) {
            const double before = s;
            s = std::min(horizon, s + step), f = gap(s);
            // Moving out past the length instead (outward only to a higher order, as a body at rest
            // level with the anchor falls): the rope pulls from the start.
            if (f < -toi_.tolerance) return before;
        }
        for (int i = 0; i < 100000 && s < horizon; ++i) {
            if (f <= 0.5 * toi_.tolerance) break;
            // The distance to the anchor changes no faster than the centre's speed (|v| + |g| ds).
            const double V = (b.velocity + acc.linear * s).norm(), A = acc.linear.norm();
            const double ds = A == 0 ? (V == 0 ? kInf : f / V) : 2.0 * f / (V + std::hypot(V, std::sqrt(2.0 * A * f)));
            const double next = std::min(horizon, s + ds);
            const double fn = gap(next);
            if (fn <= 0.5 * toi_.tolerance) {
                double lo = s, hi = next;  // f(lo) > 0 >= f(hi) - tol: bisect to the instant
                for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++k) {
                    const double mid = 0.5 * (lo + hi);
                    (gap(mid) > 0.5 * toi_.tolerance ? lo : hi) = mid;
                }
                return hi;
            }
            if (next >= horizon) return kInf;
            s = next, f = fn;
        }
        return f <= 0.5 * toi_.tolerance ? s : kInf;
    }

    // When a taut rope's tension turns negative within h (it then goes slack), or +inf.
    double ropeSlackTime(int c, double h) const {
        const Body& b = bodies_[c];
        const auto tension = [&](double s) { return ropeTension(advancedOnRope(b, settings_.gravity, s), settings_.gravity); };
        if (!(tension(h) < 0)) return kInf;
        double lo = 0, hi = h;
        for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++k) {
            const double mid = 0.5 * (lo + hi);
            (tension(mid) < 0 ? hi : lo) = mid;
        }
        return hi;
    }

    // The lesson body of part `part` of carrier c (-1: a plain carrier).
    int bodyOf(int c, int part) const {
        if (plainBody_[c] >= 0) return plainBody_[c];
        return std::get<Compound>(bodies_[c].shape).parts.at(std::max(part, 0)).body;
    }

    int carrierOfBody(int body) const {
        for (int c = 0; c < int(bodies_.size()); ++c) {
            if (plainBody_[c] == body) return c;
            if (plainBody_[c] < 0)
                for (const Part& p : std::get<Compound>(bodies_[c].shape).parts)
                    if (p.body == body) return c;
        }
        return -1;
    }

    // Phase: the blows due at this instant, in the order given (blow.hpp).
    void applyBlowsAt(double t) {
        while (nextBlow_ < blows_.size() && blows_[nextBlow_].time <= t) {
            const Blow& b = blows_[nextBlow_++];
            const int c = carrierOfBody(b.body);
            if (c < 0 || bodies_[c].isStatic) continue;  // stuck to a wall since: it cannot move
            const std::vector<Body> now = plain_ ? bodies_ : expandCarriers(bodies_, plainBody_, bodyCount_);
            const Vec2 x = std::isfinite(b.at.x()) ? b.at : now[b.body].position;
            CollisionRecord rec = applyBlow(bodies_[c], plainBody_[c], b.body, b.impulse, x);
            rec.time = t;
            rec.models = result_.models;
            rest_[c] = Rest{};
            result_.collisions.push_back(rec);
        }
    }

    double nextBlowTime() const { return nextBlow_ < blows_.size() ? blows_[nextBlow_].time : kInf; }

    // The record of an impact between carriers, in the lesson's bodies: which bodies touched,
    // their own velocities before and after, each side's mass properties and pin reaction, and
    // the audit of the carriers (momentum about the pin where there is one).
    void describeCarrierImpact(CollisionRecord& rec, int ci, int cj, const Manifold& m, const Body& before1,
                               const Body& before2) const {
        const Body& a = bodies_[ci];
        const Body& b = bodies_[cj];
        rec.body1 = bodyOf(ci, m.part1);
        rec.body2 = bodyOf(cj, m.part2);
        const auto member = [&](const Body& carrier, int c, int part) -> BodyState {
            if (plainBody_[c] >= 0) return {carrier.velocity, carrier.angularVelocity};
            const Body pb = partBody(carrier, std::max(part, 0));
            return {pb.velocity, pb.angularVelocity};
        };
        rec.before = {member(before1, ci, m.part1), member(before2, cj, m.part2)};
        rec.after = {member(a, ci, m.part1), member(b, cj, m.part2)};
        rec.sides = {sideTrace(before1, plainBody_[ci]), sideTrace(before2, plainBody_[cj])};
        Vec2 J = Vec2::Zero();  // on side 1
        for (int k = 0; k < rec.pointCount; ++k) J += rec.points[k].j * rec.normal + rec.points[k].jt * rec.tangent;
        if (a.pin) rec.sides[0].pinImpulse = a.mass * (a.velocity - before1.velocity) - J;
        if (b.pin) rec.sides[1].pinImpulse = b.mass * (b.velocity - before2.velocity) + J;
        rec.localFrame.reset();  // the two-ball method is for free balls
        ConservationAudit& au = rec.audit;
        const Vec2 O = a.pin ? a.pin->point : b.pin ? b.pin->point : rec.points[0].point;
        au.referencePoint = O;
        au.momentumBefore = momentum(before1) + momentum(before2);
        au.momentumAfter = momentum(a) + momentum(b);
        au.energyBefore = carrierEnergy(before1) + carrierEnergy(before2);
        au.energyAfter = carrierEnergy(a) + carrierEnergy(b);
        au.energyLost = au.energyBefore - au.energyAfter;
        au.angularMomentumBefore = carrierAngularMomentum(before1, O) + carrierAngularMomentum(before2, O);
        au.angularMomentumAfter = carrierAngularMomentum(a, O) + carrierAngularMomentum(b, O);
        // External: static bodies' impulses and pin reactions (which have no moment about their own pin).
        au.externalImpulse = (before1.isStatic ? Vec2(-J) : Vec2(Vec2::Zero())) + (before2.isStatic ? J : Vec2(Vec2::Zero())) +
                             rec.sides[0].pinImpulse + rec.sides[1].pinImpulse;
        au.externalAngularImpulse = 0;
        for (int k = 0; k < rec.pointCount; ++k) {
            const Vec2 Pk = rec.points[k].j * rec.normal + rec.points[k].jt * rec.tangent;
            if (before1.isStatic) au.externalAngularImpulse -= cross(rec.points[k].point - O, Pk);
            if (before2.isStatic) au.externalAngularImpulse += cross(rec.points[k].point - O, Pk);
        }
        for (int s = 0; s < 2; ++s)
            if (rec.sides[s].pin) au.externalAngularImpulse += cross(*rec.sides[s].pin - O, rec.sides[s].pinImpulse);
        au.momentumError = (au.momentumAfter - au.momentumBefore - au.externalImpulse).norm();
        au.angularMomentumError =
            std::abs(au.angularMomentumAfter - au.angularMomentumBefore - au.externalAngularImpulse);
        const double pScale = std::max({(before1.isStatic ? 0.0 : before1.mass * before1.velocity.norm()),
                                        (before2.isStatic ? 0.0 : before2.mass * before2.velocity.norm()),
                                        J.norm(), 1e-300});
        double lever = 1e-300;
        for (const Body* x : {&before1, &before2})
            if (!x->isStatic) lever = std::max(lever, (x->position - O).norm() + boundingRadius(x->shape));
        const double lScale = pScale * lever + std::max(std::abs(before1.isStatic ? 0 : before1.inertia * before1.angularVelocity),
                                                        std::abs(before2.isStatic ? 0 : before2.inertia * before2.angularVelocity));
        au.impulseError = 0;  // the solve acts on the carriers' own mass properties (checked by the tests)
        const double eps = 1e-10;
        au.conserved = au.momentumError <= eps * pScale && au.angularMomentumError <= eps * std::max(lScale, 1e-300) &&
                       au.energyLost >= -eps * std::max(au.energyBefore, 1e-300) && au.restitutionError <= 1e-9;
    }

    // A sticking pair's first impact: the two carriers become one (impact_events.hpp).
    void stickCarriers(int ci, int cj, const Manifold& m, double t, bool tie) {
        const int b1 = bodyOf(ci, m.part1), b2 = bodyOf(cj, m.part2);
        StickOutcome out = stickTogether(bodies_[ci], plainBody_[ci], bodies_[cj], plainBody_[cj], b1, b2,
                                         m.points[0].point, m.normal);
        out.rec.time = t;
        out.rec.models = result_.models;
        out.rec.orderDependent = tie;
        result_.collisions.push_back(out.rec);
        const bool stopsDead = out.rec.stick->stopsDead;
        if (stopsDead && !out.replacesBoth) {
            const int mover = bodies_[ci].isStatic ? cj : ci;
            bodies_[mover] = out.merged;
            rest_[mover] = Rest{};
            return;
        }
        // A rope on either side now holds the one body, taken as tied at its combined centre of
        // mass (as textbooks treat a bullet embedded in a hanging block: a point mass M on the
        // rope). A taut rope keeps its length and direction: its anchor moves with the tie by the
        // shift of the centre (a fraction of a mm), so V = P / M stands as the textbook has it and
        // the rope does not jerk on a tilt that is only the shift. A slack one is re-tied at its
        // present distance. A real radial speed left after the stick is the next phase's
        // (updateRopes: a jerk outward, slack inward).
        const Body& roped = bodies_[ci].rope ? bodies_[ci] : bodies_[cj];
        const bool hasRope = roped.rope.has_value();
        const RopeTie rope = hasRope ? *roped.rope : RopeTie{};
        const Vec2 tieBefore = roped.position;
        bodies_[ci] = out.merged;
        if (hasRope && !out.merged.isStatic && !out.merged.pin) {
            RopeTie& tie = bodies_[ci].rope.emplace(rope);
            if (tie.taut) tie.anchor += out.merged.position - tieBefore;
            else tie.length = (out.merged.position - tie.anchor).norm();
        }
        plainBody_[ci] = -1;
        rest_[ci] = Rest{};
        bodies_.erase(bodies_.begin() + cj);
        plainBody_.erase(plainBody_.begin() + cj);
        if (cornerPivot_.size() > size_t(cj)) cornerPivot_.erase(cornerPivot_.begin() + cj);
        if (cornerPivot_.size() > size_t(ci)) cornerPivot_[ci].reset();
        rest_.erase(rest_.begin() + cj);
        nextPair_ = {-1, -1};
    }

    // Phase: stop at the first NaN or infinity, in a body or in a collision just recorded, before
    // it can reach another body. The records that carry it are dropped: nothing non-finite is
    // handed out.
    bool stateIsFinite(double t) {
        std::optional<NonFiniteValue> bad;
        auto& records = result_.collisions;
        for (auto it = records.begin(); it != records.end();) {
            auto inRecord = it->time == t ? firstNonFinite(*it) : std::nullopt;
            if (inRecord && !bad) bad = inRecord;
            it = inRecord ? records.erase(it) : it + 1;
        }
        if (auto inBody = firstNonFinite(bodies_, t)) bad = inBody;
        if (!bad) return true;
        result_.stop = StopReason::NonFinite;
        result_.nonFinite = bad;
        result_.problem = describe(*bad);
        result_.problemBodies = {bad->body, -1};
        return false;
    }

    // The run as far as it was finite: it ends at the last keyframe kept.
    SimulationResult finish() {
        result_.endTime = result_.keyframes.empty() ? 0.0 : result_.keyframes.back().time;
        return std::move(result_);
    }

    Acceleration accelerationOf(int i) const {
        const Body& b = bodies_[i];
        if (b.isStatic || !result_.models.gravity) return {};
        const Vec2 g = settings_.gravity;
        if (rest_[i].support < 0) return {g, 0.0};
        if (rest_[i].pivot) return {pivotAcceleration(b, *rest_[i].pivot, g), 0.0};
        if (rest_[i].corner) return {cornerAcceleration(b, *rest_[i].corner, g), 0.0};
        return restingAcceleration(b, rest_[i].normal, g, settings_.friction, result_.velocityTolerance);
    }

    // Two static bodies never meet, nor do two members of one chain (hinged rods touch at the hinge).
    bool pairMatters(int i, int j) const { return !(bodies_[i].isStatic && bodies_[j].isStatic) && !sameChain(i, j); }

    // Approach slower than this (m/s) is round-off, not a collision: 1e-9 of the pair's own speeds
    // (so a slow pair in a fast scene still collides), and never below 1e-9 of sqrt(g L).
    double pairVelocityTolerance(int i, int j) const {
        auto speed = [&](const Body& b) {
            return b.isStatic ? 0.0 : b.velocity.norm() + std::abs(b.angularVelocity) * boundingRadius(b.shape);
        };
        const double floor = result_.models.gravity ? std::sqrt(settings_.gravity.norm() * result_.sceneSize) : 0.0;
        return 1e-9 * std::max({speed(bodies_[i]), speed(bodies_[j]), floor});
    }

    // Phase: the earliest of every pair's time of impact and every resting body's leaving time.
    double nextEventTime(double t, double end) {
        double best = nextBlowTime();
        const int n = int(bodies_.size());
        for (int i = 0; i < n; ++i) {
            // A pendulum has no closed form: keyframes at most kPivotChunk apart, so the times of
            // impact and stateAt() integrate only that far from one (pinned_motion.hpp).
            if (bodies_[i].pin && result_.models.gravity && !bodies_[i].isStatic) best = std::min(best, t + kPivotChunk);
            if (bodies_[i].chain) best = std::min(best, t + kPivotChunk);  // a chain has no closed form, even without gravity
            if (cornerPivot_.size() > size_t(i) && cornerPivot_[i])
                best = std::min(best, t + cornerPivotEnd(i, std::min(kPivotChunk, end - t)));
            if (bodies_[i].rope && !bodies_[i].isStatic) {
                const double h = std::min(kPivotChunk, end - t);
                if (bodies_[i].rope->taut && result_.models.gravity)
                    best = std::min({best, t + h, t + ropeSlackTime(i, h)});
                else if (!bodies_[i].rope->taut)
                    best = std::min(best, t + ropeTautTime(i, std::min(end, best) - t));
            }
            if (rest_[i].pivot)
                best = std::min(best, t + pivotEnd(bodies_[i], *rest_[i].pivot, settings_.gravity,
                                                   std::min(kPivotChunk, end - t)).dt);
            else if (rest_[i].corner)
                best = std::min(best, t + cornerLiftOffTime(bodies_[i], *rest_[i].corner, settings_.gravity,
                                                            std::min(kPivotChunk, end - t)));
            else if (rest_[i].support >= 0)
                best = std::min({best, t + leaveFaceTime(i), t + slipStopTime(bodies_[i], rest_[i].normal, accelerationOf(i))});
            for (int j = i + 1; j < n; ++j) {
                if (!pairMatters(i, j) || rest_[i].support == j || rest_[j].support == i) continue;
                if (pivotsOn(i, j) || pivotsOn(j, i)) continue;  // rolling over that corner
                const Acceleration ai = accelerationOf(i), aj = accelerationOf(j);
                const double horizon =
                    std::min({end - t, best - t, escapeTime(bodies_[i], ai.linear, bodies_[j], aj.linear)});
                if (!(horizon > 0) && separation(bodies_[i], bodies_[j]) > toi_.tolerance) continue;
                if (auto hit = timeOfImpact(bodies_[i], ai, bodies_[j], aj, std::max(horizon, 0.0), toi_))
                    if (t + *hit < best) best = t + *hit, nextPair_ = {i, j};
            }
        }
        return best;
    }

    // Half-length of the support's face with normal n, and where body i's centre is along it
    // (from the face's middle).
    std::pair<double, double> facePosition(int i, int support, const Vec2& n) const {
        const Body& s = bodies_[support];
        const Vec2 tangent = perp(n);
        if (const auto* poly = std::get_if<Polygon>(&s.shape)) {
            // A polygon's face is not centred on its centroid: edge k runs from v_k to v_k+1 along +tangent.
            const Vec2 t = rotate(tangent, -s.angle);
            const int k = poly->faceAlong(rotate(n, -s.angle));
            const double lo = poly->vertices()[k].dot(t), hi = poly->vertices()[(k + 1) % poly->count()].dot(t);
            return {0.5 * (hi - lo), (bodies_[i].position - s.position).dot(tangent) - 0.5 * (lo + hi)};
        }
        return {std::get<Box>(s.shape).reachAlong(rotate(tangent, -s.angle)), (bodies_[i].position - s.position).dot(tangent)};
    }

    // A body can rest on a face only while its centre is over it (or at its end, moving back).
    bool withinFace(int i, int support, const Vec2& n) const {
        const auto [half, s0] = facePosition(i, support, n);
        if (std::abs(s0) < half) return true;
        const double v = bodies_[i].velocity.dot(perp(n));
        return std::abs(s0) == half && s0 * v < 0;
    }

    // When the centre of a resting body passes the end of its supporting face.
    double leaveFaceTime(int i) const {
        const Rest& r = rest_[i];
        const Vec2 tangent = perp(r.normal);
        const auto [half, s0] = facePosition(i, r.support, r.normal);
        const Body& b = bodies_[i];
        const double v = b.velocity.dot(tangent), a = accelerationOf(i).linear.dot(tangent);
        double first = kInf;
        for (double bound : {-half, half}) {
            // a t^2/2 + v t + (s0 - bound) = 0, smallest positive root.
            const double c = s0 - bound;
            if (a == 0) {
                if (v != 0 && -c / v > 0) first = std::min(first, -c / v);
                continue;
            }
            const double disc = v * v - 2.0 * a * c;
            if (disc < 0) continue;
            const double q = -(v + std::copysign(std::sqrt(disc), v));
            for (double root : {q / a, q != 0 ? 2.0 * c / q : kInf})
                if (root > 0) first = std::min(first, root);
        }
        return first;
    }

    void advanceAll(double dt) {
        for (int ch = 0; ch < int(chains_.size()); ++ch) {
            const HingedChain moved = advancedChain(chainNow(ch), dt);
            for (size_t m = 0; m < chains_[ch].carriers.size(); ++m) bodies_[chains_[ch].carriers[m]] = moved.members[m];
        }
        for (size_t i = 0; i < bodies_.size(); ++i)
            if (chainOf_.empty() || chainOf_[i] < 0) bodies_[i] = rest_[i].pivot    ? advancedOnPivot(bodies_[i], *rest_[i].pivot, settings_.gravity, dt)
                         : rest_[i].corner ? advancedOverCorner(bodies_[i], *rest_[i].corner, settings_.gravity, dt)
                                           : advanced(bodies_[i], accelerationOf(int(i)), dt);
        refreshChains();
    }

    // Largest approach speed over the manifold's points (> 0: approaching).
    double approachSpeed(int i, int j, const Manifold& m) const {
        const auto vn = normalSpeeds(i, j, m);
        return m.pointCount == 2 ? std::max(vn[0], vn[1]) : vn[0];
    }

    // Is this contact of `mover` on a flat face of static `support`, with gravity pressing it on?
    // Returns the face normal (out of the support).
    std::optional<Vec2> supportFace(int mover, int support, const Manifold& m, bool supportIsBody1) const {
        if (!result_.models.gravity || !bodies_[support].isStatic || bodies_[mover].isStatic) return std::nullopt;
        const bool faceOfSupport = supportIsBody1 ? m.faceNormalOfBody1 : m.faceNormalOfBody2;
        if (!faceOfSupport) return std::nullopt;
        const Vec2 n = supportIsBody1 ? m.normal : Vec2(-m.normal);
        if (!(settings_.gravity.dot(n) < 0)) return std::nullopt;
        return n;
    }

    // Flat on the face: a ball (its normal passes through the centre) or a box face on the face.
    bool isFlat(int mover, const Manifold& m) const { return isCircle(bodies_[mover].shape) || m.pointCount == 2; }

    // The pivot of box or polygon `mover` on its corner nearest `point`, on the face of `support`
    // with normal n.
    PivotContact pivotFor(int mover, int support, const Vec2& point, const Vec2& n) const {
        const Body& b = bodies_[mover];
        PivotContact p;
        p.normal = n;
        double best = INFINITY;
        for (const Vec2& c : cornersOf(b.shape)) {
            const double d = (b.toWorld(c) - point).norm();
            if (d < best) best = d, p.localCorner = c;
        }
        // The support's face line, from its own geometry: N . x = N . centre + half-extent along N.
        const Body& s = bodies_[support];
        p.faceOffset = s.position.dot(n) + reachAlong(s.shape, rotate(n, -s.angle));
        return p;
    }

    // Normal velocity of each contact point (> 0 approaching), body order as in the manifold.
    std::array<double, 2> normalSpeeds(int i, int j, const Manifold& m) const {
        std::array<double, 2> out{0, 0};
        for (int k = 0; k < m.pointCount; ++k) {
            PointTrace pt;
            pt.point = m.points[k].point;
            measurePoint(pt, bodies_[i], bodies_[j], m.normal, true);
            out[k] = pt.vn;
        }
        return out;
    }

    // Phase: resolve every approaching contact at this instant (see simulate() in world.hpp).
    void resolveContactsAt(double t) {
        const int limit = 10000 * std::max(1, int(bodies_.size()));
        for (int iter = 0;; ++iter) {
            if (iter > limit) return stall(t, "simultaneous collisions did not finish");
            const int n = int(bodies_.size());  // a sticking impact makes two carriers one
            int bi = -1, bj = -1;
            double bestSpeed = 0;
            Manifold best;
            std::vector<std::array<double, 3>> approaching;  // (i, j, speed)
            for (int i = 0; i < n; ++i)
                for (int j = i + 1; j < n; ++j) {
                    if (!pairMatters(i, j)) continue;
                    if (plain_) {
                        const Manifold m = collide(bodies_[i], bodies_[j], toi_.tolerance);
                        if (m.pointCount == 0 || m.separation > toi_.tolerance) continue;
                        const double speed = approachSpeed(i, j, m);
                        if (!(speed > pairVelocityTolerance(i, j))) continue;
                        approaching.push_back({double(i), double(j), speed});
                        if (speed > bestSpeed) bestSpeed = speed, bi = i, bj = j, best = m;
                        continue;
                    }
                    // Compounds: each touching part pair is a contact of its own.
                    for (const Manifold& m : touchingPartManifolds(bodies_[i], bodies_[j], toi_.tolerance)) {
                        const double speed = approachSpeed(i, j, m);
                        if (!(speed > pairVelocityTolerance(i, j))) continue;
                        approaching.push_back({double(i), double(j), speed});
                        if (speed > bestSpeed) bestSpeed = speed, bi = i, bj = j, best = m;
                    }
                }
            if (bi < 0) return;
            // A wheel turning on a step's edge meets something else (it swung back onto the
            // floor): the edge can only push, so the wheel meets it free, and the edge's own
            // contact is judged afresh after that.
            if (releasePivotAgainst(bi, bj) || releasePivotAgainst(bj, bi)) continue;
            // A tie with a contact that shares a body: which goes first is the lesson's order.
            bool tie = false;
            for (const auto& [i, j, speed] : approaching) {
                const bool same = int(i) == bi && int(j) == bj;
                const bool shares = int(i) == bi || int(i) == bj || int(j) == bi || int(j) == bj;
                if (!same && shares && speed >= bestSpeed * (1 - 1e-9)) tie = true;
            }
            const int body1 = plain_ ? bi : bodyOf(bi, best.part1), body2 = plain_ ? bj : bodyOf(bj, best.part2);
            if (const PairRule* rule = pairRule(settings_, body1, body2); rule && rule->stick) {
                stickCarriers(bi, bj, best, t, tie);
                continue;
            }
            ResponseSettings rs;
            rs.restitution = pairRestitution(settings_, body1, body2);
            rs.friction = pairFriction(settings_, body1, body2);
            rs.models = result_.models;
            // A rebound that would not rise above the touching tolerance is resting contact.
            const bool staticFirst = bodies_[bi].isStatic;
            const int mover = staticFirst ? bj : bi, support = staticFirst ? bi : bj;
            const bool restable = plainCarrier(mover) && plainCarrier(support);
            if (auto face = restable ? supportFace(mover, support, best, staticFirst) : std::nullopt) {
                // How hard the contact point is pressed back onto the face in free flight: gravity,
                // less the centripetal pull of a spinning box's corner (a_corner = g - w^2 r).
                double press = -settings_.gravity.dot(*face);
                if (!isFlat(mover, best)) {
                    const Vec2 r = best.points[0].point - bodies_[mover].position;
                    const double w = bodies_[mover].angularVelocity;
                    press += w * w * r.dot(*face);
                }
                const double rebound = rs.restitution * bestSpeed;
                rs.restingContact = press > 0 && rebound * rebound / (2.0 * press) <= toi_.tolerance;
            }
            if (bodies_[bi].chain || bodies_[bj].chain) {
                resolveChainImpact(bi, bj, best, rs, t, tie);
                if (result_.stop == StopReason::Stalled) return;
                continue;
            }
            if (!(plainCarrier(bi) && plainCarrier(bj))) {
                const Body before1 = bodies_[bi], before2 = bodies_[bj];
                Body p1 = impactProxy(bodies_[bi]), p2 = impactProxy(bodies_[bj]);
                CollisionRecord rec = resolveCollision(p1, p2, best, rs);
                takeFromProxy(bodies_[bi], p1);
                takeFromProxy(bodies_[bj], p2);
                describeCarrierImpact(rec, bi, bj, best, before1, before2);
                rec.time = t;
                rec.orderDependent = tie;
                rest_[bi] = Rest{}, rest_[bj] = Rest{};
                result_.collisions.push_back(rec);
                continue;
            }
            CollisionRecord rec = resolveCollision(bodies_[bi], bodies_[bj], best, rs);
            rec.time = t;
            rec.body1 = body1;
            rec.body2 = body2;
            rec.orderDependent = tie;
            result_.collisions.push_back(rec);
        }
    }

    // Phase: which bodies rest on a static face (touching, not moving along its normal,
    // pressed on by gravity), and which have left theirs.
    void updateRests() {
        if (!result_.models.gravity) return;
        const int n = int(bodies_.size());
        for (int i = 0; i < n; ++i) {
            rest_[i] = Rest{};
            if (bodies_[i].isStatic || !plainCarrier(i)) continue;
            for (int s = 0; s < n; ++s) {
                if (!bodies_[s].isStatic || !plainCarrier(s)) continue;
                const bool supportIsBody1 = s < i;
                const Body& b1 = bodies_[std::min(i, s)];
                const Body& b2 = bodies_[std::max(i, s)];
                const Manifold m = collide(b1, b2, toi_.tolerance);
                if (m.pointCount == 0 || m.separation > toi_.tolerance) continue;
                if (tryCornerPivot(i, s, m)) break;
                if (tryCornerRoll(i, s, m)) break;
                const auto face = supportFace(i, s, m, supportIsBody1);
                if (!face) continue;
                const auto vn = normalSpeeds(std::min(i, s), std::max(i, s), m);
                const double tol = result_.velocityTolerance;
                int still = 0, stillPoint = -1;
                for (int k = 0; k < m.pointCount; ++k)
                    if (std::abs(vn[k]) <= tol) ++still, stillPoint = k;
                if (isFlat(i, m) && still == m.pointCount && withinFace(i, s, *face)) {
                    settle(i, s, *face, m.separation);
                    break;
                }
                // A box with one corner held on the face (the other point, if any, leaving it):
                // it pivots there while the face pushes (force > 0).
                if (isCircle(bodies_[i].shape) || still != 1) continue;
                if (m.pointCount == 2 && !(vn[1 - stillPoint] < -tol)) continue;
                // Only a corner of the moving box can pivot on the face (not the support's corner).
                const ContactFeature ownCorner = supportIsBody1 ? ContactFeature::CornerOfBody2 : ContactFeature::CornerOfBody1;
                if (m.points[stillPoint].feature != ownCorner) continue;
                const PivotContact pivot = pivotFor(i, s, m.points[stillPoint].point, *face);
                if (pivotForce(bodies_[i], pivot, settings_.gravity) <= 0) continue;
                const Body placed = placedOnPivot(bodies_[i], pivot);
                // Placing it must only remove round-off, never change the motion.
                if ((placed.velocity - bodies_[i].velocity).norm() > 10 * tol) continue;
                bodies_[i] = placed;
                rest_[i] = Rest{s, *face, pivot, std::nullopt};
                break;
            }
        }
    }

    // A ball on a static box's or polygon's corner, moving along it (not into or away from it),
    // pressed on by gravity: it goes over the corner (corner_roll.hpp). Friction is not modelled there.
    bool tryCornerRoll(int i, int s, const Manifold& m) {
        if (!isCircle(bodies_[i].shape) || isCircle(bodies_[s].shape) || settings_.friction > 0) return false;
        const Body& ball = bodies_[i];
        const double r = std::get<Circle>(ball.shape).radius;
        for (const Vec2& local : cornersOf(bodies_[s].shape)) {
            const Vec2 corner = bodies_[s].toWorld(local);
            const Vec2 d = ball.position - corner;
            if (std::abs(d.norm() - r) > toi_.tolerance) continue;  // this corner is not the contact
            const CornerContact c{corner, r};
            const Vec2 er = d / d.norm();
            if (std::abs(ball.velocity.dot(er)) > result_.velocityTolerance) return false;
            if (cornerForce(ball, c, settings_.gravity) <= 0) return false;
            // Over the corner only once the centre is beyond the face (else it rests on the face).
            if (m.points[0].feature != ContactFeature::CircleOnCorner && withinFaceOf(i, s)) return false;
            Body placed = ball;
            placed.position = corner + r * er;
            placed.velocity -= placed.velocity.dot(er) * er;
            rest_[i] = Rest{s, er, std::nullopt, c};
            bodies_[i] = placed;
            return true;
        }
        return false;
    }

    // Is the ball's centre strictly over one of the support's faces (then it rests on that face)?
    bool withinFaceOf(int i, int s) const {
        const Vec2 local = rotate(bodies_[i].position - bodies_[s].position, -bodies_[s].angle);
        if (const auto* poly = std::get_if<Polygon>(&bodies_[s].shape)) {
            // Outside edge k's line and between its ends.
            const auto& v = poly->vertices();
            for (int k = 0; k < poly->count(); ++k) {
                const Vec2 a = v[k], edge = v[(k + 1) % poly->count()] - a;
                const double along = (local - a).dot(edge);
                if ((local - a).dot(poly->normals()[k]) >= 0 && along > 0 && along < edge.squaredNorm()) return true;
            }
            return false;
        }
        const Vec2 h = std::get<Box>(bodies_[s].shape).halfExtents();
        return std::abs(local.x()) < h.x() || std::abs(local.y()) < h.y();
    }

    // Put a body exactly into resting contact: no normal velocity, no spin for a flat box,
    // and no gap (the correction is below the touching tolerance).
    void settle(int i, int support, const Vec2& n, double gap) {
        Body& b = bodies_[i];
        b.velocity -= b.velocity.dot(n) * n;
        if (!isCircle(b.shape)) b.angularVelocity = 0.0;
        b.position -= gap * n;
        b = withoutResidualSlip(b, n, settings_.gravity, settings_.friction, result_.velocityTolerance);
        rest_[i] = Rest{support, n, std::nullopt, std::nullopt};
    }

    void pushKeyframe(double t) {
        Keyframe k;
        k.time = t;
        if (plain_) {
            k.bodies = bodies_;
            for (size_t i = 0; i < bodies_.size(); ++i) {
                k.accel.push_back(accelerationOf(int(i)));
                k.restingOn.push_back(rest_[i].support);
            }
        } else {
            // The lesson's bodies for every reader; the carriers for stateAt (world.hpp).
            k.carriers = bodies_;
            k.plainBody = plainBody_;
            k.bodies = expandCarriers(bodies_, plainBody_, bodyCount_);
            k.accel.assign(bodyCount_, Acceleration{});
            k.restingOn.assign(bodyCount_, -1);
            for (int c = 0; c < int(bodies_.size()); ++c) {
                const Acceleration a = accelerationOf(c);
                k.carrierAccel.push_back(a);
                if (plainBody_[c] >= 0) {
                    k.accel[plainBody_[c]] = a;
                    k.restingOn[plainBody_[c]] = rest_[c].support >= 0 ? plainBody_[rest_[c].support] : -1;
                } else {
                    for (const Part& p : std::get<Compound>(bodies_[c].shape).parts) k.accel[p.body] = a;
                }
            }
        }
        result_.keyframes.push_back(std::move(k));
    }

    void stall(double t, const std::string& what) {
        result_.stop = StopReason::Stalled;
        result_.problem = what + " at t = " + std::to_string(t) + " s";
    }

    std::vector<Body> bodies_;
    WorldSettings settings_;
    std::vector<Rest> rest_;
    ToiSettings toi_;
    SimulationResult result_;
    std::array<int, 2> nextPair_{-1, -1};  // the pair whose time of impact came first
    int bodyCount_ = 0;
    // plain_: no welds, pins or sticking, so bodies_ are the lesson's bodies, as they always were.
    // Otherwise bodies_ are carriers (carrier.hpp) and plainBody_[c] is carrier c's lesson body
    // (-1 for a compound).
    bool plain_ = true;
    std::vector<int> plainBody_;
    std::vector<Blow> blows_;  // by time, stable
    std::vector<std::optional<CornerPivot>> cornerPivot_;  // per carrier: rolling over a corner
    std::vector<ChainLink> chains_;
    std::vector<int> chainOf_;  // per carrier: its chain, or -1 (empty without chains)
    Vec2 chainGravity_ = Vec2::Zero();
    size_t nextBlow_ = 0;
};

}  // namespace

SimulationResult simulate(const std::vector<Body>& bodies, const WorldSettings& settings) {
    return EventSimulation(bodies, settings).run();
}

namespace {
// The last keyframe at or before t (the first for t before it); the result has keyframes.
const Keyframe& keyframeAt(const std::vector<Keyframe>& ks, double t) {
    auto it = std::upper_bound(ks.begin(), ks.end(), t, [](double x, const Keyframe& k) { return x < k.time; });
    return (it == ks.begin()) ? ks.front() : *std::prev(it);
}
}  // namespace

std::vector<Body> stateAt(const SimulationResult& result, double t) {
    const auto& ks = result.keyframes;
    if (ks.empty()) return {};
    const Keyframe& k = keyframeAt(ks, t);
    if (!k.carriers.empty()) {
        std::vector<Body> carriers;
        for (size_t c = 0; c < k.carriers.size(); ++c) carriers.push_back(advanced(k.carriers[c], k.carrierAccel[c], t - k.time));
        return expandCarriers(carriers, k.plainBody, int(k.bodies.size()));
    }
    std::vector<Body> out;
    for (size_t i = 0; i < k.bodies.size(); ++i) out.push_back(advanced(k.bodies[i], k.accel[i], t - k.time));
    return out;
}

std::vector<double> ropeTensionsAt(const SimulationResult& result, double t, size_t jointCount) {
    std::vector<double> out(jointCount, std::numeric_limits<double>::quiet_NaN());
    if (result.keyframes.empty()) return out;
    const Keyframe& k = keyframeAt(result.keyframes, t);
    for (size_t c = 0; c < k.carriers.size(); ++c) {
        const RopeTie* rope = k.carriers[c].rope ? &*k.carriers[c].rope : nullptr;
        if (!rope || rope->joint < 0 || size_t(rope->joint) >= jointCount) continue;
        if (!rope->taut) {
            out[size_t(rope->joint)] = 0.0;
            continue;
        }
        const Body now = advanced(k.carriers[c], k.carrierAccel[c], t - k.time);
        out[size_t(rope->joint)] = ropeTension(now, k.carrierAccel[c].linear);
    }
    return out;
}

}  // namespace impulse
