#include "bench_measure.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "physics/broad_phase.hpp"
#include "physics/collide.hpp"
#include "physics/energy.hpp"
#include "physics/stepped_world.hpp"

#ifdef IMPULSE_HAVE_BOX2D
#include "reference/box2d_reference.hpp"
#endif

namespace impulse {

std::map<std::string, std::string> EngineSetting::describe() const {
    auto num = [](double x) {
        std::ostringstream os;
        os << x;
        return os.str();
    };
    if (engine == "impulse")
        return {{"rate_hz", num(impulse.rate)},
                {"substeps", num(impulse.substeps)},
                {"iterations", num(impulse.iterations)},
                {"integrator", integratorName(impulse.integrator)},
                {"continuous", continuousName(impulse.continuous)},
                {"warm_start", impulse.warmStart ? "true" : "false"}};
    return {{"rate_hz", num(box2dHz)},
            {"velocity_iterations", num(box2dVelocityIterations)},
            {"position_iterations", num(box2dPositionIterations)},
            {"restitution_threshold", num(box2dRestitutionThreshold)},
            {"bullet", box2dBullet ? "true" : "false"}};
}

bool box2dAvailable() {
#ifdef IMPULSE_HAVE_BOX2D
    return true;
#else
    return false;
#endif
}

long residentKiB() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

long peakResidentKiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;  // KiB on Linux
}

namespace {

using Clock = std::chrono::steady_clock;

// One running simulation of a scene, whichever engine runs it.
class EngineRun {
public:
    virtual ~EngineRun() = default;
    virtual void step() = 0;
    virtual std::vector<Body> state() const = 0;  // the scene's bodies at their current poses
    virtual const StepProfile* lastProfile() const { return nullptr; }  // impulse's phases, if any
};

class ImpulseRun : public EngineRun {
public:
    ImpulseRun(const Scene& scene, const SteppedSettings& s) : world_(scene.bodies, scene.world, s) {}
    void step() override {
        if (!world_.step()) {
            const SteppedFailure& f = world_.failure();
            throw std::runtime_error("the " + f.quantity + " of body " + std::to_string(f.body + 1) +
                                     " stopped being finite at t = " + std::to_string(f.time) + " s");
        }
    }
    std::vector<Body> state() const override { return world_.bodies(); }
    const StepProfile* lastProfile() const override { return &world_.lastProfile(); }

private:
    SteppedWorld world_;
};

#ifdef IMPULSE_HAVE_BOX2D
class Box2DRun : public EngineRun {
public:
    Box2DRun(const Scene& scene, const EngineSetting& s) : bodies_(scene.bodies) {
        Lesson lesson;
        lesson.path = "bench:" + scene.name;
        lesson.bodies = scene.bodies;
        lesson.settings = scene.world;
        reference::Box2DSettings b;
        b.hz = s.box2dHz;
        b.velocityIterations = s.box2dVelocityIterations;
        b.positionIterations = s.box2dPositionIterations;
        b.restitutionThreshold = s.box2dRestitutionThreshold;
        b.bullet = s.box2dBullet;
        b.listenForImpulses = false;  // no listener cost in the timing
        box2d_ = std::make_unique<reference::Box2DScene>(lesson, b);
    }
    void step() override { box2d_->step(); }
    std::vector<Body> state() const override {
        std::vector<Body> out = bodies_;
        const auto snap = box2d_->bodies();
        for (size_t i = 0; i < out.size(); ++i) {
            out[i].position = snap[i].position;
            out[i].angle = snap[i].angle;
            out[i].velocity = snap[i].velocity;
            out[i].angularVelocity = snap[i].angularVelocity;
        }
        return out;
    }

private:
    std::vector<Body> bodies_;
    std::unique_ptr<reference::Box2DScene> box2d_;
};
#endif

std::unique_ptr<EngineRun> start(const Scene& scene, const EngineSetting& s) {
    if (s.engine == "impulse") return std::make_unique<ImpulseRun>(scene, s.impulse);
#ifdef IMPULSE_HAVE_BOX2D
    if (s.engine == "box2d") return std::make_unique<Box2DRun>(scene, s);
#endif
    throw std::runtime_error("engine '" + s.engine + "' is not available in this build");
}

// The phases of the steps taken, summed (impulse only; Box2D 2.4 keeps no such profile).
class ProfileSum {
public:
    void add(const EngineRun& run) {
        if (const StepProfile* p = run.lastProfile()) {
            sum_ += *p;
            ++steps_;
        }
    }
    // The mean per step, or nothing if no step had a profile.
    std::optional<StepProfile> mean() const {
        if (steps_ == 0) return std::nullopt;
        StepProfile m = sum_;
        for (const StepPhase& phase : kStepPhases) m.*phase.seconds /= double(steps_);
        return m;
    }

private:
    StepProfile sum_;
    long steps_ = 0;
};

// Impulse's defaults get a run of their own with the phase clock on (SteppedSettings::profile),
// after the timed ones, so that the clock's own cost (50 ns a read) stays out of the time per step.
std::optional<EngineSetting> profiledSetting(const EngineSetting& s) {
    if (s.engine != "impulse" || !s.isDefault) return std::nullopt;
    EngineSetting p = s;
    p.impulse.profile = true;
    return p;
}

// Median time per step over `repeats` fresh runs of `steps` steps, into row.usPerStep, and for
// impulse's defaults the mean phase profile of one more run into row.profile. Each scene first does
// its (untimed) metrics run, which is the warm-up: caches, page faults, the allocator's first growth.
void timePerStep(const Scene& scene, const EngineSetting& s, long steps, int repeats, BenchRow& row) {
    std::vector<double> us;
    for (int r = 1; r <= repeats; ++r) {
        auto run = start(scene, s);
        const auto t0 = Clock::now();
        for (long k = 0; k < steps; ++k) run->step();
        const double elapsed = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        us.push_back(elapsed / double(steps));
    }
    std::sort(us.begin(), us.end());
    row.usPerStep = us[us.size() / 2];
    if (const std::optional<EngineSetting> p = profiledSetting(s)) {
        ProfileSum profile;
        auto run = start(scene, *p);
        for (long k = 0; k < steps; ++k) {
            run->step();
            profile.add(*run);
        }
        row.profile = profile.mean();
    }
}

long stepsFor(double seconds, double rate) { return long(std::llround(seconds * rate)); }

double kineticEnergy(const std::vector<Body>& bodies) {
    double e = 0;
    for (const Body& b : bodies) e += impulse::kineticEnergy(b, true);
    return e;
}

// Deepest overlap of any two bodies (m, >= 0), measured on the true shapes (Box2D's polygon skin
// is not counted as overlap), with the same broad phase for both engines.
// The deepest overlap between two bodies, but for those a weld or pin joins (they may overlap).
double maxPenetration(const std::vector<Body>& bodies, const std::vector<Joint>& joints = {}) {
    std::vector<Aabb> boxes;
    std::vector<bool> isStatic;
    for (const Body& b : bodies) {
        const double r = boundingRadius(b.shape);
        boxes.push_back({b.position - Vec2(r, r), b.position + Vec2(r, r)});
        isStatic.push_back(b.isStatic);
    }
    std::vector<std::pair<int, int>> pairs;
    findPairs(boxes, isStatic, 8, pairs);
    double deepest = 0;
    auto joined = [&](int i, int j) {
        return std::any_of(joints.begin(), joints.end(), [&](const Joint& jt) {
            return jt.type != JointType::Rope && ((jt.body1 == i && jt.body2 == j) || (jt.body1 == j && jt.body2 == i));
        });
    };
    for (const auto& [i, j] : pairs)
        if (joints.empty() || !joined(i, j)) deepest = std::max(deepest, -separation(bodies[i], bodies[j]));
    return deepest;
}

BenchRow rowFor(const std::string& scene, const EngineSetting& s, const std::string& errorMetric) {
    BenchRow row;
    row.scene = scene;
    row.setting = s;
    row.errorMetric = errorMetric;
    return row;
}

}  // namespace

BenchRow benchElasticGas(const EngineSetting& s, const BenchBudget& budget) {
    // 10,000 steps at 60 Hz is 166.7 s of simulated time; other rates run the same time.
    const double seconds = 10000.0 / 60.0;
    const Scene scene = elasticGas(100, seconds);
    BenchRow row = rowFor("elastic-gas-100", s, "energy_drift");
    const long steps = stepsFor(seconds, s.rate());
    auto run = start(scene, s);
    const double e0 = kineticEnergy(run->state());
    double deepest = 0;
    for (long k = 0; k < steps; ++k) {
        run->step();
        if (k % 10 == 0) deepest = std::max(deepest, maxPenetration(run->state()));
    }
    const double e1 = kineticEnergy(run->state());
    timePerStep(scene, s, std::min<long>(steps, budget.timedSteps), budget.repeats, row);
    row.metrics["energy_drift"] = std::abs(e1 - e0) / e0;
    row.metrics["energy_change"] = (e1 - e0) / e0;  // signed: < 0 lost, > 0 gained
    row.metrics["max_penetration"] = deepest;
    row.metrics["steps"] = double(steps);
    return row;
}

BenchRow benchPour(const EngineSetting& s, const BenchBudget& budget) {
    const double seconds = 10;
    const Scene scene = pour(1000, seconds);
    BenchRow row = rowFor("pour-1000", s, "max_penetration");
    const long steps = stepsFor(seconds, s.rate());
    auto run = start(scene, s);
    double deepest = 0;
    for (long k = 0; k < steps; ++k) {
        run->step();
        deepest = std::max(deepest, maxPenetration(run->state()));
    }
    // The pile changes as it forms, so every timed repeat runs the whole pour.
    timePerStep(scene, s, steps, budget.repeats, row);
    row.metrics["max_penetration"] = deepest;
    row.metrics["final_penetration"] = maxPenetration(run->state());
    row.metrics["steps"] = double(steps);
    return row;
}

BenchRow benchPyramid(const EngineSetting& s, const BenchBudget& budget) {
    const double seconds = 10;
    const Scene scene = pyramid(20, seconds);
    BenchRow row = rowFor("pyramid-20", s, "max_drift");
    const long steps = stepsFor(seconds, s.rate());
    auto run = start(scene, s);
    for (long k = 0; k < steps; ++k) run->step();
    const std::vector<Body> end = run->state();
    timePerStep(scene, s, steps, budget.repeats, row);
    // Stands: no box has slid sideways by a quarter of its width, and the top box is within
    // half a box of its starting height (it neither fell nor was thrown up).
    double drift = 0, sideways = 0;
    for (size_t i = 0; i < end.size(); ++i) {
        if (end[i].isStatic) continue;
        drift = std::max(drift, (end[i].position - scene.bodies[i].position).norm());
        sideways = std::max(sideways, std::abs(end[i].position.x() - scene.bodies[i].position.x()));
    }
    const double topDrop = std::abs(end.back().position.y() - scene.bodies.back().position.y());
    row.metrics["stands"] = (sideways < 0.25 && topDrop < 0.5 && std::isfinite(drift)) ? 1 : 0;
    row.metrics["max_drift"] = drift;
    row.metrics["top_height_change"] = end.back().position.y() - scene.bodies.back().position.y();
    row.metrics["steps"] = double(steps);
    return row;
}

BenchRow benchSeedGap(const EngineSetting& s) {
    BenchRow row = rowFor("seed-7.1-gap", s, "velocity_error");
    const double h = 1 / s.rate();
    double worst = 0, worstMomentum = 0, sumError = 0, totalSteps = 0;
    const int gaps = 10;
    // Gaps spanning one step's travel: the balls meet at t = h (1 + k / 10), k = 0..9.
    double seconds = 0;
    const std::optional<EngineSetting> profiled = profiledSetting(s);
    ProfileSum profile;
    // A warm-up first (these runs are microseconds long: the first would pay for cold caches).
    const std::unique_ptr<EngineRun> warm = start(seedObliqueBallsWithGap(h), s);
    for (long i = 0; i < stepsFor(h + 0.1, s.rate()); ++i) warm->step();
    for (int k = 0; k < gaps; ++k) {
        const double gapTime = h * (1 + k / double(gaps));
        const Scene scene = seedObliqueBallsWithGap(gapTime);
        auto run = start(scene, s);
        const long steps = stepsFor(gapTime + 0.1, s.rate());
        const auto t0 = Clock::now();
        for (long i = 0; i < steps; ++i) run->step();
        seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        if (profiled) {
            auto again = start(scene, *profiled);
            for (long i = 0; i < steps; ++i) {
                again->step();
                profile.add(*again);
            }
        }
        totalSteps += double(steps);
        const std::vector<Body> end = run->state();
        const double error = std::max((end[0].velocity - seedObliqueBall1After()).norm(),
                                      (end[1].velocity - seedObliqueBall2After()).norm());
        worst = std::max(worst, error);
        sumError += error;
        const Vec2 p0 = momentum(scene.bodies[0]) + momentum(scene.bodies[1]);
        const Vec2 p1 = momentum(end[0]) + momentum(end[1]);
        worstMomentum = std::max(worstMomentum, (p1 - p0).norm() / p0.norm());
    }
    row.usPerStep = 1e6 * seconds / totalSteps;
    row.profile = profile.mean();
    row.metrics["velocity_error"] = worst;
    row.metrics["mean_velocity_error"] = sumError / gaps;
    row.metrics["momentum_drift"] = worstMomentum;
    return row;
}

BenchRow benchScaling(const std::string& family, int n, const EngineSetting& s, const BenchBudget& budget) {
    if (family != "gas" && family != "boxes") throw std::invalid_argument("no scaling scene '" + family + "'");
    const Scene scene = family == "gas" ? elasticGas(n, 1) : boxPyramids(n, 1);
    BenchRow row = rowFor("scaling-" + family + "-" + std::to_string(n), s, "");
    const long steps = std::max<long>(20, std::min<long>(budget.timedSteps, 2000000 / std::max(n, 1)));
    start(scene, s)->step();  // warm-up
    timePerStep(scene, s, steps, budget.repeats, row);
    row.metrics["bodies"] = n;
    row.metrics["steps"] = double(steps);
    return row;
}

BenchRow benchLesson(const Scene& lesson, const SimulationResult* exact, const EngineSetting& s,
                     const BenchBudget& budget) {
    BenchRow row = rowFor(lesson.name, s, exact ? "velocity_error" : "");
    const long steps = std::max<long>(1, long(std::ceil(lesson.world.duration.value_or(1) * s.rate() - 1e-9)));
    auto run = start(lesson, s);
    for (long k = 0; k < steps; ++k) run->step();
    const std::vector<Body> end = run->state();
    timePerStep(lesson, s, steps, budget.repeats, row);
    row.metrics["max_penetration"] = maxPenetration(end, lesson.world.joints);
    if (exact) {
        const std::vector<Body> reference = stateAt(*exact, double(steps) / s.rate());
        double dv = 0, dx = 0;
        for (size_t i = 0; i < end.size(); ++i) {
            dv = std::max(dv, (end[i].velocity - reference[i].velocity).norm());
            dx = std::max(dx, (end[i].position - reference[i].position).norm());
        }
        row.metrics["velocity_error"] = dv;
        row.metrics["position_error"] = dx;
    }
    return row;
}

}  // namespace impulse
