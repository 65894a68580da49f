// Where a readout or the energy inset goes: the first of its corners, in order of preference,
// where it covers no body and nothing placed before it. Bodies are given as the screen boxes they
// take (over a whole animation, so a readout stays put, or in one frame).
#pragma once

#include <initializer_list>
#include <optional>
#include <vector>

#include "drawing.hpp"

namespace impulse {

enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };

// The frame's corners for readouts: `side` px in from the left and right, `top` px down from the
// top and `bottom` px up from the bottom.
struct CornerMargins {
    double side = 0, top = 0, bottom = 0;
};

PixelBox cornerBox(Corner c, const Vec2& size, int width, int height, const CornerMargins& m);

// The first corner of `order` whose box overlaps none of `bodies` and `taken`; none if every
// one does.
std::optional<PixelBox> freeCorner(std::initializer_list<Corner> order, const Vec2& size, int width, int height,
                                   const CornerMargins& m, const std::vector<PixelBox>& bodies,
                                   const std::vector<PixelBox>& taken);

// The corner of `order` whose box covers the least area of `bodies` (the first of equals), clear
// of `taken` where possible: where a readout goes when no corner is free.
PixelBox leastCoveredCorner(std::initializer_list<Corner> order, const Vec2& size, int width, int height,
                            const CornerMargins& m, const std::vector<PixelBox>& bodies,
                            const std::vector<PixelBox>& taken);

}  // namespace impulse
