// `impulse new`: starts a lesson file from one of the templates compiled into impulse.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace impulse {

struct NewOptions {
    std::string name;
    std::string templateName = "two-balls";
    bool force = false;
};

CLI::App* addNewCommand(CLI::App& app, NewOptions& o);
int runNew(const NewOptions& o);

}  // namespace impulse
