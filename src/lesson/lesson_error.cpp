#include "lesson_error.hpp"

#include <sstream>

namespace impulse {
namespace {

// "file:line:col: key: message", the form compilers use, so editors can jump to it.
std::string format(const std::string& file, SourceLocation where, const std::string& key, const std::string& message) {
    std::ostringstream s;
    s << file;
    if (where.line > 0) {
        s << ':' << where.line;
        if (where.column > 0) s << ':' << where.column;
    }
    s << ": error: ";
    if (!key.empty()) s << key << ": ";
    s << message;
    return s.str();
}

}  // namespace

LessonError::LessonError(std::string file, SourceLocation where, std::string key, std::string message)
    : std::runtime_error(format(file, where, key, message)),
      file_(std::move(file)),
      where_(where),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace impulse
