#include "render/sprite_program.hpp"

#include <cmath>
#include <string>

#include "render/sprite_shaders.hpp"

namespace rootdem::render {

SpriteLimits query_sprite_limits(const GlApi& gl, bool quads_only) {
  SpriteLimits limits;
  GLfloat range[2] = {1, 1};
  gl.GetFloatv(GL_POINT_SIZE_RANGE, range);
  limits.max_point_size_px = range[1];
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, limits.max_viewport_px.data());
  limits.quads_only = quads_only;
  return limits;
}

InstanceBuffer::InstanceBuffer(const GlApi& gl) : gl_(gl) {
  gl_.GenVertexArrays(1, &vertex_array_);
  gl_.GenBuffers(1, &buffer_);
  gl_.BindVertexArray(vertex_array_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffer_);
}

InstanceBuffer::~InstanceBuffer() {
  gl_.DeleteBuffers(1, &buffer_);
  gl_.DeleteVertexArrays(1, &vertex_array_);
}

void InstanceBuffer::upload(const void* data, std::size_t bytes) {
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffer_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), bytes ? data : nullptr, GL_STREAM_DRAW);
}

SpriteProgram::SpriteProgram(const GlApi& gl, const char* vertex_body, const char* fragment_source)
    : gl_(gl),
      program_(gl, std::string(kSpriteVertexPreamble) + vertex_body, fragment_source),
      image_size_px_(program_.uniform("image_size_px")),
      guard_px_(program_.uniform("guard_px")),
      as_points_(program_.uniform("as_points")) {}

void SpriteProgram::draw(const InstanceBuffer& instances, std::size_t count, float max_side_px,
                         const SpriteLimits& limits, const ImageGeometry& g) const {
  if (count == 0) return;
  const int guard_px = static_cast<int>(std::ceil(max_side_px / 2)) + 1;
  const bool points = !limits.quads_only && max_side_px <= limits.max_point_size_px &&
                      g.width_px + 2 * guard_px <= limits.max_viewport_px[0] &&
                      g.height_px + 2 * guard_px <= limits.max_viewport_px[1];
  const int guard = points ? guard_px : 0;
  gl_.Viewport(-guard, -guard, g.width_px + 2 * guard, g.height_px + 2 * guard);
  gl_.UseProgram(program_.id());
  gl_.Uniform2f(image_size_px_, static_cast<float>(g.width_px), static_cast<float>(g.height_px));
  gl_.Uniform1f(guard_px_, static_cast<float>(guard));
  gl_.Uniform1i(as_points_, points ? 1 : 0);
  gl_.BindVertexArray(instances.vertex_array());
  gl_.DrawArraysInstanced(points ? GL_POINTS : GL_TRIANGLE_STRIP, 0, points ? 1 : 4, static_cast<GLsizei>(count));
}

}  // namespace rootdem::render
