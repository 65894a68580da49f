// What `impulse bench` stands on: the stepped solver's phase profile.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "joint_builders.hpp"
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
    // Only step()'s few lines before and after advance() are outside the phases.
    CHECK(r.sum.total() >= 0.8 * r.outsideSeconds);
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
