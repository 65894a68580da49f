// What to print for a lesson the time-stepped solver ran: which solver and why, the end state
// of every body, and the energy and momentum at the start and the end. Formats the result; it
// computes no physics beyond the energy and momentum sums of the states the solver left.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "lesson/solver_choice.hpp"

namespace impulse {

// One line: "exact event-driven solver (auto: ...)" or "time-stepped solver, 60 Hz, ... (why)".
std::string solverLine(const LessonSolution& solution);

// The text `impulse solve` prints for a stepped solution (at most `maxRows` bodies listed).
std::string steppedSummary(const Lesson& lesson, const LessonSolution& solution, int maxRows = 20);

// {"mode": "exact" | "stepped", "reason", "settings": {...}} for the JSON output.
nlohmann::ordered_json solverJson(const LessonSolution& solution);

}  // namespace impulse
