// rootdem compare RUN_DIR PHOTO --out DIR: the side-by-side figure of a simulated and a
// photographed root on its own (PNG + the JSON of its numbers).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <opencv2/core/utils/logger.hpp>

#include "app/commands.hpp"
#include "workflow/side_by_side.hpp"
#include "common/error.hpp"

namespace rootdem::cli {

using namespace rootdem::workflow;

namespace {

struct CompareArgs {
  std::string run_dir, photo, out;
};

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Side-by-side figure: a simulated root beside a photograph, D ± CI and length");
  cmd->add_option("run_dir", args->run_dir, "A finished `rootdem simulate` run folder")->required();
  cmd->add_option("photo", args->photo, "Root photograph (PNG, JPEG, TIFF); a <stem>.rsml beside it is compared too")->required();
  cmd->add_option("--out", args->out, "Output folder (compare.png, compare.json, the two overlays)")->required();
  cmd->callback([args] {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
    if (!std::filesystem::is_directory(args->run_dir))
      throw InputError("RUN_DIR: folder '" + args->run_dir + "' not found, allowed a finished `rootdem simulate` run");
    RendererPool pool;
    const auto j = write_side_by_side(args->run_dir, args->photo, args->out, "compare", pool);
    auto line = [](const char* what, const nlohmann::json& m) {
      if (m["fractal_dimension"].is_null())
        std::printf("%-10s D not measured (%s)\n", what, m.value("status", "").c_str());
      else
        std::printf("%-10s D = %.4f [%.4f, %.4f], length %.1f %s\n", what, m["fractal_dimension"].get<double>(),
                    m["fractal_dimension_ci95"][0].get<double>(), m["fractal_dimension_ci95"][1].get<double>(),
                    m["length_mm"].is_null() ? m["length_px"].get<double>() : m["length_mm"].get<double>(),
                    m["length_mm"].is_null() ? "px" : "mm");
    };
    line("simulation", j["simulation"]);
    line("photo", j["photo"]);
    std::printf("figure     %s\n", (std::filesystem::path(args->out) / "compare.png").string().c_str());
  });
}

}  // namespace rootdem::cli
