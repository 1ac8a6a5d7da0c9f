#include "render/photo_palette.hpp"

#include <algorithm>
#include <cmath>

namespace rootdem::render {

namespace {

// Top layer (looser, ρ = 2.0 g/cm³ in the layered scene) a warm brown, deeper layers greyer and
// darker, as denser subsoil usually looks.
constexpr std::array<Rgb, 4> kLayerBase{{
    {0.52f, 0.38f, 0.25f},
    {0.42f, 0.35f, 0.29f},
    {0.36f, 0.30f, 0.27f},
    {0.31f, 0.27f, 0.25f},
}};
// Finer grains a little darker, so size classes can be told apart by eye.
constexpr std::array<float, 4> kSizeClassGain{1.0f, 0.88f, 0.78f, 0.72f};

constexpr float kSoilRimDarkening = 0.30f;
// Flat, so the root's edge in the photo falls where the mask's does (coverage 0.5 at dist = r).
constexpr float kRootRimDarkening = 0.0f;
constexpr float kBrightnessJitter = 0.10f;  // ± fraction
constexpr float kWarmthJitter = 0.04f;

// Integer avalanche hash (good bit mixing, no state) mapping an index to reproducible noise.
std::uint32_t mix32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

float unit(std::uint32_t bits) { return static_cast<float>(bits & 0xffffU) / 65535.0f; }

}  // namespace

DiskTint photo_tint(const SnapshotDisk& disk, std::size_t index) {
  if (disk.kind == DiskKind::Root)
    return {unit_to_byte(kRootColour.r), unit_to_byte(kRootColour.g), unit_to_byte(kRootColour.b),
            unit_to_byte(kRootRimDarkening)};
  const Rgb base = kLayerBase[std::min<std::size_t>(disk.layer, kLayerBase.size() - 1)];
  const float gain = kSizeClassGain[std::min<std::size_t>(disk.size_class, kSizeClassGain.size() - 1)];
  const std::uint32_t h = mix32(static_cast<std::uint32_t>(index) ^ 0x9e3779b9U);
  const float brightness = gain * (1.0f + kBrightnessJitter * (2.0f * unit(h) - 1.0f));
  const float warmth = kWarmthJitter * (2.0f * unit(h >> 16) - 1.0f);
  return {unit_to_byte(base.r * brightness * (1.0f + warmth)), unit_to_byte(base.g * brightness),
          unit_to_byte(base.b * brightness * (1.0f - warmth)), unit_to_byte(kSoilRimDarkening)};
}

}  // namespace rootdem::render
