// Arrows that coincide: drawn from one point along one line (n under -j n at a contact, two
// equal impulses), one would hide the other. Where one is drawn clearly wider under the other
// (the painters' way of showing both: j n wide and faint under n), they stay merged and both keep
// their labels; arrows of about the same width are set apart sideways instead.
#pragma once

#include "drawing.hpp"

namespace impulse {

// Arrows whose tails are within 1.5 px, whose directions differ by under 4 degrees, and whose
// widths differ by less than kMergedWidthRatio: each later one moves sideways (perpendicular to
// itself) until it clears the earlier by `gap` px. Returns how many moved.
constexpr double kMergedWidthRatio = 1.6;
int separateCoincidentArrows(Drawing& d, double gap);

}  // namespace impulse
