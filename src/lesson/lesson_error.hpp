// An error in a lesson file, located by file, line, column and key path.
#pragma once

#include <stdexcept>
#include <string>

namespace impulse {

struct SourceLocation {
    int line = 0;    // 1-based; 0 = the whole file
    int column = 0;  // 1-based; 0 = unknown
};

class LessonError : public std::runtime_error {
public:
    // key: the key path, e.g. "body[2].mass" (empty when the error is not about one key).
    LessonError(std::string file, SourceLocation where, std::string key, std::string message);

    const std::string& file() const { return file_; }
    SourceLocation where() const { return where_; }
    const std::string& key() const { return key_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    SourceLocation where_;
    std::string key_;
    std::string message_;
};

}  // namespace impulse
