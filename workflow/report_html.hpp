#pragma once
// report.html from report.json's content: readable offline, figures beside it (figures/*.png).
#include "common/json.hpp"
#include <string>

namespace rootdem::workflow {

std::string report_html(const nlohmann::json& report);

}  // namespace rootdem::workflow
