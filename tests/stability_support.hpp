// Shared by the stability suite (CTest label `stability`): the measured figures each test
// prints for the README's table, and small scenes several tests use.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace impulse_tests {

// One row of the README's "What impulse promises at the extremes": printed on standard output
// as "FIGURE | extreme | criterion | measured | Box2D |", collected by
// scripts/stability-table.sh. Printed whether the check passes or not, so a failing run still
// shows how far off it was.
inline void figure(const std::string& extreme, const std::string& criterion, const std::string& measured,
                   const std::string& box2d = "") {
    std::printf("FIGURE | %s | %s | %s | %s |\n", extreme.c_str(), criterion.c_str(), measured.c_str(),
                box2d.empty() ? "-" : box2d.c_str());
    std::fflush(stdout);
}

// Two significant figures, for the table.
inline std::string sci(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2g", x);
    return buf;
}

// One unit in the last place of x: the resolution of a double near x.
inline double ulp(double x) { return std::nextafter(std::abs(x), INFINITY) - std::abs(x); }

}  // namespace impulse_tests
