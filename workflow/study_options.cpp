#include "workflow/study_options.hpp"

namespace rootdem::workflow {

nlohmann::json study_record(const std::string& study, bool quick, const std::string& seeds_key, int seeds,
                            const std::filesystem::path& scene, const SceneOverrides& overrides) {
  nlohmann::json out;
  out["study"] = study;
  out["quick"] = quick;
  out[seeds_key] = seeds;
  out["base_scene"] = scene.filename().string();
  nlohmann::json ov = nlohmann::json::object();
  for (const auto& [k, v] : overrides) ov[k] = v;
  out["scene_overrides"] = ov;
  return out;
}

}  // namespace rootdem::workflow
