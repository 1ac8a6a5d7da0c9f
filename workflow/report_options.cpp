#include "workflow/report_options.hpp"

#include <algorithm>
#include <sstream>

#include "workflow/report_penetrometer.hpp"
#include "common/error.hpp"
#include "common/program_paths.hpp"
#include "sim/scene_toml.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

std::vector<std::string> quick_overrides() {
  // A CI-sized run of the paper's scenes: half the box width with half the disks (the same bed
  // depth, the root on the centre line) and half the consolidation time; growth keeps the paper's
  // 0.20 s (181 h), since a shorter root leaves the depth trends to noise (at 0.10 s the two-layer
  // cap-reaction slope came out negative), with frames at five times. Everything else is the scene's.
  return {"box.width_mm=100.0",          "soil.count=14129",
          "root.n0_x_mm=50.0",           "consolidation.duration_s=0.5",
          "growth.duration_s=0.20",      "output.times_s=[0.0, 0.05, 0.10, 0.15, 0.20]"};
}

bool ReportOptions::wants(const std::string& c) const {
  std::stringstream list(cases);
  for (std::string item; std::getline(list, item, ',');)
    if (item == c || item == "all") return true;
  return false;
}

void resolve_report_options(ReportOptions& o) {
  {
    std::stringstream list(o.cases);
    std::size_t items = 0;
    for (std::string item; std::getline(list, item, ','); ++items)
      if (item != "uniform" && item != "two_layer" && item != "penetrometer" && item != "all")
        throw InputError("--cases: '" + o.cases + "' given, allowed uniform, two_layer, penetrometer (comma-separated) or all");
    if (items == 0) throw InputError("--cases: empty, allowed uniform, two_layer, penetrometer (comma-separated) or all");
  }
  if (o.seeds < 0 || o.seeds > kMaxReportSeeds)
    throw InputError("--seeds: " + std::to_string(o.seeds) + " given, allowed 1 to " + std::to_string(kMaxReportSeeds));
  if (o.jobs < 0 || o.jobs > 64) throw InputError("--jobs: " + std::to_string(o.jobs) + " given, allowed 1 to 64");
  if (o.out.empty()) throw InputError("--out: required, the report folder");
  if (!o.photos.empty() && !fs::is_directory(o.photos))
    throw InputError("--photos: folder '" + o.photos + "' not found, allowed an existing folder of root photographs");
  if (!o.studies.empty() && !fs::is_directory(o.studies))
    throw InputError("--studies: folder '" + o.studies + "' not found, allowed a folder written by `rootdem study`");
  const fs::path scenes = scene_dir();
  if (o.scene_uniform.empty()) o.scene_uniform = (scenes / "paper_uniform.toml").string();
  if (o.scene_two_layer.empty()) o.scene_two_layer = (scenes / "paper_two_layer.toml").string();
  for (const auto& [flag, path, wanted] : {std::tuple{"--scene-uniform", o.scene_uniform, o.wants_uniform() || o.wants_penetrometer()},
                                           std::tuple{"--scene-two-layer", o.scene_two_layer, o.wants_two_layer()}})
    if (wanted && !fs::is_regular_file(path))
      throw InputError(std::string(flag) + ": scene '" + path + "' not found (set ROOTDEM_SCENE_DIR or give the scene file)");
  for (const auto& s : o.overrides) parse_override(s);  // throws with the key's problem
  for (const auto& s : o.probe_overrides) parse_override(s);
  for (const auto& s : o.two_layer_overrides) parse_override(s);
  for (const auto& p : o.probes) {
    const auto study = penetrometer_study();
    if (std::none_of(study.begin(), study.end(), [&](const ProbeVariant& v) { return v.name == p; })) {
      std::string names;
      for (const auto& v : study) names += (names.empty() ? "" : ", ") + v.name;
      throw InputError("--probes: '" + p + "' given, allowed " + names);
    }
  }
}

}  // namespace rootdem::workflow
