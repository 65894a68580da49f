// What the lesson loader must not hand to toml++ 3.3 (Debian 12's), found before it parses:
// inputs on which that version has undefined behaviour or overflows its stack. Each is rejected
// with its line and column instead, so a lesson file can never crash impulse.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "lesson_error.hpp"

namespace impulse {

struct PrescanProblem {
    SourceLocation at;
    std::string message;  // what is wrong, for a teacher (the reason is in the .cpp)
};

// Longest dotted key or table header accepted (`a.b.c` is 3): toml++ builds one nested table per
// segment and recurses over them, so 200,000 segments overflow the stack (measured: SIGSEGV).
// Lessons need 2 (`render.show`); 100 leaves room for anything reasonable.
constexpr int kMaxKeySegments = 100;

// The first of, outside strings and comments: a character that is not ASCII (TOML allows them
// only inside strings and comments; toml++ 3.3 reaches __builtin_unreachable classifying many of
// them as whitespace, e.g. U+00A1..U+0499, U+FB26..U+FEFE), or a key with more than
// kMaxKeySegments segments; and inside a multi-line basic string, a non-ASCII character right
// after a backslash (the same classification). A leading UTF-8 byte order mark is allowed.
std::optional<PrescanProblem> prescanToml(std::string_view text);

}  // namespace impulse
