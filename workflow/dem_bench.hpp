#pragma once
// `rootdem bench`: throughput of the DEM on a scene's settled bed (the paper's 28,258-disk bed by
// default), in particle-steps per second (the unit LAMMPS reports as atom-steps/s), with the time
// of each step phase, the pair counts and, optionally, a consolidation from scratch and the growth.
#include <cstdint>
#include "common/json.hpp"
#include <string>
#include <vector>

namespace rootdem::workflow {

struct DemBenchOptions {
  std::string scene;                   // empty: the built-in paper scene
  std::vector<std::string> overrides;  // dotted.key=value
  int threads = 0;                     // 0: the scene's
  std::uint64_t steps = 4000;          // steps timed on the settled bed
  std::string bed_cache_dir;           // empty: the default bed cache
  bool consolidation = false;          // also time a consolidation from scratch
  bool growth = false;                 // also time the scene's growth phase on the bed
  bool quiet = false;                  // no progress line
};

// Runs the benchmark; the figures as written to bench.json.
nlohmann::json run_dem_bench(const DemBenchOptions& options);

}  // namespace rootdem::workflow
