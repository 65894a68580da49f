// `impulse step --quiz`: asks for the answers before the worked solution, and says which
// components are right and by how much the others are off.
#pragma once

#include <iosfwd>
#include <vector>

#include <CLI/CLI.hpp>

#include "explain/quiz_questions.hpp"

namespace impulse {

struct QuizSettings {
    bool enabled = false;
    // A component is right when |given - answer| <= tolerance * max(1, |answer|): 1% of the
    // answer, or 0.01 for answers smaller than 1, at the default.
    double tolerance = 0.01;
};

// Adds --quiz and --tolerance to `impulse step`.
void addQuizOptions(CLI::App& step, QuizSettings& settings);

struct QuizScore {
    int right = 0, asked = 0;  // components
    bool endOfInput = false;   // the input ended before every question was answered
};

// Asks each question on `out` and reads one line per answer from `in` (a terminal or a pipe):
// the numbers separated by spaces or commas, in parentheses or not. A line that does not hold
// the right count of numbers is named and asked again; the end of the input ends the quiz.
// `echo`: repeat each line read after its prompt (input from a pipe is not shown by a terminal).
QuizScore runQuiz(const std::vector<QuizQuestion>& questions, std::istream& in, std::ostream& out,
                  const QuizSettings& settings, bool echo);

}  // namespace impulse
