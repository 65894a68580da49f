// The fit of time against the number of bodies, t = c n^k: a least-squares line through
// (log n, log t), so k says how the cost grows (1: linear; n log n shows as a little above 1
// over a range of n) and c is the time the fit gives for one body.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

namespace impulse {

struct PowerLawFit {
    double exponent = 0;     // k
    double coefficient = 0;  // c, in the unit of t
};

// Ordinary least squares of y = log t on x = log n: k = sum (x - mx)(y - my) / sum (x - mx)^2,
// log c = my - k mx. Needs two or more points, not all at one n, every n and t positive.
inline PowerLawFit fitPowerLaw(const std::vector<double>& n, const std::vector<double>& t) {
    if (n.size() != t.size() || n.size() < 2)
        throw std::invalid_argument("a power-law fit needs two or more (n, t) points");
    double mx = 0, my = 0;
    for (size_t i = 0; i < n.size(); ++i) {
        if (!(n[i] > 0) || !(t[i] > 0) || !std::isfinite(n[i]) || !std::isfinite(t[i]))
            throw std::invalid_argument("a power-law fit needs positive, finite n and t");
        mx += std::log(n[i]) / double(n.size());
        my += std::log(t[i]) / double(n.size());
    }
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < n.size(); ++i) {
        const double dx = std::log(n[i]) - mx;
        sxy += dx * (std::log(t[i]) - my);
        sxx += dx * dx;
    }
    if (!(sxx > 0)) throw std::invalid_argument("a power-law fit needs points at two or more n");
    PowerLawFit fit;
    fit.exponent = sxy / sxx;
    fit.coefficient = std::exp(my - fit.exponent * mx);
    return fit;
}

}  // namespace impulse
