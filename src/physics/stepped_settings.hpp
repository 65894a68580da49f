// Settings of the time-stepped solver (the speed end of the speed/accuracy trade).
#pragma once

#include <optional>
#include <string>

namespace impulse {

// How positions follow velocities inside a sub-step of length h.
enum class Integrator {
    // v += g h, then x += v h: first order, symplectic (energy errors stay bounded), and the
    // update the contact solver predicts positions with.
    SymplecticEuler,
    // x += v h + g h^2 / 2, v += g h: exact for free flight under constant gravity, so a body
    // in the air follows the same parabola as the event-driven solver. With constant gravity,
    // velocity Verlet and RK4 reduce to this update, so no higher-order integrator can do
    // better in free flight. A body that took a contact impulse in the sub-step moves by the
    // symplectic update instead, the one the contact solver predicted.
    Ballistic,
};

// How contacts are found before they happen, so fast bodies never pass through each other.
enum class Continuous {
    // Contacts only once the shapes overlap (Box2D 2.4 without its bullet flag): fast bodies
    // tunnel, and impacts are caught up to one step late with a tilted normal.
    Off,
    // Speculative contacts (Catto, GDC 2013): every pair that could touch within the step gets
    // a constraint that lets the gap close but not reverse sign, with the normal and arms of
    // the start of the step.
    Speculative,
    // Speculative contacts whose normal and arms are taken at the exact time of impact within
    // the step (conservative advancement, as in the event-driven solver), so an oblique or
    // spinning impact gets the normal the exact solver uses. The default.
    TimeOfImpact,
};

struct SteppedSettings {
    double rate = 60;        // steps per second (Hz)
    int substeps = 4;        // sub-steps per step (soft step, Solver2D's best performer)
    int iterations = 1;      // velocity iterations per sub-step, for both the biased solve and relax
    Integrator integrator = Integrator::Ballistic;
    bool warmStart = true;   // start each step from the previous step's impulses
    Continuous continuous = Continuous::TimeOfImpact;
    // Soft contact (Box2D v3's soft step): the position error is pushed out as a damped spring
    // of this stiffness (capped at a quarter of the sub-step rate so it stays stable) and damping
    // ratio, at most pushoutSpeed fast, so overlaps never explode out. Box2D v3 uses 30 Hz; at 60 Hz
    // a pile 40 balls deep sinks into itself by under 2 cm instead of 7. The whole overlap is
    // pushed out (no slop): then a damping ratio of 10 (Box2D v3's), set per unit of the lighter
    // body's mass, holds a heavy box on a light one in a sustained bounce at 30:1 to 300:1 (up
    // to 0.45 m/s at 100:1, the one velocity iteration leaving the chain unconverged while the
    // damper ties the light box to the heavy one); 4 to 5 damps every ratio from 1:1 to 1000:1
    // (2 lets 700:1 through, 7 bounces at 30:1 to 150:1: tests/test_stability_stepped.cpp).
    double contactHertz = 60;
    double dampingRatio = 5;
    double pushoutSpeed = 3;  // m/s
    // Soft joints (pins, ropes, welds): their position error is pulled out as a damped spring of
    // this stiffness, capped at an eighth of the sub-step rate (unset: the cap itself), and this
    // damping ratio. At 60 Hz with 4 sub-steps that is Box2D v3's 30 Hz and 2. Box2D keeps 60 Hz
    // at any rate; here the spring stiffens with the rate, so that a finer step is a more
    // accurate one (a fixed spring's sag, g / omega^2, would stay: a double pendulum's energy
    // error stops falling at 1.3% with it, and falls to 0.2% at 480 Hz without it).
    std::optional<double> jointHertz;
    double jointDampingRatio = 2;
    // Overlap tolerated before position correction acts, m (unset: 1% of the smallest moving
    // body's bounding radius).
    std::optional<double> linearSlop;
    // Impacts slower than this along the normal do not bounce, m/s (unset: twice the speed
    // gravity adds in one step, 2 |g| / rate, which no step can resolve as a bounce; 0 without
    // gravity, so elastic gases stay elastic).
    std::optional<double> restitutionThreshold;
    // Solve the contacts four at a time (Box2D v3's wide solver, in doubles) where the CPU has
    // AVX2; else, or when false, one at a time. Both take the contacts colour by colour (graph
    // colouring: no two contacts of a colour share a moving body), so both give the same bits:
    // the setting changes the speed only (tests/test_contact_solver_wide.cpp).
    bool wideContacts = true;
    // Contact recycling (Box2D v3's): a resting pair of boxes or polygons carries on the manifold
    // its full collision found, with the bodies, until one has moved relative to the other by
    // this much since (m; unset: a tenth of the slop; 0: every pair collided every step).
    std::optional<double> recycleDistance;
    // The broad phase is skipped (all pairs tested) for at most this many bodies.
    int allPairsBelow = 8;
    // Time each phase of every step into SteppedWorld::lastProfile(). A clock read between
    // phases costs about 50 ns, 14 a step at 4 sub-steps (a third of a lone impact's step), so
    // it is off unless a benchmark asks; it never changes a result.
    bool profile = false;
};

const char* integratorName(Integrator i);
const char* continuousName(Continuous c);
std::optional<Integrator> integratorFromName(const std::string& name);
std::optional<Continuous> continuousFromName(const std::string& name);

}  // namespace impulse
