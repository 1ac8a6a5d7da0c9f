#include "workflow/scene_stability.hpp"

#include <algorithm>
#include <sstream>

#include "common/error.hpp"
#include "sim/species.hpp"

namespace rootdem::workflow {

const char* integrator_name(Integrator i) { return i == Integrator::Leapfrog ? "leapfrog" : "verlet_predicted"; }

const char* damping_name(DampingRule d) {
  return d == DampingRule::Table ? "table" : d == DampingRule::LighterMass ? "lighter_mass" : "pair_critical";
}

StabilityReport scene_stability(const SceneDef& scene) {
  return predict_stability(scene, build_species_table(scene));
}

std::string describe_mode(const ModeLimit& m) {
  std::ostringstream out;
  out.precision(3);
  out << m.where << ", " << m.mode << " (ω = " << m.omega_rad_s << " rad/s, ζ = " << m.zeta << ")";
  return out.str();
}

double step_ratio(const SceneDef& scene, const StabilityReport& report) {
  const double bed = scene.numerics.dt_s / (scene.root.enabled ? report.bed_critical_dt_s : report.critical_dt_s);
  return std::max(bed, scene.numerics.growth_step_s() / report.critical_dt_s);
}

void require_stable(const SceneDef& scene, const StabilityReport& report) {
  // The bed consolidates at dt_s with the root held fixed; growth runs at the growth step with the
  // root chain's modes as well.
  const double bed_limit = scene.root.enabled ? report.bed_critical_dt_s : report.critical_dt_s;
  const ModeLimit& bed_mode = scene.root.enabled ? report.limiting_bed : report.limiting;
  std::ostringstream out;
  out.precision(3);
  if (scene.numerics.dt_s > bed_limit) {
    out << scene.source.string() << ": [numerics] dt_s = " << scene.numerics.dt_s
        << " s exceeds the critical time step " << bed_limit << " s set by " << describe_mode(bed_mode)
        << "; allowed (0, " << bed_limit << "] s";
    throw InputError(out.str());
  }
  const double growth = scene.numerics.growth_step_s();
  if (growth > report.critical_dt_s) {
    out << scene.source.string() << ": [numerics] " << (scene.numerics.growth_dt_s > 0 ? "growth_dt_s" : "dt_s")
        << " = " << growth << " s exceeds the growth phase's critical time step " << report.critical_dt_s
        << " s set by " << describe_mode(report.limiting) << "; allowed (0, " << report.critical_dt_s
        << "] s (set numerics.growth_dt_s for the growth phase alone)";
    throw InputError(out.str());
  }
}

}  // namespace rootdem::workflow
