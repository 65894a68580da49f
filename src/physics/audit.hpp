// Conservation audit of one collision: what must hold, computed from the states alone.
#pragma once

#include "body.hpp"
#include "trace.hpp"

namespace impulse {

// Linear momentum, angular momentum about the first contact point (a point fixed in space),
// and kinetic energy of the moving bodies before and after. Impulses from static bodies are
// external: the audit expects dP and dL to equal them. Each body's own change must match the
// impulses it received, and each point that took a frictionless impulse must leave at e times
// its approach speed. `conserved` is false on any violation beyond round-off or any energy gain.
// Needs rec.points[k].vnAfter, so it runs after the velocities after are measured.
ConservationAudit auditCollision(const Body& b1Before, const Body& b2Before, const Body& b1After,
                                 const Body& b2After, const CollisionRecord& record);

}  // namespace impulse
