// impulse bench as a user runs it: the time per simulated second beside the time per step, the
// phase profile of impulse's defaults, the scaling scenes' fit, in the table, the JSON and the CSV.
// Small scenes only (the benchmark's own scenes take minutes); no figure is checked for speed.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <regex>
#include <string>

#include "cli_support.hpp"

using namespace impulse_tests;
using namespace impulse_tests::cli;

namespace {

double rateOf(const nlohmann::json& row) { return std::stod(row["settings"]["rate_hz"].get<std::string>()); }

// Folder for one test's bench output, removed at the end.
struct BenchOut {
    fs::path path = fs::temp_directory_path() / ("impulse_bench_cli_" + std::to_string(::getpid()));
    ~BenchOut() { fs::remove_all(path); }
};

}  // namespace

TEST_CASE("cli: bench --json gives the time per simulated second and impulse's default phase profile") {
    BenchOut out;
    const RunResult r = impulse({"bench", "--quick", "--scene", "seed-7.1-gap", "--json", "--out", out.path.string()});
    REQUIRE(r.code == 0);
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    int profiled = 0;
    for (const auto& row : doc["rows"]) {
        CAPTURE(row.dump());
        // Time per simulated second = time per step x steps per second.
        CHECK(row["ms_per_simulated_second"].get<double>() ==
              doctest::Approx(row["us_per_step"].get<double>() * rateOf(row) / 1000).epsilon(1e-12));
        const bool impulseDefault = row["engine"] == "impulse" && row["default"] == true;
        CHECK(row.contains("profile") == impulseDefault);
        if (!row.contains("profile")) continue;
        ++profiled;
        const auto& phases = row["profile"]["phases"];
        const std::vector<std::string> order = {"broad_phase", "narrow_phase", "impacts", "prepare", "solve",
                                                "relax", "restitution", "store"};  // no joints in 7.1
        REQUIRE(phases.size() == order.size());
        double us = 0, share = 0;
        for (size_t i = 0; i < order.size(); ++i) {
            CHECK(phases[i]["phase"] == order[i]);
            CHECK(phases[i]["us_per_step"].get<double>() >= 0);
            us += phases[i]["us_per_step"].get<double>();
            share += phases[i]["share"].get<double>();
        }
        CHECK(us == doctest::Approx(row["profile"]["sum_us_per_step"].get<double>()).epsilon(1e-9));
        CHECK(share == doctest::Approx(1).epsilon(1e-9));
        CHECK(phases[2]["us_per_step"].get<double>() > 0);  // 7.1's impact, at its time of impact
    }
    CHECK(profiled == 1);
    CHECK(doc["scaling_fits"].is_array());
    // The CSV: the new column, and the phases as metrics.
    const std::string csv = fileText(out.path / "bench.csv");
    CHECK(has(csv, "scene,engine,label,default,us_per_step,ms_per_simulated_second,metric,value\n"));
    CHECK(has(csv, ",phase_us:impacts,"));
    CHECK(has(csv, ",phase_share:solve,"));
}

TEST_CASE("cli: bench's table prints ms per simulated second as us per step times the rate, and the profile") {
    BenchOut out;
    const RunResult r = impulse({"bench", "--quick", "--scene", "seed-7.1-gap", "--out", out.path.string()});
    REQUIRE(r.code == 0);
    CHECK(has(r.out, "ms/sim s"));
    CHECK(has(r.out, "Where impulse's default step spends its time"));
    // Rows: scene, engine, setting (maybe with " *"), us/step, ms/sim s, the errors. Every point of
    // the quick sweep runs at 60 Hz.
    const std::regex line(R"(^seed-7\.1-gap\s+(impulse|box2d)\s+\S+( \*)?\s+([0-9.e+-]+)\s+([0-9.e+-]+)\s+mean_velocity_error)");
    int rows = 0;
    std::istringstream in(r.out);
    for (std::string text; std::getline(in, text);) {
        std::smatch m;
        if (!std::regex_search(text, m, line)) continue;
        ++rows;
        CAPTURE(text);
        const double usPerStep = std::stod(m[3]), msPerSecond = std::stod(m[4]);
        CHECK(msPerSecond == doctest::Approx(usPerStep * 60 / 1000).epsilon(2e-3));  // both printed to 4 figures
    }
    CHECK(rows >= 3);
}

TEST_CASE("cli: bench --scene scaling-boxes --sizes fits t = c n^k through the sizes asked for") {
    BenchOut out;
    const RunResult r = impulse({"bench", "--scene", "scaling-boxes", "--sizes", "20", "--sizes", "60", "--repeats", "1",
                                 "--json", "--out", out.path.string()});
    REQUIRE(r.code == 0);
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    int rows = 0;
    for (const auto& row : doc["rows"]) {
        CHECK((row["scene"] == "scaling-boxes-20" || row["scene"] == "scaling-boxes-60"));
        ++rows;
    }
    CHECK(rows >= 2);  // impulse's, and Box2D's where it is built in
    REQUIRE(doc["scaling_fits"].size() >= 1);
    for (const auto& fit : doc["scaling_fits"]) {
        CAPTURE(fit.dump());
        CHECK(fit["scene"] == "scaling-boxes");
        REQUIRE(fit["bodies"] == nlohmann::json({20.0, 60.0}));
        // Two points: the fit is the line through them.
        const double t1 = fit["us_per_step"][0].get<double>(), t2 = fit["us_per_step"][1].get<double>();
        const double k = std::log(t2 / t1) / std::log(3.0);
        CHECK(fit["exponent"].get<double>() == doctest::Approx(k).epsilon(1e-9));
        CHECK(fit["coefficient_us"].get<double>() == doctest::Approx(t1 / std::pow(20.0, k)).epsilon(1e-9));
    }
    const RunResult bad = impulse({"bench", "--scene", "scaling-boxes", "--sizes", "0", "--out", out.path.string()});
    CHECK(bad.code != 0);
    CHECK(has(bad.err, "--sizes"));
}
