#pragma once
// GLSL for the force view's contact segments (sprite_program.hpp): one instance per segment,
// shaded as a capsule (round caps) whose coverage comes from the pixel centre's distance to the
// segment, as the disks' does from their centre (disk_shaders.hpp). The square of a point sprite
// is centred on the segment's midpoint; a quad runs along the segment.
namespace rootdem::render {

// Follows kSpriteVertexPreamble.
inline constexpr const char* kSegmentVertexBody = R"glsl(
layout(location = 0) in vec4 ends;        // x0, y0, x1, y1 in image pixels
layout(location = 1) in float half_width; // pixels
layout(location = 2) in vec4 colour;      // rgb, opacity
flat out vec4 v_ends;
flat out float v_half;
flat out vec4 v_colour;
void main() {
  vec2 a = ends.xy, b = ends.zw;
  vec2 along = b - a;
  float len = length(along);
  vec2 u = len > 0.0 ? along / len : vec2(1.0, 0.0);
  vec2 v = vec2(-u.y, u.x);
  // Every pixel centre within half_width + 0.5 of the segment (all that gets coverage) lies inside
  // the square or quad; a quarter pixel more keeps rounding on the safe side.
  float reach = half_width + 0.75;
  vec2 p;
  if (as_points) {
    p = 0.5 * (a + b);
    gl_PointSize = max(abs(along.x), abs(along.y)) + 2.0 * reach;
  } else {
    float s = float(gl_VertexID & 1), side = float(gl_VertexID >> 1) * 2.0 - 1.0;
    p = mix(a - u * reach, b + u * reach, s) + v * (side * reach);
  }
  gl_Position = clip_position(p);
  v_ends = ends;
  v_half = half_width;
  v_colour = colour;
}
)glsl";

inline constexpr const char* kSegmentFragmentShader = R"glsl(#version 330 core
flat in vec4 v_ends;
flat in float v_half;
flat in vec4 v_colour;
out vec4 colour;
void main() {
  vec2 a = v_ends.xy, ab = v_ends.zw - v_ends.xy;
  vec2 p = gl_FragCoord.xy - a;
  float t = dot(ab, ab) > 0.0 ? clamp(dot(p, ab) / dot(ab, ab), 0.0, 1.0) : 0.0;
  float dist = length(p - t * ab);
  float coverage = clamp(v_half - dist + 0.5, 0.0, 1.0) * v_colour.a;
  if (coverage <= 0.0) discard;
  colour = vec4(v_colour.rgb, coverage);
}
)glsl";

}  // namespace rootdem::render
