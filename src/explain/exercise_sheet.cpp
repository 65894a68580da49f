#include "exercise_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "find_report.hpp"
#include "body_data.hpp"
#include "chain_balance.hpp"
#include "format.hpp"
#include "solution_steps.hpp"

namespace impulse {
namespace {

// ---------------------------------------------------------------------------------------------
// Numbers and vectors as LaTeX, at the worked solution's 4 significant figures.

std::string tn(double x) { return texNum(x); }
// In parentheses when negative, for a number after an operator: "1 + (-0.5)".
std::string tp(double x) { return x < 0 && num(x) != "0" ? "(" + tn(x) + ")" : tn(x); }
std::string col(const Vec2& v) { return "\\begin{pmatrix} " + tn(v.x()) + " \\\\ " + tn(v.y()) + " \\end{pmatrix}"; }
std::string row(const Vec2& v) { return "(" + tn(v.x()) + ",\\ " + tn(v.y()) + ")"; }
std::string unit(const std::string& u) { return "\\,\\mathrm{" + u + "}"; }
const std::string kMs = unit("m/s"), kRad = unit("rad/s"), kNs = unit("N\\,s");

// Aligned rows, for display math of several equations.
std::string aligned(const std::vector<std::string>& rows) {
    std::string out = "\\begin{aligned}\n";
    for (size_t k = 0; k < rows.size(); ++k) out += "  " + rows[k] + (k + 1 < rows.size() ? " \\\\\n" : "\n");
    return out + "\\end{aligned}";
}

std::string capitalised(std::string s) {
    if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
    return s;
}

class SheetWriter {
public:
    SheetWriter(const Lesson& lesson, const SimulationResult& result, const SheetSettings& settings)
        : lesson_(lesson), result_(result), settings_(settings) {}

    SheetDocument write() {
        doc_.title = lesson_.title;
        question();
        given();
        if (settings_.solution) {
            doc_.heading("Solution");
            if (settings_.find) inverseQuestion(*settings_.find);
            for (size_t k = 0; k < result_.collisions.size(); ++k) {
                doc_.currentRecord = int(k);
                collision(k);
            }
            doc_.currentRecord = SheetBlock::kNoRecord;
            ropeEvents();
            if (result_.collisions.size() > 1) summary();
        }
        return std::move(doc_);
    }

private:
    // ----------------------------------------------------------------- question and data
    void question() {
        doc_.heading("Question");
        doc_.paragraph(line().t(lesson_.question.empty() ? "At what velocities do the bodies move after the collision?"
                                                         : lesson_.question));
        if (const FindAnswer* f = settings_.find) {
            const FindQuestion& q = f->question;
            doc_.paragraph(line()
                               .t(q.atLeast ? "Find the smallest " : "Find ")
                               .m(findUnknownLatex(q.unknown.kind))
                               .t(" (" + q.unknown.text + ", between ")
                               .m(tn(findUnknownShown(q.unknown.kind, q.lo)) + " \\text{ and } " +
                                  tn(findUnknownShown(q.unknown.kind, q.hi)) + findUnitLatex(findUnknownUnit(q.unknown.kind)))
                               .t(") such that " + q.target.text + " ")
                               .m((q.atLeast ? "\\geq " : "= ") + tn(findTargetShown(q.target.kind, q.value)) +
                                  findUnitLatex(findTargetUnit(q.target.kind)))
                               .t(": " + findTargetMeaning(q, lesson_.names) + "."));
        }
        if (!settings_.questionFigure.empty())
            doc_.figure(settings_.questionFigure,
                        line()
                            .t("The bodies at ")
                            .m("t = " + tn(settings_.questionTime))  // the unit as text: the alt text keeps it
                            .t(settings_.questionTime == 0 ? " s, as given, with their velocities"
                                                           : " s, with their velocities")
                            .t(result_.models.rotation ? " and spins" : "")
                            .t(settings_.questionTime == 0 ? "." : " then."));
    }

    void given() {
        doc_.heading("Given");
        bool angles = false, spins = result_.models.rotation;
        for (const Body& b : lesson_.bodies) angles = angles || b.angle != 0, spins = spins || b.angularVelocity != 0;
        std::vector<SheetLine> header = {line().t("body"), line().t("shape"), line().m("m").t(" (kg)")};
        if (result_.models.rotation) header.push_back(line().m("I").t(" (kg m²)"));
        header.push_back(line().t("position (m)"));
        if (angles) header.push_back(line().t("angle (°)"));
        header.push_back(line().m("v").t(" (m/s)"));
        if (spins) header.push_back(line().m("\\omega").t(" (rad/s)"));
        std::vector<std::vector<SheetLine>> rows;
        for (size_t i = 0; i < lesson_.bodies.size(); ++i) {
            const Body& b = lesson_.bodies[i];
            std::vector<SheetLine> r = {line().t(lesson_.names[i])};
            if (const auto* c = std::get_if<Circle>(&b.shape))
                r.push_back(line().t("circle, ").m("r = " + tn(c->radius) + unit("m")));
            else if (const auto* p = std::get_if<Polygon>(&b.shape))
                r.push_back(line().t("polygon, " + std::to_string(p->count()) + " vertices"));
            else if (const auto* x = std::get_if<Box>(&b.shape))
                r.push_back(line().t("box ").m(tn(x->width) + " \\times " + tn(x->height) + unit("m")));
            else r.push_back(line().t("compound"));
            // The unknown of an inverse question shows as its symbol, not as the value found.
            const auto is = [&](FindUnknownKind kind) { return unknownIs(kind, int(i)); };
            const bool unknownMass = is(FindUnknownKind::Mass);
            r.push_back(b.isStatic ? line().t("static") : line().m(unknownMass ? "m" : tn(b.mass)));
            if (result_.models.rotation)
                r.push_back(b.isStatic ? line().t("-") : unknownMass ? line().t("from ").m("m") : line().m(tn(b.inertia)));
            r.push_back(line().m(is(FindUnknownKind::PositionX)   ? "(x,\\ " + tn(b.position.y()) + ")"
                                 : is(FindUnknownKind::PositionY) ? "(" + tn(b.position.x()) + ",\\ y)"
                                                                  : row(b.position)));
            if (angles) r.push_back(line().m(tn(degreesInRange(b.angle))));
            r.push_back(line().m(is(FindUnknownKind::Speed) ? "v\\," + row(b.velocity.normalized())
                                 : is(FindUnknownKind::Direction)
                                     ? tn(b.velocity.norm()) + "\\,(\\cos\\theta,\\ \\sin\\theta)"
                                     : row(b.velocity)));
            if (spins) r.push_back(line().m(is(FindUnknownKind::AngularVelocity) ? "\\omega" : tn(b.angularVelocity)));
            rows.push_back(r);
        }
        doc_.table(header, rows);
        bodyData();
        if (unknownIs(FindUnknownKind::Restitution, -1))
            doc_.paragraph(line().t("Coefficient of restitution ").m("e").t(": the unknown."));
        else
            doc_.paragraph(lesson_.restitutionGiven
                               ? line().t("Coefficient of restitution ").m("e = " + tn(lesson_.settings.restitution)).t(".")
                               : line().t("Coefficient of restitution not given: perfectly elastic, ").m("e = 1").t("."));
        if (result_.models.friction)
            doc_.paragraph(line().t("Coefficient of friction ").m("\\mu = " + tn(lesson_.settings.friction)).t("."));
        if (result_.models.gravity)
            doc_.paragraph(line().t("Gravity ").m("g = " + row(lesson_.settings.gravity) + unit("m/s^2")).t("."));
        if (result_.models.rotation) inertiaNote();
        links();
    }

    // The inertia formulas of the shapes the lesson has; a named `inertia` as given.
    void inertiaNote() {
        bool box = false, disc = false;
        std::string given;
        for (size_t i = 0; i < lesson_.bodies.size(); ++i) {
            const Body& b = lesson_.bodies[i];
            if (b.isStatic) continue;
            const std::string named = i < lesson_.inertiaNames.size() ? lesson_.inertiaNames[i] : "";
            if (givenInertia(lesson_, i)) continue;  // shown with the body's data
            if (!named.empty()) given += (given.empty() ? "" : ", ") + lesson_.names[i] + ": " + named;
            else if (std::holds_alternative<Box>(b.shape)) box = true;
            else if (std::holds_alternative<Circle>(b.shape)) disc = true;
        }
        if (!box && !disc && given.empty()) return;
        LineBuilder l = line().t("Moments of inertia about the centre of mass:");
        if (box) l.t(" box ").m("I = m (w^2 + h^2)/12");
        if (box && disc) l.t(",");
        if (disc) l.t(" disc ").m("I = m r^2/2");
        if (!given.empty()) l.t(std::string(box || disc ? "; " : " ") + "given: " + given);
        doc_.paragraph(l.t("."));
    }

    std::string linkName(int i) const { return i == kWorld ? "the fixed world" : name(i); }

    void links() {
        const WorldSettings& w = lesson_.settings;
        for (const Joint& j : w.joints) {
            if (j.type == JointType::Weld)
                doc_.paragraph(line().t("Weld: " + name(j.body1) + " and " + linkName(j.body2) +
                                        " move as one rigid body."));
            else if (j.type == JointType::Pin)
                doc_.paragraph(line()
                                   .t("Pin: " + name(j.body1) + " turns about a frictionless pin at ")
                                   .m("O = " + row(j.at) + unit("m"))
                                   .t(j.body2 == kWorld ? "." : ", joined to " + name(j.body2) + "."));
            else
                doc_.paragraph(line()
                                   .t("Rope: " + name(j.body1) + " tied at ")
                                   .m(row(j.at) + unit("m"))
                                   .t(" to " + (j.body2 == kWorld ? std::string("the fixed anchor ") : name(j.body2) + " at "))
                                   .m(row(j.anchor) + unit("m"))
                                   .t(", length ")
                                   .m("L = " + tn(j.length) + unit("m"))
                                   .t(" (inextensible: it pulls when taut and is slack when not)."));
        }
        for (const PairRule& p : w.pairs) {
            LineBuilder l = line().t("Pair " + name(p.body1) + " / " + name(p.body2) + ":");
            if (p.restitution) l.t(" ").m("e = " + tn(*p.restitution));
            if (p.friction) l.t(" ").m("\\mu = " + tn(*p.friction));
            if (p.stick) l.t(" they stick at their first impact (perfectly plastic, no slip)");
            doc_.paragraph(l.t("."));
        }
        for (const Blow& b : w.blows)
            doc_.paragraph(line()
                               .t("Blow on " + name(b.body) + " at ")
                               .m("t = " + tn(b.time) + unit("s"))
                               .t(": ")
                               .m("J = " + row(b.impulse) + kNs)
                               .t(" at ")
                               .m(row(b.at) + unit("m"))
                               .t("."));
        for (size_t i = 0; i < lesson_.rolling.size(); ++i)
            if (lesson_.rolling[i])
                doc_.paragraph(line().t(name(int(i)) + " rolls without slipping: ").m("\\omega = v/r").t(" at the start."));
    }

    // ----------------------------------------------------------------- an inverse question
    bool unknownIs(FindUnknownKind kind, int body) const {
        return settings_.find && settings_.find->question.unknown.kind == kind && settings_.find->question.unknown.body == body;
    }

    void inverseQuestion(const FindAnswer& f) {
        const FindQuestion& q = f.question;
        doc_.heading("The inverse question", 3);
        doc_.paragraph(line().t(findSearchText(f)));
        doc_.equation(findUnknownLatex(q.unknown.kind) + " = " + tn(findUnknownShown(q.unknown.kind, f.value)) +
                      findUnitLatex(findUnknownUnit(q.unknown.kind)));
        doc_.paragraph(line()
                           .t("There " + q.target.text + " = ")
                           .m(tn(findTargetShown(q.target.kind, f.reached)) + findUnitLatex(findTargetUnit(q.target.kind)))
                           .t(" (" + std::to_string(f.evaluations) +
                              " solves of the lesson). The solution below is the lesson's with this value."));
    }

    // A polygon's centroid and vertices, and a given inertia, one paragraph per body that has them.
    void bodyData() {
        for (size_t i = 0; i < lesson_.bodies.size(); ++i) {
            if (const auto c = polygonCentroid(lesson_, i)) {
                std::string vertices;
                for (const Vec2& v : std::get<Polygon>(lesson_.bodies[i].shape).vertices())
                    vertices += (vertices.empty() ? "" : ",\\ ") + row(v);
                doc_.paragraph(line()
                                   .t(capitalised(lesson_.names[i]) + ": the centre of mass is the centroid of the vertices, at ")
                                   .m(row(c->given) + unit("m"))
                                   .t(" among the vertices as given; about it, in the body's own frame, the vertices are ")
                                   .m(vertices + unit("m"))
                                   .t("."));
            }
            if (const auto I = givenInertia(lesson_, i))
                doc_.paragraph(line()
                                   .t(capitalised(lesson_.names[i]) + ": moment of inertia " +
                                      (I->what == "given" ? std::string("given") : "of " + I->what) + ", ")
                                   .m(I->latex)
                                   .t("."));
        }
    }

    // ----------------------------------------------------------------- one collision
    std::string name(int i) const { return i < 0 ? std::string("the fixed world") : lesson_.names[size_t(i)]; }

    std::string partNames(const SideTrace& t) const {
        std::string out;
        for (size_t i = 0; i < t.parts.size(); ++i) out += (i ? " + " : "") + name(t.parts[i].body);
        return out;
    }

    // A welded side's M, C and I_C (parallel-axis theorem) and a pinned side's I_O, with the
    // numbers of the record (d_i = |c_i - C| from the recorded centres).
    void massProperties(const SideTrace& t, const std::string& who) {
        if (t.welded()) {
            doc_.paragraph(line().t(who + " (" + partNames(t) +
                                    ") is welded: one rigid body, by the parallel-axis theorem:"));
            std::string m, mc, icn;
            for (size_t i = 0; i < t.parts.size(); ++i) {
                const PartTrace& p = t.parts[i];
                const std::string sep = i ? " + " : "";
                m += sep + tn(p.mass);
                mc += sep + tn(p.mass) + " " + col(p.centre);
                icn += sep + "(" + tn(p.inertia) + " + " + tn(p.mass) + " \\cdot " + texSquare((p.centre - t.centre).norm()) + ")";
            }
            doc_.equation(aligned({
                "M &= \\sum m_i = " + m + " = " + tn(t.mass) + unit("kg"),
                "C &= \\frac{\\sum m_i c_i}{M} = \\frac{" + mc + "}{" + tn(t.mass) + "} = " + col(t.centre) + unit("m"),
                "I_C &= \\sum \\left(I_i + m_i d_i^2\\right),\\quad d_i = |c_i - C|",
                "&= " + icn + " = " + tn(t.inertia) + unit("kg\\,m^2"),
            }));
        }
        if (t.pin) {
            const double d = (t.centre - *t.pin).norm();
            doc_.paragraph(line()
                               .t(who + " (" + partNames(t) + ") turns about the fixed pin ")
                               .m("O = " + row(*t.pin) + unit("m"))
                               .t(":"));
            doc_.equation("I_O = I_C + M d^2 = " + tn(t.inertia) + " + " + tn(t.mass) + " \\cdot " + texSquare(d) + " = " +
                          tn(t.pinInertia) + unit("kg\\,m^2") + ",\\qquad d = |C - O| = " + tn(d) + unit("m"));
        }
    }

    double sideMass(const CollisionRecord& c, int k) const {
        const SideTrace& t = c.sides[size_t(k)];
        return t.parts.empty() ? lesson_.bodies[size_t(k == 0 ? c.body1 : c.body2)].mass : t.mass;
    }
    double sideInertia(const CollisionRecord& c, int k) const {
        const SideTrace& t = c.sides[size_t(k)];
        if (t.pin) return t.pinInertia;
        return t.parts.empty() ? lesson_.bodies[size_t(k == 0 ? c.body1 : c.body2)].inertia : t.inertia;
    }

    void energy(const CollisionRecord& c, bool work) {
        const ConservationAudit& a = c.audit;
        if (work) {
            doc_.paragraph(line()
                               .t("Kinetic energy before ")
                               .m(tn(a.energyBefore) + unit("J"))
                               .t(", after ")
                               .m(tn(a.energyAfter) + unit("J"))
                               .t(": the blow does work ")
                               .m(tn(a.energyAfter - a.energyBefore) + unit("J"))
                               .t("."));
            return;
        }
        LineBuilder l = line()
                            .t("Kinetic energy before ")
                            .m(tn(a.energyBefore) + unit("J"))
                            .t(", after ")
                            .m(tn(a.energyAfter) + unit("J"))
                            .t(", lost ")
                            .m(tn(a.energyLost) + unit("J"));
        if (a.energyBefore > 0) l.t(" (").m(tn(100 * a.energyLost / a.energyBefore) + "\\%").t(")");
        doc_.paragraph(l.t("."));
    }

    void blow(const CollisionRecord& c, const std::string& tag) {
        const std::string who = name(c.body1);
        doc_.heading(tag + "A blow on " + who, 3);
        const SideTrace& t = c.sides[0];
        const Vec2 J = c.blowImpulse;
        doc_.paragraph(line()
                           .t("At ")
                           .m("t = " + tn(c.time) + unit("s"))
                           .t(" the impulse ")
                           .m("J = " + col(J) + kNs)
                           .t(" acts at ")
                           .m("P = " + row(c.blowPoint) + unit("m"))
                           .t(". Before it: ")
                           .m("v_- = " + row(c.before[0].velocity) + kMs + ",\\ \\omega_- = " +
                              tn(c.before[0].angularVelocity) + kRad)
                           .t("."));
        massProperties(t, capitalised(who));
        const double M = sideMass(c, 0);
        if (t.pin) {
            const Vec2 r = c.blowPoint - *t.pin;
            const double rxJ = cross(r, J);
            doc_.paragraph(line().t("About the pin the reaction has no moment, so"));
            doc_.equation(aligned({
                "r &= P - O = " + col(r) + unit("m"),
                "\\Delta\\omega &= I_O^{-1}\\,(r \\times J) = \\frac{" + tn(r.x()) + " \\cdot " + tp(J.y()) + " - " +
                    tp(r.y()) + " \\cdot " + tp(J.x()) + "}{" + tn(t.pinInertia) + "} = " + tn(rxJ / t.pinInertia) + kRad,
                "\\omega_+ &= \\omega_- + \\Delta\\omega = " + tn(c.after[0].angularVelocity) + kRad,
                "v_+ &= \\omega_+ \\hat z \\times (C - O) = " + col(c.after[0].velocity) + kMs,
                "J_{\\text{pin}} &= M (v_+ - v_-) - J = " + col(t.pinImpulse) + kNs,
            }));
        } else {
            const Vec2 C = t.parts.empty() ? stateAt(result_, c.time)[size_t(c.body1)].position : t.centre;
            const double I = sideInertia(c, 0);
            const Vec2 r = c.blowPoint - C;
            const double rxJ = cross(r, J);
            // A welded side's record holds the struck body's own centre: the combined centre's
            // velocity follows by rigid-body kinematics, V = v + omega z x (C - c).
            Vec2 own = C;
            for (const PartTrace& p : t.parts)
                if (p.body == c.body1) own = p.centre;
            const Vec2 arm = C - own;
            const Vec2 vBefore = c.before[0].velocity + cross(c.before[0].angularVelocity, arm);
            const Vec2 vAfter = c.after[0].velocity + cross(c.after[0].angularVelocity, arm);
            doc_.equation(aligned({
                "\\Delta v &= \\frac{J}{M} = \\frac{1}{" + tn(M) + "}" + col(J) + " = " + col(J / M) + kMs,
                (t.welded() ? "V_+ &= V_- + \\Delta v = " + col(vBefore) + " + " + col(J / M) + " = " + col(vAfter) + kMs +
                                  "\\quad\\text{(the combined centre)}"
                            : "v_+ &= v_- + \\Delta v = " + col(c.after[0].velocity) + kMs),
                "r &= P - C = " + col(r) + unit("m"),
                "\\Delta\\omega &= I^{-1}\\,(r \\times J) = \\frac{" + tn(r.x()) + " \\cdot " + tp(J.y()) + " - " +
                    tp(r.y()) + " \\cdot " + tp(J.x()) + "}{" + tn(I) + "} = " + tn(rxJ / I) + kRad,
                "\\omega_+ &= \\omega_- + \\Delta\\omega = " + tn(c.after[0].angularVelocity) + kRad,
            }));
        }
        energy(c, true);
    }

    void ropeJerk(const CollisionRecord& c, const std::string& tag) {
        doc_.heading(tag + "The rope jerks taut", 3);
        if (c.body2 >= 0) return ropeJerkBetween(c);
        const Vec2& u = c.normal;
        const double vr = c.before[0].velocity.dot(u), vrAfter = c.after[0].velocity.dot(u);
        doc_.paragraph(line()
                           .t("At ")
                           .m("t = " + tn(c.time) + unit("s"))
                           .t(" the rope on " + name(c.body1) + " reaches its length, along ")
                           .m("u = " + col(u))
                           .t(" (from the anchor to the body). Only the component along ")
                           .m("u")
                           .t(" changes:"));
        doc_.equation(aligned({
            "v_{r-} &= v_- \\cdot u = " + tn(vr) + kMs,
            "v_{r+} &= -e\\, v_{r-} = -" + tn(c.restitution) + " \\cdot " + tp(vr) + " = " + tn(vrAfter) + kMs,
            "J &= M\\,(v_{r+} - v_{r-}) = " + tn(sideMass(c, 0)) + " \\cdot (" + tn(vrAfter) + " - " + tp(vr) + ") = " +
                tn(c.impulse) + kNs,
            "v_+ &= " + col(c.after[0].velocity) + kMs,
        }));
        energy(c, false);
    }

    // A rope between two bodies: the lecture's impulse formula with the rope as the contact, the
    // stretching speed s at the ties in place of the approach speed.
    void ropeJerkBetween(const CollisionRecord& c) {
        const PointTrace& pt = c.points[0];
        const bool rot = pt.angular1 != 0 || pt.angular2 != 0;
        doc_.paragraph(line()
                           .t("At ")
                           .m("t = " + tn(c.time) + unit("s"))
                           .t(" the rope between " + name(c.body1) + " (1) and " + name(c.body2) + " (2) reaches its length, along ")
                           .m("u = " + col(c.normal))
                           .t(" (from the tie on 1 to the tie on 2). It pulls the two together with an impulse ")
                           .m("J")
                           .t(" along the rope: 1 receives ")
                           .m("+J u")
                           .t(", 2 receives ")
                           .m("-J u")
                           .t("."));
        const std::string den = "\\frac{1}{m_1} + \\frac{1}{m_2}" +
                                std::string(rot ? " + \\frac{(r_1 \\times u)^2}{I_1} + \\frac{(r_2 \\times u)^2}{I_2}" : "");
        const std::string denNum = tn(pt.invMass1) + " + " + tn(pt.invMass2) +
                                   (rot ? " + " + tn(pt.angular1) + " + " + tn(pt.angular2) : "");
        doc_.equation(aligned({
            "s_- &= u \\cdot (v_{2-} - v_{1-}) = " + tn(pt.vn) + kMs + "\\quad\\text{(the ties moving apart)}",
            "s_+ &= -e\\, s_- = -" + tn(c.restitution) + " \\cdot " + tp(pt.vn) + " = " + tn(pt.vnAfter) + kMs,
            "J &= \\frac{(1 + e)\\, s_-}{" + den + "} = \\frac{" + tn(pt.numerator) + "}{" + denNum + "} = " + tn(c.impulse) + kNs,
            "v_{1+} &= v_{1-} + \\frac{J}{m_1} u = " + col(c.after[0].velocity) + kMs,
            "v_{2+} &= v_{2-} - \\frac{J}{m_2} u = " + col(c.after[1].velocity) + kMs,
        }));
        energy(c, false);
    }

    void sticking(const CollisionRecord& c, const std::string& tag) {
        const StickTrace& st = *c.stick;
        doc_.heading(tag + "A sticking impact (perfectly plastic, no slip)", 3);
        if (st.stopsDead) {
            doc_.paragraph(line().t(name(c.body1) + " and " + name(c.body2) +
                                    " stick; one is static, so the other stops dead: ").m("v_+ = 0,\\ \\omega_+ = 0").t("."));
            energy(c, false);
            return;
        }
        const bool pinned = bool(st.combined.pin);
        if (!pinned) {
            doc_.paragraph(line().t("Perfectly plastic, no slip: linear momentum is conserved,"));
            doc_.equation("m_1 v_{1-} + m_2 v_{2-} = " + tn(sideMass(c, 0)) + " " + col(c.before[0].velocity) + " + " +
                          tn(sideMass(c, 1)) + " " + col(c.before[1].velocity) + " = " + col(st.momentum) +
                          unit("kg\\,m/s") + " = M\\,V_+");
        } else {
            doc_.paragraph(line().t("The pin takes an impulse, so only the angular momentum about the pin is conserved."));
        }
        doc_.paragraph(line().t("The combined body:"));
        if (st.combined.welded() || st.combined.pin) massProperties(st.combined, "It");
        else
            doc_.equation("M = " + tn(st.combined.mass) + unit("kg") + ",\\quad C = " + row(st.combined.centre) +
                          ",\\quad I_C = " + tn(st.combined.inertia) + unit("kg\\,m^2"));
        doc_.paragraph(line()
                           .t("Angular momentum about ")
                           .t(pinned ? "the pin " : "the combined centre ")
                           .m(row(st.reference) + unit("m"))
                           .t(" (the sum of ")
                           .m("m\\,(c - O) \\times v + I\\,\\omega")
                           .t(" over the bodies before) is conserved:"));
        if (!pinned)
            doc_.equation(aligned({
                "L_C &= " + tn(st.angularMomentum) + unit("kg\\,m^2/s"),
                "V_+ &= \\frac{P}{M} = \\frac{1}{" + tn(st.combined.mass) + "}" + col(st.momentum) + " = " +
                    col(st.velocity) + kMs,
                "\\omega_+ &= \\frac{L_C}{I_C} = \\frac{" + tn(st.angularMomentum) + "}{" + tn(st.combined.inertia) +
                    "} = " + tn(st.angularVelocity) + kRad,
            }));
        else
            doc_.equation(aligned({
                "L_O &= " + tn(st.angularMomentum) + unit("kg\\,m^2/s"),
                "\\omega_+ &= \\frac{L_O}{I_O} = \\frac{" + tn(st.angularMomentum) + "}{" + tn(st.combined.pinInertia) +
                    "} = " + tn(st.angularVelocity) + kRad,
                "V_+ &= \\omega_+ \\hat z \\times (C - O) = " + col(st.velocity) + kMs,
                "J_{\\text{pin}} &= " + col(st.combined.pinImpulse) + kNs,
            }));
        energy(c, false);
    }

    // The textbook method for a free body striking a pinned one: angular momentum about the pin
    // and restitution at the contact, the record's numbers substituted.
    void pinnedMethod(const CollisionRecord& c, const std::string& tag) {
        const bool p1 = bool(c.sides[0].pin), p2 = bool(c.sides[1].pin);
        if (c.pointCount != 1 || c.friction || p1 == p2) return;
        const int kp = p1 ? 0 : 1, ko = 1 - kp;
        const SideTrace& t = c.sides[size_t(kp)];
        const int other = ko == 0 ? c.body1 : c.body2;
        if (lesson_.bodies[size_t(other)].isStatic || c.sides[size_t(ko)].welded()) return;
        const PointTrace& pt = c.points[0];
        const double m = sideMass(c, ko), I = sideInertia(c, ko);
        const Vec2 ro = pt.point - (ko == 0 ? pt.r1 : pt.r2) - *t.pin;
        const std::string P = std::to_string(kp + 1), Q = std::to_string(ko + 1);
        const auto L = [&](const std::array<BodyState, 2>& st) {
            return std::array<double, 3>{m * cross(ro, st[size_t(ko)].velocity), I * st[size_t(ko)].angularVelocity,
                                         t.pinInertia * st[size_t(kp)].angularVelocity};
        };
        const auto Lb = L(c.before), La = L(c.after);
        doc_.heading(tag + "Method 1: angular momentum about the pin", 3);
        doc_.paragraph(line()
                           .t("The pin's impulse has no moment about ")
                           .m("O")
                           .t(", so the angular momentum of both bodies about ")
                           .m("O")
                           .t(" is conserved, and Newton's restitution holds at the contact point:"));
        doc_.equation(aligned({
            "m_" + Q + " (c_" + Q + " - O) \\times v_{" + Q + "-} + I_" + Q + " \\omega_{" + Q + "-} + I_O \\omega_{" + P +
                "-} &= m_" + Q + " (c_" + Q + " - O) \\times v_{" + Q + "+} + I_" + Q + " \\omega_{" + Q +
                "+} + I_O \\omega_{" + P + "+}",
            "(v_{p_1+} - v_{p_2+}) \\cdot n &= -e\\,(v_{p_1-} - v_{p_2-}) \\cdot n,\\qquad v_{p_" + P + "+} = \\omega_{" +
                P + "+} \\hat z \\times r_" + P,
        }));
        doc_.paragraph(line()
                           .t("With ")
                           .m("c_" + Q + " - O = " + row(ro) + unit("m") + ",\\ m_" + Q + " = " + tn(m) + ",\\ I_" + Q +
                              " = " + tn(I) + ",\\ I_O = " + tn(t.pinInertia))
                           .t(":"));
        doc_.equation(aligned({
            "L_{O-} &= " + tn(Lb[0]) + " + " + tp(Lb[1]) + " + " + tp(Lb[2]) + " = " + tn(Lb[0] + Lb[1] + Lb[2]) +
                unit("kg\\,m^2/s"),
            "(v_{p_1+} - v_{p_2+}) \\cdot n &= -" + tn(c.restitution) + " \\cdot " + tp(pt.vn) + " = " +
                tn(-c.restitution * pt.vn) + kMs,
        }));
        doc_.paragraph(line().t("The two equations in the two unknowns give"));
        doc_.equation(aligned({
            "v_{" + Q + "+} &= " + col(c.after[size_t(ko)].velocity) + kMs + ",\\quad \\omega_{" + Q + "+} = " +
                tn(c.after[size_t(ko)].angularVelocity) + kRad + ",\\quad \\omega_{" + P + "+} = " +
                tn(c.after[size_t(kp)].angularVelocity) + kRad,
            "L_{O+} &= " + tn(La[0]) + " + " + tp(La[1]) + " + " + tp(La[2]) + " = " + tn(La[0] + La[1] + La[2]) +
                unit("kg\\,m^2/s"),
        }));
        doc_.paragraph(line()
                           .t("Method 2 below, the impulse form with the effective mass at the contact ")
                           .m("1/m_{\\text{eff}} = 1/m_" + Q + " + (r_" + Q + " \\times n)^2/I_" + Q + " + (r_" + P +
                              " \\times n)^2/I_O")
                           .t(", gives the same."));
    }

    void collision(size_t k) {
        const CollisionRecord& c = result_.collisions[k];
        const std::string tag = result_.collisions.size() > 1 ? "Collision " + std::to_string(k + 1) + ": " : "";
        const std::string eventTag = result_.collisions.size() > 1 ? "Event " + std::to_string(k + 1) + ": " : "";
        if (c.kind == RecordKind::Blow) return blow(c, eventTag);
        if (c.kind == RecordKind::RopeJerk) return ropeJerk(c, eventTag);
        instant(c, k, tag);
        lineOfAction(c, k, tag);
        // The same steps as the worked solution: the sides' mass properties, then the impact.
        bool detail = false;
        for (const SideTrace& t : c.sides) detail = detail || t.welded() || t.pin;
        if (detail) doc_.heading(tag + "The bodies' mass properties", 3);
        for (int i = 0; i < 2; ++i)
            if (c.sides[size_t(i)].welded() || c.sides[size_t(i)].pin)
                massProperties(c.sides[size_t(i)], "Body " + std::to_string(i + 1));
        if (c.stick) return sticking(c, tag);
        chainDescription(c, tag);
        if (c.models.rotation) arms(c, tag);
        components(c, tag);
        if (c.localFrame) localFrame(c, tag);
        pinnedMethod(c, tag);
        impulse(c, tag);
        after(c, tag);
        chain(c, tag);
        for (const SideTrace& t : c.sides)
            if (t.pin) {
                doc_.heading(tag + "The pin's reaction", 3);
                doc_.equation("J_{\\text{pin}} = M\\,(V_+ - V_-) - J = " + col(t.pinImpulse) + kNs);
            }
        if (c.localFrame) agree(c, tag);
        audit(c, tag);
    }

    // A side on a hinged chain: its bodies and pins, as the worked solution lists them.
    void chainDescription(const CollisionRecord& c, const std::string& tag) {
        for (int i = 0; i < 2; ++i) {
            const auto& ch = c.sides[size_t(i)].chain;
            if (!ch) continue;
            doc_.heading(tag + "The hinged chain", 3);
            doc_.paragraph(line().t("Body " + std::to_string(i + 1) + " (" + name(i == 0 ? c.body1 : c.body2) + ") is one of " +
                                    std::to_string(ch->members.size()) +
                                    " bodies joined by frictionless pins, which move together:"));
            std::vector<std::string> rows;
            for (const ChainMemberTrace& m : ch->members)
                rows.push_back("\\text{" + name(m.body) + "}: &\\quad m = " + tn(m.mass) + unit("kg") + ",\\quad I = " +
                               tn(m.inertia) + unit("kg m^2") + ",\\quad c = " + row(m.centre) + unit("m"));
            doc_.equation(aligned(rows));
            for (const HingeTrace& h : ch->hinges)
                doc_.paragraph(h.body2 < 0 ? line().t(capitalised(name(h.body1)) + " turns on a fixed pin at ").m(row(h.point) + unit("m")).t(".")
                                           : line().t(capitalised(name(h.body1)) + " and " + name(h.body2) + " are hinged at ")
                                                 .m(row(h.point) + unit("m"))
                                                 .t("."));
            doc_.paragraph(line().t("The unknowns: each body's velocity and spin after, and each pin's reaction impulse; "
                                    "each pin keeps its two bodies' points together."));
        }
    }

    // A side on a hinged chain: the pins' reactions, then each body's impulse-momentum equations
    // with the recorded numbers (the impulses on it and their moments about its centre).
    void chain(const CollisionRecord& c, const std::string& tag) {
        for (int side = 0; side < 2; ++side) {
            const auto& ch = c.sides[size_t(side)].chain;
            if (!ch || c.pointCount != 1) continue;
            const PointTrace& pt = c.points[0];
            const Vec2 J = (side == 0 ? 1.0 : -1.0) * (pt.j * c.normal + pt.jt * c.tangent);
            doc_.heading(tag + "The hinged chain: impulse and momentum for each body", 3);
            doc_.paragraph(line().t("Each pin's reaction impulse, on the first body named (the second takes the opposite):"));
            std::vector<std::string> rows;
            for (const HingeTrace& h : ch->hinges)
                rows.push_back("J_{\\text{" + std::string(h.body2 < 0 ? "pin" : "hinge") + "}} &= " + col(h.impulse) + kNs +
                               "\\quad\\text{(" + (h.body2 < 0 ? "fixed pin on " + name(h.body1)
                                                                  : name(h.body1) + " from " + name(h.body2)) +
                               " at }" + row(h.point) + unit("m") + "\\text{)}");
            doc_.equation(aligned(rows));
            for (size_t m = 0; m < ch->members.size(); ++m) {
                const ChainMemberTrace& mt = ch->members[m];
                const MemberBalance bal = memberBalance(*ch, m, pt.point, J);
                std::string terms, moments;
                for (size_t k = 0; k < bal.terms.size(); ++k) {
                    terms += (k ? " + " : "") + col(bal.terms[k].impulse);
                    moments += (k ? " + " : "") + col(bal.terms[k].arm) + " \\times " + col(bal.terms[k].impulse);
                }
                doc_.paragraph(line().t(capitalised(name(mt.body)) + ":"));
                doc_.equation(aligned({"m\\,(v_+ - v_-) &= " + terms + " = " + col(bal.sum) + kNs + ",\\quad v_+ = " +
                                           col(mt.after.velocity) + kMs,
                                       "I\\,(\\omega_+ - \\omega_-) &= " + moments + " = " + tn(bal.moment) + unit("N m s") +
                                           ",\\quad \\omega_+ = " + tn(mt.after.angularVelocity) + kRad}));
            }
        }
    }

    void instant(const CollisionRecord& c, size_t k, const std::string& tag) {
        doc_.heading(tag + "The instant of impact", 3);
        const std::string n1 = name(c.body1), n2 = name(c.body2);
        const bool rot = c.models.rotation;
        if (c.time == 0)
            doc_.paragraph(line().t(n1 + " and " + n2 + " touch at the start (").m("t = 0").t(")."));
        else if (k > 0)
            doc_.paragraph(line().t(n1 + " and " + n2 + " collide at ").m("t = " + tn(c.time) + unit("s")).t("."));
        else {
            doc_.paragraph(line()
                               .t(n1 + " and " + n2 + " first touch at ")
                               .m("t = " + tn(c.time) + unit("s"))
                               .t(c.models.gravity ? ", found exactly along their parabolas under gravity."
                                                   : ", found exactly along their straight paths."));
            const std::vector<Body> at = stateAt(result_, c.time);
            std::vector<std::string> rows;
            for (int i : {c.body1, c.body2})
                if (!lesson_.bodies[size_t(i)].isStatic)
                    rows.push_back(
                        "x_{" + std::to_string(i == c.body1 ? 1 : 2) + "} &= " + row(at[size_t(i)].position) +
                        unit("m") +
                        (rot ? ",\\quad \\theta = " + tn(degreesInRange(at[size_t(i)].angle)) + "^\\circ" : ""));
            doc_.paragraph(line().t("The centres are then at"));
            doc_.equation(aligned(rows));
        }
        doc_.paragraph(line()
                           .t("Body 1 is " + n1 + ", body 2 is " + n2 + "; the normal ")
                           .m("n")
                           .t(" points from body 1 to body 2. The velocities before the collision:"));
        std::string v =
            "v_{1-} = " + col(c.before[0].velocity) + kMs + ",\\qquad v_{2-} = " + col(c.before[1].velocity) + kMs;
        if (rot)
            v += ",\\qquad \\omega_{1-} = " + tn(c.before[0].angularVelocity) + kRad +
                 ",\\quad \\omega_{2-} = " + tn(c.before[1].angularVelocity) + kRad;
        doc_.equation(v);
        if (c.orderDependent)
            doc_.paragraph(
                line().t("Note: another contact with one of these bodies approaches exactly as fast at this "
                         "instant; the contacts are resolved one pair at a time in the lesson's order, so "
                         "listing the bodies in another order can change this result."));
    }

    void lineOfAction(const CollisionRecord& c, size_t k, const std::string& tag) {
        doc_.heading(tag + "The line of action", 3);
        if (c.pointCount == 2)
            doc_.paragraph(line()
                               .t("Face on face: two contact points, ")
                               .m(row(c.points[0].point))
                               .t(" and ")
                               .m(row(c.points[1].point))
                               .t(" m, solved together."));
        else
            doc_.paragraph(
                line()
                    .t("Contact: " + contactDescription(c.points[0].feature, name(c.body1), name(c.body2)) + ", at ")
                    .m(row(c.points[0].point) + unit("m"))
                    .t(". The line of action is the normal there:"));
        doc_.equation("n = " + col(c.normal) + ",\\qquad p = n_\\perp = " + col(c.tangent));
        if (k == 0 && !settings_.impactFigure.empty())
            doc_.figure(settings_.impactFigure, line()
                                                    .t("At the impact: the contact point, ")
                                                    .m("n")
                                                    .t(" (red), ")
                                                    .m("p")
                                                    .t(" (green) and the impulses ")
                                                    .m("j\\,n")
                                                    .t(" on body 1 and ")
                                                    .m("-j\\,n")
                                                    .t(" on body 2; the velocity arrows show the velocities after."));
    }

    void arms(const CollisionRecord& c, const std::string& tag) {
        doc_.heading(tag + "Arms and contact-point velocities", 3);
        doc_.paragraph(line()
                           .t("The arms ")
                           .m("r_1")
                           .t(", ")
                           .m("r_2")
                           .t(" go from each centre of mass to the contact; the "
                              "material points there move at ")
                           .m("v_p = v + \\omega \\times r")
                           .t(":"));
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[size_t(k)];
            if (c.pointCount == 2) doc_.paragraph(line().t("Point " + std::to_string(k + 1) + ":"));
            doc_.equation(aligned({
                "r_1 &= " + col(pt.r1) + unit("m") + ",\\qquad r_2 = " + col(pt.r2) + unit("m"),
                "v_{p_1-} &= v_{1-} + \\omega_{1-} \\times r_1 = " + col(c.before[0].velocity) + " + " +
                    tp(c.before[0].angularVelocity) + "\\,\\hat z \\times " + col(pt.r1) + " = " + col(pt.vp1) + kMs,
                "v_{p_2-} &= v_{2-} + \\omega_{2-} \\times r_2 = " + col(c.before[1].velocity) + " + " +
                    tp(c.before[1].angularVelocity) + "\\,\\hat z \\times " + col(pt.r2) + " = " + col(pt.vp2) + kMs,
            }));
        }
    }

    void components(const CollisionRecord& c, const std::string& tag) {
        doc_.heading(tag + "Components along the line of action", 3);
        const bool rot = c.models.rotation;
        const std::string v1 = rot ? "v_{p_1-}" : "v_{1-}", v2 = rot ? "v_{p_2-}" : "v_{2-}";
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[size_t(k)];
            if (c.pointCount == 2) doc_.paragraph(line().t("Point " + std::to_string(k + 1) + ":"));
            doc_.equation(aligned({
                "v^n_{1-} &= n \\cdot " + v1 + " = " + tn(pt.vn1) + kMs + ",\\qquad v^n_{2-} = n \\cdot " + v2 + " = " +
                    tn(pt.vn2) + kMs,
                "(" + v1 + " - " + v2 + ") \\cdot n &= " + tn(pt.vn) + kMs,
                "(" + v1 + " - " + v2 + ") \\cdot p &= " + tn(pt.vt) + kMs,
            }));
            doc_.paragraph(line()
                               .t(pt.vn > 0 ? "The bodies approach along " : "This point does not approach along ")
                               .m("n")
                               .t(c.models.friction ? "; the sliding speed across the contact is the component along "
                                                    : "; no force acts along ")
                               .m("p")
                               .t("."));
        }
    }

    void localFrame(const CollisionRecord& c, const std::string& tag) {
        const LocalFrameSolution& f = *c.localFrame;
        const Body& b1 = lesson_.bodies[size_t(c.body1)];
        const Body& b2 = lesson_.bodies[size_t(c.body2)];
        doc_.heading(tag + "Method 1: the local frame (n, p)", 3);
        doc_.paragraph(line().t("The velocities in the collision's own frame:"));
        doc_.equation(aligned({
            "v^n_{1-} &= v_{1-} \\cdot n = " + tn(f.v1n) + kMs + ", & v^p_{1-} &= v_{1-} \\cdot p = " + tn(f.v1p) + kMs,
            "v^n_{2-} &= v_{2-} \\cdot n = " + tn(f.v2n) + kMs + ", & v^p_{2-} &= v_{2-} \\cdot p = " + tn(f.v2p) + kMs,
        }));
        doc_.paragraph(line()
                           .t("No force acts along ")
                           .m("p")
                           .t(", so the ")
                           .m("p")
                           .t(" components do not change: ")
                           .m("v^p_{1+} = v^p_{1-}")
                           .t(", ")
                           .m("v^p_{2+} = v^p_{2-}")
                           .t("."));
        const std::string e = tn(lesson_.settings.restitution);
        if (b1.isStatic || b2.isStatic) {
            doc_.paragraph(line().t("A static body keeps its velocity; along ").m("n").t(" restitution gives"));
            doc_.equation("v^n_{1+} - v^n_{2+} = -e\\,(v^n_{1-} - v^n_{2-}) = -" + e + "\\,(" + tn(f.v1n) + " - " +
                          tp(f.v2n) + ")");
        } else {
            const std::string m1 = tn(b1.mass), m2 = tn(b2.mass);
            doc_.paragraph(line().t("Along ").m("n").t(", momentum is conserved and restitution holds:"));
            doc_.equation(aligned({"m_1 v^n_{1-} + m_2 v^n_{2-} &= m_1 v^n_{1+} + m_2 v^n_{2+}",
                                   "v^n_{1+} - v^n_{2+} &= -e\\,(v^n_{1-} - v^n_{2-})"}));
            doc_.paragraph(line().t("Solving for ").m("v^n_{1+}").t(" and substituting the numbers:"));
            doc_.equation(aligned({
                "v^n_{1+} &= \\frac{m_1 v^n_{1-} + m_2 v^n_{2-} - e\\, m_2 (v^n_{1-} - v^n_{2-})}{m_1 + m_2} = "
                "\\frac{" +
                    m1 + " \\cdot " + tp(f.v1n) + " + " + m2 + " \\cdot " + tp(f.v2n) + " - " + e + " \\cdot " + m2 +
                    " \\cdot (" + tn(f.v1n) + " - " + tp(f.v2n) + ")}{" + m1 + " + " + m2 + "}",
                "v^n_{2+} &= v^n_{1+} + e\\,(v^n_{1-} - v^n_{2-}) = " + tn(f.v1nAfter) + " + " + e + " \\cdot (" +
                    tn(f.v1n) + " - " + tp(f.v2n) + ")",
            }));
        }
        doc_.equation(aligned({
            "v^n_{1+} &= " + tn(f.v1nAfter) + kMs + ", & v^p_{1+} &= " + tn(f.v1pAfter) + kMs,
            "v^n_{2+} &= " + tn(f.v2nAfter) + kMs + ", & v^p_{2+} &= " + tn(f.v2pAfter) + kMs,
        }));
        doc_.paragraph(line().t("Back in the world frame, ").m("v_+ = v^n_+\\, n + v^p_+\\, p").t(":"));
        doc_.equation(aligned({
            "v_{1+} &= " + tn(f.v1nAfter) + "\\, n + " + tp(f.v1pAfter) + "\\, p = " + col(f.v1After) + kMs,
            "v_{2+} &= " + tn(f.v2nAfter) + "\\, n + " + tp(f.v2pAfter) + "\\, p = " + col(f.v2After) + kMs,
        }));
    }

    void impulse(const CollisionRecord& c, const std::string& tag) {
        const bool rot = c.models.rotation;
        const std::string title = c.localFrame ? "method 2: the impulse j" : "the impulse j";
        doc_.heading(tag + capitalised(title), 3);
        if (c.restingContact)
            doc_.paragraph(line()
                               .t("The rebound would rise less than the touching tolerance: this is resting contact, ")
                               .m("e = 0")
                               .t("."));
        const std::string v = rot ? "(v_{p_1-} - v_{p_2-})" : "(v_{1-} - v_{2-})";
        const std::string angular =
            "[(I_1^{-1}(r_1 \\times n)) \\times r_1 + (I_2^{-1}(r_2 \\times n)) \\times r_2] \\cdot n";
        doc_.equation("j = \\frac{-(1 + e)\\, " + v + " \\cdot n}{\\frac{1}{m_1} + \\frac{1}{m_2}" +
                      (rot ? " + " + angular : std::string()) + "}");
        if (c.pointCount != 1 || c.friction) return impulseTogether(c, v);
        const PointTrace& pt = c.points[0];
        const Body& b1 = lesson_.bodies[size_t(c.body1)];
        const Body& b2 = lesson_.bodies[size_t(c.body2)];
        doc_.paragraph(line().t("The numerator:"));
        doc_.equation("-(1 + e)\\, " + v + " \\cdot n = -(1 + " + tn(c.restitution) + ") \\times " + tp(pt.vn) + " = " +
                      tn(pt.numerator) + kMs);
        doc_.paragraph(
            line().t("The denominator, term by term (a static body's terms are 0: infinite mass and inertia):"));
        const bool chained = c.sides[0].chain || c.sides[1].chain;
        std::vector<std::string> rows;
        if (chained) {
            // A side on a hinged chain is one term: the chain's inverse mass along n at the contact.
            for (int k = 0; k < 2; ++k) {
                const std::string i = std::to_string(k + 1);
                const double inv = k == 0 ? pt.invMass1 : pt.invMass2, ang = k == 0 ? pt.angular1 : pt.angular2;
                if (c.sides[size_t(k)].chain)
                    rows.push_back("n \\cdot K_" + i + " n &= " + tn(inv) + unit("kg^{-1}") +
                                   "\\quad\\text{(the hinged chain's inverse mass at the contact)}");
                else
                    rows.push_back("\\frac{1}{m_" + i + "} + \\frac{(r_" + i + " \\times n)^2}{I_" + i + "} &= " + tn(inv) +
                                   " + " + tn(ang) + unit("kg^{-1}"));
            }
        } else {
            rows.push_back("\\frac{1}{m_1} &= " + tn(pt.invMass1) + unit("kg^{-1}") + ",\\qquad \\frac{1}{m_2} = " +
                           tn(pt.invMass2) + unit("kg^{-1}"));
        }
        if (rot && !chained) {
            const auto term = [&](int k, const Body& b, double value) {
                const std::string i = std::to_string(k);
                const bool pin = bool(c.sides[size_t(k - 1)].pin);
                const std::string I = pin ? "I_O" : "I_" + i;
                return "[(I_" + i + "^{-1}(r_" + i + " \\times n)) \\times r_" + i + "] \\cdot n &= \\frac{(r_" + i +
                       " \\times n)^2}{" + I + "}" +
                       (b.isStatic ? "" : " = \\frac{(r_" + i + " \\times n)^2}{" + tn(sideInertia(c, k - 1)) + "}") +
                       " = " + tn(value) + (pin ? "\\quad\\text{(about the pin; } 1/m_" + i + " = 0\\text{)}" : "");
            };
            rows.push_back(term(1, b1, pt.angular1));
            rows.push_back(term(2, b2, pt.angular2));
        }
        std::string sum = tn(pt.invMass1) + " + " + tn(pt.invMass2);
        if (rot) sum += " + " + tn(pt.angular1) + " + " + tn(pt.angular2);
        rows.push_back("\\text{denominator} &= " + sum + " = " + tn(pt.denominator) + unit("kg^{-1}"));
        doc_.equation(aligned(rows));
        doc_.paragraph(line().t("So"));
        doc_.equation("j = \\frac{" + tn(pt.numerator) + "}{" + tn(pt.denominator) + "} = " + tn(pt.j) + kNs);
        doc_.paragraph(line()
                           .m("j < 0")
                           .t(": body 1 receives ")
                           .m("j\\,n")
                           .t(", body 2 receives ")
                           .m("-j\\,n")
                           .t(" (equal and opposite)."));
    }


    // Two points solved together, or friction: each point's terms on its own, then the joint solve
    // (K lambda = b, lambda = -j) and Coulomb's limit, as the solver recorded them.
    void impulseTogether(const CollisionRecord& c, const std::string& v) {
        const bool rot = c.models.rotation;
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[size_t(k)];
            const double den = pt.invMass1 + pt.invMass2 + pt.angular1 + pt.angular2;
            if (c.pointCount == 2) doc_.paragraph(line().t("Point " + std::to_string(k + 1) + ", on its own:"));
            std::string terms = tn(pt.invMass1) + " + " + tn(pt.invMass2);
            if (rot) terms += " + " + tn(pt.angular1) + " + " + tn(pt.angular2);
            doc_.equation(aligned({
                "-(1 + e)\\, " + v + " \\cdot n &= -(1 + " + tn(c.restitution) + ") \\times " + tp(pt.vn) + " = " + tn(pt.numerator) + kMs,
                "\\text{denominator} &= " + terms + " = " + tn(den) + unit("kg^{-1}"),
            }));
            if (c.pointCount == 1)
                doc_.paragraph(line()
                                   .t("Without friction ")
                                   .m("j")
                                   .t(" would be ")
                                   .m("\\frac{" + tn(pt.numerator) + "}{" + tn(den) + "}")
                                   .t("; friction changes it below."));
        }
        if (c.joint) {
            const JointSolve& js = *c.joint;
            doc_.paragraph(line()
                               .t("Both points together, with the impulse magnitudes ")
                               .m("\\lambda_k = -j_k \\geq 0")
                               .t(" and the effective-mass matrix ")
                               .m("K")
                               .t(" of the two normal rows:"));
            doc_.equation("\\begin{pmatrix} " + tn(js.K[0][0]) + " & " + tn(js.K[0][1]) + " \\\\ " + tn(js.K[1][0]) +
                          " & " + tn(js.K[1][1]) + " \\end{pmatrix} \\begin{pmatrix} \\lambda_1 \\\\ \\lambda_2 "
                          "\\end{pmatrix} = \\begin{pmatrix} " + tn(js.b[0]) + " \\\\ " + tn(js.b[1]) + " \\end{pmatrix}");
            if (!js.active[0] || !js.active[1])
                doc_.paragraph(line().t("A point whose impulse would pull, or that already separates, takes none."));
            std::vector<std::string> rows;
            for (int k = 0; k < 2; ++k)
                rows.push_back("j_" + std::to_string(k + 1) + " &= " + tn(c.points[size_t(k)].j) + kNs +
                               (js.active[size_t(k)] ? "" : "\\quad\\text{(this point separates by itself)}"));
            rows.push_back("j &= j_1 + j_2 = " + tn(c.impulse) + kNs);
            doc_.equation(aligned(rows));
        }
        if (c.friction) {
            const FrictionTrace& f = *c.friction;
            doc_.paragraph(line()
                               .t("Friction (Coulomb, ")
                               .m("\\mu = " + tn(f.mu))
                               .t("): to stop the sliding would take the tangential impulse ")
                               .m(tn(f.stickingImpulse) + kNs)
                               .t("; the limit is ")
                               .m("\\mu\\,|j| = " + tn(f.limit) + kNs)
                               .t(f.sticking ? ". Within the limit: the contact sticks (no sliding after)."
                                             : ". Beyond the limit: the contact slides, friction is "
                                               "the limit, against the sliding."));
            if (!f.converged)
                doc_.paragraph(line().t("WARNING: the two-point friction solve did not converge to ")
                                   .m("10^{-14}")
                                   .t("; these impulses are approximate."));
            if (f.energyCapped)
                doc_.paragraph(line().t("Newton's restitution with this much friction would create energy here "
                                        "(Kane's paradox): the friction impulse is cut to the largest share that "
                                        "does not."));
            if (c.pointCount == 1)
                doc_.paragraph(line()
                                   .t("Normal and tangential impulse solved together: ")
                                   .m("j = " + tn(c.points[0].j) + kNs)
                                   .t(", ")
                                   .m("j_t = " + tn(c.points[0].jt) + kNs)
                                   .t(" (along ")
                                   .m("p")
                                   .t(")."));
            doc_.paragraph(line()
                               .t("Body 1 receives ")
                               .m("J = j\\,n + j_t\\,p")
                               .t(", body 2 receives ")
                               .m("-J")
                               .t(" (equal and opposite)."));
        } else {
            doc_.paragraph(line()
                               .t("Body 1 receives ")
                               .m("J = j\\,n")
                               .t(", body 2 receives ")
                               .m("-J")
                               .t(" (equal and opposite), each point's share at its own arm."));
        }
    }

    // After a two-point or friction impact: the laws with the recorded results (the impulse J is
    // j n + j_t p summed over the points, each at its own arm).
    void afterTogether(const CollisionRecord& c) {
        const std::string J = c.friction ? "(j\\,n + j_t\\,p)" : "j\\,n";
        std::vector<std::string> rows;
        for (int k = 0; k < 2; ++k) {
            const std::string i = std::to_string(k + 1), sign = k == 0 ? " + " : " - ";
            const int body = k == 0 ? c.body1 : c.body2;
            const SideTrace& t = c.sides[size_t(k)];
            const BodyState& a = c.after[size_t(k)];
            const std::string arm = c.pointCount == 2 ? "\\textstyle\\sum_k r_{" + i + ",k} \\times J_k" : "r_" + i + " \\times " + J;
            if (lesson_.bodies[size_t(body)].isStatic) rows.push_back("v_{" + i + "+} &= 0 \\quad\\text{(static)}");
            else if (t.pin) {
                rows.push_back("\\omega_{" + i + "+} &= \\omega_{" + i + "-}" + sign + "I_O^{-1}\\,(" + arm + ") = " +
                               tn(a.angularVelocity) + kRad + "\\quad\\text{(about the pin)}");
                rows.push_back("v_{" + i + "+} &= \\omega_{" + i + "+} \\hat z \\times (C - O) = " + col(a.velocity) + kMs);
            } else {
                const std::string m = t.welded() ? "M_" + i : "m_" + i, I = t.welded() ? "I_{C" + i + "}" : "I_" + i;
                rows.push_back("v_{" + i + "+} &= v_{" + i + "-}" + sign + "\\frac{" + J + "}{" + m + "} = " +
                               col(a.velocity) + kMs + (t.welded() ? "\\quad\\text{(its own centre)}" : ""));
                if (c.models.rotation)
                    rows.push_back("\\omega_{" + i + "+} &= \\omega_{" + i + "-}" + sign + I + "^{-1}\\,(" + arm + ") = " +
                                   tn(a.angularVelocity) + kRad);
            }
        }
        doc_.equation(aligned(rows));
    }

    // What a textbook adds to the velocities after: each one's angle against n and against +x,
    // the angle between the two paths, and the kinetic energy before and after (the audit's).
    void directions(const CollisionRecord& c) {
        std::vector<Vec2> moving;
        for (int k = 0; k < 2; ++k) {
            const int body = k == 0 ? c.body1 : c.body2;
            const Vec2& v = c.after[size_t(k)].velocity;
            if (body < 0 || lesson_.bodies[size_t(body)].isStatic || v.norm() < 1e-12) continue;
            moving.push_back(v);
            const double againstN = std::acos(std::clamp(v.dot(c.normal) / v.norm(), -1.0, 1.0));
            doc_.paragraph(line()
                               .t(capitalised(name(body)) + " moves at ")
                               .m(tn(v.norm()) + kMs)
                               .t(" towards ")
                               .m(tn(degreesInRange(std::atan2(v.y(), v.x()))) + "^\\circ")
                               .t(" (counter-clockwise from +x), at ")
                               .m(tn(againstN * 180 / std::numbers::pi) + "^\\circ")
                               .t(" to the normal ")
                               .m("n")
                               .t("."));
        }
        if (moving.size() == 2) {
            const double between =
                std::acos(std::clamp(moving[0].dot(moving[1]) / (moving[0].norm() * moving[1].norm()), -1.0, 1.0));
            doc_.paragraph(line().t("The angle between the two paths after: ").m(tn(between * 180 / std::numbers::pi) + "^\\circ").t("."));
        }
        doc_.paragraph(line()
                           .t("Total kinetic energy: before ")
                           .m("T_- = " + tn(c.audit.energyBefore) + unit("J"))
                           .t(", after ")
                           .m("T_+ = " + tn(c.audit.energyAfter) + unit("J"))
                           .t("."));
    }

    void after(const CollisionRecord& c, const std::string& tag) {
        const std::string title = "velocities after the collision";
        doc_.heading(tag + capitalised(title), 3);
        if (c.pointCount != 1 || c.friction) {
            afterTogether(c);
            return directions(c);
        }
        const Body& b1 = lesson_.bodies[size_t(c.body1)];
        const Body& b2 = lesson_.bodies[size_t(c.body2)];
        const PointTrace& pt = c.points[0];
        std::vector<std::string> rows;
        if (c.sides[0].pin || c.sides[1].pin || c.sides[0].welded() || c.sides[1].welded() || c.sides[0].chain ||
            c.sides[1].chain) {
            for (int k = 0; k < 2; ++k) {
                const std::string i = std::to_string(k + 1), sign = k == 0 ? " + " : " - ";
                const SideTrace& t = c.sides[size_t(k)];
                const BodyState& a = c.after[size_t(k)];
                const Vec2& r = k == 0 ? pt.r1 : pt.r2;
                if ((k == 0 ? b1 : b2).isStatic) rows.push_back("v_{" + i + "+} &= 0 \\quad\\text{(static)}");
                else if (t.chain) {
                    rows.push_back("v_{" + i + "+} &= " + col(a.velocity) + kMs + ",\\quad \\omega_{" + i + "+} = " +
                                   tn(a.angularVelocity) + kRad + "\\quad\\text{(the whole chain moves: below)}");
                } else if (t.pin) {
                    rows.push_back("\\omega_{" + i + "+} &= \\omega_{" + i + "-}" + sign + "I_O^{-1}\\,(r_" + i +
                                   " \\times j\\,n) = " + tn(c.before[size_t(k)].angularVelocity) + sign + "\\frac{1}{" +
                                   tn(t.pinInertia) + "}\\, " + col(r) + " \\times " + tp(c.impulse) + col(c.normal) +
                                   " = " + tn(a.angularVelocity) + kRad);
                    rows.push_back("v_{" + i + "+} &= \\omega_{" + i + "+} \\hat z \\times (C - O) = " + col(a.velocity) + kMs);
                    rows.push_back("J_{\\text{pin}} &= M\\,(v_{" + i + "+} - v_{" + i + "-}) - (\\pm j\\,n) = " +
                                   col(t.pinImpulse) + kNs + "\\quad\\text{(the pin's reaction)}");
                } else {
                    rows.push_back("v_{" + i + "+} &= v_{" + i + "-}" + sign + "\\frac{j}{M_" + i + "}\\, n = " +
                                   col(c.before[size_t(k)].velocity) + sign + "\\frac{" + tn(c.impulse) + "}{" +
                                   tn(sideMass(c, k)) + "}" + col(c.normal) + " = " + col(a.velocity) + kMs);
                    if (c.models.rotation)
                        rows.push_back("\\omega_{" + i + "+} &= \\omega_{" + i + "-}" + sign + "I_" + i +
                                       "^{-1}\\,(r_" + i + " \\times j\\,n) = " + tn(a.angularVelocity) + kRad);
                }
            }
            doc_.equation(aligned(rows));
            return directions(c);
        }
        rows.push_back(b1.isStatic ? "v_{1+} &= v_{1-} = 0 \\quad\\text{(static)}"
                                   : "v_{1+} &= v_{1-} + \\frac{j}{m_1}\\, n = " + col(c.before[0].velocity) +
                                         " + \\frac{" + tn(c.impulse) + "}{" + tn(b1.mass) + "}" + col(c.normal) +
                                         " = " + col(c.after[0].velocity) + kMs);
        rows.push_back(b2.isStatic ? "v_{2+} &= v_{2-} = 0 \\quad\\text{(static)}"
                                   : "v_{2+} &= v_{2-} - \\frac{j}{m_2}\\, n = " + col(c.before[1].velocity) +
                                         " - \\frac{" + tn(c.impulse) + "}{" + tn(b2.mass) + "}" + col(c.normal) +
                                         " = " + col(c.after[1].velocity) + kMs);
        if (c.models.rotation) {
            if (!b1.isStatic)
                rows.push_back("\\omega_{1+} &= \\omega_{1-} + I_1^{-1}\\,(r_1 \\times j\\,n) = " +
                               tn(c.before[0].angularVelocity) + " + \\frac{1}{" + tn(b1.inertia) + "}\\, " +
                               col(pt.r1) + " \\times " + tp(c.impulse) + col(c.normal) + " = " +
                               tn(c.after[0].angularVelocity) + kRad);
            if (!b2.isStatic)
                rows.push_back("\\omega_{2+} &= \\omega_{2-} - I_2^{-1}\\,(r_2 \\times j\\,n) = " +
                               tn(c.before[1].angularVelocity) + " - \\frac{1}{" + tn(b2.inertia) + "}\\, " +
                               col(pt.r2) + " \\times " + tp(c.impulse) + col(c.normal) + " = " +
                               tn(c.after[1].angularVelocity) + kRad);
        }
        doc_.equation(aligned(rows));
        directions(c);
    }

    void agree(const CollisionRecord& c, const std::string& tag) {
        doc_.heading(tag + "Both methods agree", 3);
        doc_.equation(aligned({
            "\\text{local frame:}&\\quad v_{1+} = " + col(c.localFrame->v1After) +
                ",\\quad v_{2+} = " + col(c.localFrame->v2After),
            "\\text{impulse:}&\\quad v_{1+} = " + col(c.after[0].velocity) +
                ",\\quad v_{2+} = " + col(c.after[1].velocity),
        }));
        const double scale = std::max(c.before[0].velocity.norm(), c.before[1].velocity.norm());
        doc_.paragraph(
            line()
                .t("Largest difference: ")
                .m(tn(c.localFrame->maxDifference) + kMs)
                .t(c.localFrame->maxDifference <= 1e-9 * scale ? " (round-off)." : " (the methods disagree!)"));
    }

    void audit(const CollisionRecord& c, const std::string& tag) {
        const ConservationAudit& a = c.audit;
        doc_.heading(tag + "Conservation check", 3);
        doc_.table({line().t("quantity"), line().t("before"), line().t("after")},
                   {{line().t("momentum (kg m/s)"), line().m(row(a.momentumBefore)), line().m(row(a.momentumAfter))},
                    {line().t("angular momentum about ").m(row(a.referencePoint)).t(" (kg m²/s)"),
                     line().m(tn(a.angularMomentumBefore)), line().m(tn(a.angularMomentumAfter))},
                    {line().t("kinetic energy (J)"), line().m(tn(a.energyBefore)), line().m(tn(a.energyAfter))}});
        if (a.externalImpulse != Vec2::Zero())
            doc_.paragraph(line().t("The static body gave the impulse ").m(row(a.externalImpulse) + kNs).t("."));
        LineBuilder lost = line().t("Energy lost: ").m(tn(a.energyLost) + unit("J"));
        if (a.energyBefore > 0) lost.t(" (").m(tn(100 * a.energyLost / a.energyBefore) + "\\%").t(")");
        doc_.paragraph(lost.t("."));
        for (int k = 0; k < c.pointCount; ++k) {
            const PointTrace& pt = c.points[size_t(k)];
            doc_.paragraph(line()
                               .t("Measured restitution at the contact" +
                                  (c.pointCount == 2 ? " point " + std::to_string(k + 1) : std::string()) + ": ")
                               .m("-\\frac{" + tn(pt.vnAfter) + "}{" + tn(pt.vn) + "} = " + tn(pt.measuredRestitution))
                               .t("."));
        }
        doc_.paragraph(line().t(a.conserved
                                    ? "All balances hold to round-off."
                                    : "WARNING: a balance fails beyond round-off (please report this lesson)."));
    }

    void ropeEvents() {
        if (result_.ropeEvents.empty()) return;
        doc_.heading("The ropes: taut and slack", 3);
        for (const RopeEvent& e : result_.ropeEvents)
            doc_.paragraph(line()
                               .m("t = " + tn(e.time) + unit("s"))
                               .t(": the rope on " + name(e.body) +
                                  (e.taut ? " goes taut (it pulls from now on)." : " goes slack (its tension would turn negative).")));
    }

    void summary() {
        doc_.heading("Summary", 3);
        std::vector<std::vector<SheetLine>> rows;
        for (const CollisionRecord& c : result_.collisions)
            rows.push_back({line().m(tn(c.time)),
                            line().t(c.kind == RecordKind::Blow       ? "a blow on " + name(c.body1)
                                     : c.kind == RecordKind::RopeJerk ? "the rope on " + name(c.body1) + " jerks"
                                                                      : name(c.body1) + " / " + name(c.body2) +
                                                                            (c.stick ? " stick" : "")),
                            c.kind == RecordKind::Blow ? line().m(row(c.blowImpulse))
                                                       : line().m(tn(c.impulse)).t(c.restingContact ? " (no rebound: it stays in contact)" : ""),
                            line().m(tn(c.audit.energyBefore)), line().m(tn(c.audit.energyAfter))});
        doc_.table({line().t("t (s)"), line().t("bodies"), line().m("j").t(" (N s)"), line().m("T_-").t(" (J)"),
                    line().m("T_+").t(" (J)")},
                   rows);
        doc_.paragraph(line().m("T_-").t(", ").m("T_+").t(": the total kinetic energy just before and just after each event."));
    }

    const Lesson& lesson_;
    const SimulationResult& result_;
    const SheetSettings& settings_;
    SheetDocument doc_;
};

}  // namespace

SheetDocument exerciseSheet(const Lesson& lesson, const SimulationResult& result, const SheetSettings& settings) {
    return SheetWriter(lesson, result, settings).write();
}

}  // namespace impulse
