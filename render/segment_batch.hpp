#pragma once
// The GL side of the force view's segments: program and instance buffer, made once per context and
// reused for every frame.
#include <vector>

#include "render/force_view.hpp"
#include "render/gl_api.hpp"
#include "render/image_geometry.hpp"
#include "render/sprite_program.hpp"

namespace rootdem::render {

class SegmentBatch {
 public:
  SegmentBatch(const GlApi& gl, const SpriteLimits& limits);

  // Uploads `segments` and draws them, blended over the bound target, in one instanced call. The
  // caller binds the target and enables blending.
  void draw(const std::vector<SegmentInstance>& segments, const ImageGeometry& geometry);

 private:
  SpriteProgram program_;
  InstanceBuffer buffer_;
  SpriteLimits limits_;
};

}  // namespace rootdem::render
