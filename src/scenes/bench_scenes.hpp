// The benchmark's scenes, built in code (a pyramid of 210 boxes is no lesson a teacher writes by
// hand). Written once and shared by `impulse bench`, the Box2D side of it and the tests.
#pragma once

#include <string>
#include <vector>

#include "physics/body.hpp"
#include "physics/world.hpp"

namespace impulse {

struct Scene {
    std::string name;
    std::vector<Body> bodies;  // SI units, radians
    WorldSettings world;       // gravity, restitution, friction, duration
};

// n elastic circles (radius 0.5 m, 1 kg) on a grid in a closed square box of static walls, no
// gravity, e = 1, no friction, speeds up to 5 m/s in directions from a fixed-seed generator.
// The box grows with sqrt(n), so the density is the same for every n.
Scene elasticGas(int n, double duration);

// n circles (radius 0.25 m, 1 kg) dropped from a loose grid into a box 12 m wide, under
// gravity 10 m/s^2, e = 0, friction 0.6: they pour into a pile with lasting contacts.
Scene pour(int n, double duration);

// A pyramid of boxes (1 m, 1 kg) with `base` boxes in its bottom row (base (base + 1) / 2 in
// all), each row centred on the one below, resting on a static ground, gravity 10 m/s^2,
// e = 0, friction 0.6. The boxes start exactly touching.
Scene pyramid(int base, double duration);

// n boxes (1 m, 1 kg) as pyramids of base 10 (55 boxes each) standing side by side, 2 m apart,
// on one static ground, the last pyramid short of its top rows when n is not a multiple of 55;
// gravity 10 m/s^2, e = 0, friction 0.6, the boxes exactly touching at the start. Every box
// has the same neighbours at every n (unlike one pyramid, whose height grows with n), so time
// against n shows how the solver scales, not how the scene changes: the boxes' scaling scene.
Scene boxPyramids(int n, double duration);
constexpr int kBoxPyramidBase = 10;

// Exercise 7.1 of the seed sheet (two balls of 1 m and 1 kg, ball 1 at 10 m/s along x, ball 2
// at rest with the line of centres at 30 degrees, e = 0.5), with ball 1 set back so that the
// balls meet at t = gapTime instead of starting in contact.
Scene seedObliqueBallsWithGap(double gapTime);
// The sheet's answer to 7.1: velocities after the collision.
inline Vec2 seedObliqueBall1After() { return Vec2(4.375, -3.2475952641916446); }  // 10 - 7.5 cos^2 30, -7.5 cos 30 sin 30
inline Vec2 seedObliqueBall2After() { return Vec2(5.625, 3.2475952641916446); }   // 7.5 cos^2 30, 7.5 cos 30 sin 30

}  // namespace impulse
