// `impulse sheet`: an exercise sheet (Markdown or LaTeX) with its figures, for a lesson.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace impulse {

struct SheetOptions {
    std::string lesson;
    std::string format = "md";  // md or tex
    std::string out;            // folder for the sheet and its figures
    bool noSolution = false;    // a handout: question, figure and data only
};

CLI::App* addSheetCommand(CLI::App& app, SheetOptions& o);

// Exit code: 0, or 1 on a lesson error or an output that cannot be written (message on
// standard error).
int runSheet(const SheetOptions& o, const std::string& argv0);

}  // namespace impulse
