// What `impulse bench` stands on: the stepped solver's phase profile, the boxes' scaling scene
// and the fit of time against the number of bodies.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "cli/bench_fit.hpp"
#include "joint_builders.hpp"
#include "physics/collide.hpp"
#include "physics/state_hash.hpp"
#include "physics/stepped_world.hpp"
#include "scenes/bench_scenes.hpp"

using namespace impulse;

namespace {

SteppedSettings profiled() {
    SteppedSettings s;
    s.profile = true;
    return s;
}

// The phases summed over `steps` steps, and the time of those steps measured around step().
struct ProfiledRun {
    StepProfile sum;
    double outsideSeconds = 0;
    bool eachStepWithinItsTime = true;  // no step's phases add up to more than the step took
    bool noNegativePhase = true;
    std::vector<double> coverage;  // per step: the phases' sum over the step's time
    // The middle step's coverage: one step preempted outside its phases (the tests run in
    // parallel) does not move it, where it could pull the sum over all steps below any bound.
    double medianCoverage() const {
        std::vector<double> c = coverage;
        std::nth_element(c.begin(), c.begin() + long(c.size() / 2), c.end());
        return c[c.size() / 2];
    }
};

ProfiledRun runProfiled(const Scene& scene, int steps) {
    SteppedWorld world(scene.bodies, scene.world, profiled());
    ProfiledRun r;
    for (int k = 0; k < steps; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        REQUIRE(world.step());
        const double outside = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const StepProfile& p = world.lastProfile();
        for (const StepPhase& phase : kStepPhases) r.noNegativePhase = r.noNegativePhase && p.*phase.seconds >= 0;
        // The phases are consecutive intervals inside the step, read from the same clock.
        r.eachStepWithinItsTime = r.eachStepWithinItsTime && p.total() <= outside + 1e-9;
        r.sum += p;
        r.outsideSeconds += outside;
        r.coverage.push_back(p.total() / outside);
    }
    return r;
}

}  // namespace

TEST_CASE("bench: the phase profile of a pyramid's steps fills every phase but the joints', and sums to nearly the step's time") {
    const ProfiledRun r = runProfiled(pyramid(6, 1), 30);  // 21 boxes in lasting contact
    CHECK(r.noNegativePhase);
    CHECK(r.eachStepWithinItsTime);
    for (const StepPhase& phase : kStepPhases) {
        CAPTURE(phase.name);
        if (phase.seconds == &StepProfile::joints) CHECK(r.sum.*phase.seconds == 0);  // no joints: never timed
        else CHECK(r.sum.*phase.seconds > 0);
    }
    // Only step()'s few lines before and after advance() are outside the phases (a step's
    // phases cover 95 to 99% of it, measured).
    CHECK(r.medianCoverage() >= 0.8);
    CHECK(r.sum.total() <= r.outsideSeconds);
}

TEST_CASE("bench: a pendulum's steps time the joints' phase") {
    Scene s;
    s.bodies.push_back(makeDynamicBody(Box{0.2, 1.0}, 1.0, Vec2(0, -0.5), 0.3, Vec2::Zero(), 0));
    s.world.gravity = Vec2(0, -10);
    s.world.joints.push_back(impulse_tests::pinJoint(0, kWorld, Vec2(0, 0)));
    const ProfiledRun r = runProfiled(s, 20);
    CHECK(r.noNegativePhase);
    CHECK(r.eachStepWithinItsTime);
    CHECK(r.sum.joints > 0);
    CHECK(r.sum.solve > 0);
}

TEST_CASE("bench: timing the phases changes no bit of the result, and off it leaves the profile at zero") {
    const Scene scene = pyramid(6, 1);
    SteppedWorld timed(scene.bodies, scene.world, profiled());
    SteppedWorld plain(scene.bodies, scene.world, SteppedSettings{});
    for (int k = 0; k < 60; ++k) {
        REQUIRE(timed.step());
        REQUIRE(plain.step());
    }
    CHECK(stateHash(timed.bodies()) == stateHash(plain.bodies()));
    CHECK(timed.lastProfile().total() > 0);
    for (const StepPhase& phase : kStepPhases) CHECK(plain.lastProfile().*phase.seconds == 0);
}

TEST_CASE("bench: boxPyramids builds n boxes in pyramids of 55 on one ground, touching and not overlapping") {
    for (int n : {1, 54, 55, 100, 137, 1000}) {
        CAPTURE(n);
        const Scene s = boxPyramids(n, 1);
        CHECK(s.name == "boxes-" + std::to_string(n));
        REQUIRE(s.bodies.size() == size_t(n) + 1);
        CHECK(s.bodies[0].isStatic);
        const double groundTop = s.bodies[0].position.y() + 0.5;
        int onGround = 0;
        double top = 0;
        for (size_t i = 1; i < s.bodies.size(); ++i) {
            const Body& b = s.bodies[i];
            CHECK_FALSE(b.isStatic);
            CHECK(b.mass == 1.0);
            CHECK(std::holds_alternative<Box>(b.shape));
            if (std::abs(b.position.y() - 0.5 - groundTop) < 1e-12) ++onGround;
            top = std::max(top, b.position.y());
            // The ground reaches past every box.
            CHECK(std::abs(b.position.x() - s.bodies[0].position.x()) < 0.5 * std::get<Box>(s.bodies[0].shape).width);
        }
        // Pyramid k of base 10 stands on 10 boxes; the last one on min(10, what is left).
        const int full = n / 55, rest = n % 55;
        CHECK(onGround == 10 * full + std::min(rest, 10));
        // The highest row: 9 (the apex, y = 9.5) with one full pyramid; else the last one's.
        int rows = 0;
        for (int left = rest; left > 0; left -= 10 - rows, ++rows) {}
        CHECK(top == doctest::Approx(0.5 + ((full > 0 ? 10 : rows) - 1)));
        // Exactly touching (as the pyramid): no pair overlaps by more than round-off.
        double deepest = 0;
        for (size_t i = 0; i < std::min<size_t>(s.bodies.size(), 120); ++i)
            for (size_t j = i + 1; j < std::min<size_t>(s.bodies.size(), 120); ++j)
                deepest = std::max(deepest, -separation(s.bodies[i], s.bodies[j]));
        CHECK(deepest < 1e-12);
    }
}

TEST_CASE("bench: the power-law fit recovers a known exponent and coefficient") {
    // t = 3.5 n^1.25 exactly.
    const std::vector<double> n = {1, 10, 100, 1000};
    std::vector<double> t;
    for (double x : n) t.push_back(3.5 * std::pow(x, 1.25));
    PowerLawFit fit = fitPowerLaw(n, t);
    CHECK(fit.exponent == doctest::Approx(1.25).epsilon(1e-12));
    CHECK(fit.coefficient == doctest::Approx(3.5).epsilon(1e-12));
    // Noise of factors e^(+d, -d, -d, +d) is orthogonal to both 1 and the centred log n
    // (-1.5, -0.5, 0.5, 1.5) log 10, so least squares ignores it and returns the same line.
    const double d = 0.2;
    const std::vector<double> noisy = {t[0] * std::exp(d), t[1] * std::exp(-d), t[2] * std::exp(-d), t[3] * std::exp(d)};
    fit = fitPowerLaw(n, noisy);
    CHECK(fit.exponent == doctest::Approx(1.25).epsilon(1e-12));
    CHECK(fit.coefficient == doctest::Approx(3.5).epsilon(1e-12));
    // Two points: the line through them, k = log(t2 / t1) / log(n2 / n1) = log(8) / log(2) = 3.
    fit = fitPowerLaw({2, 4}, {5, 40});
    CHECK(fit.exponent == doctest::Approx(3));
    CHECK(fit.coefficient == doctest::Approx(5.0 / 8.0));
    CHECK_THROWS_AS(fitPowerLaw({100}, {1}), std::invalid_argument);
    CHECK_THROWS_AS(fitPowerLaw({100, 100}, {1, 2}), std::invalid_argument);
    CHECK_THROWS_AS(fitPowerLaw({10, 100}, {1, 0}), std::invalid_argument);
    CHECK_THROWS_AS(fitPowerLaw({10, 100}, {1}), std::invalid_argument);
}
