// `impulse render`: options and the run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "solver_flags.hpp"

namespace impulse {

struct RenderOptions {
    std::string lesson;
    std::string out;
    std::string size;
    std::optional<double> fps, from, to, slowMotion;
    std::optional<std::string> still, theme, frame;
    std::string video;
    std::string format = "png";  // png or svg
    std::vector<std::string> show, hide;
    bool keepPartial = false;
    bool quiet = false;
    SolverFlags solver;
};

CLI::App* addRenderCommand(CLI::App& app, RenderOptions& o);

// Exit code: 0, or 1 on a lesson or render error (message on standard error).
int runRender(const RenderOptions& o, const std::string& argv0);

}  // namespace impulse
