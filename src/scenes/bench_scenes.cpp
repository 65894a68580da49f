#include "bench_scenes.hpp"

#include <cmath>
#include <cstdint>

namespace impulse {
namespace {

// A fixed-seed generator (splitmix64): the same scene on every machine and compiler, which
// std::uniform_real_distribution does not promise.
class SplitMix {
public:
    explicit SplitMix(std::uint64_t seed) : state_(seed) {}
    double uniform() {  // in [0, 1)
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    }

private:
    std::uint64_t state_;
};

// Four static walls of thickness 1 m around the open rectangle [x0, x1] x [y0, y1].
void addWalls(std::vector<Body>& bodies, double x0, double y0, double x1, double y1) {
    const double w = x1 - x0, h = y1 - y0, t = 1.0;
    bodies.push_back(makeStaticBody(Box{w + 2 * t, t}, Vec2(0.5 * (x0 + x1), y0 - 0.5 * t), 0));
    bodies.push_back(makeStaticBody(Box{w + 2 * t, t}, Vec2(0.5 * (x0 + x1), y1 + 0.5 * t), 0));
    bodies.push_back(makeStaticBody(Box{t, h}, Vec2(x0 - 0.5 * t, 0.5 * (y0 + y1)), 0));
    bodies.push_back(makeStaticBody(Box{t, h}, Vec2(x1 + 0.5 * t, 0.5 * (y0 + y1)), 0));
}

// The world of the piles and stacks: gravity 10 m/s^2 down, no bounce, friction 0.6.
WorldSettings pileWorld(double duration) {
    WorldSettings w;
    w.gravity = Vec2(0, -10);
    w.restitution = 0;
    w.friction = 0.6;
    w.duration = duration;
    return w;
}

}  // namespace

Scene elasticGas(int n, double duration) {
    Scene s;
    s.name = "elastic-gas-" + std::to_string(n);
    const int side = int(std::ceil(std::sqrt(double(n))));
    const double spacing = 2.0, size = side * spacing;  // 2 m cells for 1 m balls: 20% of the area
    addWalls(s.bodies, 0, 0, size, size);
    SplitMix random(12345);
    for (int k = 0; k < n; ++k) {
        const double x = (k % side + 0.5) * spacing, y = (k / side + 0.5) * spacing;
        const double speed = 5 * random.uniform(), direction = 2 * M_PI * random.uniform();
        s.bodies.push_back(makeDynamicBody(Circle{0.5}, 1.0, Vec2(x, y), 0,
                                           speed * Vec2(std::cos(direction), std::sin(direction)), 0));
    }
    s.world.restitution = 1;
    s.world.friction = 0;
    s.world.duration = duration;
    return s;
}

Scene pour(int n, double duration) {
    Scene s;
    s.name = "pour-" + std::to_string(n);
    const double width = 12, r = 0.25, spacing = 0.6;
    const int columns = int(width / spacing) - 1;
    const int rows = (n + columns - 1) / columns;
    addWalls(s.bodies, 0, 0, width, rows * spacing + 2);
    SplitMix random(2024);
    for (int k = 0; k < n; ++k) {
        // A little sideways jitter so that the columns do not stack exactly on top of each other.
        const double x = (k % columns + 1) * spacing + 0.05 * (random.uniform() - 0.5);
        const double y = 1 + (k / columns) * spacing;
        s.bodies.push_back(makeDynamicBody(Circle{r}, 1.0, Vec2(x, y), 0, Vec2::Zero(), 0));
    }
    s.world = pileWorld(duration);
    return s;
}

Scene pyramid(int base, double duration) {
    Scene s;
    s.name = "pyramid-" + std::to_string(base);
    s.bodies.push_back(makeStaticBody(Box{2.0 * base + 20, 1}, Vec2(0, -0.5), 0));
    for (int row = 0; row < base; ++row)
        for (int k = 0; k < base - row; ++k) {
            const double x = (k - 0.5 * (base - row - 1)) * 1.0, y = 0.5 + row;
            s.bodies.push_back(makeDynamicBody(Box{1, 1}, 1.0, Vec2(x, y), 0, Vec2::Zero(), 0));
        }
    s.world = pileWorld(duration);
    return s;
}

Scene boxPyramids(int n, double duration) {
    Scene s;
    s.name = "boxes-" + std::to_string(n);
    const int base = kBoxPyramidBase, perPyramid = base * (base + 1) / 2;
    const int pyramids = (n + perPyramid - 1) / perPyramid;
    const double pitch = base + 2.0;  // a pyramid's base and the 2 m gap to the next
    const double width = pyramids * pitch + 20;
    s.bodies.push_back(makeStaticBody(Box{width, 1}, Vec2(0.5 * (pyramids - 1) * pitch, -0.5), 0));
    for (int k = 0, placed = 0; placed < n; ++k)
        for (int row = 0; row < base && placed < n; ++row)
            for (int i = 0; i < base - row && placed < n; ++i, ++placed) {
                const double x = k * pitch + (i - 0.5 * (base - row - 1)), y = 0.5 + row;
                s.bodies.push_back(makeDynamicBody(Box{1, 1}, 1.0, Vec2(x, y), 0, Vec2::Zero(), 0));
            }
    s.world = pileWorld(duration);
    return s;
}

Scene seedObliqueBallsWithGap(double gapTime) {
    Scene s;
    s.name = "seed-7.1-gap";
    const Vec2 v1(10, 0);
    s.bodies.push_back(makeDynamicBody(Circle{1.0}, 1.0, -gapTime * v1, 0, v1, 0));
    s.bodies.push_back(makeDynamicBody(Circle{1.0}, 1.0, Vec2(2 * std::cos(M_PI / 6), 2 * std::sin(M_PI / 6)), 0,
                                       Vec2::Zero(), 0));
    s.world.restitution = 0.5;
    s.world.duration = gapTime + 0.1;
    return s;
}

}  // namespace impulse
