#include "solver_flags.hpp"

namespace impulse {

void addSolverFlags(CLI::App* cmd, SolverFlags& f) {
    const std::string group = "Solver (override the lesson's [solver] table)";
    cmd->add_option("--mode", f.mode,
                    "exact (event-driven, the worked solution), stepped (fixed time step, for many bodies and "
                    "lasting contacts; needs a duration) or auto (exact unless the scene needs stepping)")
        ->check(CLI::IsMember(lessonSolverModes()))
        ->group(group);
    cmd->add_option("--rate", f.rate, "Stepped: steps per second, Hz (default 60)")
        ->check(CLI::Range(1e-6, 1e6))
        ->group(group);
    cmd->add_option("--substeps", f.substeps, "Stepped: sub-steps per step (default 4)")
        ->check(CLI::Range(1, 1000))
        ->group(group);
    cmd->add_option("--iterations", f.iterations, "Stepped: velocity iterations per sub-step (default 1)")
        ->check(CLI::Range(1, 1000))
        ->group(group);
    cmd->add_option("--integrator", f.integrator,
                    "Stepped: ballistic (the exact parabola in free flight; default) or symplectic-euler")
        ->check(CLI::IsMember(lessonIntegrators()))
        ->group(group);
    cmd->add_option("--continuous", f.continuous,
                    "Stepped: toi (impacts at their exact time of impact; default), speculative, or off "
                    "(contacts only once shapes overlap: fast bodies tunnel)")
        ->check(CLI::IsMember(lessonContinuousModes()))
        ->group(group);
}

void applySolverFlags(const SolverFlags& f, Lesson& lesson) {
    LessonSolver& s = lesson.solver;
    if (f.mode) s.mode = *f.mode;
    if (f.rate) s.rate = f.rate;
    if (f.substeps) s.substeps = f.substeps;
    if (f.iterations) s.iterations = f.iterations;
    if (f.integrator) s.integrator = f.integrator;
    if (f.continuous) s.continuous = f.continuous;
}

}  // namespace impulse
