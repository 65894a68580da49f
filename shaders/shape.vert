#version 330 core
// One instanced quad per shape. Everything arrives in pixels (y down, origin top-left); the
// fragment shader draws the exact shape from its signed distance.

layout(location = 0) in vec2 corner;   // unit quad corner, in [-1, 1]^2
layout(location = 1) in vec4 i_rect;   // centre.xy, half-size.xy of the shape's box (pixels)
layout(location = 2) in vec4 i_shape;  // angle (rad, clockwise on screen), kind, p1, p2
layout(location = 3) in vec4 i_color;  // straight (not premultiplied) RGBA
layout(location = 4) in vec4 i_extra;  // per-kind data (segment ends, uv rectangle, arc angles)

uniform vec2 u_viewport;  // framebuffer size in pixels

out vec2 v_local;         // this fragment's offset from the centre, in the shape's own frame
flat out vec4 v_shape;
flat out vec4 v_color;
flat out vec4 v_extra;
flat out vec2 v_half;

const float KIND_GLYPH = 6.0;

void main() {
    // 1.5 px of margin so the anti-aliased edge is not cut off; glyphs map the quad to texels.
    float margin = (i_shape.y == KIND_GLYPH) ? 0.0 : 1.5;
    vec2 half_size = i_rect.zw + vec2(margin);
    vec2 local = corner * half_size;
    float c = cos(i_shape.x), s = sin(i_shape.x);
    vec2 pixel = i_rect.xy + vec2(c * local.x - s * local.y, s * local.x + c * local.y);
    v_local = local;
    v_shape = i_shape;
    v_color = i_color;
    v_extra = i_extra;
    v_half = i_rect.zw;
    // Pixel row 0 goes to the framebuffer's first row, so glReadPixels returns the image top row
    // first and no flip is needed.
    gl_Position = vec4(pixel / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
