#pragma once
// The vertex-shader opening every instanced sprite program (disks, contact segments) shares: its
// uniforms and the one image-pixel -> clip transform, so all views map pixels identically.
//
// Orientation: image row 0 is mapped to window row 0, which glReadPixels returns first. The image
// therefore comes back top row first and needs no flip on the CPU, and gl_FragCoord.xy is the
// pixel centre in image coordinates (x right, y down).
//
// Guard band: GL discards a point whose centre is outside the viewport, even if its square would
// reach into the image, so when drawing points the viewport extends guard_px beyond the image on
// every side (pixels there are outside the framebuffer and never written). as_points says whether
// this draw uses point sprites or quads built from gl_VertexID (sprite_program.hpp decides).
namespace rootdem::render {

inline constexpr const char* kSpriteVertexPreamble = R"glsl(#version 330 core
uniform vec2 image_size_px;
uniform float guard_px;
uniform bool as_points;
vec4 clip_position(vec2 p_px) {
  return vec4((p_px + guard_px) / (image_size_px + 2.0 * guard_px) * 2.0 - 1.0, 0.0, 1.0);
}
)glsl";

}  // namespace rootdem::render
