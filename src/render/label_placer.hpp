// Places the labels a frame's painters asked for (Drawing::label), once everything else is drawn,
// so that no label covers another, a body, an arrow's head, a readout or the inset, and none
// leaves the frame. It works on the Drawing alone, so the OpenGL canvas and the SVG/PDF writers
// show the same placement.
//
// Each label is tried first where its painter wanted it, then at positions around what it names
// (16 directions, the painter's side first, on rings further and further out). The first position
// that is free and crosses no arrow shaft or arc wins; failing that, the first free one; failing
// that, the one that covers least. A label that had to move away from what it names gets a thin
// leader line to it.
#pragma once

#include "drawing.hpp"

namespace impulse {

struct LabelPlacement {
    bool place = true;   // false: every label where its painter wanted it (the layout before placing)
    double scale = 1;    // px per px at 720 lines (gaps and leader width scale with it)
};

// Draws every pending label request of `d` (role Label) and clears them.
void placeLabels(Drawing& d, const LabelPlacement& settings);

}  // namespace impulse
