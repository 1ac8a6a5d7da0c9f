#pragma once
// Instanced sprites: every instance (a disk, a contact segment) covers a screen-aligned square
// around it, drawn as one point sprite (one primitive, which llvmpipe sets up and bins in about
// half the CPU time of a quad's two triangles) unless the widest square exceeds the largest point
// or its guard band the largest viewport; then as quads, which GL clips as triangles and which need
// no guard band (sprite_shaders.hpp). The fragment shaders decide coverage from image-pixel
// distances, so both primitives give the same pixels.
#include <array>
#include <cstddef>

#include "render/gl_api.hpp"
#include "render/gl_program.hpp"
#include "render/image_geometry.hpp"

namespace rootdem::render {

// What the context allows a point sprite.
struct SpriteLimits {
  float max_point_size_px = 1;
  std::array<GLint, 2> max_viewport_px{0, 0};
  bool quads_only = false;  // never points (a test of the quad path)
};
SpriteLimits query_sprite_limits(const GlApi& gl, bool quads_only);

// A vertex array with one per-instance buffer, re-filled every frame; the owner declares the
// attributes (bound while it does so, right after construction).
class InstanceBuffer {
 public:
  explicit InstanceBuffer(const GlApi& gl);
  InstanceBuffer(const InstanceBuffer&) = delete;
  InstanceBuffer& operator=(const InstanceBuffer&) = delete;
  ~InstanceBuffer();

  // Re-specifying the store each frame lets the driver drop the old one instead of waiting on it.
  void upload(const void* data, std::size_t bytes);
  GLuint vertex_array() const { return vertex_array_; }

 private:
  const GlApi& gl_;
  GLuint vertex_array_ = 0;
  GLuint buffer_ = 0;
};

// A program whose vertex shader is `vertex_body` after kSpriteVertexPreamble.
class SpriteProgram {
 public:
  SpriteProgram(const GlApi& gl, const char* vertex_body, const char* fragment_source);

  // Draws `count` instances of `instances` into the bound target; `max_side_px` is the side of the
  // widest instance's square, which decides points or quads.
  void draw(const InstanceBuffer& instances, std::size_t count, float max_side_px, const SpriteLimits& limits,
            const ImageGeometry& g) const;

 private:
  const GlApi& gl_;
  GlProgram program_;
  GLint image_size_px_;
  GLint guard_px_;
  GLint as_points_;
};

}  // namespace rootdem::render
