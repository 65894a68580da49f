// `impulse run`: the motion as data (a CSV time series) and as a chart of energy and momentum.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace impulse {

struct RunCommandOptions {
    std::string lesson;
    std::string csv;                 // file, or "-" for standard output
    std::string plot;                // PNG file
    double rate = 60;                // samples per second of lesson time
    std::optional<double> from, to;  // s
};

CLI::App* addRunCommand(CLI::App& app, RunCommandOptions& o);

// Exit code: 0; 1 on a lesson error or a file that cannot be written; 2 when neither --csv nor
// --plot is given (message on standard error).
int runRun(const RunCommandOptions& o, const std::string& argv0);

}  // namespace impulse
