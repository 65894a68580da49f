// The graph colouring of the stepped solver's contacts and the wide (four at a time) solve:
// the colouring's promise (no two contacts of a colour share a moving body) and the wide solve's
// (the same bits as solving the same colours one contact at a time).
#include <algorithm>
#include <cstring>
#include <random>
#include <stdexcept>

#include "physics/contact_colouring.hpp"
#include "physics/contact_solver_wide.hpp"
#include "physics/state_hash.hpp"
#include "physics/stepped_world.hpp"
#include "scenes/bench_scenes.hpp"
#include "test_support.hpp"

using namespace impulse;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A random set of prepared contacts between `n` bodies (the first `statics` static), each with
// one or two points, some speculative (apart), some overlapping, with and without friction, and
// warm-start impulses; the bodies moving and turned, as inside a step.
struct Problem {
    std::vector<SolverBody> bodies;
    std::vector<char> moving;
    std::vector<ContactConstraint> contacts;
};

Problem randomProblem(unsigned seed, int n, int statics, int contacts, bool rotation) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Problem p;
    for (int i = 0; i < n; ++i) {
        SolverBody b;
        const bool isStatic = i < statics;
        p.moving.push_back(!isStatic);
        if (!isStatic) {
            b.v = Vec2(u(random), u(random));
            b.w = rotation ? u(random) : 0.0;
            b.invMass = 0.5 + 0.5 * (u(random) + 1);
            b.invI = rotation ? 1 + u(random) * 0.5 : 0.0;
            b.dp = Vec2(0.01 * u(random), 0.01 * u(random));
            b.dq = rotation ? 0.01 * u(random) : 0.0;
            b.cosDq = std::cos(b.dq), b.sinDq = std::sin(b.dq);
        }
        p.bodies.push_back(b);
    }
    std::uniform_int_distribution<int> body(0, n - 1);
    while (int(p.contacts.size()) < contacts) {
        int a = body(random), b = body(random);
        if (a == b || (!p.moving[a] && !p.moving[b])) continue;
        if (a > b) std::swap(a, b);
        ContactConstraint c;
        c.a = a, c.b = b;
        const double angle = M_PI * u(random);
        c.normal = Vec2(std::cos(angle), std::sin(angle));
        c.friction = u(random) > 0 ? 0.6 : 0.0;
        c.pointCount = u(random) > -0.3 ? 2 : 1;
        for (int k = 0; k < c.pointCount; ++k) {
            ContactPointConstraint& cp = c.points[k];
            cp.rA = Vec2(0.5 * u(random), 0.5 * u(random));
            cp.rB = Vec2(0.5 * u(random), 0.5 * u(random));
            cp.baseSeparation = 0.02 * u(random);
            cp.normalImpulse = std::max(0.0, u(random));
            cp.tangentImpulse = c.friction * cp.normalImpulse * u(random);
        }
        c.softness = makeSoft(60, 5, 1.0 / 240);
        p.contacts.push_back(c);
    }
    std::sort(p.contacts.begin(), p.contacts.end(),
              [](const ContactConstraint& x, const ContactConstraint& y) { return std::pair(x.a, x.b) < std::pair(y.a, y.b); });
    prepareContacts(p.contacts, p.bodies, rotation, true);
    return p;
}

// Every bit of every body's velocity and push flag, and of every point's impulses and of what the
// prepare gave it.
void requireSame(const Problem& x, const Problem& y) {
    for (size_t i = 0; i < x.bodies.size(); ++i) {
        INFO("body " << i);
        REQUIRE(sameBits(x.bodies[i].v.x(), y.bodies[i].v.x()));
        REQUIRE(sameBits(x.bodies[i].v.y(), y.bodies[i].v.y()));
        REQUIRE(sameBits(x.bodies[i].w, y.bodies[i].w));
        if (x.moving[i]) REQUIRE(x.bodies[i].pushed == y.bodies[i].pushed);
    }
    for (size_t i = 0; i < x.contacts.size(); ++i)
        for (int k = 0; k < x.contacts[i].pointCount; ++k) {
            INFO("contact " << i << " point " << k);
            const ContactPointConstraint &a = x.contacts[i].points[k], &b = y.contacts[i].points[k];
            REQUIRE(sameBits(a.normalImpulse, b.normalImpulse));
            REQUIRE(sameBits(a.tangentImpulse, b.tangentImpulse));
            REQUIRE(sameBits(a.maxNormalImpulse, b.maxNormalImpulse));
            REQUIRE(sameBits(a.normalMass, b.normalMass));
            REQUIRE(sameBits(a.tangentMass, b.tangentMass));
            REQUIRE(sameBits(a.relativeVelocity, b.relativeVelocity));
        }
}

}  // namespace

TEST_CASE("contact colouring: no two contacts of a colour share a moving body, and each contact is in one colour") {
    // 30 bodies (3 static) and 400 contacts: a dense graph (27 contacts per body on average), so
    // that some bodies have more contacts than there are colours and the overflow is used.
    const Problem p = randomProblem(7, 30, 3, 400, true);
    ContactColours colours;
    std::vector<std::uint64_t> scratch;
    colourContacts(p.contacts, p.moving, colours, scratch);
    REQUIRE(colours.colourCount() == ContactColours::kColours + 1);
    REQUIRE(colours.start.front() == 0);
    REQUIRE(colours.start.back() == int(p.contacts.size()));
    std::vector<int> seen(p.contacts.size(), 0);
    for (const int i : colours.order) ++seen[i];
    CHECK(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
    int shared = 0;
    for (int k = 0; k < ContactColours::kColours; ++k) {
        std::vector<int> uses(p.bodies.size(), 0);
        for (int n = colours.start[k]; n < colours.start[k + 1]; ++n) {
            const ContactConstraint& c = p.contacts[colours.order[n]];
            ++uses[c.a], ++uses[c.b];
        }
        for (size_t b = 0; b < uses.size(); ++b) {
            if (p.moving[b]) CHECK(uses[b] <= 1);
            else shared += uses[b] > 1;
        }
    }
    CHECK(shared > 0);  // static bodies are shared within a colour, as they may be
    // Within a colour, the two-point contacts first, each run in contact order; the overflow
    // wholly in contact order (its contacts may share bodies, so its order is the solve's).
    for (int k = 0; k <= ContactColours::kColours; ++k) {
        const auto first = colours.order.begin() + colours.start[k], last = colours.order.begin() + colours.start[k + 1];
        const auto ones = std::find_if(first, last, [&](int i) { return p.contacts[i].pointCount == 1; });
        if (k < ContactColours::kColours) {
            CHECK(std::all_of(ones, last, [&](int i) { return p.contacts[i].pointCount == 1; }));
            CHECK(std::is_sorted(first, ones));
            CHECK(std::is_sorted(ones, last));
        } else {
            CHECK(std::is_sorted(first, last));
        }
    }
    const int overflow = colours.start[ContactColours::kColours + 1] - colours.start[ContactColours::kColours];
    CHECK(overflow > 0);  // the dense graph does overflow, so the next test covers it
    // Deterministic: the same contacts give the same colours.
    ContactColours again;
    colourContacts(p.contacts, p.moving, again, scratch);
    CHECK(again.order == colours.order);
    CHECK(again.start == colours.start);
}

TEST_CASE("wide contact solve: four contacts at a time give the same bits as one at a time in the colours' order, with either kernels") {
    if (!WideContacts::available()) {
        MESSAGE("this CPU has no AVX2: the wide solver is never used here, so there is nothing to compare");
        return;
    }
    for (const WideKernels kernels : {WideKernels::Avx2, WideKernels::Avx512}) {
        if (!WideContacts::available(kernels)) {
            MESSAGE("this CPU has no AVX-512 (F and VL): its kernels are never used here");
            continue;
        }
        INFO((kernels == WideKernels::Avx2 ? "AVX2 kernels" : "AVX-512 kernels"));
        for (const bool rotation : {true, false})
            for (const unsigned seed : {1u, 2u, 3u}) {
                INFO("seed " << seed << (rotation ? ", with rotation" : ", without rotation"));
                // 20 bodies and 300 contacts overflow the colours; 300 bodies and 400 contacts do not.
                for (const auto& [n, m] : {std::pair(20, 300), std::pair(300, 400)}) {
                    Problem one = randomProblem(seed, n, 3, m, rotation);
                    Problem wide = one;
                    // What the prepare gives is left for the wide path to find again.
                    for (ContactConstraint& c : wide.contacts)
                        for (ContactPointConstraint& cp : c.points) cp.normalMass = cp.tangentMass = cp.relativeVelocity = NAN;
                    ContactColours colours;
                    std::vector<std::uint64_t> scratch;
                    colourContacts(one.contacts, one.moving, colours, scratch);
                    WideContacts w(kernels);
                    CHECK(w.kernels() == kernels);
                    w.load(wide.contacts, colours, wide.bodies, wide.moving, rotation, true);
                    prepareContacts(wide.contacts, w.overflow(), wide.bodies, rotation, true);
                    CHECK(w.overflow().empty() == (n == 300));
                    ContactSolveSettings s;
                    s.invH = 240;
                    s.friction = true;
                    s.rotation = rotation;
                    // A sub-step's passes: warm start, the biased solve, the relax pass, twice over
                    // with the point order alternating.
                    for (int pass = 0; pass < 2; ++pass) {
                        warmStartContacts(one.contacts, colours.order, one.bodies, rotation);
                        w.warmStart(wide.bodies);
                        warmStartContacts(wide.contacts, w.overflow(), wide.bodies, rotation);
                        for (const bool bias : {true, false}) {
                            s.reverse = !s.reverse;
                            solveContacts(one.contacts, colours.order, one.bodies, s, bias);
                            w.solve(wide.bodies, s, bias);
                            solveContacts(wide.contacts, w.overflow(), wide.bodies, s, bias);
                        }
                    }
                    w.store(wide.contacts);
                    requireSame(one, wide);
                    // The problem is not trivial: impulses changed and bodies were pushed.
                    CHECK(std::any_of(one.bodies.begin(), one.bodies.end(), [](const SolverBody& b) { return b.pushed; }));
                }
            }
    }
}

TEST_CASE("wide contact solve: the best kernels the CPU has are the default, and kernels it lacks are refused") {
    if (!WideContacts::available()) {
        MESSAGE("this CPU has no AVX2: the wide solver is never used here");
        return;
    }
    const bool avx512 = WideContacts::available(WideKernels::Avx512);
    CHECK(WideContacts().kernels() == (avx512 ? WideKernels::Avx512 : WideKernels::Avx2));
    CHECK(WideContacts::available(WideKernels::Avx2));
    if (avx512) CHECK_NOTHROW(WideContacts(WideKernels::Avx512));
    else CHECK_THROWS_AS(WideContacts(WideKernels::Avx512), std::invalid_argument);
}

TEST_CASE("wide contact solve: passes given other bodies than the blocks were loaded with are refused, not read wrong") {
    if (!WideContacts::available()) {
        MESSAGE("this CPU has no AVX2: the wide solver is never used here");
        return;
    }
    Problem p = randomProblem(7, 30, 2, 40, true);
    ContactColours colours;
    std::vector<std::uint64_t> scratch;
    colourContacts(p.contacts, p.moving, colours, scratch);
    WideContacts w;
    w.load(p.contacts, colours, p.bodies, p.moving, true, true);
    std::vector<SolverBody> copy = p.bodies;  // equal values, other storage
    ContactSolveSettings s;
    s.invH = 240;
    CHECK_THROWS_AS(w.warmStart(copy), std::invalid_argument);
    CHECK_THROWS_AS(w.solve(copy, s, true), std::invalid_argument);
    CHECK_NOTHROW(w.warmStart(p.bodies));
    CHECK_NOTHROW(w.solve(p.bodies, s, true));
}

TEST_CASE("wide contact solve: the pyramid and the pour end in the same state with the wide solve on and off") {
    // The whole stepped solver, 120 steps of each benchmark scene: same final state hash.
    for (const Scene& scene : {pyramid(20, 2), pour(1000, 2)}) {
        INFO(scene.name);
        SteppedSettings on, off;
        off.wideContacts = false;
        SteppedWorld a(scene.bodies, scene.world, on), b(scene.bodies, scene.world, off);
        for (int k = 0; k < 120; ++k) {
            REQUIRE(a.step());
            REQUIRE(b.step());
        }
        CHECK(a.lastStep().contacts > 100);
        CHECK(stateHash(a.bodies()) == stateHash(b.bodies()));
    }
}
