// rootdem check SCENE: validates a scene without running it and prints its critical time step.
#include <CLI/CLI.hpp>
#include <cstdio>
#include "common/json.hpp"

#include "app/commands.hpp"
#include "workflow/scene_stability.hpp"
#include "common/atomic_file.hpp"
#include "sim/scene_toml.hpp"

namespace rootdem::cli {

using namespace rootdem::workflow;

namespace {

struct CheckArgs {
  std::string scene;
  std::vector<std::string> overrides;
  bool all_modes = false;
  std::string json;
};

void run_check(const CheckArgs& a) {
  std::vector<SceneOverride> overrides;
  for (const auto& o : a.overrides) overrides.push_back(parse_override(o));
  const SceneDef scene = load_scene(a.scene, overrides);
  const StabilityReport rep = scene_stability(scene);
  const double dt = scene.numerics.dt_s;
  std::printf("scene            %s (%s)\n", scene.name.c_str(), a.scene.c_str());
  std::printf("dt_s             %.4g (%s, damping %s)\n", dt, integrator_name(scene.numerics.integrator),
              damping_name(scene.contacts.damping));
  std::printf("growth dt_s      %.4g\n", scene.numerics.growth_step_s());
  std::printf("critical dt_s    %.4g, set by %s\n", rep.critical_dt_s, describe_mode(rep.limiting).c_str());
  if (scene.root.enabled)
    std::printf("bed critical     %.4g (root held fixed), set by %s\n", rep.bed_critical_dt_s,
                describe_mode(rep.limiting_bed).c_str());
  std::printf("packed bound     %.4g, set by %s\n", rep.packed_dt_s, describe_mode(rep.limiting_packed).c_str());
  std::printf("dt / critical    %.3f (growth step / critical)\n", scene.numerics.growth_step_s() / rep.critical_dt_s);
  if (dt > rep.packed_dt_s && dt <= rep.critical_dt_s)
    std::printf("note             dt_s is above the conservative packed-element bound; `rootdem study stability` measures\n"
                "                 where a packed bed really fails\n");
  if (a.all_modes)
    for (const auto& m : rep.modes) std::printf("  %-11.4g %s\n", m.dt_crit_s, describe_mode(m).c_str());
  if (!a.json.empty()) {
    nlohmann::json j;
    j["scene"] = a.scene;
    j["dt_s"] = dt;
    j["growth_dt_s"] = scene.numerics.growth_step_s();
    j["critical_dt_s"] = rep.critical_dt_s;
    j["bed_critical_dt_s"] = rep.bed_critical_dt_s;
    j["packed_dt_s"] = rep.packed_dt_s;
    j["limiting"] = {{"where", rep.limiting.where}, {"mode", rep.limiting.mode},
                     {"omega_rad_s", rep.limiting.omega_rad_s}, {"zeta", rep.limiting.zeta}};
    j["passed"] = (scene.root.enabled ? dt <= rep.bed_critical_dt_s : dt <= rep.critical_dt_s) &&
                  scene.numerics.growth_step_s() <= rep.critical_dt_s;
    write_file_atomic(a.json, j.dump(2) + "\n");
  }
  require_stable(scene, rep);
  std::printf("status           ok\n");
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  auto* cmd = app.add_subcommand("check", "Validate a scene and print its critical time step (non-zero exit when dt_s exceeds it)");
  cmd->add_option("scene", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("--set", args->overrides, "Override a scene key: dotted.key=value (repeatable)");
  cmd->add_flag("--modes", args->all_modes, "List the stability limit of every contact mode");
  cmd->add_option("--json", args->json, "Also write the verdict as JSON to this file");
  cmd->callback([args] { run_check(*args); });
}

}  // namespace rootdem::cli
