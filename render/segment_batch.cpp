#include "render/segment_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/segment_shaders.hpp"

namespace rootdem::render {

SegmentBatch::SegmentBatch(const GlApi& gl, const SpriteLimits& limits)
    : program_(gl, kSegmentVertexBody, kSegmentFragmentShader), buffer_(gl), limits_(limits) {
  gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(SegmentInstance), nullptr);
  gl.VertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(SegmentInstance),
                         reinterpret_cast<const void*>(offsetof(SegmentInstance, half_width_px)));
  gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(SegmentInstance),
                         reinterpret_cast<const void*>(offsetof(SegmentInstance, rgba)));
  for (GLuint a = 0; a < 3; ++a) {
    gl.EnableVertexAttribArray(a);
    gl.VertexAttribDivisor(a, 1);
  }
  gl.check("setting up the segment renderer");
}

void SegmentBatch::draw(const std::vector<SegmentInstance>& segments, const ImageGeometry& g) {
  if (segments.empty()) return;
  buffer_.upload(segments.data(), segments.size() * sizeof(SegmentInstance));
  // The point's square around the midpoint holds the whole capsule (segment_shaders.hpp).
  float side_px = 0;
  for (const auto& s : segments)
    side_px = std::max(side_px, std::max(std::fabs(s.x1_px - s.x0_px), std::fabs(s.y1_px - s.y0_px)) +
                                    2 * (s.half_width_px + 0.75f));
  program_.draw(buffer_, segments.size(), side_px, limits_, g);
}

}  // namespace rootdem::render
