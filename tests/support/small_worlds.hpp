#pragma once
// Small worlds for the simulator's tests: a scene with the paper's laws but no soil count, no root
// and a box sized for a handful of disks, plus a hash of a world's state for golden comparisons.
#include <cstdint>
#include <filesystem>

#include "sim/scene.hpp"
#include "sim/world.hpp"
#include "tests/support/temp_dir.hpp"  // temp_dir(), which most users of these worlds want

namespace rootdem::test {

// 50 × 50 mm box, gravity off, table damping, no root, no soil count.
SceneDef empty_scene();
// The tiny scene shipped for tests (tests/scenes/tiny.toml).
std::filesystem::path tiny_scene_path();
// FNV-1a of the positions, velocities and spins of every element (bit patterns).
std::uint64_t state_hash(const World& world);

}  // namespace rootdem::test
