// The one owner of the offscreen OpenGL context (OSMesa, Mesa's llvmpipe). Nothing else in
// impulse includes osmesa.h, so an EGL backend could replace this file alone (Mesa removed
// OSMesa in 25.1).
#pragma once

#include <cstdint>
#include <vector>

namespace impulse {

class OffscreenContext {
public:
    // A core-profile (3.3 or later) context with a width x height RGBA framebuffer.
    // Throws RenderError if the size is out of range or no context can be made.
    OffscreenContext(int width, int height);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }

    // Waits for drawing to finish and copies the frame out as RGB rows, in the order the
    // renderer drew them (the projection puts pixel row 0 at the framebuffer's first row).
    void readRGB(std::vector<std::uint8_t>& rgb) const;

    // The largest width or height accepted.
    static constexpr int kMaxSize = 16384;

private:
    void* context_ = nullptr;            // OSMesaContext
    std::vector<std::uint8_t> buffer_;   // the framebuffer OSMesa draws into (RGBA)
    int width_, height_;
};

}  // namespace impulse
