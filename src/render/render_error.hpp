// An error while rendering (bad option, missing font, GL failure, unwritable output).
#pragma once

#include <stdexcept>
#include <string>

namespace impulse {

class RenderError : public std::runtime_error {
public:
    explicit RenderError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace impulse
