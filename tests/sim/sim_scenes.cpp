#include "tests/sim/sim_scenes.hpp"

#include <vector>

#include "sim/scene_toml.hpp"
#include "tests/support/small_worlds.hpp"

namespace rootdem::test {

SceneDef tiny_scene(std::initializer_list<const char*> overrides) {
  std::vector<SceneOverride> parsed;
  for (const char* kv : overrides) parsed.push_back(parse_override(kv));
  return load_scene(tiny_scene_path(), parsed);
}

SceneDef short_growth_scene() {
  return tiny_scene({"soil.count=600", "consolidation.duration_s=0.1", "root.n0_y_mm=22.0", "growth.duration_s=0.02",
                     "box.generation_height_mm=70.0", "output.times_s=[0.0, 0.02]"});
}

SceneDef narrow_box(std::uint32_t soil_count) {
  SceneDef s = empty_scene();
  s.box.width_m = 0.03;
  s.box.generation_height_m = 0.06;
  s.soil.count = soil_count;
  return s;
}

SceneDef dropped_bed(std::uint32_t soil_count, DampingRule damping) {
  SceneDef s = narrow_box(soil_count);
  s.numerics.gravity_m_s2 = 9.81;
  s.contacts.damping = damping;
  return s;
}

}  // namespace rootdem::test
