#pragma once
// What a frame looks like and how it is drawn. Limits are explicit so a bad scale is refused with
// the allowed range instead of allocating gigabytes or producing an empty image.
#include <optional>

namespace rootdem::render {

inline constexpr double kMinScalePxPerMm = 0.5;
inline constexpr double kMaxScalePxPerMm = 50.0;
inline constexpr double kMaxMarginMm = 100.0;
inline constexpr int kMaxImageSidePx = 16384;        // llvmpipe's largest render target
inline constexpr long long kMaxImagePixels = 64'000'000;  // 256 MB of RGBA per frame at most

struct RenderOptions {
  double scale_px_per_mm = 10.0;
  // Border around the soil box in both views, so a frame or a wall-hugging grain is not cut off.
  double margin_mm = 0.0;
  // Soil-box outline and a scale bar in the photo view. Off by default because the photo view also
  // feeds the photo pipeline, which would take a light bar or frame for root.
  bool frame = false;
  bool scale_bar = false;
  // Draw every disk and segment as a two-triangle quad instead of a point sprite (sprite_program.hpp). Same
  // pixels, slower; for tests and benchmarks.
  bool force_quads = false;
};

// Throws InputError naming the option and its allowed range.
void validate(const RenderOptions& options);

}  // namespace rootdem::render
