#include "json_report.hpp"

#include <cmath>

namespace impulse {
namespace {

using json = nlohmann::ordered_json;

// -0.0 prints as "-0.0" in JSON; the sign of a zero carries no meaning here.
double clean(double x) { return x == 0 ? 0.0 : x; }
json pair(const Vec2& v) { return json::array({clean(v.x()), clean(v.y())}); }

const char* stopName(StopReason r) {
    switch (r) {
        case StopReason::FirstCollision: return "first_collision";
        case StopReason::Duration: return "duration";
        case StopReason::NoMoreCollisions: return "no_more_collisions";
        case StopReason::Stalled: return "stalled";
        case StopReason::TooManyEvents: return "too_many_events";
        case StopReason::NonFinite: return "non_finite";
    }
    return "";
}

const char* featureName(ContactFeature f) {
    switch (f) {
        case ContactFeature::CircleCircle: return "circle_circle";
        case ContactFeature::CircleOnFace: return "circle_on_face";
        case ContactFeature::CircleOnCorner: return "circle_on_corner";
        case ContactFeature::CornerOfBody1: return "corner_of_body1";
        case ContactFeature::CornerOfBody2: return "corner_of_body2";
    }
    return "";
}

json states(const Lesson& lesson, const CollisionRecord& c, const std::array<BodyState, 2>& s) {
    json out = json::array();
    for (int k = 0; k < (c.kind == RecordKind::Collision ? 2 : 1); ++k)
        out.push_back({{"name", lesson.names[k == 0 ? c.body1 : c.body2]},
                       {"velocity", pair(s[k].velocity)},
                       {"angular_velocity", s[k].angularVelocity}});
    return out;
}

json contact(const PointTrace& p, bool rotation) {
    json j = {{"point", pair(p.point)}, {"feature", featureName(p.feature)}};
    if (rotation) j["r1"] = pair(p.r1), j["r2"] = pair(p.r2);
    j["vp1"] = pair(p.vp1);
    j["vp2"] = pair(p.vp2);
    j["vn"] = p.vn;
    j["vt"] = p.vt;
    j["numerator"] = p.numerator;
    j["inv_mass1"] = p.invMass1;
    j["inv_mass2"] = p.invMass2;
    if (rotation) j["angular1"] = p.angular1, j["angular2"] = p.angular2;
    j["denominator"] = p.denominator;
    j["j"] = p.j;
    j["jt"] = p.jt;
    j["vn_after"] = p.vnAfter;
    j["vt_after"] = p.vtAfter;
    j["measured_restitution"] = p.measuredRestitution;
    return j;
}

const char* jointTypeName(JointType t) {
    switch (t) {
        case JointType::Weld: return "weld";
        case JointType::Pin: return "pin";
        case JointType::Rope: return "rope";
    }
    return "";
}

// The joints, pairs and blows as the lesson gave them (SI, world points at t = 0).
void addLinks(json& out, const Lesson& lesson) {
    const auto& st = lesson.settings;
    const auto name = [&](int i) { return i < 0 ? json(nullptr) : json(lesson.names[i]); };
    json joints = json::array();
    for (const Joint& jt : st.joints) {
        json j = {{"type", jointTypeName(jt.type)}};
        j["bodies"] = jt.body2 == kWorld ? json::array({name(jt.body1)}) : json::array({name(jt.body1), name(jt.body2)});
        if (jt.type != JointType::Weld) j["at"] = pair(jt.at);
        if (jt.type == JointType::Rope) j["anchor"] = pair(jt.anchor), j["length"] = jt.length;
        joints.push_back(j);
    }
    out["joints"] = joints;
    json pairs = json::array();
    for (const PairRule& p : st.pairs) {
        json j = {{"bodies", {name(p.body1), name(p.body2)}}};
        j["restitution"] = p.restitution ? json(*p.restitution) : json(nullptr);
        j["friction"] = p.friction ? json(*p.friction) : json(nullptr);
        j["stick"] = p.stick;
        pairs.push_back(j);
    }
    out["pairs"] = pairs;
    json blows = json::array();
    for (const Blow& b : st.blows)
        blows.push_back({{"body", name(b.body)},
                         {"impulse", pair(b.impulse)},
                         {"at", std::isfinite(b.at.x()) ? pair(b.at) : json(nullptr)},
                         {"time", b.time}});
    out["blows"] = blows;
}

// A side that is more than one body alone: welded parts, or turning about a pin.
json side(const Lesson& lesson, const SideTrace& s) {
    json parts = json::array();
    for (const PartTrace& p : s.parts)
        parts.push_back({{"name", lesson.names[p.body]}, {"mass", p.mass}, {"inertia", p.inertia}, {"centre", pair(p.centre)}});
    json j = {{"bodies", parts}, {"mass", s.mass}, {"centre", pair(s.centre)}, {"inertia", s.inertia}};
    if (s.pin) j["pin"] = pair(*s.pin), j["pin_inertia"] = s.pinInertia, j["pin_impulse"] = pair(s.pinImpulse);
    if (s.chain) {
        // A hinged chain: every member before and after, every pin's reaction, K at the contact.
        const ChainTrace& c = *s.chain;
        json members = json::array(), hinges = json::array();
        for (const ChainMemberTrace& m : c.members)
            members.push_back({{"name", lesson.names[m.body]},
                               {"velocity_before", pair(m.before.velocity)},
                               {"angular_velocity_before", m.before.angularVelocity},
                               {"velocity_after", pair(m.after.velocity)},
                               {"angular_velocity_after", m.after.angularVelocity},
                               {"impulse", pair(m.impulse)},
                               {"angular_impulse", m.angularImpulse}});
        for (const HingeTrace& h : c.hinges)
            hinges.push_back({{"joint", h.joint + 1},
                              {"body1", lesson.names[h.body1]},
                              {"body2", h.body2 < 0 ? json(nullptr) : json(lesson.names[h.body2])},
                              {"point", pair(h.point)},
                              {"impulse", pair(h.impulse)}});
        j["chain"] = {{"members", members},
                      {"pins", hinges},
                      {"struck", lesson.names[c.members.at(size_t(c.struck)).body]},
                      {"inverse_mass", {{c.inverseMass[0][0], c.inverseMass[0][1]}, {c.inverseMass[1][0], c.inverseMass[1][1]}}},
                      {"normal_inverse_mass", c.normalInverseMass},
                      {"angular_momentum_before", c.angularMomentumBefore},
                      {"angular_momentum_after", c.angularMomentumAfter}};
    }
    return j;
}

bool plainSide(const SideTrace& s) { return s.parts.size() <= 1 && !s.pin && !s.chain; }

}  // namespace

nlohmann::ordered_json jsonReport(const Lesson& lesson, const SimulationResult& r) {
    json out;
    out["title"] = lesson.title;
    out["question"] = lesson.question;
    out["restitution"] = lesson.settings.restitution;
    if (!lesson.settings.bodyRestitution.empty()) {
        // Each body's own e (null: the lesson's), and how a pair's e follows from them.
        json own = json::array();
        for (const auto& e : lesson.settings.bodyRestitution) own.push_back(e ? json(*e) : json(nullptr));
        out["body_restitution"] = own;
        out["restitution_rule"] = restitutionRuleFormula(lesson.settings.restitutionRule);
    }
    out["models"] = {{"gravity", r.models.gravity},
                     {"rotation", r.models.rotation},
                     {"friction", r.models.friction},
                     {"static_bodies", r.models.staticBodies}};
    addLinks(out, lesson);
    out["stop"] = stopName(r.stop);
    out["end_time"] = r.endTime;
    json cs = json::array();
    for (const CollisionRecord& c : r.collisions) {
        json j;
        j["kind"] = c.kind == RecordKind::Blow ? "blow" : c.kind == RecordKind::RopeJerk ? "rope" : "collision";
        j["time"] = c.time;
        if (c.kind != RecordKind::Collision) {
            j["bodies"] = json::array({lesson.names[c.body1]});
            if (c.kind == RecordKind::Blow) {
                j["blow_impulse"] = pair(c.blowImpulse);
                j["blow_point"] = pair(c.blowPoint);
            } else {
                j["normal"] = pair(c.normal);
                j["impulse"] = c.impulse;
                j["restitution"] = c.restitution;
            }
            j["before"] = states(lesson, c, c.before);
            j["after"] = states(lesson, c, c.after);
            if (!plainSide(c.sides[0])) j["sides"] = json::array({side(lesson, c.sides[0])});
            j["energy_before"] = c.audit.energyBefore;
            j["energy_after"] = c.audit.energyAfter;
            cs.push_back(j);
            continue;
        }
        j["bodies"] = {lesson.names[c.body1], lesson.names[c.body2]};
        if (c.stick) {
            const StickTrace& st = *c.stick;
            j["stick"] = true;
            j["stuck"] = {{"reference", pair(st.reference)},
                          {"momentum", pair(st.momentum)},
                          {"angular_momentum", st.angularMomentum},
                          {"combined", side(lesson, st.combined)},
                          {"velocity", pair(st.velocity)},
                          {"angular_velocity", st.angularVelocity},
                          {"impulse", pair(st.impulse)},
                          {"stops_dead", st.stopsDead}};
        }
        if (!plainSide(c.sides[0]) || !plainSide(c.sides[1]))
            j["sides"] = json::array({side(lesson, c.sides[0]), side(lesson, c.sides[1])});
        j["point"] = pair(c.impulseCentre);
        j["normal"] = pair(c.normal);
        j["tangent"] = pair(c.tangent);
        j["impulse"] = c.impulse;
        j["restitution"] = c.restitution;
        j["resting_contact"] = c.restingContact;
        j["order_dependent"] = c.orderDependent;
        j["before"] = states(lesson, c, c.before);
        j["after"] = states(lesson, c, c.after);
        json pts = json::array();
        for (int k = 0; k < c.pointCount; ++k) pts.push_back(contact(c.points[k], c.models.rotation));
        j["contacts"] = pts;
        if (c.friction)
            j["friction"] = {{"mu", c.friction->mu},
                             {"sticking", c.friction->sticking},
                             {"sticking_impulse", c.friction->stickingImpulse},
                             {"limit", c.friction->limit},
                             {"energy_capped", c.friction->energyCapped},
                             {"converged", c.friction->converged}};
        if (c.localFrame) {
            const auto& f = *c.localFrame;
            j["local_frame"] = {{"v1n", f.v1n}, {"v1p", f.v1p}, {"v2n", f.v2n}, {"v2p", f.v2p},
                                {"v1n_after", f.v1nAfter}, {"v1p_after", f.v1pAfter},
                                {"v2n_after", f.v2nAfter}, {"v2p_after", f.v2pAfter},
                                {"v1_after", pair(f.v1After)}, {"v2_after", pair(f.v2After)},
                                {"max_difference", f.maxDifference}};
        }
        const auto& a = c.audit;
        j["audit"] = {{"reference_point", pair(a.referencePoint)},
                      {"momentum_before", pair(a.momentumBefore)},
                      {"momentum_after", pair(a.momentumAfter)},
                      {"external_impulse", pair(a.externalImpulse)},
                      {"angular_momentum_before", a.angularMomentumBefore},
                      {"angular_momentum_after", a.angularMomentumAfter},
                      {"energy_before", a.energyBefore},
                      {"energy_after", a.energyAfter},
                      {"energy_lost", a.energyLost},
                      {"conserved", a.conserved}};
        cs.push_back(j);
    }
    out["collisions"] = cs;
    json ropes = json::array();
    for (const RopeEvent& e : r.ropeEvents)
        ropes.push_back({{"time", e.time}, {"joint", e.joint + 1}, {"body", lesson.names[e.body]}, {"taut", e.taut}});
    out["rope_events"] = ropes;
    json fin = json::array();
    const Keyframe& last = r.keyframes.back();
    for (size_t i = 0; i < last.bodies.size(); ++i)
        fin.push_back({{"name", lesson.names[i]},
                       {"position", pair(last.bodies[i].position)},
                       {"angle", last.bodies[i].angle},
                       {"velocity", pair(last.bodies[i].velocity)},
                       {"angular_velocity", last.bodies[i].angularVelocity}});
    out["final"] = fin;
    return out;
}

nlohmann::ordered_json findJson(const FindAnswer& a) {
    const FindQuestion& q = a.question;
    const auto unknown = [&](double x) { return clean(findUnknownShown(q.unknown.kind, x)); };
    const auto target = [&](double x) { return clean(findTargetShown(q.target.kind, x)); };
    json j;
    j["unknown"] = q.unknown.text;
    j["value"] = unknown(a.value);
    j["unit"] = findUnknownUnit(q.unknown.kind);
    j["target"] = q.target.text;
    j[q.atLeast ? "at_least" : "equals"] = target(q.value);
    j["reached"] = target(a.reached);
    j["target_unit"] = findTargetUnit(q.target.kind);
    j["between"] = {unknown(q.lo), unknown(q.hi)};
    j["evaluations"] = a.evaluations;
    return j;
}

}  // namespace impulse
