// Where a step of the stepped solver spends its time, phase by phase (Box2D v3's b2Profile), so
// the benchmark can show which phase a speed-up must come from. Timing reads a clock between the
// phases and never touches the physics: the same bits come out with or without anyone looking.
#pragma once

#include <array>
#include <chrono>

namespace impulse {

// Seconds spent in each phase of the last step (a step split by blows: summed over its parts),
// with SteppedSettings::profile on.
struct StepProfile {
    double broadPhase = 0;   // findCandidatePairs: the grid, boxes grown by each body's reach
    double narrowPhase = 0;  // updateContacts (collide per pair, meeting times) and loading the solver bodies
    double impacts = 0;      // resolveImpacts at their time of impact, and the ropes' jerks
    double prepare = 0;      // contact rows' and joints' effective masses, the speeds kept for restitution
    double solve = 0;        // per sub-step: integrate velocities, warm start, the iterations with bias
    double relax = 0;        // per sub-step: integrate positions, the iterations without bias
    double restitution = 0;  // applyRestitution, once per step
    double joints = 0;       // jointed bodies' bounces solved with the joints' rigid rows, their records
    double store = 0;        // storeBodies (the finiteness check, the write-back), welding what stuck

    double total() const;  // s, the sum of the phases
    StepProfile& operator+=(const StepProfile& o);
};

// One phase: its name as the benchmark prints it (JSON key, CSV metric) and its field.
struct StepPhase {
    const char* name;
    double StepProfile::*seconds;
};
// The phases in the order a step runs them.
inline constexpr std::array<StepPhase, 9> kStepPhases = {{{"broad_phase", &StepProfile::broadPhase},
                                                         {"narrow_phase", &StepProfile::narrowPhase},
                                                         {"impacts", &StepProfile::impacts},
                                                         {"prepare", &StepProfile::prepare},
                                                         {"solve", &StepProfile::solve},
                                                         {"relax", &StepProfile::relax},
                                                         {"restitution", &StepProfile::restitution},
                                                         {"joints", &StepProfile::joints},
                                                         {"store", &StepProfile::store}}};

inline double StepProfile::total() const {
    double sum = 0;
    for (const StepPhase& phase : kStepPhases) sum += this->*phase.seconds;
    return sum;
}

inline StepProfile& StepProfile::operator+=(const StepProfile& o) {
    for (const StepPhase& phase : kStepPhases) this->*phase.seconds += o.*phase.seconds;
    return *this;
}

// The clock between phases: each lap() adds the time since the last lap (or the start) to a
// phase. Switched off, it reads no clock and adds nothing.
class PhaseClock {
public:
    explicit PhaseClock(bool on) : on_(on) {
        if (on_) last_ = Clock::now();
    }
    void lap(double& phaseSeconds) {
        if (!on_) return;
        const Clock::time_point now = Clock::now();
        phaseSeconds += std::chrono::duration<double>(now - last_).count();
        last_ = now;
    }

private:
    using Clock = std::chrono::steady_clock;
    bool on_;
    Clock::time_point last_;
};

}  // namespace impulse
