// rootdem study stability|speed-accuracy|flexibility [--quick] --out DIR: the studies (data + charts).
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "workflow/study_flexibility.hpp"
#include "workflow/study_speed_accuracy.hpp"
#include "workflow/study_stability.hpp"
#include "common/error.hpp"

namespace rootdem::cli {

using namespace rootdem::workflow;

namespace {

struct StudyArgs {
  std::string name;
  std::string out;
  StudyOptions options;
};

}  // namespace

void add_study_command(CLI::App& app) {
  auto args = std::make_shared<StudyArgs>();
  auto* cmd = app.add_subcommand("study", "Studies: stability (where methods fail), speed-accuracy (Pareto front), flexibility (tip force against bending stiffness)");
  cmd->add_option("study", args->name, "stability, speed-accuracy or flexibility")->required();
  cmd->add_option("--out", args->out, "Output directory (JSON, CSV, PNG charts)")->required();
  cmd->add_flag("--quick", args->options.quick, "Small scene and few seeds (a few minutes)");
  cmd->add_option("--bed-cache", args->options.bed_cache_dir, "Folder of consolidated beds (speed-accuracy, flexibility)");
  cmd->callback([args] {
    args->options.out = args->out;
    if (args->name == "stability") return run_stability_study(args->options);
    if (args->name == "speed-accuracy") return run_speed_accuracy_study(args->options);
    if (args->name == "flexibility") return run_flexibility_study(args->options);
    throw InputError("unknown study '" + args->name + "', allowed stability, speed-accuracy or flexibility");
  });
}

}  // namespace rootdem::cli
