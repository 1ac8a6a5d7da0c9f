#pragma once
// A sweep file names a base scene, parameters (dotted scene keys) with lists or ranges of values,
// fixed overrides and seeds; it expands to the cross product of runs. A run's id depends only on
// its seed and parameter values, so a sweep can be resumed or extended without renumbering.
//
//   [sweep]
//   scene = "../scenes/paper_uniform.toml"   # relative to the sweep file
//   seeds = 4                                # 1..4, or a list [1, 7, 9]
//   [parameters]
//   "root.elongation_rate_mm_s" = [600.0, 900.0]
//   "numerics.dt_s" = {start = 1.0e-5, stop = 2.5e-5, count = 4}
//   [overrides]
//   "growth.duration_s" = 0.05
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sim/scene_toml.hpp"

namespace rootdem::workflow {

struct SweepRun {
  std::string id;                          // e.g. "s1-3fa2c9e1"
  std::uint64_t seed = 1;
  std::vector<SceneOverride> parameters;   // this run's parameter values (in sweep order)
};

struct SweepPlan {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path scene;             // resolved path of the base scene
  std::vector<std::string> parameter_keys;
  std::vector<SceneOverride> overrides;    // applied to every run
  std::vector<SweepRun> runs;              // in expansion order
  // Every --set a run passes to `simulate`: overrides, then its parameters, then its seed.
  std::vector<SceneOverride> assignments(const SweepRun& run) const;
};

// Reads and expands a sweep file; refuses unknown keys (in the sweep file and, by loading each
// run's scene once, in the parameters) before anything runs.
SweepPlan load_sweep(const std::filesystem::path& path);

// A sweep file of seeds 1..seeds of one scene with fixed overrides (TOML literals by dotted key),
// as the studies write them; `comment` becomes the file's first line.
struct SweepFile {
  std::string comment;
  std::string name;
  std::filesystem::path scene;
  int seeds = 1;
  std::map<std::string, std::string> overrides;
};

// Writes `sweep` to `path` through toml++ (atomically). Throws InputError for an override value
// that is not a TOML literal.
void write_sweep_file(const std::filesystem::path& path, const SweepFile& sweep);

}  // namespace rootdem::workflow
