#include "workflow/run_files.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include "analysis/rsml_writer.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/program_paths.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

void write_timeseries_csv(const fs::path& path, const std::vector<TimeseriesRow>& rows) {
  std::ostringstream out;
  out.precision(10);
  // The contract's columns first, in their order; later columns are appended, never inserted.
  out << "t_sim_s,t_exp_h,root_length_mm,tip_x_mm,tip_depth_mm,cap_reaction_N,elements,"
         "surface_heave_mm,stiffenings,element_time_s,growth_work_J\n";
  for (const auto& r : rows)
    out << r.t_sim_s << ',' << r.t_exp_h << ',' << r.root_length_mm << ',' << r.tip_x_mm << ',' << r.tip_depth_mm
        << ',' << r.cap_reaction_N << ',' << r.elements << ',' << r.surface_heave_mm << ',' << r.stiffenings << ','
        << r.element_time_s << ',' << r.growth_work_J << '\n';
  write_file_atomic(path, out.str());
}

void write_root_csv(const fs::path& path, const Snapshot& snap) {
  std::ostringstream out;
  out.precision(9);
  out << "index,x_mm,y_mm,depth_mm,radius_mm\n";
  for (std::size_t k = 0; k < snap.root_chain.size(); ++k) {
    const auto& d = snap.disks[snap.root_chain[k]];
    out << k << ',' << d.x_mm << ',' << d.y_mm << ',' << snap.surface_y_mm - d.y_mm << ',' << d.radius_mm << '\n';
  }
  write_file_atomic(path, out.str());
}

void write_root_rsml(const fs::path& path, const Snapshot& snap, const std::string& scene_name) {
  analysis::RsmlDocument doc;
  doc.unit = "mm";
  doc.software = "rootdem " + rootdem_version();
  doc.user = "rootdem";
  doc.file_key = scene_name + "_t" + std::to_string(snap.t_sim_s);
  analysis::RsmlRoot root;
  root.label = "main root";
  root.accession = analysis::kPrimaryRootTerm;
  for (auto idx : snap.root_chain) {
    const auto& d = snap.disks[idx];
    root.polyline.emplace_back(static_cast<double>(d.x_mm), snap.box_height_mm - d.y_mm);
    root.diameters.push_back(2.0 * d.radius_mm);
  }
  doc.plants.push_back({scene_name, {root}});
  analysis::write_rsml(path, doc);
}

std::vector<TimeseriesSample> read_timeseries(const fs::path& csv) {
  std::vector<TimeseriesSample> rows;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return rows;
  std::map<std::string, std::size_t> col;
  {
    std::stringstream header(line);
    std::size_t k = 0;
    for (std::string name; std::getline(header, name, ',');) col[name] = k++;
  }
  for (const char* need : {"t_sim_s", "t_exp_h", "root_length_mm", "tip_depth_mm", "cap_reaction_N"})
    if (!col.count(need)) throw InputError(csv.string() + ": no column " + need);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(c.empty() ? 0.0 : std::stod(c));
    if (v.size() < col.size()) continue;
    rows.push_back({v[col["t_sim_s"]], v[col["t_exp_h"]], v[col["root_length_mm"]], v[col["tip_depth_mm"]],
                    v[col["cap_reaction_N"]]});
  }
  return rows;
}

}  // namespace rootdem::workflow
