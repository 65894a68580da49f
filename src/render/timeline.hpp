// Which lesson instants become frames.
#pragma once

#include <vector>

#include "lesson/lesson.hpp"
#include "physics/world.hpp"
#include "render_settings.hpp"

namespace impulse {

struct Timeline {
    double from = 0, to = 0;       // s
    std::vector<double> times;     // the instant of each frame, increasing
};

// Defaults around the collisions: a lesson that starts touching begins a little before the
// impact (the bodies' straight approach, extrapolated back); one that starts apart begins at
// t = 0; it ends at the lesson's duration, or a while after the last collision. At `fps` frames
// per second of lesson time, both ends included; near impacts (within slowWindow) lesson time
// runs `slowMotion` times slower. Throws RenderError on an empty range or bad rate.
Timeline makeTimeline(const SimulationResult& result, const RenderSettings& s, std::optional<double> duration);

// The default time range, before any simulation beyond it is run (uses the first run).
std::pair<double, double> defaultTimeRange(const SimulationResult& result, std::optional<double> duration);

// The lesson's motion up to `end` (s), and at least to its duration: without a duration a lesson
// stops at its first collision (`first`, its own run), so the run is extended to cover the range
// shown, with every later collision. Throws RenderError when the exact solver cannot get there,
// rather than drawing past the point where it stopped.
SimulationResult motionUpTo(const Lesson& lesson, const SimulationResult& first, double end);

}  // namespace impulse
