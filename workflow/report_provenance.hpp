#pragma once
// Where a report's numbers came from: program version and commit, library versions, machine.
#include "common/json.hpp"
#include <string>

namespace rootdem::workflow {

// {rootdem_version, rootdem_commit, libraries: {opencv, gsl, eigen, nlohmann_json, cli11, tomlplusplus,
// gl_renderer}, machine: {...}, python}
nlohmann::json report_provenance(const std::string& gl_renderer);

}  // namespace rootdem::workflow
