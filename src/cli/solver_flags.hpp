// The command-line flags that choose and set up the solver; they override a lesson's [solver].
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "lesson/lesson.hpp"

namespace impulse {

struct SolverFlags {
    std::optional<std::string> mode, integrator, continuous;
    std::optional<double> rate;
    std::optional<int> substeps, iterations;
};

// Adds --mode, --rate, --substeps, --iterations, --integrator and --continuous to a command.
void addSolverFlags(CLI::App* cmd, SolverFlags& flags);

// The lesson's [solver] table with the flags given on the command line put over it.
void applySolverFlags(const SolverFlags& flags, Lesson& lesson);

}  // namespace impulse
