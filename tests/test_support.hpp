// Helpers shared by the physics tests.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

// |actual - expected| <= tol, with both values printed at full precision on failure.
#define CHECK_NEAR(actual, expected, tol)                                                           \
    do {                                                                                            \
        const double a_ = (actual), e_ = (expected), t_ = (tol);                                    \
        std::ostringstream os_;                                                                     \
        os_ << std::setprecision(17) << #actual << " = " << a_ << ", expected " << e_ << ", |diff| = " \
            << std::abs(a_ - e_) << " > tol " << t_;                                                \
        INFO(os_.str());                                                                            \
        CHECK(std::abs(a_ - e_) <= t_);                                                             \
    } while (0)
