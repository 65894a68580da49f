// A one-line label on a plate of the background colour, so it stays legible over lines and
// hatching: asked of the label placer (label_placer.hpp), which draws it at `topLeft` when that
// is free and otherwise near `names`, the point or box it belongs to.
#pragma once

#include <string>

#include "drawing.hpp"

namespace impulse {

void plateText(Drawing& c, const Vec2& topLeft, const std::string& s, double size, const Rgba& color, const Rgba& plate,
               const PixelBox& names);

// The box of a single point, for a label that names a point (an arrow's tip, a contact).
inline PixelBox pointBox(const Vec2& p) { return {p.x(), p.y(), p.x(), p.y()}; }

}  // namespace impulse
