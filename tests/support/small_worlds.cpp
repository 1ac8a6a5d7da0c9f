#include "tests/support/small_worlds.hpp"

#include <unistd.h>

#include "common/binary_io.hpp"

namespace rootdem::test {

SceneDef empty_scene() {
  SceneDef s = default_scene();
  s.name = "test";
  s.box.width_m = 0.05;
  s.box.height_m = 0.05;
  s.box.generation_height_m = 0.05;
  s.soil.count = 0;
  s.root.enabled = false;
  s.numerics.gravity_m_s2 = 0;
  s.contacts.damping = DampingRule::Table;
  s.source = "test scene";
  return s;
}

std::filesystem::path tiny_scene_path() { return std::filesystem::path(ROOTDEM_SOURCE_DIR) / "tests/scenes/tiny.toml"; }

std::uint64_t state_hash(const World& world) {
  const auto& s = world.particles().state;
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.w}) h = fnv1a64(v->data(), v->size() * sizeof(double), h);
  return h;
}
}  // namespace rootdem::test
