#include "workflow/sweep_table.hpp"

#include <fstream>
#include "common/json.hpp"
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "workflow/run_summary.hpp"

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

// The cells of one CSV record starting at `pos` (RFC 4180 quoting, as csv_field writes it); `pos`
// ends past the record's newline.
std::vector<std::string> csv_record(const std::string& text, std::size_t& pos) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (; pos < text.size(); ++pos) {
    const char c = text[pos];
    if (quoted) {
      if (c == '"' && pos + 1 < text.size() && text[pos + 1] == '"') cells.back() += '"', ++pos;
      else if (c == '"') quoted = false;
      else cells.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c == '\n') {
      ++pos;
      break;
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace

RunState run_state(const fs::path& run_dir, std::string* message) {
  const auto j = read_summary(run_dir);
  if (!j) return RunState::Pending;
  const std::string status = j->value("status", "");
  if (message) *message = j->value("message", "");
  if (is_finished(status)) return RunState::Done;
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
    const auto summary = read_summary(out / "runs" / run.id);
    const bool have = summary.has_value();
    const nlohmann::json j = summary.value_or(nlohmann::json::object());
    csv << ',' << (have ? j.value("status", "unknown") : std::string("pending"));
    for (const char* c : kResultColumns) {
      csv << ',';
      if (have && j.contains(c) && j[c].is_number()) csv << j[c].dump();
    }
    csv << ',' << csv_field(have ? j.value("message", "") : "") << '\n';
  }
  write_file_atomic(out / "sweep.csv", csv.str());
}

SweepTable read_sweep_table(const fs::path& csv) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw InputError(csv.string() + ": cannot read (no such file)");
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  SweepTable table;
  std::size_t pos = 0;
  table.columns = csv_record(text, pos);
  while (pos < text.size()) {
    const std::vector<std::string> cells = csv_record(text, pos);
    if (cells.size() > table.columns.size())
      throw InputError(csv.string() + ": a row has " + std::to_string(cells.size()) + " cells, allowed " +
                       std::to_string(table.columns.size()) + " (the header's)");
    auto& row = table.rows.emplace_back();
    for (std::size_t k = 0; k < cells.size(); ++k) row[table.columns[k]] = cells[k];
  }
  return table;
}

}  // namespace rootdem::workflow
