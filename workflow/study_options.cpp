#include "workflow/study_options.hpp"

#include <cstdio>

namespace rootdem::workflow {

std::string toml_float(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  std::string s = b;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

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
