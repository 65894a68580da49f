// "Did you mean ...?" for misspelt keys and names.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace impulse {

// The candidate closest to `word` by edit distance (Levenshtein, case-insensitive), if it is
// close enough to be a plausible typo: at most 2 edits, and fewer than half the word's length.
std::optional<std::string> closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace impulse
