// `impulse bench`: the speed/accuracy trade of the stepped solver, measured against the exact
// answers and against Box2D 2.4.1 in the same run.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace impulse {

struct BenchOptions {
    std::string lesson;          // empty: the benchmark scenes
    bool quick = false;          // a reduced sweep, under a minute
    bool json = false;           // print the JSON instead of the table
    std::string out = "bench-results";  // CSV, JSON and chart PNGs go here
    int repeats = 0;             // 0: 3 (1 with --quick)
    std::vector<std::string> scenes;  // only these benchmark scenes (empty: all)
    std::vector<int> sizes;           // bodies in the scaling scenes (empty: 100, 1000, 10000)
};

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& options);
int runBench(const BenchOptions& options, const std::string& argv0);

}  // namespace impulse
