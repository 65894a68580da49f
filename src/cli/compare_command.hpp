// `impulse compare`: the lesson in impulse and in Box2D, side by side (when built with Box2D).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace impulse {

struct CompareOptions {
    std::string lesson;
    double hz = 60;
    double threshold = 0;
    bool bullet = false;
};

CLI::App* addCompareCommand(CLI::App& app, CompareOptions& o);
int runCompare(const CompareOptions& o, const std::string& argv0);

}  // namespace impulse
