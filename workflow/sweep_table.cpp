#include "workflow/sweep_table.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

const char* kResultColumns[] = {"root_length_mm", "tip_depth_mm", "tip_x_mm",   "tortuosity", "tortuosity_top",
                                "tortuosity_bottom", "fractal_dimension", "elements", "stiffenings",
                                "cap_reaction_depth_slope_N_per_mm", "wall_time_s", "particle_steps_per_s"};

std::string csv_field(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string unquote(const std::string& v) {
  return v.size() >= 2 && v.front() == '"' && v.back() == '"' ? v.substr(1, v.size() - 2) : v;
}

bool read_summary(const fs::path& run_dir, nlohmann::json& j) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return false;
  try {
    in >> j;
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace

RunState run_state(const fs::path& run_dir, std::string* message) {
  nlohmann::json j;
  if (!read_summary(run_dir, j)) return RunState::Pending;
  const std::string status = j.value("status", "");
  if (message) *message = j.value("message", "");
  if (status == "ok" || status == "stalled") return RunState::Done;
  if (status == "failed") return RunState::Failed;
  return RunState::Pending;
}

void write_sweep_table(const SweepPlan& plan, const fs::path& out) {
  std::ostringstream csv;
  csv << "id,seed";
  for (const auto& k : plan.parameter_keys) csv << ',' << csv_field(k);
  csv << ",status";
  for (const char* c : kResultColumns) csv << ',' << c;
  csv << ",message\n";
  for (const auto& run : plan.runs) {
    csv << run.id << ',' << run.seed;
    for (const auto& p : run.parameters) csv << ',' << csv_field(unquote(p.value));
    nlohmann::json j;
    const bool have = read_summary(out / "runs" / run.id, j);
    csv << ',' << (have ? j.value("status", "unknown") : std::string("pending"));
    for (const char* c : kResultColumns) {
      csv << ',';
      if (have && j.contains(c) && j[c].is_number()) csv << j[c].dump();
    }
    csv << ',' << csv_field(have ? j.value("message", "") : "") << '\n';
  }
  write_file_atomic(out / "sweep.csv", csv.str());
}

}  // namespace rootdem::workflow
