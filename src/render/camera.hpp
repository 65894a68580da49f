// The view: world metres (y up) to frame pixels (y down).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "physics/world.hpp"

namespace impulse {

struct Camera {
    Vec2 centre = Vec2::Zero();  // m, world point at the frame's centre
    double scale = 100;          // pixels per metre
    int width = 1280, height = 720;

    Vec2 toPixel(const Vec2& world) const {
        return Vec2(0.5 * width + (world.x() - centre.x()) * scale, 0.5 * height - (world.y() - centre.y()) * scale);
    }
    double toPixels(double metres) const { return metres * scale; }
};

// Frames what moves over the given instants (every moving body's extent, with a margin), plus
// the parts of static bodies near it; or exactly `window` (xmin, ymin, xmax, ymax) when given.
// `reserveTop` and `reserveBottom` are fractions of the height kept free for readouts.
// `fixedPoints` (m) are framed with the motion: a pendulum's pin, a rope's anchor.
Camera frameMotion(const SimulationResult& result, const std::vector<double>& times, int width, int height,
                   const std::optional<std::array<double, 4>>& window, const std::vector<Vec2>& fixedPoints = {});

// The fraction of the frame (of its usable height or width, whichever is tighter) that an
// impact's bodies fill under frameImpacts: the rest is room for the arrows and labels around them.
constexpr double kImpactFill = 0.5;

// Frames the impacts `records` (indices into result.collisions): each one's contact points and
// the bodies in its contact at its instant, a large static body only near the contact (a 6 m wall
// shows the part by the puck). The box around them fills kImpactFill of the frame.
Camera frameImpacts(const SimulationResult& result, const std::vector<size_t>& records, int width, int height);

}  // namespace impulse
