#include "suggest.hpp"

#include <algorithm>
#include <cctype>

namespace impulse {
namespace {

size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

}  // namespace

std::optional<std::string> closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    size_t bestDistance = 3;
    for (const auto& c : candidates) {
        const size_t d = editDistance(word, c);
        if (d < bestDistance && 2 * d < std::max(word.size(), c.size())) best = c, bestDistance = d;
    }
    return best;
}

}  // namespace impulse
