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

std::string vec(const Vec2& v) {
    // Appended piece by piece: operator+ chains here trip GCC 12's false -Wrestrict (PR 105329).
    std::string s = "(";
    s.append(num(v.x())).append(", ").append(num(v.y())).append(")");
    return s;
}

std::string num(double x, const std::string& unit) { return num(x) + " " + unit; }

std::string vec(const Vec2& v, const std::string& unit) { return vec(v) + " " + unit; }

double degreesInRange(double radians) {
    double d = std::remainder(radians * 180.0 / M_PI, 360.0);
    if (d <= -180.0) d += 360.0;
    return d;
}

}  // namespace impulse
