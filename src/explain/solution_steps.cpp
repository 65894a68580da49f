#include "solution_steps.hpp"

#include <cmath>

#include "body_data.hpp"
#include "chain_balance.hpp"
#include "format.hpp"

namespace impulse {
namespace {

std::string shapeText(const Body& b) {
    if (const auto* c = std::get_if<Circle>(&b.shape)) return "circle, radius " + num(c->radius, "m");
    if (const auto* p = std::get_if<Polygon>(&b.shape)) return "polygon of " + std::to_string(p->count()) + " vertices";
    if (const auto* x = std::get_if<Box>(&b.shape)) return "box " + num(x->width) + " x " + num(x->height) + " m";
    return "compound body";
}

std::string degrees(double radians) { return num(degreesInRange(radians)) + " deg"; }

class SolutionWriter {
public:
    SolutionWriter(const Lesson& lesson, const SimulationResult& result) : lesson_(lesson), result_(result) {}

    std::vector<SolutionStep> write() {
        problem();
        for (size_t k = 0; k < result_.collisions.size(); ++k) {
            const CollisionRecord& c = result_.collisions[k];
            record_ = int(k);
            if (c.kind == RecordKind::Blow) blow(k);
            else if (c.kind == RecordKind::RopeJerk) ropeJerk(k);
            else collision(k);
        }
        record_ = SolutionStep::kNoRecord;
        ropeEvents();
        if (result_.collisions.size() > 1) summary();
        return std::move(steps_);
    }

private:
    SolutionStep& step(const std::string& title) {
        steps_.push_back({title, {}, record_});
        return steps_.back();
    }

    void problem() {
        SolutionStep& s = step(lesson_.title);
        if (!lesson_.question.empty()) s.lines.push_back(lesson_.question);
        s.lines.push_back("Data:");
        for (size_t i = 0; i < lesson_.bodies.size(); ++i) {
            const Body& b = lesson_.bodies[i];
            std::string line = "  " + lesson_.names[i] + ": " + shapeText(b);
            if (b.isStatic) line += ", static (infinite mass, never moves)";
            else {
                line += ", m = " + num(b.mass, "kg");
                if (result_.models.rotation) line += ", I = " + num(b.inertia, "kg m^2");
            }
            line += ", at " + vec(b.position, "m");
            if (b.angle != 0) line += ", turned " + degrees(b.angle);
            if (!b.isStatic) {
                line += ", v = " + vec(b.velocity, "m/s");
                if (result_.models.rotation || b.angularVelocity != 0) line += ", w = " + num(b.angularVelocity, "rad/s");
            }
            if (i < lesson_.ownRestitution.size() && lesson_.ownRestitution[i])
                line += ", own e = " + num(*lesson_.ownRestitution[i]);
            s.lines.push_back(line);
            bodyData(s, i);
        }
        s.lines.push_back("  coefficient of restitution e = " + num(lesson_.settings.restitution) +
                          (lesson_.restitutionGiven ? "" : " (not given: perfectly elastic)"));
        if (!lesson_.settings.bodyRestitution.empty())
            s.lines.push_back(std::string("  a collision in which a body has its own e takes e = ") +
                              restitutionRuleFormula(lesson_.settings.restitutionRule) +
                              " (the lesson's e for a body without one)" +
                              (lesson_.restitutionRuleGiven ? "" : "; rule not given: max, as Box2D"));
        if (result_.models.friction) s.lines.push_back("  coefficient of friction mu = " + num(lesson_.settings.friction));
        if (result_.models.gravity) s.lines.push_back("  gravity g = " + vec(lesson_.settings.gravity, "m/s^2"));
        if (result_.models.rotation) inertiaNote(s);
        links(s);
        std::string models = "Models used: ";
        std::vector<std::string> on;
        if (result_.models.gravity) on.push_back("gravity");
        if (result_.models.rotation) on.push_back("rotation");
        if (result_.models.friction) on.push_back("friction");
        if (result_.models.staticBodies) on.push_back("static bodies");
        // Only what the scene uses: a list of what it does not would send a reader looking for it.
        const WorldSettings& w = lesson_.settings;
        const auto uses = [&](JointType t) {
            for (const Joint& j : w.joints)
                if (j.type == t) return true;
            return false;
        };
        if (uses(JointType::Weld)) on.push_back("welds");
        if (uses(JointType::Pin)) on.push_back("pins");
        if (uses(JointType::Rope)) on.push_back("ropes");
        for (const PairRule& p : w.pairs)
            if (p.stick) {
                on.push_back("sticking");
                break;
            }
        if (!w.blows.empty()) on.push_back("blows");
        models += on.empty() ? "none beyond momentum and restitution" : join(on);
        s.lines.push_back(models + ".");
        if (!result_.models.rotation)
            for (const Body& b : lesson_.bodies)
                if (b.angularVelocity != 0) {
                    s.lines.push_back("  (spin cannot change without friction: it is carried through unchanged)");
                    break;
                }
    }

    // The inertia formulas of the shapes this lesson has (a given `inertia` is stated as given).
    void inertiaNote(SolutionStep& s) const {
        bool box = false, disc = false;
        std::vector<std::string> given;
        for (size_t i = 0; i < lesson_.bodies.size(); ++i) {
            const Body& b = lesson_.bodies[i];
            if (b.isStatic) continue;
            const std::string named = i < lesson_.inertiaNames.size() ? lesson_.inertiaNames[i] : "";
            if (!named.empty() || givenInertia(lesson_, i)) continue;  // shown under the body's line
            if (std::holds_alternative<Box>(b.shape)) box = true;
            else if (std::holds_alternative<Circle>(b.shape)) disc = true;
        }
        std::vector<std::string> f;
        if (box) f.push_back("box inertia I = m (w^2 + h^2) / 12");
        if (disc) f.push_back("disc I = m r^2 / 2");
        for (const std::string& g : given) f.push_back(g);
        if (!f.empty()) {
            std::string line = "  (";
            for (size_t i = 0; i < f.size(); ++i) line += (i ? "; " : "") + f[i];
            s.lines.push_back(line + ")");
        }
    }

    std::string jointName(int i) const { return i == kWorld ? "the fixed world" : name(i); }

    // The lesson's joints, pair rules, blows and rolling bodies, as given.
    void links(SolutionStep& s) const {
        const WorldSettings& w = lesson_.settings;
        for (const Joint& j : w.joints) {
            if (j.type == JointType::Weld)
                s.lines.push_back("  weld: " + name(j.body1) + " and " + jointName(j.body2) + " move as one rigid body");
            else if (j.type == JointType::Pin)
                s.lines.push_back(j.body2 == kWorld ? "  pin: " + name(j.body1) + " turns about a frictionless pin at " + vec(j.at, "m")
                                                    : "  hinge: " + name(j.body1) + " and " + name(j.body2) +
                                                          " are joined by a frictionless pin at " + vec(j.at, "m"));
            else
                s.lines.push_back("  rope: " + name(j.body1) + " tied at " + vec(j.at, "m") + " to " +
                                  (j.body2 == kWorld ? "the fixed anchor " : name(j.body2) + " at ") + vec(j.anchor, "m") +
                                  ", length L = " + num(j.length, "m") + " (inextensible: pulls when taut, slack when not)");
        }
        for (const PairRule& p : w.pairs) {
            std::string line = "  pair " + name(p.body1) + " / " + name(p.body2) + ":";
            if (p.restitution) line += " e = " + num(*p.restitution);
            if (p.friction) line += std::string(p.restitution ? "," : "") + " mu = " + num(*p.friction);
            if (p.stick) line += std::string(p.restitution || p.friction ? "," : "") +
                                 " they stick (perfectly plastic, no slip) at their first impact";
            s.lines.push_back(line);
        }
        for (const Blow& b : w.blows)
            s.lines.push_back("  blow on " + name(b.body) + " at t = " + num(b.time, "s") + ": J = " +
                              vec(b.impulse, "N s") + " at " + vec(b.at, "m"));
        for (size_t i = 0; i < lesson_.rolling.size(); ++i)
            if (lesson_.rolling[i])
                s.lines.push_back("  " + name(int(i)) + " rolls without slipping: w = v / r at the start");
    }

    // A polygon's centroid (where its vertices were moved) and a given inertia, under body i's line.
    void bodyData(SolutionStep& s, size_t i) const {
        if (const auto c = polygonCentroid(lesson_, i)) {
            const std::string moved =
                c->given == Vec2::Zero() ? ", and it is placed at " : ", so they were moved by " + vec(-c->given, "m") + " and it is placed at ";
            s.lines.push_back("    its centre of mass is the centroid of its vertices: " + vec(c->given, "m") +
                              " in the coordinates they were given in" + moved + vec(c->position, "m"));
            s.lines.push_back("    vertices about the centroid, in its own frame (before its angle): " + c->vertices + " m");
        }
        if (const auto I = givenInertia(lesson_, i)) {
            std::string line = "    inertia " + (I->what == "given" ? std::string("given") : "of " + I->what) + ": " + I->formula;
            if (!result_.models.rotation) line += " (not needed here: nothing can make it spin)";
            s.lines.push_back(line);
        } else if (isPolygon(lesson_.bodies[i].shape) && !lesson_.bodies[i].isStatic && result_.models.rotation) {
            s.lines.push_back("    inertia of a uniform plate of this outline (triangles fanned from a vertex, "
                              "moved to the centroid by the parallel-axis theorem): I = " +
                              num(lesson_.bodies[i].inertia, "kg m^2"));
        }
    }

    static std::string join(const std::vector<std::string>& items) {
        std::string out;
        for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
        return out;
    }

    std::string name(int i) const { return i < 0 ? std::string("the fixed world") : lesson_.names[size_t(i)]; }

    // The mass properties of side k of a record: from the record's SideTrace when the solver
    // filled it (welds, pins, a blow), else the lesson's body.
    struct SideView {
        double mass = 0, inertia = 0;
        Vec2 centre = Vec2::Zero();
        bool welded = false, pinned = false, isStatic = false;
        Vec2 pin = Vec2::Zero();
        double pinInertia = 0;
        Vec2 pinImpulse = Vec2::Zero();
    };

    SideView side(const CollisionRecord& c, int k) const {
        SideView v;
        const int body = k == 0 ? c.body1 : c.body2;
        const SideTrace& t = c.sides[size_t(k)];
        if (!t.parts.empty()) {
            v.mass = t.mass;
            v.inertia = t.inertia;
            v.centre = t.centre;
            v.welded = t.welded();
            v.pinned = bool(t.pin);
            if (t.pin) v.pin = *t.pin;
            v.pinInertia = t.pinInertia;
            v.pinImpulse = t.pinImpulse;
            v.isStatic = !std::isfinite(t.mass);
        } else if (body >= 0) {
            const Body& b = lesson_.bodies[size_t(body)];
            v.mass = b.mass;
            v.inertia = b.inertia;
            v.centre = stateAt(result_, c.time)[size_t(body)].position;
            v.isStatic = b.isStatic;
        }
        return v;
    }

    std::string partNames(const SideTrace& t) const {
        std::string out;
        for (size_t i = 0; i < t.parts.size(); ++i) out += (i ? " + " : "") + name(t.parts[i].body);
        return out;
    }

    // A welded side: M = sum m_i, C = sum m_i c_i / M, I_C = sum (I_i + m_i d_i^2) with the
    // numbers (d_i = |c_i - C| from the recorded centres). A pinned side: I_O = I_C + M d^2.
    void massProperties(SolutionStep& s, const SideTrace& t, const std::string& who) const {
        if (t.welded()) {
            std::string m = "  M = ", mc = "  C = (", ic = "  I_C = ", icn = "      = ";
            for (size_t i = 0; i < t.parts.size(); ++i) {
                const PartTrace& p = t.parts[i];
                const std::string sep = i ? " + " : "";
                const double d = (p.centre - t.centre).norm();
                m += sep + num(p.mass);
                mc += sep + num(p.mass) + " x " + vec(p.centre);
                ic += sep + "(I_" + name(p.body) + " + m_" + name(p.body) + " d_" + name(p.body) + "^2)";
                icn += sep + "(" + num(p.inertia) + " + " + num(p.mass) + " x " + num(d) + "^2)";
            }
            s.lines.push_back(who + " is welded (" + partNames(t) +
                              "): one rigid body, its mass, centre and inertia by the parallel-axis theorem:");
            s.lines.push_back(m + " = " + num(t.mass, "kg"));
            s.lines.push_back(mc + ") / " + num(t.mass) + " = " + vec(t.centre, "m"));
            s.lines.push_back(ic + ",  d = |c - C|");
            s.lines.push_back(icn + " = " + num(t.inertia, "kg m^2"));
        }
        if (t.pin) {
            const double d = (t.centre - *t.pin).norm();
            s.lines.push_back(who + " turns about the fixed pin O = " + vec(*t.pin, "m") + ": d = |C - O| = " +
                              num(d, "m"));
            s.lines.push_back("  I_O = I_C + M d^2 = " + num(t.inertia) + " + " + num(t.mass) + " x " + num(d) +
                              "^2 = " + num(t.pinInertia, "kg m^2") + "   (parallel-axis theorem)");
        }
    }

    bool anySideDetail(const CollisionRecord& c) const {
        for (const SideTrace& t : c.sides)
            if (t.welded() || t.pin) return true;
        return false;
    }

    void blow(size_t k) {
        const CollisionRecord& c = result_.collisions[k];
        const std::string tag = result_.collisions.size() > 1 ? "Event " + std::to_string(k + 1) + ": " : "";
        const std::string who = name(c.body1);
        const SideView v = side(c, 0);
        const Vec2 J = c.blowImpulse;
        SolutionStep& s = step(tag + "a blow on " + who);
        s.lines.push_back("At t = " + num(c.time, "s") + ": J = " + vec(J, "N s") + ", acting at P = " + vec(c.blowPoint, "m") + ".");
        massProperties(s, c.sides[0], who);
        s.lines.push_back("Before: v- = " + vec(c.before[0].velocity, "m/s") + ", w- = " +
                          num(c.before[0].angularVelocity, "rad/s"));
        if (v.pinned) {
            // About the pin the reaction has no moment: I_O dw = (P - O) x J.
            const Vec2 r = c.blowPoint - v.pin;
            const double rxJ = cross(r, J);
            s.lines.push_back("Angular impulse about the pin (the pin's reaction has no moment about O):");
            s.lines.push_back("  r = P - O = " + vec(r, "m"));
            s.lines.push_back("  r x J = " + num(r.x()) + " x " + num(J.y()) + " - " + num(r.y()) + " x " + num(J.x()) +
                              " = " + num(rxJ, "N m s"));
            s.lines.push_back("  delta w = I_O^-1 (r x J) = " + num(rxJ) + " / " + num(v.pinInertia) + " = " +
                              num(rxJ / v.pinInertia, "rad/s"));
            s.lines.push_back("  w+ = w- + delta w = " + num(c.after[0].angularVelocity, "rad/s"));
            s.lines.push_back("The centre turns about O: v+ = w+ z x (C - O) = " + vec(c.after[0].velocity, "m/s"));
            s.lines.push_back("The pin's reaction impulse: J_pin = M (v+ - v-) - J = " + vec(v.pinImpulse, "N s"));
        } else {
            const Vec2 r = c.blowPoint - v.centre;
            const double rxJ = cross(r, J);
            s.lines.push_back("delta v = J / M = " + vec(J) + " / " + num(v.mass) + " = " + vec(J / v.mass, "m/s"));
            if (v.welded) weldedCentre(s, c);
            else s.lines.push_back("  v+ = v- + delta v = " + vec(c.after[0].velocity, "m/s"));
            s.lines.push_back("r = P - C = " + vec(c.blowPoint) + " - " + vec(v.centre) + " = " + vec(r, "m"));
            s.lines.push_back("r x J = " + num(r.x()) + " x " + num(J.y()) + " - " + num(r.y()) + " x " + num(J.x()) +
                              " = " + num(rxJ, "N m s"));
            s.lines.push_back("delta w = I^-1 (r x J) = " + num(rxJ) + " / " + num(v.inertia) + " = " +
                              num(rxJ / v.inertia, "rad/s"));
            s.lines.push_back("  w+ = w- + delta w = " + num(c.after[0].angularVelocity, "rad/s"));
        }
        s.lines.push_back("Kinetic energy before " + num(c.audit.energyBefore, "J") + ", after " +
                          num(c.audit.energyAfter, "J") + " (the blow does work " +
                          num(c.audit.energyAfter - c.audit.energyBefore, "J") + ").");
    }

    // A welded side's record holds the struck body's own centre velocity: the combined centre's
    // follows by rigid-body kinematics, V = v + w z x (C - c).
    void weldedCentre(SolutionStep& s, const CollisionRecord& c) const {
        const SideTrace& t = c.sides[0];
        Vec2 own = t.centre;
        for (const PartTrace& p : t.parts)
            if (p.body == c.body1) own = p.centre;
        const Vec2 arm = t.centre - own;
        const Vec2 vBefore = c.before[0].velocity + cross(c.before[0].angularVelocity, arm);
        const Vec2 vAfter = c.after[0].velocity + cross(c.after[0].angularVelocity, arm);
        s.lines.push_back("  the combined centre before: V- = v- + w- z x (C - c) = " + vec(vBefore, "m/s") +
                          "  (c = " + vec(own, "m") + ", " + name(c.body1) + "'s own centre)");
        s.lines.push_back("  V+ = V- + delta v = " + vec(vAfter, "m/s"));
        s.lines.push_back("  " + name(c.body1) + "'s own centre after: v+ = V+ + w+ z x (c - C) = " +
                          vec(c.after[0].velocity, "m/s") + "  (w+ below)");
    }

    void ropeJerk(size_t k) {
        const CollisionRecord& c = result_.collisions[k];
        const std::string tag = result_.collisions.size() > 1 ? "Event " + std::to_string(k + 1) + ": " : "";
        if (c.body2 >= 0) return ropeJerkBetween(c, tag);
        const std::string who = name(c.body1);
        const SideView v = side(c, 0);
        const Vec2& u = c.normal;
        const double vr = c.before[0].velocity.dot(u), vrAfter = c.after[0].velocity.dot(u);
        SolutionStep& s = step(tag + "the rope jerks taut");
        s.lines.push_back("At t = " + num(c.time, "s") + ":");
        s.lines.push_back("The rope on " + who + " reaches its length: u = " + vec(u) +
                          " (from the anchor to the body), the line of the rope's impulse.");
        s.lines.push_back("v- = " + vec(c.before[0].velocity, "m/s") + ":  v_r- = v- . u = " + num(vr, "m/s") +
                          " (> 0: moving away from the anchor)");
        s.lines.push_back("An inextensible rope with restitution e = " + num(c.restitution) + ":");
        s.lines.push_back("  v_r+ = -e v_r- = -" + num(c.restitution) + " x " + num(vr) + " = " + num(vrAfter, "m/s"));
        s.lines.push_back("  the component across the rope does not change");
        s.lines.push_back("Impulse along u: J = M (v_r+ - v_r-) = " + num(v.mass) + " x (" + num(vrAfter) + " - " +
                          num(vr) + ") = " + num(c.impulse, "N s") + " (< 0: the rope pulls towards the anchor)");
        s.lines.push_back("v+ = " + vec(c.after[0].velocity, "m/s"));
        s.lines.push_back("Kinetic energy before " + num(c.audit.energyBefore, "J") + ", after " +
                          num(c.audit.energyAfter, "J") + ", lost " + num(c.audit.energyLost, "J") +
                          " = (1 - e^2) M v_r-^2 / 2");
    }

    // A rope between two bodies: the lecture's impulse formula with the rope as the contact, the
    // stretching speed s at the ties in place of the approach speed.
    void ropeJerkBetween(const CollisionRecord& c, const std::string& tag) {
        const PointTrace& pt = c.points[0];
        const bool rot = pt.angular1 != 0 || pt.angular2 != 0;
        const std::string a = name(c.body1), b = name(c.body2);
        SolutionStep& s = step(tag + "the rope jerks taut");
        s.lines.push_back("At t = " + num(c.time, "s") + ":");
        s.lines.push_back("The rope between " + a + " (1) and " + b + " (2) reaches its length: u = " + vec(c.normal) +
                          " (from the tie on 1 to the tie on 2). It pulls them together: 1 receives +J u, 2 receives -J u.");
        s.lines.push_back("Stretching speed s- = u . (v2- - v1-) at the ties = " + num(pt.vn, "m/s") + " (> 0: the ties move apart)");
        s.lines.push_back("An inextensible rope with restitution e = " + num(c.restitution) + ": s+ = -e s- = " +
                          num(pt.vnAfter, "m/s"));
        s.lines.push_back(std::string("J = (1 + e) s- / (1/m1 + 1/m2") + (rot ? " + (r1 x u)^2/I1 + (r2 x u)^2/I2" : "") +
                          ") = " + num(pt.numerator) + " / (" + num(pt.invMass1) + " + " + num(pt.invMass2) +
                          (rot ? " + " + num(pt.angular1) + " + " + num(pt.angular2) : "") + ") = " + num(c.impulse, "N s"));
        s.lines.push_back("v1+ = v1- + (J/m1) u = " + vec(c.after[0].velocity, "m/s") + ",  v2+ = v2- - (J/m2) u = " +
                          vec(c.after[1].velocity, "m/s"));
        if (rot)
            s.lines.push_back("w1+ = " + num(c.after[0].angularVelocity, "rad/s") + ",  w2+ = " +
                              num(c.after[1].angularVelocity, "rad/s"));
        s.lines.push_back("Kinetic energy before " + num(c.audit.energyBefore, "J") + ", after " + num(c.audit.energyAfter, "J") +
                          ", lost " + num(c.audit.energyLost, "J"));
    }

    void ropeEvents() {
        if (result_.ropeEvents.empty()) return;
        SolutionStep& s = step("The ropes: taut and slack");
        for (const RopeEvent& e : result_.ropeEvents)
            s.lines.push_back("  t = " + num(e.time, "s") + ": the rope on " + name(e.body) +
                              (e.taut ? " goes taut (it pulls from now on)" : " goes slack (its tension would turn negative)"));
    }

    // A sticking impact: momentum (free sides) and angular momentum about the reference are
    // conserved; the combined body is one rigid body from now on.
    void sticking(const CollisionRecord& c, const std::string& tag) {
        const StickTrace& st = *c.stick;
        SolutionStep& s = step(tag + "a sticking impact (perfectly plastic, no slip)");
        const SideView s1 = side(c, 0), s2 = side(c, 1);
        if (st.stopsDead) {
            s.lines.push_back(name(st.combined.parts.empty() ? c.body1 : st.combined.parts[0].body) +
                              " sticks to a static body: it stops dead, v+ = (0, 0) m/s, w+ = 0 rad/s.");
        } else {
            const bool pinned = bool(st.combined.pin);
            if (!pinned) {
                s.lines.push_back("Linear momentum is conserved: m1 v1- + m2 v2- = M V+");
                s.lines.push_back("  " + num(s1.mass) + " x " + vec(c.before[0].velocity) + " + " + num(s2.mass) + " x " +
                                  vec(c.before[1].velocity) + " = " + vec(st.momentum, "kg m/s"));
            } else {
                s.lines.push_back("The pin takes an impulse, so linear momentum is not conserved; angular momentum about "
                                  "the pin is (the pin's reaction has no moment about it).");
            }
            massProperties(s, st.combined, "The combined body");
            if (!st.combined.welded())
                s.lines.push_back("  M = " + num(st.combined.mass, "kg") + ", C = " + vec(st.combined.centre, "m") +
                                  ", I_C = " + num(st.combined.inertia, "kg m^2"));
            const std::string about = pinned ? "the pin O = " : "the combined centre C = ";
            s.lines.push_back("Angular momentum about " + about + vec(st.reference, "m") +
                              (pinned ? " (sum of m (c - O) x v + I w over the bodies, before) = "
                                      : " (sum of m (c - C) x v + I w over the bodies, before) = ") +
                              num(st.angularMomentum, "kg m^2/s"));
            if (!pinned) {
                s.lines.push_back("V+ = P / M = " + vec(st.momentum) + " / " + num(st.combined.mass) + " = " +
                                  vec(st.velocity, "m/s"));
                s.lines.push_back("w+ = L_C / I_C = " + num(st.angularMomentum) + " / " + num(st.combined.inertia) +
                                  " = " + num(st.angularVelocity, "rad/s"));
            } else {
                s.lines.push_back("w+ = L_O / I_O = " + num(st.angularMomentum) + " / " + num(st.combined.pinInertia) +
                                  " = " + num(st.angularVelocity, "rad/s"));
                s.lines.push_back("V+ = w+ z x (C - O) = " + vec(st.velocity, "m/s"));
                s.lines.push_back("The pin's reaction impulse: " + vec(st.combined.pinImpulse, "N s"));
            }
        }
        s.lines.push_back("Impulse on " + name(c.body1) + ": " + vec(st.impulse, "N s"));
        const ConservationAudit& a = c.audit;
        s.lines.push_back("Kinetic energy before " + num(a.energyBefore, "J") + ", after " + num(a.energyAfter, "J") +
                          ", lost " + num(a.energyLost, "J") +
                          (a.energyBefore > 0 ? " (" + num(100 * a.energyLost / a.energyBefore) + "%)" : ""));
    }

    // The textbook method for an impact on a pinned body (one side turns about its pin, the
    // other is a free body): angular momentum about the pin and Newton's restitution at the
    // contact, two equations in the two unknowns, with every number from the record.
    void pinnedMethod(const CollisionRecord& c, const std::string& tag) {
        const SideView a = side(c, 0), b = side(c, 1);
        if (c.pointCount != 1 || c.friction || a.pinned == b.pinned) return;
        const int kp = a.pinned ? 0 : 1, ko = 1 - kp;
        const SideView& p = kp == 0 ? a : b;
        const SideView& o = ko == 0 ? a : b;
        if (o.isStatic || o.welded) return;
        const PointTrace& pt = c.points[0];
        const std::string P = std::to_string(kp + 1), Q = std::to_string(ko + 1);
        const Vec2 co = pt.point - (ko == 0 ? pt.r1 : pt.r2);  // the free body's centre: contact - arm
        const Vec2 ro = co - p.pin;
        const auto L = [&](int when) {
            const BodyState& so = (when == 0 ? c.before : c.after)[size_t(ko)];
            const BodyState& sp = (when == 0 ? c.before : c.after)[size_t(kp)];
            return std::array<double, 3>{o.mass * cross(ro, so.velocity), o.inertia * so.angularVelocity,
                                         p.pinInertia * sp.angularVelocity};
        };
        const auto Lb = L(0), La = L(1);
        SolutionStep& s = step(tag + "method 1: angular momentum about the pin");
        s.lines.push_back("The pin's impulse has no moment about O = " + vec(p.pin, "m") +
                          ", so the angular momentum of both bodies about O is conserved:");
        s.lines.push_back("  m" + Q + " (c" + Q + " - O) x v" + Q + "- + I" + Q + " w" + Q + "- + I_O w" + P + "- = m" + Q +
                          " (c" + Q + " - O) x v" + Q + "+ + I" + Q + " w" + Q + "+ + I_O w" + P + "+");
        s.lines.push_back("  c" + Q + " - O = " + vec(ro, "m") + ", m" + Q + " = " + num(o.mass, "kg") + ", I" + Q +
                          " = " + num(o.inertia, "kg m^2") + ", I_O = " + num(p.pinInertia, "kg m^2"));
        s.lines.push_back("  before: " + num(Lb[0]) + " + " + num(Lb[1]) + " + " + num(Lb[2]) + " = " +
                          num(Lb[0] + Lb[1] + Lb[2], "kg m^2/s"));
        s.lines.push_back("Newton's restitution at the contact point:");
        s.lines.push_back("  (vp1+ - vp2+) . n = -e (vp1- - vp2-) . n = -" + num(c.restitution) + " x " + num(pt.vn) +
                          " = " + num(-c.restitution * pt.vn, "m/s"));
        s.lines.push_back("  with vp" + P + "+ = w" + P + "+ z x r" + P + " (r" + P + " = " + vec(kp == 0 ? pt.r1 : pt.r2, "m") +
                          " from the pin)");
        s.lines.push_back("The two equations in the unknowns v" + Q + "+ and w" + P + "+ give:");
        s.lines.push_back("  v" + Q + "+ = " + vec(c.after[size_t(ko)].velocity, "m/s") + ", w" + Q + "+ = " +
                          num(c.after[size_t(ko)].angularVelocity, "rad/s") + ",  w" + P + "+ = " +
                          num(c.after[size_t(kp)].angularVelocity, "rad/s"));
        s.lines.push_back("  check: after " + num(La[0]) + " + " + num(La[1]) + " + " + num(La[2]) + " = " +
                          num(La[0] + La[1] + La[2], "kg m^2/s") + ";  (vp1+ - vp2+) . n = " + num(pt.vnAfter, "m/s"));
    }

    // A side on a hinged chain: its members and pins, as the lesson joins them.
    void chainDescription(const CollisionRecord& c, const std::string& tag) {
        for (int i = 0; i < 2; ++i) {
            const auto& ch = c.sides[size_t(i)].chain;
            if (!ch) continue;
            SolutionStep& s = step(tag + "the hinged chain");
            s.lines.push_back("Body " + std::to_string(i + 1) + " (" + name(i == 0 ? c.body1 : c.body2) +
                              ") is one of " + std::to_string(ch->members.size()) +
                              " bodies joined by frictionless pins, which move together:");
            for (const ChainMemberTrace& m : ch->members)
                s.lines.push_back("  " + name(m.body) + ": m = " + num(m.mass, "kg") + ", I = " + num(m.inertia, "kg m^2") +
                                  " about its centre " + vec(m.centre, "m"));
            for (const HingeTrace& h : ch->hinges)
                s.lines.push_back(h.body2 < 0 ? "  " + name(h.body1) + " turns on a fixed pin at " + vec(h.point, "m")
                                              : "  " + name(h.body1) + " and " + name(h.body2) + " are hinged at " +
                                                    vec(h.point, "m"));
            s.lines.push_back("Unknowns: each body's velocity and spin after, and each pin's reaction impulse; each pin "
                              "keeps its two bodies' points together.");
        }
    }

    // The chain's impulse-momentum equations, one pair per member, with the recorded numbers:
    // m (v+ - v-) = the impulses it receives, I (w+ - w-) = their moments about its centre; and
    // at every hinge both bodies' points move alike.
    void chainMethod(const CollisionRecord& c, const std::string& tag) {
        for (int i = 0; i < 2; ++i) {
            const auto& ch = c.sides[size_t(i)].chain;
            if (!ch) continue;
            const PointTrace& pt = c.points[0];
            const Vec2 J = (i == 0 ? 1.0 : -1.0) * (pt.j * c.normal + pt.jt * c.tangent);  // on this side
            SolutionStep& s = step(tag + "the hinged chain: impulse and momentum for each body");
            s.lines.push_back("The pins' reaction impulses (on the first body named; the second takes the opposite):");
            for (const HingeTrace& h : ch->hinges)
                s.lines.push_back("  " + (h.body2 < 0 ? "fixed pin at " + vec(h.point, "m") + " on " + name(h.body1)
                                                      : "hinge at " + vec(h.point, "m") + " on " + name(h.body1)) +
                                  ": " + vec(h.impulse, "N s"));
            for (size_t m = 0; m < ch->members.size(); ++m) {
                const ChainMemberTrace& mt = ch->members[m];
                const MemberBalance bal = memberBalance(*ch, m, pt.point, J);
                std::string terms, moments;
                for (size_t k = 0; k < bal.terms.size(); ++k) {
                    terms += (k ? " + " : "") + vec(bal.terms[k].impulse);
                    moments += (k ? " + " : "") + vec(bal.terms[k].arm) + " x " + vec(bal.terms[k].impulse);
                }
                s.lines.push_back(name(mt.body) + ":");
                s.lines.push_back("  m (v+ - v-) = " + terms + " = " + vec(bal.sum, "N s") + "  =>  v+ = " +
                                  vec(mt.after.velocity, "m/s"));
                s.lines.push_back("  I (w+ - w-) = " + moments + " = " + num(bal.moment, "N m s") + "  =>  w+ = " +
                                  num(mt.after.angularVelocity, "rad/s"));
            }
            for (const HingeTrace& h : ch->hinges) {
                // Each side's material point at the pin, after: v+ + w+ z x (pin - c).
                const auto pointAfter = [&](int body) {
                    for (const ChainMemberTrace& mt : ch->members)
                        if (mt.body == body) return Vec2(mt.after.velocity + cross(mt.after.angularVelocity, h.point - mt.centre));
                    return Vec2(Vec2::Zero());
                };
                s.lines.push_back("Check at " + vec(h.point, "m") + ": " + name(h.body1) + "'s point moves at " +
                                  vec(pointAfter(h.body1), "m/s") + ", " +
                                  (h.body2 < 0 ? std::string("the fixed pin's at (0, 0) m/s")
                                               : name(h.body2) + "'s at " + vec(pointAfter(h.body2), "m/s")));
            }
            s.lines.push_back("The chain's angular momentum about " +
                              (ch->worldPin ? "the fixed pin " + vec(*ch->worldPin, "m") : "the contact point " + vec(pt.point, "m")) +
                              ": " + num(ch->angularMomentumBefore) + " before, " + num(ch->angularMomentumAfter) +
                              " kg m^2/s after (changed by the contact impulse's moment only).");
        }
    }

    void pinReaction(const CollisionRecord& c, const std::string& tag) {
        for (int k = 0; k < 2; ++k) {
            const SideTrace& t = c.sides[size_t(k)];
            if (!t.pin) continue;
            SolutionStep& s = step(tag + "the pin's reaction");
            s.lines.push_back("The centre of " + partNames(t) + " turns about O: V+ = w+ z x (C - O) = " +
                              vec(c.after[size_t(k)].velocity, "m/s"));
            s.lines.push_back("The pin's reaction impulse on " + partNames(t) + ": J_pin = M (V+ - V-) - J = " +
                              vec(t.pinImpulse, "N s"));
        }
    }

    void collision(size_t k) {
        const CollisionRecord& c = result_.collisions[k];
        const std::string n1 = name(c.body1), n2 = name(c.body2);
        const bool many = result_.collisions.size() > 1;
        const std::string tag = many ? "Collision " + std::to_string(k + 1) + ": " : "";
        const bool rot = c.models.rotation;

        {
            SolutionStep& s = step(tag + "the instant of impact");
            if (c.time == 0) s.lines.push_back(n1 + " and " + n2 + " touch at the start (t = 0).");
            else if (k > 0) {
                s.lines.push_back(n1 + " and " + n2 + " collide at t = " + num(c.time, "s") + ".");
            } else {
                std::string how = c.models.gravity ? "along their parabolas under gravity" : "in straight lines";
                if (rot) how += ", spinning";
                s.lines.push_back(n1 + " and " + n2 + " first touch at t = " + num(c.time, "s") +
                                  " (found exactly: the bodies move " + how + " until then).");
                const std::vector<Body> at = stateAt(result_, c.time);
                for (int i : {c.body1, c.body2})
                    if (!lesson_.bodies[i].isStatic)
                        s.lines.push_back("  " + name(i) + " is then at " + vec(at[i].position, "m") +
                                          (rot ? ", turned " + degrees(at[i].angle) : ""));
            }
            s.lines.push_back("Body 1 = " + n1 + ", body 2 = " + n2 + "; the normal points from body 1 to body 2.");
            if (c.orderDependent)
                s.lines.push_back("Note: another contact with one of these bodies approaches exactly as fast at this "
                                  "instant. impulse resolves simultaneous contacts one pair at a time (fastest first, "
                                  "then in the lesson's order), so listing the bodies in another order can change "
                                  "this result.");
            s.lines.push_back("Velocities before:  v1- = " + vec(c.before[0].velocity, "m/s") +
                              (rot ? ", w1- = " + num(c.before[0].angularVelocity, "rad/s") : "") +
                              ";  v2- = " + vec(c.before[1].velocity, "m/s") +
                              (rot ? ", w2- = " + num(c.before[1].angularVelocity, "rad/s") : ""));
        }
        {
            SolutionStep& s = step(tag + "the line of action");
            if (c.pointCount == 1) s.lines.push_back("Contact: " + contactDescription(c.points[0].feature, n1, n2) + ".");
            if (c.pointCount == 2)
                s.lines.push_back("Face on face: two contact points, " + vec(c.points[0].point, "m") + " and " +
                                  vec(c.points[1].point, "m") + ", solved together.");
            else s.lines.push_back("Contact point: " + vec(c.points[0].point, "m"));
            s.lines.push_back("n = " + vec(c.normal) + "   (the normal at the contact, the line of action)");
            s.lines.push_back("p = " + vec(c.tangent) + "   (perpendicular to n)");
        }
        if (anySideDetail(c)) {
            SolutionStep& s = step(tag + "the bodies' mass properties");
            for (int i = 0; i < 2; ++i)
                if (c.sides[size_t(i)].welded() || c.sides[size_t(i)].pin)
                    massProperties(s, c.sides[size_t(i)], "body " + std::to_string(i + 1) + " (" +
                                                              partNames(c.sides[size_t(i)]) + ")");
        }
        if (c.stick) {
            sticking(c, tag);
            return;
        }
        chainDescription(c, tag);
        if (rot) arms(c, tag);
        components(c, tag);
        pinnedMethod(c, tag);
        if (c.localFrame) localFrame(c, tag);
        impulse(c, tag);
        after(c, tag);
        chainMethod(c, tag);
        pinReaction(c, tag);
        if (c.localFrame) {
            SolutionStep& s = step(tag + "both methods agree");
            s.lines.push_back("Local frame:  v1+ = " + vec(c.localFrame->v1After, "m/s") + ", v2+ = " +
                              vec(c.localFrame->v2After, "m/s"));
            s.lines.push_back("Impulse:      v1+ = " + vec(c.after[0].velocity, "m/s") + ", v2+ = " +
                              vec(c.after[1].velocity, "m/s"));
            const double scale = std::max(c.before[0].velocity.norm(), c.before[1].velocity.norm());
            s.lines.push_back("Largest difference: " + num(c.localFrame->maxDifference, "m/s") +
                              (c.localFrame->maxDifference <= 1e-9 * scale ? " (round-off)." : " (the methods disagree!)"));
        }
        audit(c, tag);
    }

    void arms(const CollisionRecord& c, const std::string& tag) {
        SolutionStep& s = step(tag + "arms and contact-point velocities");
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[k];
            if (c.pointCount == 2) s.lines.push_back("Point " + std::to_string(k + 1) + " at " + vec(pt.point, "m") + ":");
            const bool pin1 = bool(c.sides[0].pin), pin2 = bool(c.sides[1].pin);
            s.lines.push_back("  r1 = " + vec(pt.r1, "m") + ",  r2 = " + vec(pt.r2, "m") +
                              (pin1 || pin2 ? std::string("   (to the contact from ") + (pin1 ? "the pin" : "the centre of mass") +
                                                  " of body 1 and " + (pin2 ? "the pin" : "the centre of mass") + " of body 2)"
                                            : "   (from each centre of mass to the contact)"));
            s.lines.push_back("  vp1- = v1- + w1- x r1 = " + vec(c.before[0].velocity) + " + " +
                              num(c.before[0].angularVelocity) + " z x " + vec(pt.r1) + " = " + vec(pt.vp1, "m/s"));
            s.lines.push_back("  vp2- = v2- + w2- x r2 = " + vec(c.before[1].velocity) + " + " +
                              num(c.before[1].angularVelocity) + " z x " + vec(pt.r2) + " = " + vec(pt.vp2, "m/s"));
        }
    }

    void components(const CollisionRecord& c, const std::string& tag) {
        SolutionStep& s = step(tag + "components along the line of action");
        const bool rot = c.models.rotation;
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[k];
            const std::string v1 = rot ? "vp1-" : "v1-", v2 = rot ? "vp2-" : "v2-";
            if (c.pointCount == 2) s.lines.push_back("Point " + std::to_string(k + 1) + ":");
            s.lines.push_back("  v1n- = n . " + v1 + " = " + num(pt.vn1, "m/s") + ",  v2n- = n . " + v2 + " = " +
                              num(pt.vn2, "m/s"));
            s.lines.push_back("  (" + v1 + " - " + v2 + ") . n = " + num(pt.vn, "m/s") +
                              (pt.vn > 0 ? "  (> 0: approaching)" : "  (not approaching at this point)"));
            s.lines.push_back("  (" + v1 + " - " + v2 + ") . p = " + num(pt.vt, "m/s") +
                              (c.models.friction ? "  (sliding speed across the contact)" : "  (no force acts along p)"));
        }
    }

    void localFrame(const CollisionRecord& c, const std::string& tag) {
        const LocalFrameSolution& f = *c.localFrame;
        const Body& b1 = lesson_.bodies[c.body1];
        const Body& b2 = lesson_.bodies[c.body2];
        SolutionStep& s = step(tag + "method 1: the local frame (n, p)");
        s.lines.push_back("v1n- = v1- . n = " + num(f.v1n, "m/s") + ",  v1p- = v1- . p = " + num(f.v1p, "m/s"));
        s.lines.push_back("v2n- = v2- . n = " + num(f.v2n, "m/s") + ",  v2p- = v2- . p = " + num(f.v2p, "m/s"));
        s.lines.push_back("No force acts along p, so the p components do not change: v1p+ = v1p-, v2p+ = v2p-.");
        if (b1.isStatic || b2.isStatic) {
            s.lines.push_back("A static body keeps its velocity; restitution along n:");
            s.lines.push_back("  v1n+ - v2n+ = -e (v1n- - v2n-)");
        } else {
            s.lines.push_back("Along n, momentum and restitution:");
            s.lines.push_back("  m1 v1n- + m2 v2n- = m1 v1n+ + m2 v2n+");
            s.lines.push_back("  v1n+ - v2n+ = -e (v1n- - v2n-)");
            s.lines.push_back("  => v1n+ = (m1 v1n- + m2 v2n- - e m2 (v1n- - v2n-)) / (m1 + m2)");
        }
        s.lines.push_back("v1n+ = " + num(f.v1nAfter, "m/s") + ",  v1p+ = " + num(f.v1pAfter, "m/s"));
        s.lines.push_back("v2n+ = " + num(f.v2nAfter, "m/s") + ",  v2p+ = " + num(f.v2pAfter, "m/s"));
        s.lines.push_back("Back to the world frame, v+ = vn+ n + vp+ p:");
        s.lines.push_back("  v1+ = " + num(f.v1nAfter) + " n + " + num(f.v1pAfter) + " p = " + vec(f.v1After, "m/s"));
        s.lines.push_back("  v2+ = " + num(f.v2nAfter) + " n + " + num(f.v2pAfter) + " p = " + vec(f.v2After, "m/s"));
    }

    void impulse(const CollisionRecord& c, const std::string& tag) {
        const bool rot = c.models.rotation;
        SolutionStep& s = step(tag + (c.localFrame ? "method 2: the impulse j" : "the impulse j"));
        if (c.restingContact)
            s.lines.push_back("The rebound would rise less than the touching tolerance: this is resting contact, e = 0.");
        if (rot)
            s.lines.push_back("j = -(1 + e) (vp1- - vp2-) . n / (1/m1 + 1/m2 + [(I1^-1 (r1 x n)) x r1 + (I2^-1 (r2 x n)) x r2] . n)");
        else s.lines.push_back("j = -(1 + e) (v1- - v2-) . n / (1/m1 + 1/m2)");
        for (int i = 0; i < 2; ++i)
            if (c.sides[size_t(i)].pin)
                s.lines.push_back("Body " + std::to_string(i + 1) + " turns about its pin: 1/m" + std::to_string(i + 1) +
                                  " = 0 (the pin takes up the linear part), r" + std::to_string(i + 1) +
                                  " from the pin and I_O in place of I: the effective mass at the contact is "
                                  "1/m_eff = 1/m_other + (r x n)^2 / I_O (+ the other's own turning term).");
        for (int i = 0; i < 2; ++i)
            if (const auto& ch = c.sides[size_t(i)].chain) {
                const std::string n = std::to_string(i + 1);
                s.lines.push_back("Body " + n + " is held by its hinges: in place of 1/m" + n + " + [(I" + n + "^-1 (r" + n +
                                  " x n)) x r" + n + "] . n the formula takes the chain's inverse mass along n at the "
                                  "contact, n . K" + n + " n, where K" + n + " (the contact point's velocity change per "
                                  "unit impulse, with every member's momentum and the hinges' reactions) is");
                s.lines.push_back("  K" + n + " = [" + num(ch->inverseMass[0][0]) + "  " + num(ch->inverseMass[0][1]) + "; " +
                                  num(ch->inverseMass[1][0]) + "  " + num(ch->inverseMass[1][1]) + "] 1/kg,  n . K" + n +
                                  " n = " + num(ch->normalInverseMass, "1/kg"));
            }
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[k];
            if (c.pointCount == 2) s.lines.push_back("Point " + std::to_string(k + 1) + ", on its own:");
            s.lines.push_back("  numerator   -(1 + " + num(c.restitution) + ") x " + num(pt.vn) + " = " +
                              num(pt.numerator, "m/s"));
            const bool chain1 = bool(c.sides[0].chain), chain2 = bool(c.sides[1].chain);
            if (chain1 || chain2) {
                // A chain's side is one term, n . K n (recorded in invMass, its angular term 0).
                const auto term = [&](int i) {
                    const std::string n = std::to_string(i + 1);
                    const bool ch = bool(c.sides[size_t(i)].chain);
                    return std::pair<std::string, std::string>{
                        ch ? "n . K" + n + " n" : "1/m" + n + " + [(I" + n + "^-1 (r" + n + " x n)) x r" + n + "] . n",
                        ch ? num(i == 0 ? pt.invMass1 : pt.invMass2)
                           : num(i == 0 ? pt.invMass1 : pt.invMass2) + " + " + num(i == 0 ? pt.angular1 : pt.angular2)};
                };
                s.lines.push_back("  denominator " + term(0).first + " + " + term(1).first);
                s.lines.push_back("            = " + term(0).second + " + " + term(1).second + " = " +
                                  num(pt.invMass1 + pt.invMass2 + pt.angular1 + pt.angular2, "1/kg"));
            } else {
                std::string den = "  denominator 1/m1 + 1/m2";
                if (rot) den += " + [(I1^-1 (r1 x n)) x r1] . n + [(I2^-1 (r2 x n)) x r2] . n";
                s.lines.push_back(den);
                std::string terms = "            = " + num(pt.invMass1) + " + " + num(pt.invMass2);
                if (rot) terms += " + " + num(pt.angular1) + " + " + num(pt.angular2);
                s.lines.push_back(terms + " = " + num(pt.invMass1 + pt.invMass2 + pt.angular1 + pt.angular2, "1/kg"));
            }
            if (c.pointCount == 1 && !c.friction)
                s.lines.push_back("  j = " + num(pt.numerator) + " / " + num(pt.denominator) + " = " + num(pt.j, "N s"));
            else if (c.pointCount == 1)
                s.lines.push_back("  (without friction j would be " + num(pt.numerator) + " / " +
                                  num(pt.invMass1 + pt.invMass2 + pt.angular1 + pt.angular2) + "; friction changes it below)");
        }
        if (c.joint) {
            const JointSolve& js = *c.joint;
            s.lines.push_back("Both points together (impulse magnitudes L1 = -j1, L2 = -j2 >= 0):");
            s.lines.push_back("  [" + num(js.K[0][0]) + "  " + num(js.K[0][1]) + "] [L1]   [" + num(js.b[0]) + "]");
            s.lines.push_back("  [" + num(js.K[1][0]) + "  " + num(js.K[1][1]) + "] [L2] = [" + num(js.b[1]) + "]");
            if (!js.active[0] || !js.active[1])
                s.lines.push_back("  a point whose impulse would pull, or that already separates, takes none;");
            for (int k = 0; k < 2; ++k)
                s.lines.push_back("  j" + std::to_string(k + 1) + " = " + num(c.points[k].j, "N s") +
                                  (js.active[k] ? "" : "  (this point separates by itself)"));
            s.lines.push_back("  total j = " + num(c.impulse, "N s"));
        }
        if (c.friction) {
            const FrictionTrace& f = *c.friction;
            s.lines.push_back("Friction (Coulomb, mu = " + num(f.mu) + "): to stop sliding would take a tangential impulse " +
                              num(f.stickingImpulse, "N s") + "; the limit is mu |j| = " + num(f.limit, "N s") + ".");
            s.lines.push_back(f.sticking ? "  Within the limit: the contact sticks (no sliding after)."
                                         : "  Beyond the limit: the contact slides, friction = mu |j| against the sliding.");
            if (!f.converged)
                s.lines.push_back("  WARNING: the two-point friction solve did not converge to 1e-14; these impulses "
                                  "are approximate.");
            if (f.energyCapped)
                s.lines.push_back("  Newton's restitution with this much friction would create energy here (Kane's "
                                  "paradox): the friction impulse is cut to the largest share that does not.");
            if (c.pointCount == 1) {
                s.lines.push_back("  Normal and tangential impulse solved together: j = " + num(c.points[0].j, "N s") +
                                  ",  jt = " + num(c.points[0].jt, "N s") + " (along p)");
            }
            s.lines.push_back("Body 1 receives j n + jt p, body 2 receives -(j n + jt p) (equal and opposite).");
        } else {
            s.lines.push_back("j < 0: body 1 receives j n, body 2 receives -j n (equal and opposite).");
        }
    }

    void after(const CollisionRecord& c, const std::string& tag) {
        const bool rot = c.models.rotation;
        const Body& b1 = lesson_.bodies[c.body1];
        const Body& b2 = lesson_.bodies[c.body2];
        SolutionStep& s = step(tag + "velocities after the collision");
        const std::string J = c.friction ? "(j n + jt p)" : "j n";
        for (int i = 0; i < 2; ++i) {
            const std::string n = std::to_string(i + 1), sign = i == 0 ? " + " : " - ";
            const SideTrace& t = c.sides[size_t(i)];
            const BodyState& a = c.after[size_t(i)];
            if ((i == 0 ? b1 : b2).isStatic) s.lines.push_back("v" + n + "+ = v" + n + "- = (0, 0) m/s (static)");
            else if (t.chain) {
                s.lines.push_back("v" + n + "+ = " + vec(a.velocity, "m/s") + ", w" + n + "+ = " +
                                  num(a.angularVelocity, "rad/s") + "   (" + J + " moves the whole chain: see below)");
            } else if (t.pin) {
                s.lines.push_back("w" + n + "+ = w" + n + "-" + sign + "I_O^-1 (r" + n + " x " + J + ") = " +
                                  num(a.angularVelocity, "rad/s") + "   (about the pin)");
                s.lines.push_back("v" + n + "+ = w" + n + "+ z x (C - O) = " + vec(a.velocity, "m/s"));
            } else {
                const std::string m = t.welded() ? "M" + n : "m" + n, I = t.welded() ? "I_C" + n : "I" + n;
                if (t.welded())
                    s.lines.push_back("V" + n + "+ = V" + n + "-" + sign + J + " / " + m + " for the combined centre; " +
                                      name(i == 0 ? c.body1 : c.body2) + "'s own centre: v" + n + "+ = V" + n + "+ + w" +
                                      n + "+ z x (c - C) = " + vec(a.velocity, "m/s"));
                else
                    s.lines.push_back("v" + n + "+ = v" + n + "-" + sign + J + " / " + m + " = " + vec(a.velocity, "m/s"));
                if (rot)
                    s.lines.push_back("w" + n + "+ = w" + n + "-" + sign + I + "^-1 (r" + n + " x " + J + ") = " +
                                      num(a.angularVelocity, "rad/s"));
            }
        }
        for (int i = 0; i < 2; ++i) {
            const Vec2& v = c.after[i].velocity;
            if ((i == 0 ? b1 : b2).isStatic || v.norm() < 1e-12) continue;
            s.lines.push_back("  " + name(i == 0 ? c.body1 : c.body2) + " moves at " + num(v.norm(), "m/s") +
                              " towards " + degrees(std::atan2(v.y(), v.x())) + " (counter-clockwise from +x)");
        }
    }

    void audit(const CollisionRecord& c, const std::string& tag) {
        const ConservationAudit& a = c.audit;
        const auto chainPinned = [](const SideTrace& t) { return t.chain && t.chain->worldPin; };
        const bool pinned = c.sides[0].pin || c.sides[1].pin || chainPinned(c.sides[0]) || chainPinned(c.sides[1]);
        SolutionStep& s = step(tag + "conservation check");
        if (a.externalImpulse == Vec2::Zero()) {
            s.lines.push_back("Momentum      before " + vec(a.momentumBefore) + ", after " + vec(a.momentumAfter) +
                              " kg m/s" + (a.conserved ? "  (conserved)" : ""));
        } else {
            s.lines.push_back("Momentum      before " + vec(a.momentumBefore) + ", after " + vec(a.momentumAfter) +
                              " kg m/s; " + (pinned ? "the pin" : "the static body") + " gave " +
                              vec(a.externalImpulse, "N s"));
        }
        s.lines.push_back(std::string("Angular momentum about ") + (pinned ? "the pin " : "the contact point ") +
                          vec(a.referencePoint, "m") + ": before " +
                          num(a.angularMomentumBefore) + ", after " + num(a.angularMomentumAfter) + " kg m^2/s");
        s.lines.push_back("Kinetic energy before " + num(a.energyBefore, "J") + ", after " + num(a.energyAfter, "J") +
                          ", lost " + num(a.energyLost, "J") +
                          (a.energyBefore > 0 ? " (" + num(100 * a.energyLost / a.energyBefore) + "%)" : ""));
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[k];
            s.lines.push_back("Measured restitution at the contact" +
                              (c.pointCount == 2 ? " point " + std::to_string(k + 1) : std::string()) + ": -(" +
                              num(pt.vnAfter) + ") / " + num(pt.vn) + " = " + num(pt.measuredRestitution));
        }
        s.lines.push_back(a.conserved ? "All balances hold to round-off."
                                      : "WARNING: a balance fails beyond round-off (please report this lesson).");
    }

    void summary() {
        SolutionStep& s = step("Summary");
        bool onlyCollisions = true;
        for (const CollisionRecord& c : result_.collisions) onlyCollisions &= c.kind == RecordKind::Collision;
        s.lines.push_back(std::to_string(result_.collisions.size()) + (onlyCollisions ? " collisions" : " events") +
                          " up to t = " +
                          num(result_.endTime, "s") + ":");
        for (const CollisionRecord& c : result_.collisions)
            if (c.kind == RecordKind::Blow)
                s.lines.push_back("  t = " + num(c.time, "s") + ": a blow on " + name(c.body1) + ", J = " +
                                  vec(c.blowImpulse, "N s"));
            else if (c.kind == RecordKind::RopeJerk)
                s.lines.push_back("  t = " + num(c.time, "s") + ": the rope on " + name(c.body1) + " jerks taut, J = " +
                                  num(c.impulse, "N s"));
            else
                s.lines.push_back("  t = " + num(c.time, "s") + ": " + name(c.body1) + " / " + name(c.body2) +
                                  (c.stick ? " stick together" : ", j = " + num(c.impulse, "N s")) +
                                  (c.restingContact ? " (no rebound: it stays in contact)" : ""));
        const std::vector<Body>& last = result_.keyframes.back().bodies;
        s.lines.push_back("At the end:");
        for (size_t i = 0; i < last.size(); ++i)
            if (!last[i].isStatic)
                s.lines.push_back("  " + lesson_.names[i] + " at " + vec(last[i].position, "m") + ", v = " +
                                  vec(last[i].velocity, "m/s") +
                                  (result_.models.rotation ? ", w = " + num(last[i].angularVelocity, "rad/s") : "") +
                                  (result_.keyframes.back().restingOn[i] >= 0
                                       ? ", resting on " + lesson_.names[result_.keyframes.back().restingOn[i]]
                                       : ""));
    }

    const Lesson& lesson_;
    const SimulationResult& result_;
    std::vector<SolutionStep> steps_;
    int record_ = SolutionStep::kNoRecord;  // the record the steps being written work out
};

}  // namespace

std::string contactDescription(ContactFeature f, const std::string& n1, const std::string& n2) {
    switch (f) {
        case ContactFeature::CircleCircle: return "the two round surfaces touch on the line of centres";
        case ContactFeature::CircleOnFace: return "a ball against a flat face";
        case ContactFeature::CircleOnCorner: return "a ball against a corner";
        case ContactFeature::CornerOfBody1: return "a corner of " + n1 + " against a face of " + n2;
        case ContactFeature::CornerOfBody2: return "a corner of " + n2 + " against a face of " + n1;
    }
    return "";
}

std::vector<SolutionStep> workedSolution(const Lesson& lesson, const SimulationResult& result) {
    return SolutionWriter(lesson, result).write();
}

std::string solutionText(const std::vector<SolutionStep>& steps) {
    std::string out;
    for (size_t i = 0; i < steps.size(); ++i) {
        if (i) out += "\n";
        out += (i == 0 ? "== " : "-- ") + steps[i].title + (i == 0 ? " ==" : "") + "\n";
        for (const auto& l : steps[i].lines) out += l + "\n";
    }
    return out;
}

}  // namespace impulse
