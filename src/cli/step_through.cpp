#include "step_through.hpp"

#include <iostream>
#include <string>

namespace impulse {
namespace {

void printStep(const std::vector<SolutionStep>& steps, size_t i, std::ostream& out) {
    out << "\nStep " << i + 1 << "/" << steps.size() << ": " << steps[i].title << "\n";
    for (const auto& line : steps[i].lines) out << "  " << line << "\n";
}

}  // namespace

void stepThrough(const std::vector<SolutionStep>& steps, std::istream& in, std::ostream& out, bool interactive) {
    if (!interactive) {
        for (size_t i = 0; i < steps.size(); ++i) printStep(steps, i, out);
        return;
    }
    size_t i = 0;
    printStep(steps, i, out);
    for (;;) {
        out << "\n[Enter/n] next   [b] back   [q] quit > " << std::flush;
        std::string line;
        if (!std::getline(in, line)) {
            out << "\n";
            return;
        }
        if (line == "q") return;
        if (line == "b") {
            if (i == 0) out << "(this is the first step)\n";
            else printStep(steps, --i, out);
        } else if (line.empty() || line == "n") {
            if (i + 1 == steps.size()) {
                out << "(that was the last step)\n";
                return;
            }
            printStep(steps, ++i, out);
        } else {
            out << "(unknown answer '" << line << "': press Enter or n for the next step, b for back, q to quit)\n";
        }
    }
}

}  // namespace impulse
