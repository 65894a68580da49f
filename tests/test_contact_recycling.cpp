// Contact recycling (contact_recycling.hpp): a kept manifold carried on with the bodies against
// the full collision (collide) of the same poses, and the stepped solver with it on and off.
#include <cmath>

#include "physics/collide.hpp"
#include "physics/contact_recycling.hpp"
#include "physics/stepped_world.hpp"
#include "scenes/bench_scenes.hpp"
#include "test_support.hpp"

using namespace impulse;

namespace {

Pose poseOf(const Body& b) { return Pose{b.position, b.angle, Rotation(b.angle)}; }

// A 1 m box resting on a wider one, its centre 0.3 m off to the side, overlapping by 1 mm: a
// face-on-face contact with two points, the lower box's face the reference.
struct Resting {
    Body lower = makeStaticBody(Box{4, 1}, Vec2(0, 0), 0);
    Body upper = makeDynamicBody(Box{1, 1}, 1.0, Vec2(0.3, 0.999), 0, Vec2::Zero(), 0);
};

// collide's tolerance as the stepped solver passes it (its speculative margin, about 4 slops).
constexpr double kTolerance = 0.03;

}  // namespace

TEST_CASE("contact recycling: kept and carried on at the same poses, the manifold is the full collision's") {
    Resting s;
    s.upper.angle = 0.001;  // one corner lower than the other: two points of different depth
    const Manifold fresh = collide(s.lower, s.upper, kTolerance);
    REQUIRE(fresh.pointCount == 2);
    const KeptManifold kept = keepManifold(fresh, poseOf(s.lower), poseOf(s.upper));
    Manifold again;
    REQUIRE(recycleManifold(kept, poseOf(s.lower), poseOf(s.upper), 0.71, 1e-3, again));
    CHECK(again.pointCount == fresh.pointCount);
    CHECK((again.normal - fresh.normal).norm() < 1e-15);
    CHECK(std::abs(again.separation - fresh.separation) < 1e-15);
    for (int i = 0; i < 2; ++i) {
        CHECK((again.points[i].point - fresh.points[i].point).norm() < 1e-15);
        CHECK(std::abs(again.points[i].separation - fresh.points[i].separation) < 1e-15);
        CHECK(again.points[i].feature == fresh.points[i].feature);
    }
    CHECK(again.faceNormalOfBody1 == fresh.faceNormalOfBody1);
    CHECK(again.faceNormalOfBody2 == fresh.faceNormalOfBody2);
}

TEST_CASE("contact recycling: a small move along the normal or along the face changes the separations as the full collision does") {
    Resting s;
    const Manifold fresh = collide(s.lower, s.upper, kTolerance);
    REQUIRE(fresh.pointCount == 2);
    const KeptManifold kept = keepManifold(fresh, poseOf(s.lower), poseOf(s.upper));
    const double eps = 2e-4;  // under the limit below
    SUBCASE("0.2 mm deeper: every separation falls by 0.2 mm") {
        s.upper.position.y() -= eps;
        Manifold m;
        REQUIRE(recycleManifold(kept, poseOf(s.lower), poseOf(s.upper), 0.71, 1e-3, m));
        const Manifold now = collide(s.lower, s.upper, kTolerance);
        for (int i = 0; i < 2; ++i) {
            CHECK(m.points[i].separation == doctest::Approx(fresh.points[i].separation - eps).epsilon(1e-9));
            CHECK(m.points[i].separation == doctest::Approx(now.points[i].separation).epsilon(1e-9));
        }
        CHECK(m.separation == doctest::Approx(now.separation).epsilon(1e-9));
    }
    SUBCASE("0.2 mm along the face: the separations stay, the points move with the box by at most that") {
        s.upper.position.x() += eps;
        Manifold m;
        REQUIRE(recycleManifold(kept, poseOf(s.lower), poseOf(s.upper), 0.71, 1e-3, m));
        const Manifold now = collide(s.lower, s.upper, kTolerance);
        CHECK((m.normal - now.normal).norm() < 1e-15);
        for (int i = 0; i < 2; ++i) {
            CHECK(m.points[i].separation == doctest::Approx(now.points[i].separation).epsilon(1e-9));
            CHECK((m.points[i].point - now.points[i].point).norm() <= eps + 1e-12);
        }
    }
}

TEST_CASE("contact recycling: the normal turns with the face it belongs to") {
    // The upper box is the narrower, so the lower box's top face is the reference: turning the
    // pair together as one turns the normal by the same angle.
    Resting s;
    const Manifold fresh = collide(s.lower, s.upper, kTolerance);
    const KeptManifold kept = keepManifold(fresh, poseOf(s.lower), poseOf(s.upper));
    const double turn = 1e-4;
    const Rotation q(turn);
    s.lower.angle += turn;
    s.upper.angle += turn;
    s.upper.position = s.lower.position + q.apply(Vec2(s.upper.position - s.lower.position));
    Manifold m;
    REQUIRE(recycleManifold(kept, poseOf(s.lower), poseOf(s.upper), 0.71, 1e-3, m));
    CHECK((m.normal - q.apply(fresh.normal)).norm() < 1e-15);
    const Manifold now = collide(s.lower, s.upper, kTolerance);
    CHECK((m.normal - now.normal).norm() < 1e-12);
    for (int i = 0; i < 2; ++i) CHECK(m.points[i].separation == doctest::Approx(now.points[i].separation).epsilon(1e-9));
}

TEST_CASE("contact recycling: at or beyond the limit, or with a position that is not finite, the pair is collided again") {
    Resting s;
    const Manifold fresh = collide(s.lower, s.upper, kTolerance);
    const KeptManifold kept = keepManifold(fresh, poseOf(s.lower), poseOf(s.upper));
    const double limit = 1e-3, extent = 0.71;
    Manifold m;
    Body moved = s.upper;
    moved.position.x() += 0.999 * limit;
    CHECK(recycleManifold(kept, poseOf(s.lower), poseOf(moved), extent, limit, m));
    moved.position.x() = s.upper.position.x() + limit;
    CHECK_FALSE(recycleManifold(kept, poseOf(s.lower), poseOf(moved), extent, limit, m));
    // A turn moves the box's corners by extent times the angle.
    moved = s.upper;
    moved.angle += 0.999 * limit / extent;
    CHECK(recycleManifold(kept, poseOf(s.lower), poseOf(moved), extent, limit, m));
    moved.angle = s.upper.angle + 1.001 * limit / extent;
    CHECK_FALSE(recycleManifold(kept, poseOf(s.lower), poseOf(moved), extent, limit, m));
    // Half the limit moved and half turned: together at the limit.
    moved.position.y() -= 0.5 * limit;
    moved.angle = s.upper.angle + 0.5001 * limit / extent;
    CHECK_FALSE(recycleManifold(kept, poseOf(s.lower), poseOf(moved), extent, limit, m));
    moved = s.upper;
    moved.position.x() = NAN;
    CHECK_FALSE(recycleManifold(kept, poseOf(s.lower), poseOf(moved), extent, limit, m));
    CHECK_FALSE(recycleManifold(KeptManifold{}, poseOf(s.lower), poseOf(s.upper), extent, limit, m));  // nothing kept
}

TEST_CASE("contact recycling in the stepped solver: the pyramid recycles nearly every pair and stands as it does without") {
    const Scene scene = pyramid(20, 5);
    SteppedSettings on, off;
    off.recycleDistance = 0;
    SteppedWorld a(scene.bodies, scene.world, on), b(scene.bodies, scene.world, off);
    long recycled = 0, contacts = 0;
    for (int k = 0; k < 300; ++k) {
        REQUIRE(a.step());
        REQUIRE(b.step());
        recycled += a.lastStep().recycled;
        contacts += a.lastStep().contacts;
        CHECK(b.lastStep().recycled == 0);
    }
    CHECK(recycled > 0.9 * contacts);
    // The two runs stay within a fifth of the slop of each other, box by box, where each has
    // drifted over a centimetre from the start.
    double apart = 0, drift = 0;
    for (size_t i = 0; i < scene.bodies.size(); ++i) {
        apart = std::max(apart, (a.bodies()[i].position - b.bodies()[i].position).norm());
        drift = std::max(drift, (b.bodies()[i].position - scene.bodies[i].position).norm());
    }
    INFO("apart " << apart << " m, drift " << drift << " m, slop " << a.linearSlop() << " m");
    CHECK(apart < 0.2 * a.linearSlop());
    CHECK(drift > apart);
}

TEST_CASE("contact recycling in the stepped solver: a box sliding to rest recycles only once it has stopped, and stops where mu g predicts") {
    // 2 m/s on a floor with mu = 0.5: it stops after v^2 / (2 mu g) = 0.408 m, in v / (mu g) = 0.41 s.
    const double mu = 0.5, g = 9.81, v = 2;
    std::vector<Body> bodies = {makeStaticBody(Box{20, 1}, Vec2(0, -0.5), 0),
                                makeDynamicBody(Box{0.5, 0.5}, 1.0, Vec2(0, 0.25), 0, Vec2(v, 0), 0)};
    WorldSettings world;
    world.gravity = Vec2(0, -g);
    world.friction = mu;
    world.duration = 1;
    SteppedWorld w(bodies, world, SteppedSettings{});
    for (int k = 0; k < 60; ++k) {
        REQUIRE(w.step());
        const double speed = w.bodies()[1].velocity.norm();
        // Sliding, a step moves the box by far more than the limit.
        if (w.time() < 0.35) CHECK(w.lastStep().recycled == 0);
        if (w.time() > 0.6) CHECK(speed < 1e-3);
    }
    CHECK(w.lastStep().recycled == 1);
    CHECK(w.bodies()[1].position.x() == doctest::Approx(v * v / (2 * mu * g)).epsilon(0.02));
}
