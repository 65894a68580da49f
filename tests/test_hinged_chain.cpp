// The exact solver's hinged chains (hinged_chain.hpp, chain_impact.hpp) against closed forms:
// the impulsive double pendulum (Lagrange's equations for impulsive forces), the free hinged pair
// struck at its end (Newton's laws for each rod, solved by hand), the small-angle normal modes of
// the compound double pendulum, and energy kept over a large swing.
#include <doctest/doctest.h>

#include <cmath>

#include "joint_builders.hpp"
#include "physics/exact_support.hpp"
#include "physics/hinged_chain.hpp"
#include "physics/world.hpp"

using namespace impulse;
using impulse_tests::pinJoint;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A uniform 1 kg rod of length l (a thin box) with the thin-rod inertia m l^2 / 12.
Body rod(const Vec2& centre, double angle, double l = 1.0, double m = 1.0) {
    Body b = makeDynamicBody(Box{0.02, l}, m, centre, angle, Vec2::Zero(), 0);
    return withInertia(b, m * l * l / 12);
}

const CollisionRecord& onlyCollision(const SimulationResult& r) {
    REQUIRE(r.collisions.size() == 1);
    return r.collisions[0];
}

}  // namespace

TEST_CASE("hinged chain: a ball strikes a hanging double pendulum (J = 50/29, w = -30/29 and 180/29 rad/s)") {
    // Two uniform 1 kg, 1 m rods hang from A = (0, 0), hinged at B = (0, -1); a 0.5 kg ball at
    // 4 m/s strikes the lower rod elastically 0.9 m below B. Lagrange's impulsive equations give
    // M w = J [l, d] with M = [[4/3, 1/2], [1/2, 1/3]]: k = 2.64 /kg, J = 8 / 4.64 = 50/29 N s.
    std::vector<Body> bodies{rod(Vec2(0, -0.5), 0), rod(Vec2(0, -1.5), 0),
                             makeDynamicBody(Circle{0.05}, 0.5, Vec2(-0.06, -1.9), 0, Vec2(4, 0), 0)};
    WorldSettings s;
    s.restitution = 1;
    s.joints = {pinJoint(0, kWorld, Vec2(0, 0)), pinJoint(0, 1, Vec2(0, -1))};
    REQUIRE_FALSE(exactSolverLimit(bodies, s).has_value());
    const SimulationResult r = simulate(bodies, s);
    const CollisionRecord& c = onlyCollision(r);
    REQUIRE(c.pointCount == 1);
    CHECK(c.body1 + c.body2 == 3);  // the lower rod and the ball
    const int rodSide = c.body1 == 1 ? 0 : 1, ballSide = 1 - rodSide;
    const double tol = 1e-12;
    CHECK(std::abs(c.impulse) == doctest::Approx(50.0 / 29).epsilon(tol));
    CHECK(c.after[ballSide].velocity.x() == doctest::Approx(16.0 / 29).epsilon(tol));
    CHECK(c.after[rodSide].angularVelocity == doctest::Approx(180.0 / 29).epsilon(tol));
    REQUIRE(c.sides[rodSide].chain.has_value());
    const ChainTrace& ch = *c.sides[rodSide].chain;
    CHECK(ch.normalInverseMass == doctest::Approx(2.64).epsilon(tol));
    REQUIRE(ch.members.size() == 2);
    CHECK(ch.members[0].after.angularVelocity == doctest::Approx(-30.0 / 29).epsilon(tol));
    CHECK(ch.members[1].after.angularVelocity == doctest::Approx(180.0 / 29).epsilon(tol));
    // The hinge B passes X = 10/29 N s (along +x) to the lower rod, and A gives the upper rod
    // -5/29 (its centre's momentum -15/29 less the -10/29 from B).
    REQUIRE(ch.hinges.size() == 2);
    for (const HingeTrace& h : ch.hinges) {
        if (h.body2 == -1) {
            CHECK(h.impulse.x() == doctest::Approx(-5.0 / 29).epsilon(1e-10));
        } else {
            const double onLower = h.body1 == 1 ? h.impulse.x() : -h.impulse.x();
            CHECK(onLower == doctest::Approx(10.0 / 29).epsilon(1e-10));
        }
        CHECK(std::abs(h.impulse.y()) < 1e-12);
    }
    // About A the pin has no moment: the chain's angular momentum changes by the ball's impulse's
    // moment only, (x - A) x P = 1.9 * 50/29 = 95/29 (the chain and the ball together keep theirs).
    CHECK(ch.angularMomentumBefore == 0);
    CHECK(ch.angularMomentumAfter == doctest::Approx(95.0 / 29).epsilon(1e-12));
    CHECK(c.audit.conserved);
    CHECK(std::abs(c.audit.energyLost) < 1e-12);
}

TEST_CASE("hinged chain: a free hinged pair struck near its end (Newton's laws for each rod)") {
    // Rods 1 (from x = -1 to 0) and 2 (0 to 1) hinged at 0, lying along x, free (m = l = 1,
    // I = 1/12). An impulse P along y at x = s on rod 1, arm a = s + 1/2 from its centre, and the
    // hinge's X on rod 1 (-X on rod 2): v1 = P + X, w1 = 12 (a P + X/2), v2 = -X, w2 = 6 X.
    // Joined at the hinge (v1 + w1/2 = v2 - w2/2): X = -P (1 + 6a)/8, and the struck point moves
    // at k P with k = (1 + 12 a^2) - (1 + 6a)^2 / 8 (7/2 at the very end, a = -1/2).
    // A 1 kg ball at 3 m/s along -y, elastic: |P| = 2 * 3 / (1 + k).
    const double s = -0.9, a = s + 0.5;
    const double k = (1 + 12 * a * a) - (1 + 6 * a) * (1 + 6 * a) / 8;
    const double P = -2 * 3 / (1 + k);  // along y, on the rod
    const double X = -P * (1 + 6 * a) / 8;
    std::vector<Body> bodies{rod(Vec2(-0.5, 0), kPi / 2), rod(Vec2(0.5, 0), kPi / 2),
                             makeDynamicBody(Circle{0.1}, 1.0, Vec2(s, 0.11), 0, Vec2(0, -3), 0)};
    WorldSettings ws;
    ws.restitution = 1;
    ws.joints = {pinJoint(0, 1, Vec2(0, 0))};
    const SimulationResult r = simulate(bodies, ws);
    const CollisionRecord& c = onlyCollision(r);
    CHECK(std::abs(c.impulse) == doctest::Approx(std::abs(P)).epsilon(1e-12));
    const int rodSide = c.body1 == 0 ? 0 : 1;
    REQUIRE(c.sides[rodSide].chain.has_value());
    const ChainTrace& ch = *c.sides[rodSide].chain;
    CHECK(ch.normalInverseMass == doctest::Approx(k).epsilon(1e-12));
    CHECK(ch.members[0].after.velocity.y() == doctest::Approx(P + X).epsilon(1e-12));
    CHECK(ch.members[0].after.angularVelocity == doctest::Approx(12 * (a * P + X / 2)).epsilon(1e-12));
    CHECK(ch.members[1].after.velocity.y() == doctest::Approx(-X).epsilon(1e-12));
    CHECK(ch.members[1].after.angularVelocity == doctest::Approx(6 * X).epsilon(1e-12));
    REQUIRE(ch.hinges.size() == 1);
    const double onRod1 = ch.hinges[0].body1 == 0 ? ch.hinges[0].impulse.y() : -ch.hinges[0].impulse.y();
    CHECK(onRod1 == doctest::Approx(X).epsilon(1e-12));
    // Free: momentum kept exactly.
    CHECK(c.audit.momentumError < 1e-12);
    CHECK(c.audit.conserved);
}

TEST_CASE("hinged chain: small swings of a compound double pendulum keep its normal-mode period") {
    // Two uniform rods (m, l) from a fixed pin: M = m l^2 [[4/3, 1/2], [1/2, 1/3]],
    // K = m g l [[3/2, 0], [0, 1/2]]; det(K - w^2 M) = 0 gives 7 L^2 - 42 L + 27 = 0 for
    // L = w^2 l / g: L = 3 - sqrt(1008)/14 (the slow mode), with a2/a1 = (3/2 - 4L/3)/(L/2).
    const double g = 9.81, l = 1.0;
    const double L = 3 - std::sqrt(1008.0) / 14;
    const double omega = std::sqrt(L * g / l), period = 2 * kPi / omega;
    const double a1 = 1e-3, a2 = a1 * (1.5 - 4 * L / 3) / (L / 2);
    // Rods turned by a1 and a2 from hanging (angle from -y, counter-clockwise).
    const Vec2 u1(std::sin(a1), -std::cos(a1)), u2(std::sin(a2), -std::cos(a2));
    const Vec2 B = l * u1;
    std::vector<Body> members{rod(0.5 * l * u1, a1), rod(B + 0.5 * l * u2, a2)};
    std::vector<ChainPin> pins(2);
    pins[0].a = 0, pins[0].b = kWorld, pins[0].world = Vec2(0, 0);
    pins[1].a = 0, pins[1].b = 1, pins[1].world = B;
    HingedChain chain = makeHingedChain(members, pins, Vec2(0, -g));
    // Released from rest: the upper rod's angle crosses zero at a quarter period, then every half.
    double t = 0, prevAngle = chain.members[0].angle;
    const double h = 1e-3;
    std::vector<double> crossings;
    while (crossings.size() < 3 && t < 3 * period) {
        const HingedChain next = advancedChain(chain, h);
        const double a = next.members[0].angle;
        if ((prevAngle > 0) != (a > 0)) crossings.push_back(t + h * prevAngle / (prevAngle - a));
        prevAngle = a;
        chain = next;
        t += h;
    }
    REQUIRE(crossings.size() == 3);
    CHECK(crossings[0] == doctest::Approx(period / 4).epsilon(1e-4));
    CHECK(crossings[2] - crossings[0] == doctest::Approx(period).epsilon(1e-4));
    CHECK(chain.largestGap() < 1e-12);
}

TEST_CASE("hinged chain: a double pendulum swinging wide keeps its energy and its pins") {
    // Released with both rods horizontal: chaotic, but its energy is kept (RK4 at <= 1e-4 s).
    std::vector<Body> members{rod(Vec2(0.5, 0), kPi / 2), rod(Vec2(1.5, 0), kPi / 2)};
    std::vector<ChainPin> pins(2);
    pins[0].a = 0, pins[0].b = kWorld, pins[0].world = Vec2(0, 0);
    pins[1].a = 0, pins[1].b = 1, pins[1].world = Vec2(1, 0);
    const HingedChain start = makeHingedChain(members, pins, Vec2(0, -9.81));
    const double E0 = start.kineticEnergy() + start.potentialEnergy();
    const HingedChain end = advancedChain(start, 1.0);
    const double scale = 2 * 9.81 * 1.0;  // m g l, the swing's energy scale
    CHECK(std::abs(end.kineticEnergy() + end.potentialEnergy() - E0) < 1e-8 * scale);
    CHECK(end.largestGap() < 1e-12);
    CHECK(end.kineticEnergy() > 1.0);  // it did swing
    // Same chain, same dt: same bits.
    const HingedChain again = advancedChain(start, 1.0);
    CHECK(again.members[1].position == end.members[1].position);
    CHECK(again.members[1].angularVelocity == end.members[1].angularVelocity);
}

TEST_CASE("hinged chain: a chain given moving apart at its hinge takes the one motion the hinge allows") {
    // Two rods hinged at 0, the second given 1 m/s along +x (pulling the hinge apart): joined,
    // they share the momentum, 0.5 m/s each along the line of the rods.
    std::vector<Body> members{rod(Vec2(-0.5, 0), kPi / 2), rod(Vec2(0.5, 0), kPi / 2)};
    members[1].velocity = Vec2(1, 0);
    std::vector<ChainPin> pins(1);
    pins[0].a = 0, pins[0].b = 1, pins[0].world = Vec2(0, 0);
    const HingedChain c = makeHingedChain(members, pins, Vec2::Zero());
    CHECK(c.members[0].velocity.x() == doctest::Approx(0.5).epsilon(1e-14));
    CHECK(c.members[1].velocity.x() == doctest::Approx(0.5).epsilon(1e-14));
}

TEST_CASE("hinged chain: the exact solver says which chain features it does not model") {
    std::vector<Body> bodies{rod(Vec2(0, -0.5), 0), rod(Vec2(0, -1.5), 0)};
    WorldSettings s;
    s.joints = {pinJoint(0, kWorld, Vec2(0, 0)), pinJoint(0, 1, Vec2(0, -1))};
    CHECK_FALSE(exactSolverLimit(bodies, s).has_value());
    s.blows = {Blow{1, Vec2(1, 0), Vec2(0, -1.9), 0.0}};
    const auto limit = exactSolverLimit(bodies, s);
    REQUIRE(limit.has_value());
    CHECK(limit->find("blow 1") != std::string::npos);
    CHECK(limit->find("hinged chain") != std::string::npos);
}
