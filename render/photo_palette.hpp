#pragma once
// Colours of the photo view. The root is far lighter than any soil tone so that the photo
// pipeline's bright-object segmentation finds it; pores and air are darkest, grains in between.
// Per-grain variation comes from a hash of the disk's index in the snapshot, so the same snapshot
// always renders the same bytes and a grain keeps its shade from frame to frame as long as the
// simulator keeps disk order stable.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "sim/snapshot.hpp"

namespace rootdem::render {

// R, G, B and a fourth byte that the disk shader reads as rim darkening (0 flat, 255 black rim).
using DiskTint = std::array<std::uint8_t, 4>;

struct Rgb {
  float r, g, b;  // 0..1
};

inline constexpr Rgb kPoreColour{0.17f, 0.125f, 0.09f};   // gaps between grains
inline constexpr Rgb kAirColour{0.10f, 0.10f, 0.11f};     // above the soil surface
inline constexpr Rgb kRootColour{0.95f, 0.925f, 0.84f};   // cream-white
inline constexpr Rgb kFrameColour{0.45f, 0.45f, 0.47f};
inline constexpr Rgb kScaleBarColour{0.97f, 0.97f, 0.97f};

// A colour channel in [0, 1] (clamped) as a byte.
inline std::uint8_t unit_to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// Tint of disk `index` of a snapshot: soil by layer and size class with mild variation, root plain.
DiskTint photo_tint(const SnapshotDisk& disk, std::size_t index);

}  // namespace rootdem::render
