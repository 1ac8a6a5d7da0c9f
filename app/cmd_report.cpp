// rootdem report [--quick] [--cases uniform,two_layer,penetrometer|all] [--photos DIR] [--seeds N] --out DIR:
// the paper reproduced, checked and put beside photographs (DESIGN.md section 4).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/commands.hpp"
#include "workflow/report_job.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace rootdem::cli {

using namespace rootdem::workflow;

void add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Reproduce the paper: ensembles, penetrometer, figures, checks -> report.html and report.json");
  cmd->add_option("--out", o->out, "Report folder (report.html, report.json, figures/, ensembles/)")->required();
  cmd->add_flag("--quick", o->quick, "Coarser run for CI: half-width bed, 0.5 s consolidation, five frames");
  cmd->add_option("--cases", o->cases, "uniform, two_layer, penetrometer (comma-separated) or all (default)");
  cmd->add_option("--photos", o->photos, "Folder of root photographs to measure and compare (default none)");
  cmd->add_option("--seeds", o->seeds, "Packings per case (default " + std::to_string(kDefaultReportSeeds) + ")")
      ->check(CLI::Range(1, kMaxReportSeeds));
  cmd->add_option("--jobs", o->jobs, "Runs at once (default: cores)")->check(CLI::Range(1, 64));
  cmd->add_option("--studies", o->studies, "Folder written by `rootdem study`: embed its charts and headline numbers");
  cmd->add_option("--bed-cache", o->bed_cache, "Folder of consolidated beds (default $ROOTDEM_BED_CACHE or ~/.cache)");
  cmd->add_option("--set", o->overrides, "Scene override key=value for every run (after --quick's)");
  cmd->add_option("--probe-set", o->probe_overrides, "Scene override key=value for the penetrometer runs only (last)");
  // For tests: other scene files, checks left out (listed as not requested), no matplotlib.
  cmd->add_option("--scene-uniform", o->scene_uniform, "Scene of the uniform case (and of the penetrometer's beds)")->group("");
  cmd->add_option("--scene-two-layer", o->scene_two_layer, "Scene of the two-layer case")->group("");
  cmd->add_option("--skip-check", o->skip_checks, "Leave a check out (NAME or all): listed as not requested")->group("");
  cmd->add_option("--two-layer-set", o->two_layer_overrides, "Scene override key=value for the two-layer case only (last)")->group("");
  cmd->add_option("--probes", o->probes, "Penetrometer variants to run (default the whole study)")->group("");
  cmd->add_flag("!--no-figures", o->figures, "Write the figures' data but draw no figure")->group("");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o] {
    const ReportOutcome r = run_report(*o);
    std::printf("report: %s\n", (o->out / "report.html").string().c_str());
    // The summary says which of "all evaluated checks passed", "failed", "inconclusive" and
    // "nothing evaluated" it is; main.cpp turns the error's type into the exit status (0, 1, 5, 5).
    const std::string line = r.summary + " (see " + (o->out / "report.json").string() + ")";
    switch (r.verdict) {
      case ReportVerdict::passed: std::fprintf(stderr, "rootdem report: %s\n", line.c_str()); break;
      case ReportVerdict::failed: throw RunFailed(line);
      case ReportVerdict::inconclusive:
      case ReportVerdict::nothing_evaluated: throw Inconclusive(line);
    }
  });
}

}  // namespace rootdem::cli
