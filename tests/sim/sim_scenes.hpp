#pragma once
// Scenes the simulator's tests share: the tiny shipped scene with overrides, the short growth run
// several tests take as a whole, and the narrow box of a few hundred dropped disks.
#include <cstdint>
#include <initializer_list>

#include "sim/scene.hpp"

namespace rootdem::test {

// tests/scenes/tiny.toml with `overrides` ("key=value", as `--set` takes them), in order.
SceneDef tiny_scene(std::initializer_list<const char*> overrides);

// The tiny scene as a root growing for 20 ms from a 600-disk bed consolidated for 0.1 s, with a
// snapshot at the start and the end.
SceneDef short_growth_scene();

// empty_scene() narrowed to a 30 mm wide box generated 60 mm high with `soil_count` disks.
SceneDef narrow_box(std::uint32_t soil_count);

// narrow_box under gravity (9.81 m/s²): a bed dropped to settle with `damping`.
SceneDef dropped_bed(std::uint32_t soil_count, DampingRule damping);

}  // namespace rootdem::test
