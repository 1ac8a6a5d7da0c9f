#include "workflow/analyze_images.hpp"

#include <map>
#include <optional>

#include "analysis/architecture_rsml.hpp"
#include "analysis/loglog_plot.hpp"
#include "analysis/measurement_json.hpp"
#include "analysis/overlay.hpp"
#include "analysis/summary_csv.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/program_paths.hpp"
#include "workflow/memory_reuse.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;
namespace an = rootdem::analysis;

namespace {

// Pairs every trace with the image of the same stem; a single image and a single trace pair
// whatever their names.
std::map<std::string, fs::path> match_traces(const std::vector<fs::path>& images, const std::vector<std::string>& traces) {
  std::map<std::string, fs::path> by_stem;
  if (traces.empty()) return by_stem;
  if (images.size() == 1 && traces.size() == 1) {
    by_stem[images.front().string()] = traces.front();
    return by_stem;
  }
  for (const std::string& t : traces) {
    const std::string stem = fs::path(t).stem().string();
    bool found = false;
    for (const fs::path& image : images) {
      if (image.stem().string() == stem) {
        by_stem[image.string()] = t;
        found = true;
      }
    }
    if (!found) throw InputError(t + ": matches no image stem, allowed a trace named like its image (<stem>.rsml)");
  }
  return by_stem;
}

void refuse_clashing_stems(const std::vector<fs::path>& images) {
  std::map<std::string, std::string> stems;
  for (const fs::path& p : images) {
    const auto [it, fresh] = stems.emplace(p.stem().string(), p.string());
    if (!fresh) throw InputError(p.string() + ": same file stem as " + it->second + ", allowed images with distinct stems (outputs are named <stem>.json)");
  }
}

// One image's files in `out`; its measurement moves out of `a`.
void write_image_files(an::Analysis& a, const fs::path& image, const fs::path& out, const AnalyzeImagesOptions& args) {
  const std::string stem = image.stem().string();
  an::write_measurement_json(out / (stem + ".json"), a.measurement);
  an::write_overlay(out / (stem + "_overlay.png"), a);
  if (args.debug) an::write_debug_overlay(out / (stem + "_debug.png"), a);
  if (args.rsml)
    an::write_rsml(out / (stem + ".rsml"),
                   an::architecture_document(a.architecture, an::distance_to_background(a.images.mask), a.images.origin,
                                             stem, "rootdem " + rootdem_version()));
}

}  // namespace

void analyze_images(const an::AnalysisOptions& options, const AnalyzeImagesOptions& args, const ImageCallbacks& on) {
  reuse_freed_memory();
  std::vector<fs::path> images(args.images.begin(), args.images.end());
  refuse_clashing_stems(images);
  const std::map<std::string, fs::path> traces = match_traces(images, args.traces);
  const fs::path out(args.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw EnvironmentError(args.out + ": cannot create the output directory (" + ec.message() + ")");

  std::vector<an::Measurement> measurements;
  measurements.reserve(images.size());
  std::vector<an::SummaryRow> rows;
  std::vector<std::pair<fs::path, fs::path>> plots;
  int failures = 0;
  for (const fs::path& image : images) {
    const auto trace = traces.find(image.string());
    try {
      an::Analysis a = an::analyze_image(image, options, trace == traces.end() ? std::nullopt : std::optional<fs::path>(trace->second));
      write_image_files(a, image, out, args);
      plots.emplace_back(out / (image.stem().string() + ".json"), out / (image.stem().string() + "_loglog.png"));
      if (on.measured) on.measured(a.measurement);
      measurements.push_back(std::move(a.measurement));
      rows.push_back({image.string(), "", nullptr});
    } catch (const InputError& e) {
      if (images.size() == 1) throw;
      if (on.failed) on.failed(e.what());
      rows.push_back({image.string(), e.what(), nullptr});
      ++failures;
    }
  }
  // `measurements` was reserved up front, so pointers into it stay valid.
  std::size_t next = 0;
  for (an::SummaryRow& row : rows)
    if (row.error.empty()) row.measurement = &measurements[next++];
  if (!measurements.empty()) write_file_atomic(out / "summary.csv", an::summary_csv(rows));
  if (args.plot) an::write_loglog_plots(plots);
  if (failures > 0)
    throw InputError(std::to_string(failures) + " of " + std::to_string(images.size()) +
                     " images could not be analysed (see the messages above)");
}

}  // namespace rootdem::workflow
