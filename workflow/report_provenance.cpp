#include "workflow/report_provenance.hpp"

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <gsl/gsl_version.h>
#include <opencv2/core/version.hpp>
#include <toml++/toml.h>

#include "workflow/machine_info.hpp"
#include "common/plot_runner.hpp"
#include "common/program_paths.hpp"

namespace rootdem::workflow {

nlohmann::json report_provenance(const std::string& gl_renderer) {
  nlohmann::json j;
  j["rootdem_version"] = rootdem_version();
  j["rootdem_commit"] = rootdem_git_commit();
  j["libraries"] = {
      {"opencv", CV_VERSION},
      {"gsl", GSL_VERSION},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                    std::to_string(EIGEN_MINOR_VERSION)},
      {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                            "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
      {"cli11", CLI11_VERSION},
      {"tomlplusplus", std::to_string(TOML_LIB_MAJOR) + "." + std::to_string(TOML_LIB_MINOR) + "." +
                           std::to_string(TOML_LIB_PATCH)},
      {"gl_renderer", gl_renderer},
  };
  j["plot_python"] = plot_python();
  j["machine"] = machine_info();
  return j;
}

}  // namespace rootdem::workflow
