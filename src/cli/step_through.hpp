// `impulse step`: the worked solution one step at a time.
#pragma once

#include <iosfwd>
#include <vector>

#include "explain/solution_steps.hpp"

namespace impulse {

// Interactive: shows one step, then reads a line: Enter or "n" next, "b" back, "q" quit.
// Otherwise prints every step, numbered, and returns.
void stepThrough(const std::vector<SolutionStep>& steps, std::istream& in, std::ostream& out, bool interactive);

}  // namespace impulse
