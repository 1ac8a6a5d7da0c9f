#pragma once
// `rootdem analyze IMAGE... --out DIR`: measures photographs or masks (DESIGN.md section 4) and
// writes, per image, <stem>.json, <stem>_overlay.png (and on request _debug.png, .rsml, the
// log-log chart), then summary.csv over all of them.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"

namespace rootdem::workflow {

struct AnalyzeImagesOptions {
  std::vector<std::string> images;
  std::string out;
  std::vector<std::string> traces;  // hand-traced RSML, matched to images by stem
  bool debug = false;               // also <stem>_debug.png
  bool rsml = false;                // also <stem>.rsml
  bool plot = true;                 // the log-log charts (matplotlib)
};

struct ImageCallbacks {
  std::function<void(const analysis::Measurement&)> measured;
  std::function<void(const std::string& error)> failed;  // an image that could not be analysed
};

// Analyses every image; one that fails is reported and the rest go on. Throws InputError for
// clashing stems or unmatched traces (before anything is written), for the one image given when it
// fails, and after the others when any failed.
void analyze_images(const analysis::AnalysisOptions& options, const AnalyzeImagesOptions& files, const ImageCallbacks& on);

}  // namespace rootdem::workflow
