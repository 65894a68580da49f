#include "offscreen_context.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/glcorearb.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "render_error.hpp"

namespace impulse {

namespace {

// Mesa reads these at context creation. Any GALLIUM_DRIVER but a software rasteriser makes
// context creation crash on a machine without a GPU, and without a cache directory Mesa writes
// shader caches into $HOME.
void prepareEnvironment() {
    const char* driver = std::getenv("GALLIUM_DRIVER");
    if (driver && std::strcmp(driver, "llvmpipe") != 0 && std::strcmp(driver, "softpipe") != 0)
        setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    if (!std::getenv("MESA_SHADER_CACHE_DIR")) setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
}

}  // namespace

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
    if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
        throw RenderError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                          " is out of range (1 to " + std::to_string(kMaxSize) + " pixels each way)");
    prepareEnvironment();
    const int attribs[] = {OSMESA_FORMAT,          OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS,      0,           OSMESA_PROFILE,    OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,     OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) throw RenderError("cannot create an OSMesa OpenGL 3.3 core context (is libosmesa6 installed?)");
    context_ = ctx;
    buffer_.assign(std::size_t(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(ctx);
        throw RenderError("cannot make the OSMesa context current at " + std::to_string(width) + "x" +
                          std::to_string(height));
    }
    glViewport(0, 0, width, height);
}

OffscreenContext::~OffscreenContext() {
    if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::readRGB(std::vector<std::uint8_t>& rgb) const {
    rgb.resize(std::size_t(width_) * height_ * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
}

}  // namespace impulse
