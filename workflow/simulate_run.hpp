#pragma once
// `rootdem simulate` as a function, so the sweep and report commands can run scenes the same way.
#include <string>
#include <vector>

namespace rootdem::workflow {

struct SimulateArgs {
  std::string scene;
  std::string out;
  std::vector<std::string> overrides;
  std::string bed_cache_dir;
  bool bed_cache = true;
  int threads = 0;
  // A file holding the run's thread count, re-read every second (a sweep hands a run the cores
  // other runs freed); empty: the count stays fixed.
  std::string threads_file;
  double scale_px_per_mm = 0;
  bool render = true;
  bool resume = false;
  bool allow_unstable = false;
  bool quiet = false;
};

// Runs one scene into args.out. Throws InputError (bad input) or SimulationError (blow-up; the
// run's summary.json then records status "failed").
void run_simulate(const SimulateArgs& args);

}  // namespace rootdem::workflow
