#include "plate_text.hpp"

namespace impulse {

void plateText(Drawing& c, const Vec2& topLeft, const std::string& s, double size, const Rgba& color, const Rgba& plate,
               const PixelBox& names) {
    c.label(LabelRequest{{LabelLine{s, size, color}}, topLeft, names, plate});
}

}  // namespace impulse
