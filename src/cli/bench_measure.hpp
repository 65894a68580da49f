// The benchmark's measurements: each scene under one engine and one setting, timed and checked
// against its exact answer (the exact solver, a closed form or the seed sheet).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "physics/step_profile.hpp"
#include "physics/stepped_settings.hpp"
#include "scenes/bench_scenes.hpp"

namespace impulse {

// One engine at one setting: the impulse stepped solver, or Box2D 2.4.1.
struct EngineSetting {
    std::string engine = "impulse";  // "impulse" or "box2d"
    std::string label;               // what this point varies, e.g. "substeps=8"
    bool isDefault = false;          // the engine's default settings
    SteppedSettings impulse;         // engine == "impulse"
    double box2dHz = 60;             // engine == "box2d"
    int box2dVelocityIterations = 8, box2dPositionIterations = 3;
    double box2dRestitutionThreshold = 1.0;  // Box2D's default
    bool box2dBullet = false;
    double rate() const { return engine == "impulse" ? impulse.rate : box2dHz; }
    std::map<std::string, std::string> describe() const;  // for JSON and CSV
};

struct BenchRow {
    std::string scene;
    EngineSetting setting;
    double usPerStep = 0;                    // median over repeats, after a warm-up
    // Impulse only: the mean time of each phase per step over the timed runs (s).
    std::optional<StepProfile> profile;
    std::map<std::string, double> metrics;   // errors (m, m/s, relative) and flags (0/1)
    std::string errorMetric;                 // the metric the chart plots for this scene
    // What a render of one second of motion waits for: the steps of a second, each usPerStep.
    double msPerSimulatedSecond() const { return usPerStep * setting.rate() / 1000; }
};

struct BenchBudget {
    int repeats = 3;        // timed repeats (median), after the untimed metrics run
    int timedSteps = 2000;  // steps per timed repeat (at most the scene's length)
};

bool box2dAvailable();

// The four scenes of the issue, each with the error that matters for it.
BenchRow benchElasticGas(const EngineSetting& s, const BenchBudget& budget);  // energy_drift over 10,000 steps at 60 Hz (the same 166.7 s at other rates)
BenchRow benchPour(const EngineSetting& s, const BenchBudget& budget);        // max_penetration over 10 s
BenchRow benchPyramid(const EngineSetting& s, const BenchBudget& budget);     // stands, max_drift after 10 s
BenchRow benchSeedGap(const EngineSetting& s);                                // velocity_error against the sheet
// Time per step against the number of bodies: `family` "gas" (an elastic gas of n circles,
// scene "scaling-gas-N") or "boxes" (n boxes in pyramids, boxPyramids: "scaling-boxes-N").
BenchRow benchScaling(const std::string& family, int n, const EngineSetting& s, const BenchBudget& budget);

// A lesson under one stepped setting against the exact solver's state at the same time
// (velocity_error, position_error), or without it when the exact solver cannot serve the scene.
BenchRow benchLesson(const Scene& lesson, const SimulationResult* exact, const EngineSetting& s,
                     const BenchBudget& budget);

// Resident memory of this process now and at its peak, KiB.
long residentKiB();
long peakResidentKiB();

}  // namespace impulse
