// What the exact event-driven solver can model of a scene's joints. A scene it cannot model
// is still a valid lesson: `auto` hands it to the time-stepped solver (solver_choice.hpp), and
// `--mode exact` stops with this reason.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "body.hpp"
#include "world.hpp"

namespace impulse {

// Nothing when simulate() models every joint of the scene exactly; otherwise why not, in a
// sentence that names the joint by its index ("joint 2 ties two bodies to each other: ...").
std::optional<std::string> exactSolverLimit(const std::vector<Body>& bodies, const WorldSettings& settings);

}  // namespace impulse
