#include "render/frame_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <vector>

#include "render/disk_instances.hpp"
#include "render/disk_shaders.hpp"
#include "render/force_legend.hpp"
#include "render/gl_api.hpp"
#include "render/photo_annotations.hpp"
#include "render/photo_palette.hpp"
#include "render/pixel_layout.hpp"
#include "render/render_target.hpp"
#include "render/segment_batch.hpp"
#include "render/sprite_program.hpp"

namespace rootdem::render {

namespace {

using Clock = std::chrono::steady_clock;

std::unique_ptr<GlContext> made_current(std::unique_ptr<GlContext> context) {
  context->make_current();
  return context;
}

// A continuous image of the given shape in `m`, reusing its memory when it already is one.
void ensure_image(cv::Mat& m, int rows, int cols, int type) {
  if (m.rows == rows && m.cols == cols && m.type() == type && m.isContinuous()) return;
  m = cv::Mat(rows, cols, type);
}

double ms_since(Clock::time_point& t) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

}  // namespace

// Everything that lives in the GL context. Declared in the order it must be built; members are
// destroyed in reverse, GL objects before the context.
struct FrameRenderer::Gpu {
  std::unique_ptr<GlContext> context;
  GlApi gl;
  SpriteLimits sprite_limits;
  SpriteProgram photo_program;
  SpriteProgram mask_program;
  RenderTarget photo_target;
  RenderTarget mask_target;
  SegmentBatch segments;
  InstanceBuffer disk_buffer;
  std::vector<DiskInstance> instances;
  std::vector<SegmentInstance> segment_instances;
  cv::Mat rgba_scratch;

  Gpu(std::unique_ptr<GlContext> ctx, bool quads_only)
      : context(made_current(std::move(ctx))),
        gl(*context),
        sprite_limits(query_sprite_limits(gl, quads_only)),
        photo_program(gl, kDiskVertexBody, kPhotoFragmentShader),
        mask_program(gl, kDiskVertexBody, kMaskFragmentShader),
        photo_target(gl, GL_RGBA8),
        mask_target(gl, GL_R8),
        segments(gl, sprite_limits),
        disk_buffer(gl) {
    gl.Enable(GL_PROGRAM_POINT_SIZE);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(DiskInstance), nullptr);
    gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(DiskInstance),
                           reinterpret_cast<const void*>(offsetof(DiskInstance, tint)));
    gl.EnableVertexAttribArray(0);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribDivisor(0, 1);
    gl.VertexAttribDivisor(1, 1);
    gl.check("setting up the disk renderer");
  }

  ~Gpu() { context->make_current(); }

  void upload() { disk_buffer.upload(instances.data(), instances.size() * sizeof(DiskInstance)); }

  // Makes the context current and uploads the frame's disks; the frame's first step after
  // building them on the CPU.
  void start_frame() {
    context->make_current();
    upload();
  }

  // Binds `target` at the image's size and fills it with `background` (alpha 1), blending off.
  void clear(RenderTarget& target, const ImageGeometry& g, const Rgb& background) {
    target.bind(g.width_px, g.height_px);
    gl.Disable(GL_BLEND);
    gl.ClearColor(background.r, background.g, background.b, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }

  // Colours blended over what is drawn, the target's alpha left alone.
  void blend_over() {
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  }

  // Waits for the drawing to end (so the timing is the GPU's) and reports any GL error as `what`.
  void finish(const char* what) {
    gl.Disable(GL_BLEND);
    gl.Finish();
    gl.check(what);
  }

  // The photo target's pixels as a BGR image in `out`.
  void read_photo_target(const ImageGeometry& g, cv::Mat& out) {
    ensure_image(rgba_scratch, g.height_px, g.width_px, CV_8UC4);
    photo_target.read(GL_RGBA, rgba_scratch.data);
    ensure_image(out, g.height_px, g.width_px, CV_8UC3);
    rgba_to_bgr(rgba_scratch.data, out.data, out.total());
  }

  // One instanced draw call for every disk of the frame; each disk's square has side 2 (r + 0.5).
  void draw_disks(const SpriteProgram& program, const ImageGeometry& g) {
    float max_radius_px = 0;
    for (const auto& d : instances) max_radius_px = std::max(max_radius_px, d.radius_px);
    program.draw(disk_buffer, instances.size(), 2 * (max_radius_px + 0.5f), sprite_limits, g);
  }
};

FrameRenderer::FrameRenderer(RenderOptions options) : options_(options) {
  validate(options_);
  gpu_ = std::make_unique<Gpu>(create_offscreen_context(ContextOptions{}), options_.force_quads);
  warm_up();
}

FrameRenderer::FrameRenderer(RenderOptions options, std::unique_ptr<GlContext> context) : options_(options) {
  validate(options_);
  gpu_ = std::make_unique<Gpu>(std::move(context), options_.force_quads);
  warm_up();
}

// llvmpipe compiles shader variants at their first draw; doing that here on an 8 x 8 px frame keeps
// the one-off cost out of the first real frame's timing.
void FrameRenderer::warm_up() {
  const double side_mm = 8.0 / options_.scale_px_per_mm;
  Snapshot tiny;
  tiny.box_width_mm = tiny.box_height_mm = side_mm;
  tiny.surface_y_mm = side_mm / 2;
  for (DiskKind kind : {DiskKind::Soil, DiskKind::Root}) {
    SnapshotDisk d;
    d.kind = kind;
    d.x_mm = d.y_mm = static_cast<float>(side_mm / 2);
    d.radius_mm = static_cast<float>(side_mm / 4);
    tiny.disks.push_back(d);
  }
  SnapshotContact contact;
  contact.a = 0;
  contact.b = 1;
  contact.normal_N = 1;
  tiny.contacts.push_back(contact);
  cv::Mat image;
  photo(tiny, image);
  mask(tiny, image);
  ForceViewOptions force_options;
  force_options.colour_bar = false;
  forces(tiny, force_options, image);
  last_timing_ = {};
}

FrameRenderer::~FrameRenderer() = default;

ImageGeometry FrameRenderer::geometry(const Snapshot& snap) const { return image_geometry(snap, options_); }

std::string FrameRenderer::gl_description() const {
  gpu_->context->make_current();
  const auto str = [&](GLenum name) {
    const GLubyte* s = gpu_->gl.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return gpu_->context->kind() + ": " + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

double FrameRenderer::max_point_sprite_radius_px() const {
  return gpu_->sprite_limits.max_point_size_px / 2.0 - 0.5;
}

cv::Mat FrameRenderer::photo(const Snapshot& snap) {
  cv::Mat out;
  photo(snap, out);
  return out;
}

cv::Mat FrameRenderer::forces(const Snapshot& snap, const ForceViewOptions& force_options) {
  cv::Mat out;
  forces(snap, force_options, out);
  return out;
}

cv::Mat FrameRenderer::mask(const Snapshot& snap) {
  cv::Mat out;
  mask(snap, out);
  return out;
}

void FrameRenderer::photo(const Snapshot& snap, cv::Mat& out) {
  auto t = Clock::now();
  const ImageGeometry g = geometry(snap);
  Gpu& gpu = *gpu_;
  const GlApi& gl = gpu.gl;
  build_disk_instances(snap, g, DiskSelection::SoilThenRoot, gpu.instances);
  gpu.start_frame();
  FrameTiming timing;
  timing.prepare_ms = ms_since(t);

  gpu.clear(gpu.photo_target, g, kPoreColour);
  // Everything above the soil surface is air; the scissor box is in image rows (see sprite_shaders.hpp).
  const int surface_row = std::isfinite(snap.surface_y_mm)
                              ? static_cast<int>(std::lround(std::clamp(g.y_px(snap.surface_y_mm), 0.0, double(g.height_px))))
                              : 0;
  if (surface_row > 0) {
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(0, 0, g.width_px, surface_row);
    gl.ClearColor(kAirColour.r, kAirColour.g, kAirColour.b, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Disable(GL_SCISSOR_TEST);
  }
  gpu.blend_over();
  gpu.draw_disks(gpu.photo_program, g);
  gpu.finish("drawing the photo view");
  timing.draw_ms = ms_since(t);

  gpu.read_photo_target(g, out);
  timing.readback_ms = ms_since(t);

  draw_photo_annotations(out, g, options_);
  timing.readback_ms += ms_since(t);
  last_timing_ = timing;
}

void FrameRenderer::mask(const Snapshot& snap, cv::Mat& out) {
  auto t = Clock::now();
  const ImageGeometry g = geometry(snap);
  Gpu& gpu = *gpu_;
  build_disk_instances(snap, g, DiskSelection::RootOnly, gpu.instances);
  gpu.start_frame();
  FrameTiming timing;
  timing.prepare_ms = ms_since(t);

  gpu.clear(gpu.mask_target, g, Rgb{0, 0, 0});
  gpu.draw_disks(gpu.mask_program, g);
  gpu.finish("drawing the root mask");
  timing.draw_ms = ms_since(t);

  ensure_image(out, g.height_px, g.width_px, CV_8UC1);
  gpu.mask_target.read(GL_RED, out.data);
  timing.readback_ms = ms_since(t);
  last_timing_ = timing;
}

void FrameRenderer::forces(const Snapshot& snap, const ForceViewOptions& force_options, cv::Mat& out) {
  auto t = Clock::now();
  validate(force_options);
  const ImageGeometry g = geometry(snap);
  Gpu& gpu = *gpu_;
  build_force_segments(snap, g, force_options, gpu.segment_instances);
  build_force_disks(snap, g, false, gpu.instances);
  gpu.start_frame();
  FrameTiming timing;
  timing.prepare_ms = ms_since(t);

  gpu.clear(gpu.photo_target, g, kForceBackground);
  gpu.blend_over();
  gpu.draw_disks(gpu.photo_program, g);
  gpu.segments.draw(gpu.segment_instances, g);
  // The root over the chains it presses on (uploaded after the grains were drawn, so the buffer
  // re-specification lets the driver keep the grains' data until their draw is done).
  auto t_root = Clock::now();
  build_force_disks(snap, g, true, gpu.instances);
  gpu.upload();
  const double root_prepare_ms = ms_since(t_root);
  timing.prepare_ms += root_prepare_ms;
  gpu.draw_disks(gpu.photo_program, g);
  gpu.finish("drawing the force view");
  timing.draw_ms = ms_since(t) - root_prepare_ms;

  gpu.read_photo_target(g, out);
  timing.readback_ms = ms_since(t);

  draw_photo_annotations(out, g, options_);
  if (force_options.colour_bar) draw_force_colour_bar(out, g, force_options);
  timing.readback_ms += ms_since(t);
  last_timing_ = timing;
}

}  // namespace rootdem::render
