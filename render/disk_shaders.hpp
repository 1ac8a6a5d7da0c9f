#pragma once
// GLSL for the instanced disks (sprite_program.hpp). Each instance is one disk, drawn as a
// screen-aligned square of side 2 (r + 0.5) px around its centre, as a point sprite or a quad.
// The fragment shader decides coverage from the pixel centre's distance to the disk centre, both
// in image pixels (sprite_shaders.hpp), so both primitives give the same pixels and every view
// drawn with the same instances shares its geometry.
namespace rootdem::render {

// Follows kSpriteVertexPreamble.
inline constexpr const char* kDiskVertexBody = R"glsl(
layout(location = 0) in vec3 disk;   // centre x, y and radius in image pixels
layout(location = 1) in vec4 tint;   // rgb, rim darkening
flat out vec3 v_disk;
flat out vec4 v_tint;
void main() {
  // The antialiased rim ends at r + 0.5; every pixel centre closer than that is in the square.
  float half_side = disk.z + 0.5;
  vec2 p = disk.xy;
  if (as_points) {
    gl_PointSize = 2.0 * half_side;
  } else {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
    p += corner * half_side;
  }
  gl_Position = clip_position(p);
  v_disk = disk;
  v_tint = tint;
}
)glsl";

// Photo: shaded grain, edge antialiased by the fraction of the pixel inside the disk (estimated
// from the centre distance), blended over what is already there. Coverage 0.5 falls exactly on the
// mask's edge, dist = r.
inline constexpr const char* kPhotoFragmentShader = R"glsl(#version 330 core
flat in vec3 v_disk;
flat in vec4 v_tint;
out vec4 colour;
void main() {
  float dist = length(gl_FragCoord.xy - v_disk.xy);
  float coverage = clamp(v_disk.z - dist + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float rel = min(dist / v_disk.z, 1.0);
  colour = vec4(v_tint.rgb * (1.0 - v_tint.a * rel * rel), coverage);
}
)glsl";

// Mask: a pixel is root exactly when its centre lies within a root disk; no antialiasing.
inline constexpr const char* kMaskFragmentShader = R"glsl(#version 330 core
flat in vec3 v_disk;
flat in vec4 v_tint;
out vec4 colour;
void main() {
  vec2 d = gl_FragCoord.xy - v_disk.xy;
  if (dot(d, d) > v_disk.z * v_disk.z) discard;
  colour = vec4(1.0);
}
)glsl";

}  // namespace rootdem::render
