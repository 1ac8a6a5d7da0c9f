#pragma once
// What every study (`rootdem study stability|speed-accuracy|flexibility`) is asked, and the head
// of the JSON record each writes.
#include <filesystem>
#include "common/json.hpp"
#include <string>
#include <utility>
#include <vector>

namespace rootdem::workflow {

struct StudyOptions {
  std::filesystem::path out;
  bool quick = false;
  std::string bed_cache_dir;  // speed-accuracy and flexibility; empty: the default cache
};

// Scene overrides as dotted key and TOML literal, in the order they apply.
using SceneOverrides = std::vector<std::pair<std::string, std::string>>;

// A number as a TOML float literal for an override, six significant digits ("0.03", "1e-08", "42.0").
std::string toml_float(double v);

// {study, quick, <seeds_key>: seeds, base_scene: the scene's file name, scene_overrides: {key: literal}}
nlohmann::json study_record(const std::string& study, bool quick, const std::string& seeds_key, int seeds,
                            const std::filesystem::path& scene, const SceneOverrides& overrides);

}  // namespace rootdem::workflow
