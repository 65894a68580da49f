#include "format.hpp"

#include <cmath>
#include <cstdio>

namespace impulse {

std::string num(double x) {
    if (std::abs(x) < 1e-12) return "0";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", x);
    return buf;
}

std::string vec(const Vec2& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ")"; }

std::string num(double x, const std::string& unit) { return num(x) + " " + unit; }

std::string vec(const Vec2& v, const std::string& unit) { return vec(v) + " " + unit; }

}  // namespace impulse
