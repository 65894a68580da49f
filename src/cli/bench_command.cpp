#include "lesson_input.hpp"
#include "bench_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench_fit.hpp"
#include "bench_measure.hpp"
#include "lesson/bundled_lessons.hpp"
#include "lesson/inverse_question.hpp"
#include "lesson/lesson.hpp"
#include "physics/exact_support.hpp"
#include "physics/stepped_world.hpp"
#include "render/chart.hpp"

namespace impulse {
namespace {

EngineSetting impulseDefault() {
    EngineSetting s;
    s.engine = "impulse";
    s.label = "default";
    s.isDefault = true;
    return s;
}

EngineSetting box2dDefault() {
    EngineSetting s;
    s.engine = "box2d";
    s.label = "default";
    s.isDefault = true;
    return s;
}

// The sweep: each point changes one setting from the engine's defaults.
std::vector<EngineSetting> sweep(bool quick) {
    std::vector<EngineSetting> out;
    auto vary = [&](EngineSetting s, const std::string& label) {
        s.isDefault = false;
        s.label = label;
        out.push_back(s);
    };
    // The two engines' defaults first, one right after the other: the ratios between them are
    // the ones the verdict prints, and a machine's load drifts less over seconds than minutes.
    out.push_back(impulseDefault());
    if (box2dAvailable()) out.push_back(box2dDefault());
    for (int n : quick ? std::vector<int>{1, 8} : std::vector<int>{1, 2, 8}) {
        EngineSetting s = impulseDefault();
        s.impulse.substeps = n;
        vary(s, "substeps=" + std::to_string(n));
    }
    if (!quick) {
        for (double hz : {30.0, 120.0, 240.0}) {
            EngineSetting s = impulseDefault();
            s.impulse.rate = hz;
            vary(s, "rate=" + std::to_string(int(hz)));
        }
        EngineSetting s = impulseDefault();
        s.impulse.iterations = 2;
        vary(s, "iterations=2");
        s = impulseDefault();
        s.impulse.integrator = Integrator::SymplecticEuler;
        vary(s, "integrator=symplectic-euler");
        for (Continuous c : {Continuous::Speculative, Continuous::Off}) {
            s = impulseDefault();
            s.impulse.continuous = c;
            vary(s, std::string("continuous=") + continuousName(c));
        }
    }
    if (!box2dAvailable()) return out;
    for (int n : quick ? std::vector<int>{1} : std::vector<int>{1, 2, 4, 16}) {
        EngineSetting s = box2dDefault();
        s.box2dVelocityIterations = n;
        vary(s, "velocity_iterations=" + std::to_string(n));
    }
    if (!quick) {
        for (double hz : {120.0, 240.0}) {
            EngineSetting s = box2dDefault();
            s.box2dHz = hz;
            vary(s, "rate=" + std::to_string(int(hz)));
        }
        EngineSetting s = box2dDefault();
        s.box2dRestitutionThreshold = 0;
        vary(s, "restitution_threshold=0");
        s = box2dDefault();
        s.box2dBullet = true;
        vary(s, "bullet");
    }
    return out;
}

std::string fixed(double x, int digits) {
    std::ostringstream os;
    os << std::setprecision(digits) << x;
    return os.str();
}

// A time in us for a table column: three figures without an exponent (7210, 33.2, 0.0614).
std::string columnUs(double us) {
    std::ostringstream os;
    const double a = std::abs(us);
    os << std::fixed << std::setprecision(a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3) << us;
    return os.str();
}

// A phase's mean time per step (us) and its share of the phases' sum, in the order a step runs
// them; the joints' phase only where there are joints.
struct PhaseShare {
    const char* name;
    double us, share;
};
std::vector<PhaseShare> phaseShares(const StepProfile& p) {
    std::vector<PhaseShare> out;
    const double sum = p.total();
    for (const StepPhase& phase : kStepPhases) {
        const double seconds = p.*phase.seconds;
        if (phase.seconds == &StepProfile::joints && seconds == 0) continue;
        out.push_back({phase.name, 1e6 * seconds, sum > 0 ? seconds / sum : 0});
    }
    return out;
}

nlohmann::json rowJson(const BenchRow& r) {
    nlohmann::json settings = nlohmann::json::object();
    for (const auto& [k, v] : r.setting.describe()) settings[k] = v;
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [k, v] : r.metrics) metrics[k] = (k == "stands") ? nlohmann::json(v != 0) : nlohmann::json(v);
    nlohmann::json row = {{"scene", r.scene},
                          {"engine", r.setting.engine},
                          {"mode", r.setting.engine == "impulse" ? "stepped" : "box2d"},
                          {"label", r.setting.label},
                          {"default", r.setting.isDefault},
                          {"settings", settings},
                          {"us_per_step", r.usPerStep},
                          {"ms_per_simulated_second", r.msPerSimulatedSecond()},
                          {"metrics", metrics}};
    if (r.profile) {
        nlohmann::json phases = nlohmann::json::array();
        for (const PhaseShare& p : phaseShares(*r.profile))
            phases.push_back({{"phase", p.name}, {"us_per_step", p.us}, {"share", p.share}});
        row["profile"] = {{"phases", phases}, {"sum_us_per_step", 1e6 * r.profile->total()}};
    }
    return row;
}

// The scaling rows of one family ("scaling-gas", "scaling-boxes") and engine, and the fit of
// their time per step against the number of bodies.
struct ScalingSeries {
    std::string family, engine;
    std::vector<double> bodies, usPerStep;
    std::optional<PowerLawFit> fit;  // with two or more sizes
};

std::vector<ScalingSeries> scalingSeries(const std::vector<BenchRow>& rows) {
    std::vector<ScalingSeries> out;
    for (const char* family : {"scaling-gas", "scaling-boxes"})
        for (const char* engine : {"impulse", "box2d"}) {
            ScalingSeries series{family, engine, {}, {}, std::nullopt};
            for (const BenchRow& r : rows)
                if (r.scene.rfind(std::string(family) + "-", 0) == 0 && r.setting.engine == engine) {
                    series.bodies.push_back(r.metrics.at("bodies"));
                    series.usPerStep.push_back(r.usPerStep);
                }
            if (series.bodies.empty()) continue;
            if (series.bodies.size() >= 2) series.fit = fitPowerLaw(series.bodies, series.usPerStep);
            out.push_back(series);
        }
    return out;
}

nlohmann::json scalingJson(const std::vector<BenchRow>& rows) {
    nlohmann::json out = nlohmann::json::array();
    for (const ScalingSeries& s : scalingSeries(rows)) {
        nlohmann::json j = {{"scene", s.family}, {"engine", s.engine}, {"bodies", s.bodies}, {"us_per_step", s.usPerStep}};
        if (s.fit) {
            j["exponent"] = s.fit->exponent;
            j["coefficient_us"] = s.fit->coefficient;
        }
        out.push_back(j);
    }
    return out;
}

void writeCsv(const std::string& path, const std::vector<BenchRow>& rows) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << "scene,engine,label,default,us_per_step,ms_per_simulated_second,metric,value\n";
    for (const BenchRow& r : rows) {
        auto line = [&](const std::string& metric, double value) {
            out << r.scene << "," << r.setting.engine << "," << r.setting.label << "," << (r.setting.isDefault ? 1 : 0)
                << "," << std::setprecision(6) << r.usPerStep << "," << r.msPerSimulatedSecond() << "," << metric
                << "," << std::setprecision(10) << value << "\n";
        };
        for (const auto& [k, v] : r.metrics) line(k, v);
        if (r.profile)  // the phases as metrics: phase_us:NAME (us per step) and phase_share:NAME
            for (const PhaseShare& p : phaseShares(*r.profile)) {
                line(std::string("phase_us:") + p.name, p.us);
                line(std::string("phase_share:") + p.name, p.share);
            }
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

// Error against time per step, log-log, one series per engine (its defaults a series of their own).
void writeCharts(const std::string& dir, const std::vector<BenchRow>& rows, std::vector<std::string>& written) {
    std::vector<std::string> scenes;
    for (const BenchRow& r : rows)
        if (!r.errorMetric.empty() && std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end())
            scenes.push_back(r.scene);
    constexpr double floor = 1e-12;  // exact results (error 0) are drawn at this level
    for (const std::string& scene : scenes) {
        std::vector<ChartSeries> series;
        std::string metric;
        for (const char* engine : {"impulse", "box2d"})
            for (bool defaults : {false, true}) {
                ChartSeries s;
                s.name = std::string(engine == std::string("impulse") ? "impulse stepped" : "Box2D 2.4.1") +
                         (defaults ? " (default)" : " (sweep)");
                s.lines = false;
                for (const BenchRow& r : rows) {
                    if (r.scene != scene || r.setting.engine != engine || r.setting.isDefault != defaults) continue;
                    metric = r.errorMetric;
                    s.x.push_back(r.usPerStep);
                    s.y.push_back(std::max(r.metrics.at(r.errorMetric), floor));
                }
                if (!s.x.empty()) series.push_back(s);
            }
        ChartSettings settings;
        settings.title = scene + ": " + metric + " against time per step (lower left is better)";
        settings.xLabel = "time per step (us)";
        settings.yLabel = metric + " (values below 1e-12 drawn at 1e-12)";
        settings.logX = settings.logY = true;
        const std::string path = (std::filesystem::path(dir) / ("bench-" + scene + ".png")).string();
        writeChartPng(path, settings, series);
        written.push_back(path);
    }
}

// bench.json, bench.csv and one chart per scene with an error metric, into o.out. Returns the
// JSON document and the paths written, in that order.
std::pair<nlohmann::json, std::vector<std::string>> writeResults(const BenchOptions& o, const std::vector<BenchRow>& rows) {
    std::filesystem::create_directories(o.out);
    nlohmann::json doc;
    doc["rows"] = nlohmann::json::array();
    for (const BenchRow& r : rows) doc["rows"].push_back(rowJson(r));
    doc["scaling_fits"] = scalingJson(rows);
    doc["quick"] = o.quick;
    const std::string jsonPath = (std::filesystem::path(o.out) / "bench.json").string();
    const std::string csvPath = (std::filesystem::path(o.out) / "bench.csv").string();
    std::ofstream json(jsonPath);
    json << doc.dump(2) << "\n";
    if (!json) throw std::runtime_error("cannot write " + jsonPath);
    writeCsv(csvPath, rows);
    std::vector<std::string> written = {jsonPath, csvPath};
    writeCharts(o.out, rows, written);
    return {doc, written};
}

void printWritten(std::ostream& os, const std::vector<std::string>& written) {
    os << "Wrote";
    for (size_t i = 0; i < written.size(); ++i) os << (i ? ", " : " ") << written[i];
    os << "\n";
}

const BenchRow* find(const std::vector<BenchRow>& rows, const std::string& scene, const std::string& engine) {
    for (const BenchRow& r : rows)
        if (r.scene == scene && r.setting.engine == engine && r.setting.isDefault) return &r;
    return nullptr;
}

void printTable(std::ostream& os, const std::vector<BenchRow>& rows) {
    os << std::left << std::setw(18) << "scene" << std::setw(9) << "engine" << std::setw(30) << "setting" << std::right
       << std::setw(11) << "us/step" << std::setw(11) << "ms/sim s" << "  error\n";
    for (const BenchRow& r : rows) {
        os << std::left << std::setw(18) << r.scene << std::setw(9) << r.setting.engine << std::setw(30)
           << (r.setting.label + (r.setting.isDefault ? " *" : "")) << std::right << std::setw(11)
           << fixed(r.usPerStep, 4) << std::setw(11) << fixed(r.msPerSimulatedSecond(), 4) << "  ";
        bool first = true;
        for (const auto& [k, v] : r.metrics) {
            if (k == "steps" || k == "bodies") continue;
            os << (first ? "" : ", ") << k << " " << (k == "stands" ? (v != 0 ? "yes" : "NO") : fixed(v, 3));
            first = false;
        }
        os << "\n";
    }
    os << "(* = the engine's default settings; ms/sim s = the time one simulated second takes, us/step x rate)\n";
}

// Where impulse's default step spends its time, per scene: each phase's mean per step and share.
void printProfiles(std::ostream& os, const std::vector<BenchRow>& rows) {
    std::vector<const BenchRow*> profiled;
    for (const BenchRow& r : rows)
        if (r.profile && r.setting.isDefault && r.setting.engine == "impulse") profiled.push_back(&r);
    if (profiled.empty()) return;
    const bool joints = std::any_of(profiled.begin(), profiled.end(), [](const BenchRow* r) { return r->profile->joints > 0; });
    os << "\nWhere impulse's default step spends its time: each phase's mean per step, us (share of the phases'\n"
          "sum), from a run of its own with the phase clock on; us/step is the timed runs', without the clock:\n";
    os << std::left << std::setw(19) << "scene";
    for (const StepPhase& phase : kStepPhases)
        if (joints || phase.seconds != &StepProfile::joints) os << std::right << std::setw(16) << phase.name;
    os << std::setw(10) << "sum" << std::setw(10) << "us/step" << "\n";
    for (const BenchRow* r : profiled) {
        os << std::left << std::setw(19) << r->scene << std::right;
        for (const PhaseShare& p : phaseShares(*r->profile)) {
            if (!joints && p.name == std::string("joints")) continue;
            std::ostringstream cell;
            cell << columnUs(p.us) << " (" << std::fixed << std::setprecision(0) << 100 * p.share << "%)";
            os << std::setw(16) << cell.str();
        }
        os << std::setw(10) << columnUs(1e6 * r->profile->total()) << std::setw(10) << columnUs(r->usPerStep) << "\n";
    }
}

// The targets, each from rows measured side by side in this run.
void printVerdicts(std::ostream& os, const std::vector<BenchRow>& rows) {
    os << "\nimpulse default against Box2D default, same run:\n";
    for (const std::string scene : {"elastic-gas-100", "pour-1000", "pyramid-20", "seed-7.1-gap"}) {
        const BenchRow* a = find(rows, scene, "impulse");
        const BenchRow* b = find(rows, scene, "box2d");
        if (!a) continue;
        os << "  " << std::left << std::setw(16) << scene << std::right;
        if (b) os << " time ratio impulse/Box2D " << fixed(a->usPerStep / b->usPerStep, 3);
        const std::string& m = a->errorMetric;
        os << ", " << m << " " << fixed(a->metrics.at(m), 3);
        if (b) os << " vs " << fixed(b->metrics.at(m), 3);
        if (scene == "pyramid-20")
            os << ", stands: " << (a->metrics.at("stands") ? "yes" : "no") << (b ? std::string(" vs ") + (b->metrics.at("stands") ? "yes" : "no") : "");
        os << "\n";
        if (!b) continue;
        // The target: at equal or better error, time per step at most Box2D's. The
        // cheapest impulse setting of the sweep whose error is at most Box2D's default's.
        const BenchRow* best = nullptr;
        for (const BenchRow& r : rows) {
            if (r.scene != scene || r.setting.engine != "impulse") continue;
            if (r.metrics.at(m) > b->metrics.at(m)) continue;
            if (scene == "pyramid-20" && !r.metrics.at("stands")) continue;
            if (!best || r.usPerStep < best->usPerStep) best = &r;
        }
        if (best)
            os << "    cheapest impulse setting at equal or better error: " << best->setting.label << ", "
               << fixed(best->usPerStep, 4) << " us, ratio " << fixed(best->usPerStep / b->usPerStep, 3) << " ("
               << m << " " << fixed(best->metrics.at(m), 3) << ")\n";
    }
    for (const ScalingSeries& s : scalingSeries(rows)) {
        os << "Scaling (" << (s.family == "scaling-gas" ? "elastic gas of circles" : "boxes in pyramids of 55") << ", "
           << s.engine << " default): ";
        for (size_t i = 0; i < s.bodies.size(); ++i)
            os << s.bodies[i] << " bodies " << fixed(s.usPerStep[i], 4) << " us; ";
        os << "\n";
        if (!s.fit) continue;
        const double n0 = s.bodies.front(), n1 = s.bodies.back();
        os << "  fit t = c n^k (least squares of log t on log n): k = " << fixed(s.fit->exponent, 3)
           << ", c = " << fixed(s.fit->coefficient, 3) << " us; time grew " << fixed(s.usPerStep.back() / s.usPerStep.front(), 3)
           << "x for " << fixed(n1 / n0, 3) << "x the bodies (n log n: " << fixed(n1 * std::log(n1) / (n0 * std::log(n0)), 3)
           << "x)\n";
    }
}

int benchScenes(const BenchOptions& o) {
    BenchBudget budget;
    budget.repeats = o.repeats > 0 ? o.repeats : (o.quick ? 1 : 3);
    budget.timedSteps = o.quick ? 500 : 2000;
    std::vector<BenchRow> rows;
    const std::vector<EngineSetting> settings = sweep(o.quick);
    auto wanted = [&](const std::string& scene) {
        return o.scenes.empty() || std::find(o.scenes.begin(), o.scenes.end(), scene) != o.scenes.end();
    };
    auto progress = [&](const std::string& what) {
        if (!o.json) std::cerr << "  " << what << "\n";
    };
    for (const EngineSetting& s : settings) {
        progress(s.engine + " " + s.label);
        // Box2D's bullet flag is continuous collision for every moving pair: it is what the seed
        // exercise with a gap needs, and takes minutes on a pile of 1000 bullets.
        if (wanted("seed-7.1-gap")) rows.push_back(benchSeedGap(s));
        if (s.box2dBullet) continue;
        if (wanted("elastic-gas-100")) rows.push_back(benchElasticGas(s, budget));
        if (wanted("pour-1000")) rows.push_back(benchPour(s, budget));
        if (wanted("pyramid-20")) rows.push_back(benchPyramid(s, budget));
    }
    long rssAfterBuild = 0;
    for (const std::string family : {"gas", "boxes"}) {
        if (!wanted(family == "gas" ? "scaling" : "scaling-boxes")) continue;
        for (int n : o.sizes.empty() ? std::vector<int>{100, 1000, 10000} : o.sizes)
            for (const EngineSetting& s : {impulseDefault(), box2dDefault()}) {
                if (s.engine == "box2d" && !box2dAvailable()) continue;
                progress("scaling " + family + " " + std::to_string(n) + " " + s.engine);
                rows.push_back(benchScaling(family, n, s, budget));
            }
    }
    // Memory: 10,000 bodies, resident size early in a long run and at its end (no growth).
    if (wanted("memory")) {
        progress("memory, 10,000 bodies");
        const long before = residentKiB();
        const Scene gas = elasticGas(10000, 1);
        SteppedWorld world(gas.bodies, gas.world, SteppedSettings{});
        const int steps = o.quick ? 300 : 3000;
        for (int k = 0; k < 100; ++k) world.step();
        rssAfterBuild = residentKiB();
        for (int k = 100; k < steps; ++k) world.step();
        BenchRow r;
        r.scene = "memory-10000";
        r.setting = impulseDefault();
        r.metrics["rss_before_kib"] = double(before);
        r.metrics["rss_at_step_100_kib"] = double(rssAfterBuild);
        r.metrics["rss_at_end_kib"] = double(residentKiB());
        r.metrics["peak_rss_kib"] = double(peakResidentKiB());
        r.metrics["steps"] = steps;
        rows.push_back(r);
    }

    const auto [doc, written] = writeResults(o, rows);
    if (o.json) {
        std::cout << doc.dump(2) << "\n";
        return 0;
    }
    printTable(std::cout, rows);
    printVerdicts(std::cout, rows);
    printProfiles(std::cout, rows);
    if (wanted("memory"))
        std::cout << "Memory, 10,000 bodies: resident " << rows.back().metrics["rss_at_step_100_kib"]
                  << " KiB at step 100, " << rows.back().metrics["rss_at_end_kib"] << " KiB at step "
                  << rows.back().metrics["steps"] << "; peak of the whole benchmark "
                  << rows.back().metrics["peak_rss_kib"] << " KiB\n";
    printWritten(std::cout, written);
    return 0;
}

int benchOneLesson(const BenchOptions& o, const std::string& argv0) {
    const Lesson lesson = lessonAnswered(loadLessonArgument(o.lesson, argv0));  // [find]: its value
    if (!lesson.settings.duration)
        throw LessonError(lesson.path, SourceLocation{}, "duration",
                          "impulse bench LESSON needs a 'duration' (s) to run the stepped solver for");
    Scene scene;
    scene.name = std::filesystem::path(lesson.path).stem().string();
    scene.bodies = lesson.bodies;
    scene.world = lesson.settings;
    // The exact solver is the reference where it can serve the scene (and models its joints).
    std::optional<SimulationResult> exact;
    if (const std::optional<std::string> limit = exactSolverLimit(lesson.bodies, lesson.settings)) {
        if (!o.json) std::cerr << "impulse: the exact solver cannot serve this scene (" << *limit << "); no error column\n";
    } else {
        const SimulationResult r = simulate(lesson.bodies, lesson.settings);
        if (r.stop == StopReason::Duration || r.stop == StopReason::NoMoreCollisions) exact = r;
        else if (!o.json)
            std::cerr << "impulse: the exact solver cannot serve this scene (" << r.problem << "); no error column\n";
    }
    BenchBudget budget;
    budget.repeats = o.repeats > 0 ? o.repeats : 3;
    std::vector<BenchRow> rows;
    for (const EngineSetting& s : sweep(o.quick)) rows.push_back(benchLesson(scene, exact ? &*exact : nullptr, s, budget));
    // Without the exact solver the rows have no error metric, and so no chart.
    const auto [doc, written] = writeResults(o, rows);
    if (o.json) std::cout << doc.dump(2) << "\n";
    else {
        printTable(std::cout, rows);
        printProfiles(std::cout, rows);
        std::cout << "Errors are against the exact solver at the same instant. ";
        printWritten(std::cout, written);
    }
    return 0;
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "bench", "Measure the stepped solver's speed against its accuracy, beside Box2D 2.4.1");
    cmd->add_option("LESSON", o.lesson,
                    "A lesson (with a duration) to run under the sweep, against the exact solver; "
                    "without it, the benchmark scenes");
    cmd->add_flag("--quick", o.quick, "A reduced sweep (under a minute)");
    cmd->add_flag("--json", o.json, "Print the rows as JSON instead of the table");
    cmd->add_option("--out", o.out, "Folder for bench.json, bench.csv and the charts")->capture_default_str();
    cmd->add_option("--scene", o.scenes,
                    "Only these scenes (repeatable): elastic-gas-100, pour-1000, pyramid-20, seed-7.1-gap, "
                    "scaling, scaling-boxes, memory")
        ->check(CLI::IsMember(
            {"elastic-gas-100", "pour-1000", "pyramid-20", "seed-7.1-gap", "scaling", "scaling-boxes", "memory"}));
    cmd->add_option("--sizes", o.sizes,
                    "Bodies in the scaling scenes (repeatable; default 100, 1000 and 10000), fitted as t = c n^k")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--repeats", o.repeats, "Timed repeats per point (median; default 3, 1 with --quick)")
        ->check(CLI::Range(1, 100));
    cmd->footer(
        "Scenes: elastic-gas-100 (energy_drift after 10,000 steps at 60 Hz), pour-1000 (max_penetration, m),\n"
        "pyramid-20 (stands, max_drift after 10 s), seed-7.1-gap (velocity_error against the sheet, m/s, worst\n"
        "over gaps spanning one step's travel), time per step for 100/1,000/10,000 circles (scaling: an elastic\n"
        "gas) and boxes (scaling-boxes: pyramids of 55 boxes side by side), each with the fit t = c n^k, and\n"
        "resident memory for 10,000 bodies. Each point is the median of repeated runs after a warm-up; Box2D runs\n"
        "the same scenes in the same process. Beside the time per step, the time per simulated second (ms/sim s:\n"
        "what a render of one second waits for) and, for impulse's defaults, where a step spends its time, phase\n"
        "by phase (broad phase, narrow phase, impacts, prepare, solve, relax, restitution, joints, store). Compare\n"
        "ratios within one run: these machines vary by +-30% between runs.\n"
        "Examples:\n  impulse bench --quick\n  impulse bench --json > bench.json\n"
        "  impulse bench lessons/ball-dropped-on-floor.toml");
    return cmd;
}

int runBench(const BenchOptions& o, const std::string& argv0) {
    return o.lesson.empty() ? benchScenes(o) : benchOneLesson(o, argv0);
}

}  // namespace impulse
