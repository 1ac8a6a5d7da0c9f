#pragma once
// What `rootdem report` was asked to do, checked before anything is written.
#include <filesystem>
#include <string>
#include <vector>

namespace rootdem::workflow {

// Seeds per case when --seeds is not given: enough for the 95 % intervals of the paired checks to
// decide (experiments/REPORT.md, "Seed count"), in full and quick runs alike.
inline constexpr int kDefaultReportSeeds = 8;
inline constexpr int kMaxReportSeeds = 64;

struct ReportOptions {
  std::filesystem::path out;
  bool quick = false;
  // Comma-separated: uniform, two_layer, penetrometer, or all (all three).
  std::string cases = "all";
  std::string photos;                 // folder of photographs (optional)
  int seeds = 0;                      // 0: kDefaultReportSeeds
  int jobs = 0;                       // runs at once; 0: the machine's cores
  std::string studies;                // folder written by `rootdem study` (optional)
  std::string scene_uniform;          // default: experiments/scenes/paper_uniform.toml
  std::string scene_two_layer;        // default: experiments/scenes/paper_two_layer.toml
  std::vector<std::string> overrides; // --set key=value, applied to every run after --quick's
  std::vector<std::string> probe_overrides;  // --probe-set key=value, penetrometer runs only, last
  std::vector<std::string> two_layer_overrides;  // --two-layer-set key=value, the two-layer case only, last
  std::vector<std::string> skip_checks;      // names, or "all": listed as not requested
  std::vector<std::string> probes;           // penetrometer variants to run (default: the whole study)
  std::string bed_cache;
  bool figures = true;                // --no-figures (tests): data only, no matplotlib
  bool quiet = false;

  bool wants(const std::string& c) const;
  bool wants_uniform() const { return wants("uniform"); }
  bool wants_two_layer() const { return wants("two_layer"); }
  bool wants_penetrometer() const { return wants("penetrometer"); }
  int seed_count() const { return seeds > 0 ? seeds : kDefaultReportSeeds; }
};

// Fills in defaults (scene paths) and refuses bad input with one line naming the option and the
// allowed values. Touches nothing on disk.
void resolve_report_options(ReportOptions& o);

// Overrides --quick applies to every run, in order (documented in report.html and REPORT.md).
std::vector<std::string> quick_overrides();

}  // namespace rootdem::workflow
