// Glyphs of a TrueType font packed into one coverage texture (stb_truetype's pack API):
// Latin-1, Greek, arrows, sub- and superscript digits and signs, so labels like "ω", "v₁₊",
// "Δp" render.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace impulse {

struct Glyph {
    float u0, v0, u1, v1;        // atlas rectangle (0..1)
    float x0, y0, x1, y1;        // quad relative to the pen on the baseline, at the bake size
    float advance;               // pen advance at the bake size
};

class FontAtlas {
public:
    // Throws RenderError if the font file cannot be read or is not a font.
    explicit FontAtlas(const std::string& ttfPath, float bakeSize = 48.0f);

    int size() const { return size_; }  // the atlas is size x size
    const std::vector<std::uint8_t>& pixels() const { return pixels_; }
    float bakeSize() const { return bakeSize_; }
    float ascent() const { return ascent_; }    // at the bake size, pixels above the baseline
    float lineHeight() const { return lineHeight_; }
    // The glyph for a code point, or for '?' when the font lacks it.
    const Glyph& glyph(char32_t codepoint) const;

private:
    int size_ = 1024;
    float bakeSize_;
    float ascent_ = 0, lineHeight_ = 0;
    std::vector<std::uint8_t> pixels_;
    std::map<char32_t, Glyph> glyphs_;
};

// UTF-8 to code points (invalid bytes become U+FFFD).
std::u32string decodeUtf8(const std::string& s);

}  // namespace impulse
